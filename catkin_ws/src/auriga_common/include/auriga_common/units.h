// Units and angles, ROS-free. SI inside the stack (m, s, rad); degrees only at the edges (YAML,
// logs, plots), converted with these.
#pragma once

#include <cmath>

namespace auriga_common {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;  ///< [rad] one degree: `60 * kDeg`

constexpr double deg2rad(double deg) { return deg * kDeg; }
constexpr double rad2deg(double rad) { return rad / kDeg; }

/// An angle wrapped to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace auriga_common
