#include "laser_odom/params.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace laser_odom {
namespace {
using auriga_common::kDeg;
using auriga_common::Range;
using P = IcpOdometryParams;
}  // namespace

const std::vector<ParamSpec>& paramSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"icp_max_iterations",
       {"-", Range::closed(1, 1000)},
       &P::icp_max_iterations,
       "CICP iterations"},
      {"icp_threshold_dist",
       {"m", Range::closed(0.01, 5.0)},
       &P::icp_threshold_dist,
       "initial correspondence distance"},
      {"icp_threshold_ang",
       {"deg", Range::closed(0.0, 5.0), kDeg},
       &P::icp_threshold_ang,
       "range-proportional growth of the distance threshold"},
      {"icp_alfa", {"-", Range::closed(0.01, 0.99)}, &P::icp_alfa, "threshold shrink factor"},
      {"icp_smallest_threshold_dist",
       {"m", Range::closed(0.001, 1.0)},
       &P::icp_smallest_threshold_dist,
       "final correspondence distance"},
      {"icp_min_abs_step_trans",
       {"m", Range::closed(1e-9, 0.01)},
       &P::icp_min_abs_step_trans,
       "convergence step in translation"},
      {"icp_min_abs_step_rot",
       {"deg", Range::closed(1e-7, 1.0), kDeg},
       &P::icp_min_abs_step_rot,
       "convergence step in rotation"},
      {"icp_corresponding_points_decimation",
       {"-", Range::closed(1, 100)},
       &P::icp_corresponding_points_decimation,
       "CICP kd-tree query decimation"},
      {"scan_decimation",
       {"-", Range::closed(1, 20)},
       &P::scan_decimation,
       "keep every n-th valid beam"},
      {"min_point_distance",
       {"m", Range::closed(0.0, 1.0)},
       &P::min_point_distance,
       "minimum distance between consecutive points"},
      {"refine_iterations",
       {"-", Range::closed(0, 50)},
       &P::refine_iterations,
       "point-to-line GN steps"},
      {"max_correspondence_dist",
       {"m", Range::closed(0.005, 2.0)},
       &P::max_correspondence_dist,
       "point-to-line pairing distance"},
      {"normal_window",
       {"-", Range::closed(1, 10)},
       &P::normal_window,
       "neighbours each side for normals"},
      {"normal_max_gap",
       {"m", Range::closed(0.01, 5.0)},
       &P::normal_max_gap,
       "neighbour gap for normals"},
      {"normal_gap_beams",
       {"-", Range::closed(0.0, 20.0)},
       &P::normal_gap_beams,
       "neighbour gap for normals in beam spacings"},
      {"point_sigma",
       {"m", Range::closed(1e-4, 1.0)},
       &P::point_sigma,
       "range point standard deviation"},
      {"robust_kernel", {"m", Range::closed(1e-4, 5.0)}, &P::robust_kernel, "Cauchy kernel width"},
      {"min_points",
       {"-", Range::closed(3, 100000)},
       &P::min_points,
       "valid points needed per scan"},
      {"min_correspondences",
       {"-", Range::closed(3, 100000)},
       &P::min_correspondences,
       "paired points needed per alignment"},
      {"min_goodness", {"-", Range::closed(0.0, 1.0)}, &P::min_goodness, "CICP goodness needed"},
      {"degenerate_min_constraints",
       {"-", Range::closed(0.0, 1e6)},
       &P::degenerate_min_constraints,
       "weakest translational information in points"},
      {"degenerate_exit_factor",
       {"-", Range::closed(1.0, 10.0)},
       &P::degenerate_exit_factor,
       "hysteresis factor to leave the degenerate state"},
      {"max_correction_trans",
       {"m", Range::closed(0.001, 10.0)},
       &P::max_correction_trans,
       "largest correction of the odometry guess per scan"},
      {"max_correction_rot",
       {"deg", Range::closed(0.01, 90.0), kDeg},
       &P::max_correction_rot,
       "largest correction of the odometry guess per scan"},
      {"max_correction_sigmas",
       {"-", Range::closed(0.0, 100.0)},
       &P::max_correction_sigmas,
       "std of the odometry increment the correction may reach too"},
      {"fallback_cov_inflation",
       {"-", Range::closed(1.0, 1e6)},
       &P::fallback_cov_inflation,
       "odometry covariance factor in fallback"},
      {"keyframe_trans",
       {"m", Range::closed(0.0, 10.0)},
       &P::keyframe_trans,
       "keyframe distance (0: every scan)"},
      {"keyframe_rot",
       {"deg", Range::closed(0.0, 90.0), kDeg},
       &P::keyframe_rot,
       "keyframe rotation"},
      {"keyframe_min_overlap",
       {"-", Range::closed(0.0, 1.0)},
       &P::keyframe_min_overlap,
       "keyframe when the paired fraction drops below"},
      {"odom_sigma_trans_per_m",
       {"m/m", Range::closed(0.0, 1.0)},
       &P::odom_sigma_trans_per_m,
       "odometry translation noise per metre"},
      {"odom_sigma_trans_per_rad",
       {"m/rad", Range::closed(0.0, 1.0)},
       &P::odom_sigma_trans_per_rad,
       "odometry translation noise per radian turned"},
      {"odom_sigma_rot_per_rad",
       {"rad/rad", Range::closed(0.0, 1.0)},
       &P::odom_sigma_rot_per_rad,
       "odometry rotation noise per radian"},
      {"odom_sigma_rot_per_m",
       {"deg/m", Range::closed(0.0, 90.0), kDeg},
       &P::odom_sigma_rot_per_m,
       "odometry rotation noise per metre"},
      {"odom_prior_weight",
       {"-", Range::closed(0.0, 1.0)},
       &P::odom_prior_weight,
       "weight of the odometry prior in the refinement"},
      {"odom_sigma_trans_min",
       {"m", Range::closed(1e-6, 1.0)},
       &P::odom_sigma_trans_min,
       "odometry translation noise floor per increment"},
      {"odom_sigma_rot_min",
       {"deg", Range::closed(1e-6, 10.0), kDeg},
       &P::odom_sigma_rot_min,
       "odometry rotation noise floor per increment"},
      {"max_speed",
       {"m/s", Range::closed(0.01, 50.0)},
       &P::max_speed,
       "the vehicle's top speed (bounds the motion priors)"},
      {"max_yaw_rate",
       {"deg/s", Range::closed(1.0, 3600.0), kDeg},
       &P::max_yaw_rate,
       "the vehicle's top yaw rate (bounds the motion priors)"},
      {"max_acceleration",
       {"m/s^2", Range::closed(0.01, 100.0)},
       &P::max_acceleration,
       "the vehicle's top acceleration (bounds the change of the motion priors)"},
      {"min_prior_dt",
       {"s", Range::closed(0.001, 10.0)},
       &P::min_prior_dt,
       "a velocity only from poses at least this far apart in time"},
      {"record_period",
       {"s", Range::closed(0.001, 3600.0)},
       &P::record_period,
       "period of /recorded_pose"},
  };
  return specs;
}

const std::vector<std::string>& adapterKeys() {
  static const std::vector<std::string> keys{
      "map_frame",           "odom_frame",           "base_frame",    "publish_tf",
      "transform_tolerance", "odom_buffer_duration", "max_scan_wait", "scan_timeout",
      "odom_timeout",        "outage_periods"};
  return keys;
}

std::vector<std::string> validate(const IcpOdometryParams& p) {
  std::vector<std::string> errors;
  if (p.icp_algorithm != "classic" && p.icp_algorithm != "lm")
    errors.push_back("laser_odom parameter 'icp_algorithm' = '" + p.icp_algorithm +
                     "' is not one of: classic, lm");
  for (const auto& s : paramSpecs())
    for (const auto& problem : auriga_common::fieldProblems(p, {s}))
      errors.push_back("laser_odom parameter " + problem + " (" + s.doc + ")");
  if (p.icp_smallest_threshold_dist > p.icp_threshold_dist)
    errors.push_back("laser_odom parameter 'icp_smallest_threshold_dist' = " +
                     auriga_common::formatNumber(p.icp_smallest_threshold_dist) +
                     " m must not exceed 'icp_threshold_dist' = " +
                     auriga_common::formatNumber(p.icp_threshold_dist) + " m");
  if (p.min_correspondences > p.min_points)
    errors.push_back(
        "laser_odom parameter 'min_correspondences' = " + std::to_string(p.min_correspondences) +
        " must not exceed 'min_points' = " + std::to_string(p.min_points));
  return errors;
}

void validateOrThrow(const IcpOdometryParams& p) {
  const auto errors = validate(p);
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  throw ParamError(msg);
}

void completeParams(IcpOdometryParams& p) {
  validateOrThrow(p);
  if (p.vehicle_file.empty()) return;
  try {
    p.vehicle_bounds = applyVehicleFile(p.vehicle_file, p);
  } catch (const ParamError& e) {
    throw ParamError("laser_odom parameter 'vehicle_file' = '" + p.vehicle_file + "': " + e.what());
  }
  validateOrThrow(p);
}

IcpOdometryParams readParams(auriga_common::YamlSection& section) {
  IcpOdometryParams p;
  auriga_common::readFields(section, p, paramSpecs());
  p.icp_algorithm = section.choice("icp_algorithm", p.icp_algorithm, {"classic", "lm"});
  p.vehicle_file = section.text("vehicle_file", p.vehicle_file);
  try {
    completeParams(p);
  } catch (const ParamError& e) {
    throw ParamError(section.source() + ": " + e.what());
  }
  return p;
}

std::string applyVehicleFile(const std::string& path, IcpOdometryParams& p) {
  namespace ac = auriga_common;
  ac::YamlSection top(ac::loadYamlFile(path, "vehicle"), "", path);
  // the vehicle file's other keys belong to its owner (auriga_trailers): none is refused here
  ac::YamlSection tr = top.requiredSection("tractor", "a vehicle file of config/vehicles");
  const double inf = std::numeric_limits<double>::infinity();
  const double speed = tr.required("max_track_speed", {"m/s", Range::leftOpen(0.0, inf)});
  // absent or 0: the parameter's value is kept
  const Range at_least_zero = Range::rightOpen(0.0, inf);
  const double width = tr.number("track_width", 0.0, {"m", at_least_zero});
  const double tau = tr.number("motor_time_constant", 0.0, {"s", at_least_zero});
  // .inf: turns on the spot (a differential drive): no bound from the curvature
  const double curvature = tr.number("max_curvature", 0.0, {"1/m", Range::closed(0.0, inf)});
  const std::string type = tr.text("type", "");
  std::ostringstream os;
  p.max_speed = speed;
  os << "max_speed " << speed << " m/s (tractor.max_track_speed)";
  if (type == "ackermann") {
    if (curvature > 0.0 && std::isfinite(curvature)) {
      p.max_yaw_rate = speed * curvature;
      os << "; max_yaw_rate " << p.max_yaw_rate / kDeg
         << " deg/s (max_track_speed x tractor.max_curvature)";
    }
  } else if (width > 0.0) {
    p.max_yaw_rate = 2.0 * speed / width;
    os << "; max_yaw_rate " << p.max_yaw_rate / kDeg
       << " deg/s (2 max_track_speed / tractor.track_width)";
  }
  if (tau > 0.0) {
    p.max_acceleration = speed / tau;
    os << "; max_acceleration " << p.max_acceleration
       << " m/s^2 (max_track_speed / tractor.motor_time_constant)";
  }
  return os.str();
}

IcpOdometryParams loadParamsYaml(const std::string& path) {
  auriga_common::YamlSection top(auriga_common::loadYamlFile(path, "laser_odom parameters"), "",
                                 path);
  IcpOdometryParams p = readParams(top);
  for (const auto& k : adapterKeys()) top.markSeen(k);
  top.rejectUnknown();
  return p;
}

std::string describe(const IcpOdometryParams& p) {
  std::ostringstream os;
  os << "icp_algorithm: " << p.icp_algorithm << "\n";
  if (!p.vehicle_file.empty())
    os << "vehicle_file: " << p.vehicle_file << " (" << p.vehicle_bounds << ")\n";
  for (const auto& s : paramSpecs())
    os << s.key << ": " << auriga_common::fieldValue(p, s) << " " << s.spec.unit << "\n";
  return os.str();
}
}  // namespace laser_odom
