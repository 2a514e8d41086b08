// Planar rigid transforms and their uncertainty (ROS-free). SI units: metres, radians.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace laser_odom {
/// Wraps an angle to (-pi, pi] [rad].
inline double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

/// Pose of frame B in frame A: x, y [m], yaw [rad]. Written T_A_B.
struct Pose2D {
  double x{0.0};    ///< [m]
  double y{0.0};    ///< [m]
  double yaw{0.0};  ///< [rad]

  Pose2D() = default;
  Pose2D(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(wrapAngle(yaw_)) {}

  /// T_A_C = T_A_B (+) T_B_C.
  Pose2D operator*(const Pose2D& b) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2D(x + c * b.x - s * b.y, y + s * b.x + c * b.y, yaw + b.yaw);
  }
  /// T_B_A.
  Pose2D inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2D(-c * x - s * y, s * x - c * y, -yaw);
  }
  Eigen::Vector3d vec() const { return {x, y, yaw}; }
  double norm() const { return std::hypot(x, y); }
};

/// T_a_b given T_w_a and T_w_b: the increment from a to b.
inline Pose2D between(const Pose2D& a, const Pose2D& b) { return a.inverse() * b; }

/// Linear interpolation between two poses (yaw along the shortest arc), s in [0, 1].
inline Pose2D interpolate(const Pose2D& a, const Pose2D& b, double s) {
  return Pose2D(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * wrapAngle(b.yaw - a.yaw));
}

/// Covariance of c = a * b (first order): J_a Ca J_a^T + J_b Cb J_b^T, a and b independent.
inline Eigen::Matrix3d composeCovariance(const Pose2D& a, const Eigen::Matrix3d& cov_a,
                                         const Pose2D& b, const Eigen::Matrix3d& cov_b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * b.x - c * b.y;
  ja(1, 2) = c * b.x - s * b.y;
  Eigen::Matrix3d jb = Eigen::Matrix3d::Zero();
  jb << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return ja * cov_a * ja.transpose() + jb * cov_b * jb.transpose();
}
}  // namespace laser_odom
