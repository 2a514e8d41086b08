// laser_odom's planar poses: auriga_common's Pose2D (x, y, theta [rad]; geometry.h), the headings
// of its estimates kept wrapped to (-pi, pi] (normalized), its Eigen view and the first-order
// covariance of a composition (ROS-free). A pose T_A_B is frame B seen from frame A.
#pragma once

#include <auriga_common/geometry.h>

#include <Eigen/Core>
#include <cmath>

namespace laser_odom {
using auriga_common::between;
using auriga_common::compose;
using auriga_common::interpolate;
using auriga_common::inverse;
using auriga_common::normalized;
using auriga_common::Pose2D;
using auriga_common::translationNorm;
using auriga_common::wrapAngle;

/// (x, y, theta) as a vector, for the estimator's linear algebra.
inline Eigen::Vector3d toVector(const Pose2D& p) { return {p.x, p.y, p.theta}; }

/// Covariance of c = compose(a, b) (first order): J_a Ca J_a^T + J_b Cb J_b^T, a and b
/// independent.
inline Eigen::Matrix3d composeCovariance(const Pose2D& a, const Eigen::Matrix3d& cov_a,
                                         const Pose2D& b, const Eigen::Matrix3d& cov_b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * b.x - c * b.y;
  ja(1, 2) = c * b.x - s * b.y;
  Eigen::Matrix3d jb = Eigen::Matrix3d::Zero();
  jb << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return ja * cov_a * ja.transpose() + jb * cov_b * jb.transpose();
}
}  // namespace laser_odom
