// Parameters of the laser odometry core (ROS-free): one struct, a table that names every entry
// with its YAML key, unit, default and allowed range, and a pure validation function.
#pragma once

#include <auriga_common/error.h>
#include <auriga_common/field_spec.h>
#include <auriga_common/units.h>
#include <auriga_common/yaml_reader.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace laser_odom {
/// Thrown when a parameter is missing its type, unknown, or out of range. The message names the
/// parameter, its value and the allowed range.
using ParamError = auriga_common::ConfigError;

/// Everything the ICP odometry core reads. SI inside (m, rad, s); the YAML gives angles in deg.
struct IcpOdometryParams {
  // --- MRPT CICP (mrpt::slam::CICP::TConfigParams) -------------------------------------------
  std::string icp_algorithm{"classic"};  ///< "classic" (icpClassic) or "lm" (Levenberg-Marquardt)
  /// a vehicle file (config/vehicles/*.yaml) that sets max_speed, max_yaw_rate and
  /// max_acceleration (applyVehicleFile); empty: the values of the parameters
  std::string vehicle_file;
  std::string vehicle_bounds;      ///< what the vehicle file set (completeParams, for the log)
  int icp_max_iterations{40};      ///< [-] per alignment
  double icp_threshold_dist{0.5};  ///< [m] initial correspondence distance
  double icp_threshold_ang{0.15 * M_PI /
                           180.0};           ///< [rad] growth of the distance threshold with range
  double icp_alfa{0.5};                      ///< [-] threshold shrink factor at each convergence
  double icp_smallest_threshold_dist{0.05};  ///< [m] final correspondence distance
  double icp_min_abs_step_trans{1e-6};       ///< [m] convergence step
  double icp_min_abs_step_rot{0.001 * M_PI / 180.0};  ///< [rad] convergence step
  int icp_corresponding_points_decimation{5};         ///< [-] CICP's own kd-tree query decimation
  // --- scan conversion ---------------------------------------------------------------------------
  int scan_decimation{1};          ///< [-] keep every n-th valid beam of the current scan
  double min_point_distance{0.0};  ///< [m] MRPT minDistBetweenLaserPoints (0 keeps all)
  // --- point-to-line refinement and covariance --------------------------------------------------
  int refine_iterations{5};              ///< [-] Gauss-Newton steps after CICP (0 disables)
  double max_correspondence_dist{0.30};  ///< [m] point-to-line pairing distance
  int normal_window{2};                  ///< [-] neighbours on each side for keyframe normals
  double normal_gap_beams{3.0};  ///< [-] or this many beam spacings (range x step), if larger
  double normal_max_gap{0.25};   ///< [m] neighbours further than this are not used
  double point_sigma{0.01};      ///< [m] standard deviation of one range point
  double robust_kernel{0.05};    ///< [m] Cauchy kernel width on point-to-line residuals
  // --- failure and degeneracy detection ---------------------------------------------------------
  int min_points{40};           ///< [-] valid points a scan needs to be matched
  int min_correspondences{40};  ///< [-] paired points an alignment needs to be accepted
  double min_goodness{0.3};     ///< [-] CICP goodness (fraction of paired points) to accept
  double degenerate_min_constraints{12.0};  ///< [-] weakest translational information, in points
  double degenerate_exit_factor{1.3};       ///< [-] hysteresis: leave DEGENERATE above factor * min
  double max_correction_trans{0.10};  ///< [m] largest departure from the odometry guess per scan
  double max_correction_rot{5.0 * M_PI /
                            180.0};  ///< [rad] largest departure from the odometry guess per scan
  /// [-] the correction may also reach this many standard deviations of the odometry increment
  /// since the previous scan (under the noise model): the gate widens after a gap of scans
  double max_correction_sigmas{3.0};
  double fallback_cov_inflation{10.0};  ///< [-] odometry covariance factor while falling back
  // --- keyframe policy
  // ------------------------------------------------------------------------------
  double keyframe_trans{2.0};                ///< [m] new keyframe after this translation
  double keyframe_rot{30.0 * M_PI / 180.0};  ///< [rad] new keyframe after this rotation
  double keyframe_min_overlap{0.50};         ///< [-] new keyframe when fewer points pair
  // --- odometry noise model (per increment)
  // ---------------------------------------------------------
  double odom_sigma_trans_per_m{0.05};    ///< [m/m] translation noise per metre
  double odom_sigma_trans_per_rad{0.05};  ///< [m/rad] translation noise per radian turned (slip)
  double odom_sigma_rot_per_rad{0.05};    ///< [rad/rad] rotation noise per radian turned
  double odom_sigma_rot_per_m{1.0 * M_PI / 180.0};  ///< [rad/m] rotation noise per metre travelled
  double odom_prior_weight{0.1};  ///< [-] weight of the odometry prior in the refinement (0..1)
  double odom_sigma_trans_min{0.0005};             ///< [m] floor per increment
  double odom_sigma_rot_min{0.02 * M_PI / 180.0};  ///< [rad] floor per increment
  // --- the vehicle's physical bounds on the motion priors ---------------------------------------
  // A prior taken from time (a constant velocity times the time since the previous scan, when
  // odometry is silent) never moves the pose further than the vehicle can move. The defaults are
  // the Auriga tractor's (config/vehicles/*.yaml; `vehicle_file` derives them from such a file).
  double max_speed{1.0};  ///< [m/s] top speed (tractor.max_track_speed)
  double max_yaw_rate{2.0 * 1.0 /
                      0.55};  ///< [rad/s] top yaw rate (2 max_track_speed / track_width)
  double max_acceleration{
      10.0};  ///< [m/s^2] top acceleration (max_track_speed / motor_time_constant)
  /// [s] a velocity is taken only from two poses at least this far apart in time (the stamps of a
  /// burst, 1 ms apart, say nothing about the speed); the shortest time over which a step is
  /// judged against the bounds (stamp jitter)
  double min_prior_dt{0.1};
  // --- pose record
  // --------------------------------------------------------------------------------
  double record_period{0.27};  ///< [s] period of /recorded_pose (the paper's 270 ms)
};

/// The physical bounds of a vehicle file (config/vehicles/*.yaml, read with yaml-cpp; laser_odom
/// does not depend on the package that owns the format): max_speed = tractor.max_track_speed,
/// max_yaw_rate = 2 max_track_speed / track_width (differential: the tracks at full speed in
/// opposite directions) or max_track_speed x max_curvature (ackermann), max_acceleration =
/// max_track_speed / motor_time_constant (a first-order speed response: its steepest slope, at
/// the start of a full step). Keys that are absent or zero leave the value of `p` as it is.
/// Returns what was set, one line per value ("max_speed 1 m/s (tractor.max_track_speed)").
/// Throws ParamError naming the file and the key when the file is unreadable or a value invalid.
std::string applyVehicleFile(const std::string& path, IcpOdometryParams& p);

/// One row of the parameter table (auriga_common's FieldSpec): key, unit, range and scale of the
/// YAML value (SI value = YAML value * scale), member, doc.
using ParamSpec = auriga_common::FieldSpec<IcpOdometryParams>;

/// The table (every numeric parameter). The string parameters are `icp_algorithm` and
/// `vehicle_file`.
const std::vector<ParamSpec>& paramSpecs();

/// Problems of `p` as messages naming parameter, value and range ("laser_odom parameter
/// 'icp_alfa' = 2 is out of range: allowed [0.01, 0.99] (threshold shrink factor)"); empty when
/// valid. The cross-field rules: icp_smallest_threshold_dist <= icp_threshold_dist,
/// min_correspondences <= min_points.
std::vector<std::string> validate(const IcpOdometryParams& p);

/// Throws ParamError with every problem of `p` (one per line).
void validateOrThrow(const IcpOdometryParams& p);

/// Validates `p` (validateOrThrow), then applies its vehicle_file (vehicle_bounds tells what it
/// set) and validates again: the last step of every reader. Throws ParamError.
void completeParams(IcpOdometryParams& p);

/// Reads the core's keys of `section` (a YAML mapping of key: value, angles in deg) into a
/// IcpOdometryParams (absent keys keep their defaults), applies `vehicle_file` and validates.
/// Marks the core's keys as read; the caller rejects the unknown ones. Throws ParamError naming
/// the section's source and the key.
IcpOdometryParams readParams(auriga_common::YamlSection& section);

/// Keys of the ROS adapter (frames, timing) that may share the YAML file; ignored by the core.
const std::vector<std::string>& adapterKeys();

/// Reads the YAML file `path` (a map of key: value, angles in deg) with readParams; unknown keys
/// are refused. Throws ParamError naming the file and the key. The adapter's keys are accepted
/// but not read (ros_adapter.h reads and checks both).
IcpOdometryParams loadParamsYaml(const std::string& path);

/// The parameters echoed one per line ("key: value unit"), in YAML units.
std::string describe(const IcpOdometryParams& p);
}  // namespace laser_odom
