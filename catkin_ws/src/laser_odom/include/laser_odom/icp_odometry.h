// ROS-free laser odometry core: MRPT CICP scan-to-keyframe matching seeded by the odometry
// increment, a point-to-line Gauss-Newton refinement fused with the odometry prior, covariance
// from the information of both, degeneracy/failure detection with odometry fallback.
// Time as double seconds, poses in metres and radians.
#pragma once

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/slam/CICP.h>

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "laser_odom/params.h"
#include "laser_odom/pose2d.h"

namespace laser_odom {
enum class MatchStatus {
  kInitialised,  ///< first scan: becomes the first keyframe, pose = its odometry pose (map = odom)
  kOk,           ///< ICP accepted, well constrained in every direction
  kDegenerate,   ///< ICP accepted but weak along one direction: odometry fills that direction
  kFallback,     ///< ICP rejected: pose follows odometry, covariance inflated
  kOdomOnly,     ///< no scan (set by the ROS adapter, never by the core): the last scan's pose
                 ///< composed with the odometry since then (dead reckoning)
};

const char* toString(MatchStatus s);

/// Result of one scan.
struct Estimate {
  double stamp{0.0};  ///< [s]
  Pose2D pose;        ///< T_map_base: corrected pose of base_link in map
  Eigen::Matrix3d covariance{
      Eigen::Matrix3d::Zero()};  ///< of (x [m], y [m], yaw [rad]) of `pose`, in map
  Pose2D odom;                   ///< T_odom_base given with the scan
  MatchStatus status{MatchStatus::kInitialised};
  std::string detail;               ///< why the status (empty when kOk)
  int points{0};                    ///< valid points of the scan after decimation
  int correspondences{0};           ///< points paired in the final refinement
  double goodness{0.0};             ///< CICP goodness [0, 1]
  double residual_rms{0.0};         ///< [m] point-to-line RMS at the solution
  double weakest_constraints{0.0};  ///< smallest eigenvalue of the translational information [pts]
  bool new_keyframe{false};         ///< this scan became the reference
  bool odometry_prior{
      true};  ///< false: matched with a MotionPrior instead of the odometry increment
};

/// Motion prior of a scan when odometry cannot give one (odometry silent): the increment of
/// base_link since the previous scan from a constant-velocity model, trusted less than odometry.
struct MotionPrior {
  Pose2D increment;            ///< T_prev_base: base_link now in base_link at the previous scan
  double cov_inflation{10.0};  ///< [-] factor on odomIncrementCovariance(increment)
  /// true: a measured odometry increment (the odometry reference was re-anchored), which says
  /// how far the vehicle moved whatever the stamps say; false: taken from time (a velocity times
  /// the time since the previous scan), bounded by the vehicle's max_speed and max_yaw_rate
  bool measured{false};
};

/// Scales `d`, a motion over `dt` [s], down to what the vehicle can do in that time: its
/// translation to max_speed x dt, its rotation to max_yaw_rate x dt (each keeping its direction).
/// Returns true when it had to (d was not physical).
bool boundMotion(const IcpOdometryParams& p, double dt, Pose2D& d);

/// A velocity (vx, vy [m/s] in the robot frame, w [rad/s]) estimated from poses, bounded by the
/// vehicle: see VelocityEstimator.
struct Velocity {
  double vx{0.0}, vy{0.0}, w{0.0};
  double stamp{0.0};    ///< [s] of the newest pose it comes from
  bool valid{false};    ///< false until two poses at least min_prior_dt apart were seen
  bool bounded{false};  ///< the poses' own motion exceeded max_speed/max_yaw_rate/acceleration
};

/// The constant-velocity model of the motion priors: the mean motion of the poses of the last
/// `window` seconds, taken only from two poses at least min_prior_dt apart (the newest pose and the
/// oldest one in the window, or the newest one at least min_prior_dt older when the window holds
/// none that old: a burst of stamps 1 ms apart says nothing about the speed), its change since the
/// previous estimate bounded by max_acceleration, its speed by max_speed, its yaw rate by
/// max_yaw_rate. Without such a pair the previous estimate is kept.
class VelocityEstimator {
 public:
  VelocityEstimator(const IcpOdometryParams& p, double window) : p_(p), window_(window) {}
  /// A pose at `t` [s] (in time order; older or equal stamps are ignored).
  void add(double t, const Pose2D& pose);
  const Velocity& velocity() const { return v_; }
  /// The motion over `dt` [s] at the current velocity (zero while it is not valid).
  Pose2D increment(double dt) const;
  void clear();

 private:
  IcpOdometryParams p_;
  double window_;
  std::deque<std::pair<double, Pose2D>> poses_;
  Velocity v_;
};

/// Points of a scan in the robot frame, in beam order, with unit normals where available.
struct ScanPoints {
  mrpt::maps::CSimplePointsMap map;      ///< x, y [m] in base_link
  std::vector<Eigen::Vector2d> normals;  ///< per point; (0, 0) when none
  std::vector<float> spacing;  ///< [m] per point: range x beam step (distance to the next beam)
};

/// Converts the valid beams of `scan` (validity and sensorPose honoured) into points in the robot
/// frame, keeping every `decimation`-th valid point. Non-finite ranges are rejected even when
/// flagged valid.
void scanToPoints(const mrpt::obs::CObservation2DRangeScan& scan, int decimation,
                  double min_point_distance, ScanPoints& out);

/// Estimates unit normals from the neighbours in beam order (PCA over +-window points); two
/// consecutive points are neighbours when closer than max(max_gap [m], gap_beams x their beam
/// spacing), so that far, sparse surfaces get normals too. Points without 2 neighbours get (0, 0).
void computeNormals(ScanPoints& pts, int window, double max_gap, double gap_beams);

class IcpOdometry {
 public:
  /// Throws ParamError when `params` is invalid.
  explicit IcpOdometry(const IcpOdometryParams& params);

  /// Processes one scan taken at `stamp` [s] with the robot at `odom` (T_odom_base at the scan's
  /// time). Scans must come in time order; an older or equal stamp is refused
  /// (std::invalid_argument). With `prior`, the motion since the previous scan is
  /// `prior->increment` instead of the odometry increment (odometry silent); `odom` is then only
  /// the odometry reference of this scan (the last odometry pose known), from which the next
  /// odometry increment starts. The first scan ignores `prior`.
  Estimate process(double stamp, const mrpt::obs::CObservation2DRangeScan& scan, const Pose2D& odom,
                   const std::optional<MotionPrior>& prior = std::nullopt);

  /// Forgets everything; the next scan re-initialises map = odom at that scan.
  void reset();

  bool initialised() const { return initialised_; }
  const Estimate& last() const { return last_; }
  const IcpOdometryParams& params() const { return params_; }
  /// Number of keyframes created so far.
  int keyframes() const { return keyframes_; }

  /// Covariance of an odometry increment `d` under the noise model (diagonal, in the frame of the
  /// increment's start).
  Eigen::Matrix3d odomIncrementCovariance(const Pose2D& d) const;

 private:
  struct Refinement {
    Pose2D x;
    Eigen::Matrix3d laser_info{Eigen::Matrix3d::Zero()};  ///< sum of w J^T J (no sigma) [pts]
    int correspondences{0};
    double rms{0.0};
  };
  Refinement refine(const Pose2D& start, const Pose2D& prior, const Eigen::Matrix3d& prior_info,
                    const ScanPoints& cur) const;
  void setKeyframe(ScanPoints&& pts, const Pose2D& pose_map, const Eigen::Matrix3d& cov_map);

  IcpOdometryParams params_;
  mrpt::slam::CICP icp_;
  bool initialised_{false};
  int keyframes_{0};
  ScanPoints kf_;   ///< keyframe points, in the keyframe's base frame
  Pose2D kf_pose_;  ///< T_map_kf
  Eigen::Matrix3d kf_cov_{Eigen::Matrix3d::Zero()};
  Pose2D rel_;  ///< T_kf_base of the last scan
  Eigen::Matrix3d rel_cov_{Eigen::Matrix3d::Zero()};
  Pose2D last_odom_;
  bool degenerate_{false};  ///< hysteresis state of the degeneracy test
  Estimate last_;
  ScanPoints cur_;  ///< scratch, reused to avoid allocations
};
}  // namespace laser_odom
