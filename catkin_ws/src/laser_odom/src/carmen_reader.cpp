#include "laser_odom/carmen_reader.h"

#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace laser_odom {
namespace {
constexpr double kDeg = M_PI / 180.0;

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// A PARAM value as a number; nullopt when absent. Throws when present and not a number.
std::optional<double> paramNumber(const CarmenLog& log, const std::string& path,
                                  const std::vector<std::string>& names, std::string* used) {
  for (const auto& name : names) {
    const auto it = log.params.find(name);
    if (it == log.params.end()) continue;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v))
      throw CarmenError(path + ": PARAM " + name + " = '" + it->second + "' is not a number");
    if (used) *used = name;
    return v;
  }
  return std::nullopt;
}

/// The beam geometry of `n`-reading FLASER lines (see readCarmenLog).
CarmenLaserGeometry geometryOf(const CarmenLog& log, const std::string& path, int n,
                               const CarmenOptions& options) {
  CarmenLaserGeometry g;
  g.beams = n;
  std::string fov_name, res_name;
  const auto fov_deg =
      paramNumber(log, path, {"laser_front_laser_fov", "laser_laser1_fov"}, &fov_name);
  const auto res_deg = paramNumber(
      log, path, {"laser_front_laser_resolution", "laser_laser1_resolution"}, &res_name);
  // the geometry the log's own parameters give, if they give one
  std::optional<CarmenLaserGeometry> from_params;
  if (fov_deg || res_deg) {
    if (!fov_deg || !res_deg)
      throw CarmenError(path + ": PARAM " + (fov_deg ? fov_name : res_name) +
                        " is given without PARAM " +
                        (fov_deg ? "laser_front_laser_resolution" : "laser_front_laser_fov") +
                        ": the beam geometry is incomplete (give both, or neither and "
                        "--carmen-fov DEG)");
    if (!(*fov_deg > 0.0 && *fov_deg <= 360.0) || !(*res_deg > 0.0 && *res_deg <= *fov_deg))
      throw CarmenError(path + ": PARAM " + fov_name + " = " + fmt(*fov_deg) + " deg and " +
                        res_name + " = " + fmt(*res_deg) +
                        " deg are not a field of view in (0, 360] deg and a step in (0, fov]");
    const double steps = *fov_deg / *res_deg;
    const long whole = std::lround(steps);
    if (std::abs(steps - static_cast<double>(whole)) > 1e-6 || (n != whole + 1 && n != whole))
      throw CarmenError(path + ": PARAM " + fov_name + " = " + fmt(*fov_deg) + " deg at " +
                        res_name + " = " + fmt(*res_deg) + " deg means " +
                        std::to_string(whole + 1) + " readings (or " + std::to_string(whole) +
                        " without the last beam), but the FLASER lines have " + std::to_string(n));
    CarmenLaserGeometry p = g;
    p.start_angle = -0.5 * *fov_deg * kDeg;
    p.increment = *res_deg * kDeg;
    p.source = "PARAM " + fov_name + " " + fmt(*fov_deg) + " deg, " + res_name + " " +
               fmt(*res_deg) + " deg" + (n == whole ? " (the last beam not logged)" : "");
    from_params = p;
  }
  if (options.fov) {
    const double fov = *options.fov;
    if (!(fov > 0.0 && fov <= 2.0 * M_PI))
      throw CarmenError("the given field of view " + fmt(fov / kDeg) +
                        " deg is not in (0, 360] deg");
    if (from_params && std::abs(from_params->aperture() - fov) > 1e-6)
      throw CarmenError(path + ": the given field of view " + fmt(fov / kDeg) +
                        " deg contradicts the log's " + from_params->source + " (readings over " +
                        fmt(from_params->aperture() / kDeg) + " deg)");
    g.start_angle = -0.5 * fov;
    g.increment = fov / static_cast<double>(n - 1);
    g.source = "the given field of view " + fmt(fov / kDeg) + " deg";
    return g;
  }
  if (from_params) return *from_params;
  // CARMEN's convention for a SICK LMS (carmen_laser_get_fov / _angle_increment)
  if (n == 181 || n == 180 || n == 361 || n == 360) {
    const bool half = n > 200;
    g.start_angle = -0.5 * M_PI;
    g.increment = (half ? 0.5 : 1.0) * kDeg;
    g.source = "CARMEN's convention for " + std::to_string(n) +
               " readings: " + (half ? "0.5" : "1") + " deg steps from -90 deg" +
               ((n == 180 || n == 360) ? " (the last beam of 180 deg not logged)" : "");
    return g;
  }
  throw CarmenError(path + ": FLASER lines with " + std::to_string(n) +
                    " readings and no PARAM laser_front_laser_fov/resolution: the field of "
                    "view is unknown; give it (offline --carmen-fov DEG, carmen_to_bag --fov DEG)");
}
}  // namespace

CarmenLog readCarmenLog(const std::string& path, const CarmenOptions& options) {
  std::ifstream in(path);
  if (!in) throw CarmenError("cannot open CARMEN log '" + path + "'");
  CarmenLog log;
  std::string line;
  int lineno = 0;
  double last_stamp = -1e300;
  int first_n = 0, first_n_line = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream is(line);
    std::string tag;
    if (!(is >> tag)) continue;
    if (tag == "PARAM") {
      std::string name, value;
      if (!(is >> name >> value))
        throw CarmenError(path + ":" + std::to_string(lineno) +
                          ": malformed PARAM line: expected a name and a value");
      log.params[name] = value;
      continue;
    }
    if (tag != "FLASER") {
      ++log.other_lines;
      continue;
    }
    auto fail = [&](const std::string& what) {
      return CarmenError(path + ":" + std::to_string(lineno) + ": malformed FLASER line: " + what);
    };
    int n = 0;
    if (!(is >> n) || n < 2 || n > 10000) throw fail("bad number of readings");
    if (first_n == 0) {
      first_n = n;
      first_n_line = lineno;
    } else if (n != first_n) {
      throw CarmenError(path + ":" + std::to_string(lineno) + ": FLASER line has " +
                        std::to_string(n) + " readings, line " + std::to_string(first_n_line) +
                        " has " + std::to_string(first_n) +
                        ": one log, one laser geometry (split the log)");
    }
    CarmenScan s;
    s.line = lineno;
    s.ranges.resize(n);
    for (int i = 0; i < n; ++i)
      if (!(is >> s.ranges[i]))
        throw fail("expected " + std::to_string(n) + " ranges, got " + std::to_string(i));
    double x, y, th, ox, oy, oth, ipc_ts, logger_ts;
    std::string host;
    if (!(is >> x >> y >> th >> ox >> oy >> oth >> ipc_ts >> host >> logger_ts))
      throw fail("missing pose, odometry or timestamps after the ranges");
    if (!std::isfinite(ox) || !std::isfinite(oy) || !std::isfinite(oth) ||
        !std::isfinite(logger_ts))
      throw fail("non-finite odometry or timestamp");
    s.odom = normalized({ox, oy, oth});
    s.stamp = logger_ts;
    if (s.stamp < last_stamp) {
      ++log.out_of_order;
      log.max_backstep = std::max(log.max_backstep, last_stamp - s.stamp);
    }
    last_stamp = std::max(last_stamp, s.stamp);
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw CarmenError(path + ": no FLASER line");
  log.geometry = geometryOf(log, path, first_n, options);
  std::string unused;
  const double lx = paramNumber(log, path, {"robot_frontlaser_offset"}, &unused).value_or(0.0);
  const double ly = paramNumber(log, path, {"robot_frontlaser_side_offset"}, &unused).value_or(0.0);
  const double lyaw =
      paramNumber(log, path, {"robot_frontlaser_angular_offset"}, &unused).value_or(0.0);
  log.laser_pose = normalized({lx, ly, lyaw});  // CARMEN gives the angular offset in rad
  std::stable_sort(log.scans.begin(), log.scans.end(),
                   [](const CarmenScan& a, const CarmenScan& b) { return a.stamp < b.stamp; });
  std::vector<CarmenScan> unique;
  unique.reserve(log.scans.size());
  for (auto& s : log.scans) {
    if (!unique.empty() && s.stamp <= unique.back().stamp) {
      ++log.duplicates;
      continue;
    }
    unique.push_back(std::move(s));
  }
  log.scans.swap(unique);
  return log;
}

void toObservation(const CarmenScan& s, const CarmenLaserGeometry& g, const Pose2D& laser_pose,
                   double no_return_range, mrpt::obs::CObservation2DRangeScan& obs) {
  const size_t n = s.ranges.size();
  obs.aperture = static_cast<float>(g.aperture());
  obs.rightToLeft = true;
  obs.maxRange = static_cast<float>(no_return_range);
  // MRPT's beams span [-aperture/2, aperture/2] about the sensor's x axis: the sensor pose turns
  // that onto [start, start + aperture] in the laser's frame, composed with the mounting
  const double centre = g.start_angle + 0.5 * g.aperture();
  obs.sensorPose =
      mrpt::poses::CPose3D(laser_pose.x, laser_pose.y, 0, laser_pose.theta + centre, 0, 0);
  obs.resizeScan(n);
  for (size_t i = 0; i < n; ++i) {
    const float r = s.ranges[i];
    obs.setScanRange(i, r);
    obs.setScanRangeValidity(i, std::isfinite(r) && r > 0.f && r < no_return_range);
  }
}
}  // namespace laser_odom
