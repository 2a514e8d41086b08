// Thin ROS adapter of the simulator: message conversions (no node handles, no tf broadcasters),
// so that they can be unit-tested without a roscore. Frames follow docs/architecture.md.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "auriga_trailers/camera/camera_model.h"
#include "auriga_trailers/sim/sensors.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"

namespace auriga_trailers {
namespace sim_ros {

/// Unit frame names: base_link, trailer_1, ... (index 0 = tractor).
std::string unitFrame(std::size_t unit);

/// /odom: pose in `odom`, twist in `base_link`, covariances from the odometry parameters.
nav_msgs::Odometry toOdometry(const sim::OdometrySensor::Reading& r, const sim::OdometryParams& p,
                              const ros::Time& stamp);

/// odom -> base_link from the same reading.
geometry_msgs::TransformStamped odomTransform(const sim::OdometrySensor::Reading& r,
                                              const ros::Time& stamp);

/// /hitch_angles: names hitch_1..hitch_N, positions [rad] (NaN for a failed sensor).
sensor_msgs::JointState toHitchAngles(const std::vector<double>& beta, const ros::Time& stamp);

/// /scan in frame `laser`, REP-117 special values kept. The simulated scan is instantaneous
/// (time_increment 0), scan_time is the period.
sensor_msgs::LaserScan toScan(const std::vector<float>& ranges, const sim::Fan& fan,
                              const sim::LaserParams& p, const ros::Time& stamp);

/// /ground_truth/<unit>: pose in `map`, twist in the unit's frame, zero covariance.
nav_msgs::Odometry toGroundTruth(const Pose2D& pose_in_map, const Twist2D& twist, std::size_t unit,
                                 const ros::Time& stamp);

/// A planar transform parent -> child.
geometry_msgs::TransformStamped planarTransform(const Pose2D& p, const std::string& parent,
                                                const std::string& child, const ros::Time& stamp);

/// Transform of a PTZ joint: rotation about z (pan) or y (tilt) by `angle` [rad].
geometry_msgs::TransformStamped jointTransform(double angle, bool about_z,
                                               const std::string& parent, const std::string& child,
                                               const ros::Time& stamp);

/// A BGR CV_8UC3 image as a `bgr8` sensor_msgs/Image (rows copied, no padding).
sensor_msgs::ImagePtr toImage(const cv::Mat& bgr, const ros::Time& stamp, const std::string& frame);

/// camera_info of a pinhole camera without distortion (plumb_bob, D = 0, R = I) for `header`.
sensor_msgs::CameraInfoPtr toCameraInfo(const camera::Intrinsics& k,
                                        const std_msgs::Header& header);

/// /ground_truth/path: the trail of the tractor's true axle midpoint in `map`, a pose every
/// 0.1 s of simulated time, the last 6000 (10 min).
class PathTrail {
 public:
  PathTrail();
  /// Adds the pose of `stamp` when 0.1 s have passed since the last one kept. Returns true when
  /// the path is due for publishing (every 10th pose kept: once a second).
  bool add(const Pose2D& pose_in_map, const ros::Time& stamp);
  const nav_msgs::Path& path() const { return path_; }

 private:
  nav_msgs::Path path_;
};

/// World markers in frame `world`: cones, trees, walls, zone outlines, lane centre lines.
visualization_msgs::MarkerArray worldMarkers(const sim::World& world);

}  // namespace sim_ros
}  // namespace auriga_trailers
