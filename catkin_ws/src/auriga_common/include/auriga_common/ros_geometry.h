// ROS adapter of geometry.h: planar poses <-> geometry_msgs, yaw <-> quaternion (tf2). Header
// only (tf2, geometry_msgs). A planar pose is a rotation about z only; z, roll and pitch are zero.
#pragma once

#include <auriga_common/geometry.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

namespace auriga_common {

/// The rotation about z by `yaw` [rad].
inline geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

/// The yaw [rad, (-pi, pi]] of a rotation (its heading when roll and pitch are small).
inline double quaternionToYaw(const geometry_msgs::Quaternion& m) {
  return tf2::getYaw(tf2::Quaternion(m.x, m.y, m.z, m.w));
}

inline geometry_msgs::Pose toPoseMsg(const Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = yawToQuaternion(p.theta);
  return m;
}

inline Pose2D fromPoseMsg(const geometry_msgs::Pose& m) {
  return {m.position.x, m.position.y, quaternionToYaw(m.orientation)};
}

inline geometry_msgs::Transform toTransformMsg(const Pose2D& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.x;
  t.translation.y = p.y;
  t.rotation = yawToQuaternion(p.theta);
  return t;
}

}  // namespace auriga_common
