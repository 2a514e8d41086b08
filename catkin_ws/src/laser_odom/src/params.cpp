#include "laser_odom/params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

namespace laser_odom {
namespace {
constexpr double kDeg = M_PI / 180.0;
using P = IcpOdometryParams;

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

double yamlValue(const P& p, const ParamSpec& s) {
  if (auto d = std::get_if<double P::*>(&s.member)) return p.**d / s.scale;
  return static_cast<double>(p.*std::get<int P::*>(s.member));
}
}  // namespace

const std::vector<ParamSpec>& paramSpecs() {
  static const std::vector<ParamSpec> specs = {
      {"icp_max_iterations", "-", 1, 1, 1000, &P::icp_max_iterations, "CICP iterations"},
      {"icp_threshold_dist", "m", 1, 0.01, 5.0, &P::icp_threshold_dist,
       "initial correspondence distance"},
      {"icp_threshold_ang", "deg", kDeg, 0.0, 5.0, &P::icp_threshold_ang,
       "range-proportional growth of the distance threshold"},
      {"icp_alfa", "-", 1, 0.01, 0.99, &P::icp_alfa, "threshold shrink factor"},
      {"icp_smallest_threshold_dist", "m", 1, 0.001, 1.0, &P::icp_smallest_threshold_dist,
       "final correspondence distance"},
      {"icp_min_abs_step_trans", "m", 1, 1e-9, 0.01, &P::icp_min_abs_step_trans,
       "convergence step in translation"},
      {"icp_min_abs_step_rot", "deg", kDeg, 1e-7, 1.0, &P::icp_min_abs_step_rot,
       "convergence step in rotation"},
      {"icp_corresponding_points_decimation", "-", 1, 1, 100,
       &P::icp_corresponding_points_decimation, "CICP kd-tree query decimation"},
      {"scan_decimation", "-", 1, 1, 20, &P::scan_decimation, "keep every n-th valid beam"},
      {"min_point_distance", "m", 1, 0.0, 1.0, &P::min_point_distance,
       "minimum distance between consecutive points"},
      {"refine_iterations", "-", 1, 0, 50, &P::refine_iterations, "point-to-line GN steps"},
      {"max_correspondence_dist", "m", 1, 0.005, 2.0, &P::max_correspondence_dist,
       "point-to-line pairing distance"},
      {"normal_window", "-", 1, 1, 10, &P::normal_window, "neighbours each side for normals"},
      {"normal_max_gap", "m", 1, 0.01, 5.0, &P::normal_max_gap, "neighbour gap for normals"},
      {"normal_gap_beams", "-", 1, 0.0, 20.0, &P::normal_gap_beams,
       "neighbour gap for normals in beam spacings"},
      {"point_sigma", "m", 1, 1e-4, 1.0, &P::point_sigma, "range point standard deviation"},
      {"robust_kernel", "m", 1, 1e-4, 5.0, &P::robust_kernel, "Cauchy kernel width"},
      {"min_points", "-", 1, 3, 100000, &P::min_points, "valid points needed per scan"},
      {"min_correspondences", "-", 1, 3, 100000, &P::min_correspondences,
       "paired points needed per alignment"},
      {"min_goodness", "-", 1, 0.0, 1.0, &P::min_goodness, "CICP goodness needed"},
      {"degenerate_min_constraints", "-", 1, 0.0, 1e6, &P::degenerate_min_constraints,
       "weakest translational information in points"},
      {"degenerate_exit_factor", "-", 1, 1.0, 10.0, &P::degenerate_exit_factor,
       "hysteresis factor to leave the degenerate state"},
      {"max_correction_trans", "m", 1, 0.001, 10.0, &P::max_correction_trans,
       "largest correction of the odometry guess per scan"},
      {"max_correction_rot", "deg", kDeg, 0.01, 90.0, &P::max_correction_rot,
       "largest correction of the odometry guess per scan"},
      {"max_correction_sigmas", "-", 1, 0.0, 100.0, &P::max_correction_sigmas,
       "std of the odometry increment the correction may reach too"},
      {"fallback_cov_inflation", "-", 1, 1.0, 1e6, &P::fallback_cov_inflation,
       "odometry covariance factor in fallback"},
      {"keyframe_trans", "m", 1, 0.0, 10.0, &P::keyframe_trans,
       "keyframe distance (0: every scan)"},
      {"keyframe_rot", "deg", kDeg, 0.0, 90.0, &P::keyframe_rot, "keyframe rotation"},
      {"keyframe_min_overlap", "-", 1, 0.0, 1.0, &P::keyframe_min_overlap,
       "keyframe when the paired fraction drops below"},
      {"odom_sigma_trans_per_m", "m/m", 1, 0.0, 1.0, &P::odom_sigma_trans_per_m,
       "odometry translation noise per metre"},
      {"odom_sigma_trans_per_rad", "m/rad", 1, 0.0, 1.0, &P::odom_sigma_trans_per_rad,
       "odometry translation noise per radian turned"},
      {"odom_sigma_rot_per_rad", "rad/rad", 1, 0.0, 1.0, &P::odom_sigma_rot_per_rad,
       "odometry rotation noise per radian"},
      {"odom_sigma_rot_per_m", "deg/m", kDeg, 0.0, 90.0, &P::odom_sigma_rot_per_m,
       "odometry rotation noise per metre"},
      {"odom_prior_weight", "-", 1, 0.0, 1.0, &P::odom_prior_weight,
       "weight of the odometry prior in the refinement"},
      {"odom_sigma_trans_min", "m", 1, 1e-6, 1.0, &P::odom_sigma_trans_min,
       "odometry translation noise floor per increment"},
      {"odom_sigma_rot_min", "deg", kDeg, 1e-6, 10.0, &P::odom_sigma_rot_min,
       "odometry rotation noise floor per increment"},
      {"max_speed", "m/s", 1, 0.01, 50.0, &P::max_speed,
       "the vehicle's top speed (bounds the motion priors)"},
      {"max_yaw_rate", "deg/s", kDeg, 1.0, 3600.0, &P::max_yaw_rate,
       "the vehicle's top yaw rate (bounds the motion priors)"},
      {"max_acceleration", "m/s^2", 1, 0.01, 100.0, &P::max_acceleration,
       "the vehicle's top acceleration (bounds the change of the motion priors)"},
      {"min_prior_dt", "s", 1, 0.001, 10.0, &P::min_prior_dt,
       "a velocity only from poses at least this far apart in time"},
      {"record_period", "s", 1, 0.001, 3600.0, &P::record_period, "period of /recorded_pose"},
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
  for (const auto& s : paramSpecs()) {
    const double v = yamlValue(p, s);
    if (!std::isfinite(v) || v < s.min || v > s.max)
      errors.push_back("laser_odom parameter '" + std::string(s.key) + "' = " + fmt(v) + " " +
                       s.unit + " is out of the allowed range [" + fmt(s.min) + ", " + fmt(s.max) +
                       "] " + s.unit + " (" + s.doc + ")");
  }
  if (p.icp_smallest_threshold_dist > p.icp_threshold_dist)
    errors.push_back("laser_odom parameter 'icp_smallest_threshold_dist' = " +
                     fmt(p.icp_smallest_threshold_dist) +
                     " m must not exceed 'icp_threshold_dist' = " + fmt(p.icp_threshold_dist) +
                     " m");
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

IcpOdometryParams loadParams(const ParamSource& src) {
  IcpOdometryParams p;
  std::set<std::string> known{"icp_algorithm", "vehicle_file"};
  for (const auto& k : adapterKeys()) known.insert(k);
  for (const auto& s : paramSpecs()) {
    known.insert(s.key);
    double v = 0.0;
    bool is_int = false;
    if (!src.number(s.key, v, is_int)) continue;
    if (auto d = std::get_if<double P::*>(&s.member)) {
      p.** d = v * s.scale;
    } else {
      if (!is_int || v != std::floor(v))
        throw ParamError("laser_odom parameter '" + std::string(s.key) + "' = " + fmt(v) +
                         " must be an integer in [" + fmt(s.min) + ", " + fmt(s.max) + "]");
      if (v < s.min || v > s.max)  // before the cast, so that a huge value is not wrapped
        throw ParamError("laser_odom parameter '" + std::string(s.key) + "' = " + fmt(v) +
                         " is out of the allowed range [" + fmt(s.min) + ", " + fmt(s.max) + "] (" +
                         s.doc + ")");
      p.*std::get<int P::*>(s.member) = static_cast<int>(v);
    }
  }
  std::string text;
  if (src.text("icp_algorithm", text)) p.icp_algorithm = text;
  if (src.text("vehicle_file", text)) p.vehicle_file = text;
  if (src.keys)
    for (const auto& k : src.keys())
      if (!known.count(k))
        throw ParamError("laser_odom parameter '" + k +
                         "' is unknown (misspelt?); see config/laser_odom.yaml for the keys");
  validateOrThrow(p);
  if (!p.vehicle_file.empty()) {
    p.vehicle_bounds = applyVehicleFile(p.vehicle_file, p);
    validateOrThrow(p);
  }
  return p;
}

std::string applyVehicleFile(const std::string& path, IcpOdometryParams& p) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw ParamError("laser_odom parameter 'vehicle_file' = '" + path +
                     "': cannot read it: " + e.what());
  }
  const YAML::Node tr = root.IsMap() ? root["tractor"] : YAML::Node();
  if (!tr || !tr.IsMap())
    throw ParamError("laser_odom parameter 'vehicle_file' = '" + path +
                     "' has no 'tractor' section (a vehicle file of config/vehicles)");
  auto number = [&](const char* key, double& v) {
    if (!tr[key]) return false;
    try {
      v = tr[key].as<double>();
    } catch (const std::exception&) {
      throw ParamError(path + ": tractor." + key + " = '" + tr[key].Scalar() + "' is not a number");
    }
    return true;
  };
  double speed = 0.0, width = 0.0, tau = 0.0, curvature = 0.0;
  if (!number("max_track_speed", speed) || !(speed > 0.0) || !std::isfinite(speed))
    throw ParamError(path +
                     ": tractor.max_track_speed is missing or not > 0 m/s: laser_odom "
                     "needs the vehicle's top speed");
  std::ostringstream os;
  p.max_speed = speed;
  os << "max_speed " << speed << " m/s (tractor.max_track_speed)";
  std::string type;
  if (tr["type"] && tr["type"].IsScalar()) type = tr["type"].Scalar();
  if (type == "ackermann") {
    if (number("max_curvature", curvature) && curvature > 0.0 && std::isfinite(curvature)) {
      p.max_yaw_rate = speed * curvature;
      os << "; max_yaw_rate " << p.max_yaw_rate / kDeg
         << " deg/s (max_track_speed x tractor.max_curvature)";
    }
  } else if (number("track_width", width) && width > 0.0 && std::isfinite(width)) {
    p.max_yaw_rate = 2.0 * speed / width;
    os << "; max_yaw_rate " << p.max_yaw_rate / kDeg
       << " deg/s (2 max_track_speed / tractor.track_width)";
  }
  if (number("motor_time_constant", tau) && tau > 0.0 && std::isfinite(tau)) {
    p.max_acceleration = speed / tau;
    os << "; max_acceleration " << p.max_acceleration
       << " m/s^2 (max_track_speed / tractor.motor_time_constant)";
  }
  return os.str();
}

IcpOdometryParams loadParamsYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw ParamError("cannot read laser_odom parameters from '" + path + "': " + e.what());
  }
  if (!root.IsMap()) throw ParamError("'" + path + "' is not a YAML map of laser_odom parameters");
  ParamSource src;
  src.number = [&](const std::string& key, double& v, bool& is_int) {
    if (!root[key]) return false;
    const std::string s = root[key].Scalar();
    try {
      v = root[key].as<double>();
    } catch (const std::exception&) {
      throw ParamError("laser_odom parameter '" + key + "' = '" + s + "' is not a number");
    }
    is_int = s.find_first_of(".eEnN") == std::string::npos;
    return true;
  };
  src.text = [&](const std::string& key, std::string& v) {
    if (!root[key]) return false;
    if (root[key].IsSequence() || root[key].IsMap())
      throw ParamError("laser_odom parameter '" + key + "' must be a string, not a list or a map");
    v = root[key].as<std::string>();
    return true;
  };
  src.keys = [&]() {
    std::vector<std::string> keys;
    for (const auto& kv : root) {
      if (kv.first.IsSequence() || kv.first.IsMap())
        throw ParamError("'" + path + "': a key is a list or a map, not a parameter name");
      keys.push_back(kv.first.as<std::string>());
    }
    return keys;
  };
  try {
    return loadParams(src);
  } catch (const ParamError& e) {
    throw ParamError(path + ": " + e.what());
  }
}

std::string describe(const IcpOdometryParams& p) {
  std::ostringstream os;
  os << "icp_algorithm: " << p.icp_algorithm << "\n";
  if (!p.vehicle_file.empty())
    os << "vehicle_file: " << p.vehicle_file << " (" << p.vehicle_bounds << ")\n";
  for (const auto& s : paramSpecs())
    os << s.key << ": " << yamlValue(p, s) << " " << s.unit << "\n";
  return os.str();
}
}  // namespace laser_odom
