// Thin ROS adapter of the laser odometry core: parameters from the parameter server, message
// conversion (MRPT's ROS bridge for scans), scan/odometry synchronisation and the output
// messages. Shared by the nodelet and the offline bag runner; owns no node handle or publisher.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <nav_msgs/Odometry.h>
#include <ros/node_handle.h>
#include <sensor_msgs/LaserScan.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "laser_odom/icp_odometry.h"
#include "laser_odom/pose_recorder.h"

namespace laser_odom {
/// Parameters of the ROS side (frames, timing).
struct AdapterParams {
  std::string map_frame{"map"};
  std::string odom_frame{"odom"};
  std::string base_frame{"base_link"};
  bool publish_tf{true};             ///< broadcast map -> odom
  double transform_tolerance{0.1};   ///< [s] map->odom is stamped scan time + this (REP-105 use)
  double odom_buffer_duration{5.0};  ///< [s] odometry history kept for interpolation
  double max_scan_wait{0.5};         ///< [s] a scan waits at most this for odometry to cover it
};

std::vector<std::string> validate(const AdapterParams& p);

/// Reads the adapter's keys present in `src` (absent ones keep their defaults) and validates
/// them: wrong types and out-of-range values throw ParamError naming the parameter.
AdapterParams loadAdapterParams(const ParamSource& src);

/// The core's and the adapter's parameters from the YAML file `path` (config/laser_odom.yaml, the
/// file laser_odom.launch loads into the node's namespace): the same checks as the node makes,
/// without a parameter server. Throws ParamError naming the file and the parameter.
void loadParamsYaml(const std::string& path, IcpOdometryParams& core, AdapterParams& adapter);

/// Reads the core's and the adapter's parameters from the private namespace `pnh`; unknown keys,
/// wrong types and out-of-range values throw ParamError naming the parameter.
void loadParamsFromRos(const ros::NodeHandle& pnh, IcpOdometryParams& core, AdapterParams& adapter);

/// ROS scan -> MRPT scan with `laser_in_base` (from TF) via mrpt::ros1bridge::fromROS; REP-117
/// invalid returns (NaN, +-inf, outside [range_min, range_max)) become invalid beams. Scans that
/// are not symmetric about the laser's x axis are re-centred through the sensor pose.
/// Returns an empty string on success, else what is wrong with the message.
std::string convertScan(const sensor_msgs::LaserScan& msg,
                        const mrpt::poses::CPose3D& laser_in_base,
                        mrpt::obs::CObservation2DRangeScan& out);

mrpt::poses::CPose3D toCPose3D(const geometry_msgs::Transform& t);
Pose2D toPose2D(const geometry_msgs::Pose& p);
geometry_msgs::Pose toPoseMsg(const Pose2D& p);

/// Everything published for one processed scan.
struct ScanOutputs {
  Estimate estimate;
  nav_msgs::Odometry odom;                           ///< /laser_odom/odom (map -> base_link)
  geometry_msgs::PoseWithCovarianceStamped pose;     ///< /laser_odom/pose
  geometry_msgs::TransformStamped map_to_odom;       ///< TF map -> odom
  std::vector<geometry_msgs::PoseStamped> recorded;  ///< /recorded_pose (0..n)
  bool status_changed{false};
  std::string status;  ///< "STATUS[: detail]" (/laser_odom/status)
};

class LaserOdomRos {
 public:
  LaserOdomRos(const IcpOdometryParams& core, const AdapterParams& adapter);

  /// Returns an error message (and ignores the message) for non-finite poses or stamps that go
  /// back in time; "" when accepted.
  std::string addOdom(const nav_msgs::Odometry& msg);
  /// Queues a scan with the laser's mounting in base_link. Returns "" or why it was refused.
  std::string addScan(const sensor_msgs::LaserScan& msg, const mrpt::poses::CPose3D& laser_in_base);
  /// Processes the queued scans that odometry covers; scans older than the odometry history or
  /// waiting longer than max_scan_wait are dropped (counted in dropped()).
  std::vector<ScanOutputs> processReady();
  /// Processes what is left (end of a bag); scans odometry does not cover are dropped.
  std::vector<ScanOutputs> flush();

  int dropped() const { return dropped_; }
  const IcpOdometry& core() const { return core_; }
  const AdapterParams& params() const { return params_; }

  /// Builds the messages of an estimate (also used by the CARMEN path of the offline tool).
  ScanOutputs makeOutputs(const Estimate& e);

 private:
  bool processOne(bool final_flush, std::vector<ScanOutputs>& out);

  IcpOdometryParams core_params_;
  AdapterParams params_;
  IcpOdometry core_;
  OdomBuffer odom_;
  PoseRecorder recorder_;
  struct Pending {
    double stamp;
    mrpt::obs::CObservation2DRangeScan obs;
  };
  std::deque<Pending> scans_;
  int dropped_{0};
  std::string last_status_;
  std::optional<Estimate> prev_;
};
}  // namespace laser_odom
