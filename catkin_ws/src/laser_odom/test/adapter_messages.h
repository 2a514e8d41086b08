// Messages of the adapter tests (no master): a LaserScan from ranges and an Odometry from a pose.
#pragma once

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

#include <vector>

#include "laser_odom/ros_adapter.h"

namespace adapter_messages {
inline sensor_msgs::LaserScan makeScan(double t, const std::vector<float>& r, double amin,
                                       double inc) {
  sensor_msgs::LaserScan s;
  s.header.stamp = ros::Time(t);
  s.header.frame_id = "laser";
  s.angle_min = static_cast<float>(amin);
  s.angle_increment = static_cast<float>(inc);
  s.angle_max = static_cast<float>(amin + inc * (r.size() - 1));
  s.range_min = 0.05f;
  s.range_max = 30.0f;
  s.ranges = r;
  return s;
}

inline nav_msgs::Odometry makeOdom(double t, const laser_odom::Pose2D& p) {
  nav_msgs::Odometry o;
  o.header.stamp = ros::Time(t);
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose.pose = laser_odom::toPoseMsg(p);
  return o;
}
}  // namespace adapter_messages
