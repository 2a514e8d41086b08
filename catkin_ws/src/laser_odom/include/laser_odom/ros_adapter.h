// Thin ROS adapter of the laser odometry core: parameters from the parameter server, message
// conversion (MRPT's ROS bridge for scans), scan/odometry synchronisation and the output
// messages. Shared by the nodelet and the offline bag runner; owns no node handle or publisher.
#pragma once

#include <auriga_common/ros_geometry.h>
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

#include "laser_odom/diagnostics.h"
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
  double scan_timeout{0.5};  ///< [s] no scan for longer (odometry's time): ODOM_ONLY, poses from
                             ///< odometry composed on the last scan's pose
  double odom_timeout{0.5};  ///< [s] no odometry for longer (the scans' time): ICP_ONLY, scans
                             ///< matched with a constant-velocity prior
  /// [-] each sensor's timeout is at least this many of its own typical intervals (the 90th
  /// percentile of its last 50): a sensor that comes irregularly or slowly is not taken for out
  double outage_periods{3.0};
};

/// The adapter's numeric parameters (FieldSpec table: key, unit, range, member, doc).
const std::vector<auriga_common::FieldSpec<AdapterParams>>& adapterSpecs();

/// Problems of `p` (frame ids, the table's ranges, distinct frames), naming parameter, value and
/// range; empty when valid.
std::vector<std::string> validate(const AdapterParams& p);

/// Reads the adapter's keys of `section` (absent ones keep their defaults) and validates them;
/// marks them as read. Throws ParamError naming the source and the parameter.
AdapterParams readAdapterParams(auriga_common::YamlSection& section);

/// The core's and the adapter's parameters from the YAML file `path` (config/laser_odom.yaml, the
/// file laser_odom.launch loads into the node's namespace): the same checks as the node makes,
/// without a parameter server. Throws ParamError naming the file and the parameter.
void loadParamsYaml(const std::string& path, IcpOdometryParams& core, AdapterParams& adapter);

/// Reads the core's and the adapter's parameters from the private namespace `pnh` (the same
/// tables, through auriga_common/ros_params.h); unknown keys, wrong types and out-of-range values
/// throw ParamError naming the parameter ("'~icp_alfa' = 2 is out of range: allowed [0.01,
/// 0.99]").
void loadParamsFromRos(const ros::NodeHandle& pnh, IcpOdometryParams& core, AdapterParams& adapter);

/// ROS scan -> MRPT scan with `laser_in_base` (from TF) via mrpt::ros1bridge::fromROS; REP-117
/// invalid returns (NaN, +-inf, outside [range_min, range_max)) become invalid beams. Scans that
/// are not symmetric about the laser's x axis are re-centred through the sensor pose.
/// Returns an empty string on success, else what is wrong with the message.
std::string convertScan(const sensor_msgs::LaserScan& msg,
                        const mrpt::poses::CPose3D& laser_in_base,
                        mrpt::obs::CObservation2DRangeScan& out);

mrpt::poses::CPose3D toCPose3D(const geometry_msgs::Transform& t);
/// Planar poses <-> geometry_msgs::Pose (yaw <-> quaternion): auriga_common/ros_geometry.h.
using auriga_common::fromPoseMsg;
using auriga_common::toPoseMsg;

/// Everything published for one processed scan.
struct ScanOutputs {
  Estimate estimate;
  nav_msgs::Odometry odom;                           ///< /laser_odom/odom (map -> base_link)
  geometry_msgs::PoseWithCovarianceStamped pose;     ///< /laser_odom/pose
  geometry_msgs::TransformStamped map_to_odom;       ///< TF map -> odom
  std::vector<geometry_msgs::PoseStamped> recorded;  ///< /recorded_pose (0..n)
  bool status_changed{false};
  std::string status;  ///< "STATUS[: detail]" (/laser_odom/status)
  bool warn{false};    ///< the status is a degraded state (logged as a warning)
};

/// Which sensors the pose comes from.
enum class SensorMode {
  kNormal,    ///< scans matched with the odometry prior
  kOdomOnly,  ///< no scan for more than scan_timeout: odometry composed on the last scan's pose
  kIcpOnly,   ///< no odometry for more than odom_timeout: scans matched with a constant-velocity
              ///< prior from the last poses
};

class LaserOdomRos {
 public:
  LaserOdomRos(const IcpOdometryParams& core, const AdapterParams& adapter);

  /// Returns an error message (and ignores the message) for non-finite poses or stamps that go
  /// back in time; "" when accepted. `receipt` [s]: when the message was received (the node's
  /// clock, a bag's record time); it tells a sensor that is only late (still arriving) from one
  /// that is out. Without it, the message's stamp stands for it.
  std::string addOdom(const nav_msgs::Odometry& msg, std::optional<double> receipt = std::nullopt);
  /// Queues a scan with the laser's mounting in base_link. Returns "" or why it was refused.
  /// A scan older than a queued one (but newer than the last processed) takes its place in time
  /// order; a repeated stamp is refused. Clock glitches: a message stamped more than its sensor's
  /// timeout after both its sensor's previous message and the other sensor's newest waits for
  /// confirmation (a later message of its sensor stamped after it, or one of the other sensor
  /// stamped within that timeout of it: the end of an outage); a later message of its sensor
  /// stamped before it shows that its stamp was a glitch: it is dropped (stamp_glitches()).
  /// Odometry the same way (addOdom).
  std::string addScan(const sensor_msgs::LaserScan& msg, const mrpt::poses::CPose3D& laser_in_base,
                      std::optional<double> receipt = std::nullopt);
  /// Processes the queued scans that odometry covers; scans older than the odometry history, or
  /// waiting while the scans run more than odom_buffer_duration ahead of odometry, are dropped
  /// (counted in dropped()). `now` [s]: the receipt clock's time (see addOdom).
  /// Sensor faults, judged on the messages' stamps (simulated time or a bag's time alike), each
  /// sensor against its own timeout (scanTimeout(), odomTimeout()), and on receipts: a sensor
  /// counts as still arriving (late, waited for) while something of it was received within
  /// max(X_timeout / 2, outage_periods x its typical interval) (half the timeout: the
  /// detection is not held up by the transport's lag of the last message before an outage;
  /// the whole X_timeout until the sensor has shown 5 intervals):
  /// - the newest odometry more than the scan timeout newer than the newest scan stamped before
  ///   it, and no scan received for that long (scans that are only late are waited for): ODOM_ONLY,
  ///   one output per odometry pose from the last output on (dead reckoning on the last scan's
  ///   pose; map -> odom held), until a scan is matched again ("OK: scans back after
  ///   ...");
  /// - the newest scan more than the odometry timeout newer than the newest odometry, once the
  ///   oldest waiting scan has waited max_scan_wait (or a scan inside a gap of odometry longer
  ///   than that timeout; a scan at an odometry pose's own time is inside no gap) and no odometry
  ///   received for that long (odometry that is only late is waited for): ICP_ONLY,
  ///   scans matched with a constant-velocity prior (VelocityEstimator: bounded by the vehicle)
  ///   as they come, until odometry covers a scan again ("OK: odometry back after ...").
  std::vector<ScanOutputs> processReady(std::optional<double> now = std::nullopt);
  /// Processes what is left (end of a bag); scans odometry does not cover are dropped.
  std::vector<ScanOutputs> flush();

  int dropped() const { return dropped_; }
  /// Messages dropped as clock glitches (stamps far ahead of the messages that followed them).
  int stamp_glitches() const { return stamp_glitches_; }
  /// [s] the silence after which the laser counts as out: max(scan_timeout, outage_periods x
  /// its typical interval).
  double scanTimeout() const;
  /// [s] the same for odometry: max(odom_timeout, outage_periods x its typical interval).
  double odomTimeout() const;
  /// What the last clock glitch was ("" if none).
  const std::string& glitch_note() const { return glitch_note_; }
  SensorMode mode() const { return mode_; }
  const IcpOdometry& core() const { return core_; }
  const AdapterParams& params() const { return params_; }

  /// What the adapter is doing now (counts, the last status, timeouts, the last ICP match), for
  /// /diagnostics (diagnostics.h; the rates are measured there).
  LaserOdomHealth health() const;

  /// Builds the messages of an estimate (also used by the CARMEN path of the offline tool).
  ScanOutputs makeOutputs(const Estimate& e);

 private:
  std::string acceptOdom(const nav_msgs::Odometry& msg, std::optional<double> receipt);
  std::string acceptScan(const sensor_msgs::LaserScan& msg,
                         const mrpt::poses::CPose3D& laser_in_base, std::optional<double> receipt);
  struct Pending;
  /// core_.process, timed (last_icp_wall_), its stamp kept (last_icp_).
  Estimate match(const Pending& s, const Pose2D& odom, const std::optional<MotionPrior>& prior);
  bool processOne(bool final_flush, std::vector<ScanOutputs>& out);
  /// ODOM_ONLY: outputs for the odometry poses newer than the last output.
  void deadReckon(std::vector<ScanOutputs>& out);
  void emit(const Estimate& e, std::vector<ScanOutputs>& out);
  /// [s] how long nothing of a sensor may be received before it counts as not arriving.
  double receiptTimeout(const SensorPeriod& period, double configured) const;
  /// The newest confirmed queued scan's stamp.
  double newestQueued() const;
  void addConfirmedOdom(double t, const Pose2D& p);
  void confirmHeldOdom();
  void confirmScan(Pending& s);
  /// `t` more than `timeout` after its sensor's previous stamp and the other sensor's newest.
  bool aheadOfBoth(double t, std::optional<double> own_previous, std::optional<double> other_newest,
                   double timeout) const;
  /// The newest confirmed scan stamp.
  std::optional<double> newestScanStamp() const;
  /// [s] the stamp of the newest scan accepted at or before `t` (-1e300 if none).
  double newestScanAtOrBefore(double t) const;

  IcpOdometryParams core_params_;
  AdapterParams params_;
  IcpOdometry core_;
  OdomBuffer odom_;
  PoseRecorder recorder_;
  struct Pending {
    double stamp;
    mrpt::obs::CObservation2DRangeScan obs;
    bool confirmed{true};  ///< false: stamped far ahead of both sensors, waiting (a glitch?)
  };
  std::deque<Pending> scans_;
  int dropped_{0};
  std::string last_status_;
  std::optional<Estimate> prev_;
  SensorMode mode_{SensorMode::kNormal};
  std::string mode_detail_;         ///< why the mode ("no scan for 0.52 s: odometry only")
  std::string notice_;              ///< said with the next output ("scans back after 3.10 s: ...")
  std::deque<double> scan_stamps_;  ///< [s] the stamps of the last accepted scans, in order
  double odom_gap_{0.0};            ///< [s] the last silence of odometry longer than its timeout
  bool reanchor_{false};            ///< the core's odometry reference is stale (after ICP_ONLY)
  std::optional<Pose2D> odom_ref_;  ///< T_odom_base standing in for the last scan's, if reanchor_
  SensorPeriod scan_period_, odom_period_;
  std::optional<std::pair<double, Pose2D>> odom_held_;  ///< odometry waiting for confirmation
  int stamp_glitches_{0};
  std::string glitch_note_;
  bool use_receipts_{false};     ///< receipt times are given (else the stamps stand for them)
  double now_{-1e300};           ///< [s] the receipt clock: the newest receipt or `now` given
  double scan_receipt_{-1e300};  ///< [s] when the last scan was received
  double odom_receipt_{-1e300};  ///< [s] when the last odometry was received
  VelocityEstimator velocity_;   ///< of the outputs: the constant-velocity prior, ICP_ONLY's twist
  std::uint64_t scans_received_{0}, scans_refused_{0}, odom_received_{0}, odom_refused_{0};
  std::string output_status_;  ///< the last output's status text
  bool output_warn_{false};
  std::optional<double> last_icp_;                   ///< [s] stamp of the last scan matched
  double last_icp_wall_{LaserOdomHealth::kUnknown};  ///< [s of wall time] its core_.process
};
}  // namespace laser_odom
