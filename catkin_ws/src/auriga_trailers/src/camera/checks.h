// Private helpers of the camera library: the messages of refused values (CameraError).
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "auriga_trailers/camera/camera_types.h"

namespace auriga_trailers {
namespace camera {
namespace detail {

inline std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// CameraError "<name> = <value>: must be <range>".
[[noreturn]] inline void fail(const std::string& name, double value, const std::string& range) {
  throw CameraError(name + " = " + fmt(value) + ": must be " + range);
}

inline void requireFinite(const std::string& name, double v) {
  if (!std::isfinite(v)) fail(name, v, "finite");
}
inline void requirePositive(const std::string& name, double v) {
  if (!std::isfinite(v) || v <= 0.0) fail(name, v, "> 0 and finite");
}
inline void requireNonNegative(const std::string& name, double v) {
  if (!std::isfinite(v) || v < 0.0) fail(name, v, ">= 0 and finite");
}

}  // namespace detail
}  // namespace camera
}  // namespace auriga_trailers
