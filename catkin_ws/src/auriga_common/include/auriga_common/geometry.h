// Planar geometry of the stack, ROS-free: points, poses (x, y, theta) and the rigid transforms
// between frames. SI units (m, rad); frames follow REP-103 (x forward, y left, theta
// counter-clockwise). Yaw <-> quaternion and message conversions are in ros_geometry.h.
//
// A pose `T_a_b` is frame b seen from frame a: b's origin in a's coordinates and the angle from
// a's x axis to b's. Then compose(T_a_b, T_b_c) = T_a_c, inverse(T_a_b) = T_b_a and
// between(T_w_a, T_w_b) = T_a_b (b seen from a: e.g. a world pose seen from `map`, whose origin is
// the world's start pose).
#pragma once

#include <auriga_common/units.h>

#include <cmath>

namespace auriga_common {

/// A point or a vector of the plane.
struct Vec2 {
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
};

/// A frame's pose in another, or a body's pose.
struct Pose2D {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad] heading (yaw), not necessarily wrapped
};

/// [m] distance of the pose's origin from the frame's: the length of an increment's translation.
inline double translationNorm(const Pose2D& p) { return std::hypot(p.x, p.y); }

/// Smallest signed angle from `b` to `a`, in (-pi, pi].
inline double angleDifference(double a, double b) { return wrapAngle(a - b); }

/// The same pose with its heading wrapped to (-pi, pi].
inline Pose2D normalized(const Pose2D& p) { return {p.x, p.y, wrapAngle(p.theta)}; }

/// T_a_c = T_a_b (+) T_b_c.
inline Pose2D compose(const Pose2D& a_b, const Pose2D& b_c) {
  const double c = std::cos(a_b.theta), s = std::sin(a_b.theta);
  return {a_b.x + c * b_c.x - s * b_c.y, a_b.y + s * b_c.x + c * b_c.y, a_b.theta + b_c.theta};
}

/// T_b_a from T_a_b.
inline Pose2D inverse(const Pose2D& a_b) {
  const double c = std::cos(a_b.theta), s = std::sin(a_b.theta);
  return {-c * a_b.x - s * a_b.y, s * a_b.x - c * a_b.y, -a_b.theta};
}

/// A point of frame b (`p_b`) in frame a, given T_a_b.
inline Vec2 transformPoint(const Pose2D& a_b, const Vec2& p_b) {
  const double c = std::cos(a_b.theta), s = std::sin(a_b.theta);
  return {a_b.x + c * p_b.x - s * p_b.y, a_b.y + s * p_b.x + c * p_b.y};
}

/// A point of frame w (`p_w`) seen from frame a, given T_w_a: the inverse of transformPoint.
inline Vec2 pointInFrame(const Pose2D& w_a, const Vec2& p_w) {
  const double dx = p_w.x - w_a.x, dy = p_w.y - w_a.y;
  const double c = std::cos(w_a.theta), s = std::sin(w_a.theta);
  return {c * dx + s * dy, -s * dx + c * dy};
}

/// T_a_b from T_w_a and T_w_b: pose b seen from frame a, heading wrapped to (-pi, pi].
inline Pose2D between(const Pose2D& w_a, const Pose2D& w_b) {
  const Vec2 p = pointInFrame(w_a, {w_b.x, w_b.y});
  return {p.x, p.y, angleDifference(w_b.theta, w_a.theta)};
}

/// Linear interpolation from `a` (s = 0) to `b` (s = 1), the heading along the shorter arc.
inline Pose2D interpolate(const Pose2D& a, const Pose2D& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
          a.theta + s * angleDifference(b.theta, a.theta)};
}

}  // namespace auriga_common
