#include "laser_odom/carmen_reader.h"

#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace laser_odom {
CarmenLog readCarmenLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CarmenError("cannot open CARMEN log '" + path + "'");
  CarmenLog log;
  std::string line;
  int lineno = 0;
  double last_stamp = -1e300;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream is(line);
    std::string tag;
    if (!(is >> tag)) continue;
    if (tag != "FLASER") {
      ++log.other_lines;
      continue;
    }
    auto fail = [&](const std::string& what) {
      return CarmenError(path + ":" + std::to_string(lineno) + ": malformed FLASER line: " + what);
    };
    int n = 0;
    if (!(is >> n) || n < 2 || n > 10000) throw fail("bad number of readings");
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
    s.odom = Pose2D(ox, oy, oth);
    s.stamp = logger_ts;
    if (s.stamp < last_stamp) ++log.out_of_order;
    last_stamp = std::max(last_stamp, s.stamp);
    log.scans.push_back(std::move(s));
  }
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

void toObservation(const CarmenScan& s, double no_return_range,
                   mrpt::obs::CObservation2DRangeScan& obs) {
  const size_t n = s.ranges.size();
  const double inc = M_PI / static_cast<double>(n);  // 180 deg over n beams
  obs.aperture = static_cast<float>(inc * static_cast<double>(n - 1));
  obs.rightToLeft = true;
  obs.maxRange = static_cast<float>(no_return_range);
  // first beam at -90 deg: the centre of the aperture is at -90 + aperture/2
  obs.sensorPose = mrpt::poses::CPose3D(0, 0, 0, -0.5 * M_PI + 0.5 * obs.aperture, 0, 0);
  obs.resizeScan(n);
  for (size_t i = 0; i < n; ++i) {
    const float r = s.ranges[i];
    obs.setScanRange(i, r);
    obs.setScanRangeValidity(i, std::isfinite(r) && r > 0.f && r < no_return_range);
  }
}
}  // namespace laser_odom
