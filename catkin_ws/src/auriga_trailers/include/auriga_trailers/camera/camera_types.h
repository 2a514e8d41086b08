// Types every part of the camera library shares: its error and colours. ROS-free.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace auriga_trailers {
namespace camera {

/// Thrown on an invalid parameter, PTZ command or scene item; the message names it, its value and
/// the allowed range.
class CameraError : public std::invalid_argument {
 public:
  explicit CameraError(const std::string& what) : std::invalid_argument(what) {}
};

/// 8-bit colour, red/green/blue (the renderer writes BGR images, as OpenCV and `bgr8` expect).
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

}  // namespace camera
}  // namespace auriga_trailers
