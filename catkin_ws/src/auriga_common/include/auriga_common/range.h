// Allowed intervals of configuration values and how messages print numbers. ROS-free, shared by
// the YAML reader (yaml_reader.h) and the ROS parameter reader (ros_params.h).
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

namespace auriga_common {

/// A number as messages show it: the stream's default (6 significant digits), and the infinities
/// as YAML writes them (.inf, -.inf), so that a message can be pasted back into a file.
inline std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << v;
  return s.str();
}

/// A number with `digits` after the point ("%.*f"), "n/a" when it is not finite: the status
/// values of /diagnostics.
inline std::string formatFixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// An interval of allowed values, closed unless an end is marked open. NaN is never inside.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool open_lo = false;
  bool open_hi = false;

  /// [lo, hi]
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]: a positive length, period, rate...
  static Range leftOpen(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi)
  static Range rightOpen(double lo, double hi) { return {lo, hi, false, true}; }

  bool contains(double v) const {
    if (std::isnan(v)) return false;
    const bool above = open_lo ? v > lo : v >= lo;
    const bool below = open_hi ? v < hi : v <= hi;
    return above && below;
  }

  /// "[0, 50]", "(0, 50]", "[0, .inf]"
  std::string str() const {
    return (open_lo ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (open_hi ? ")" : "]");
  }
};

}  // namespace auriga_common
