// Reader of CARMEN logs (FLASER lines with odometry), ROS-free. See ../shared/data/README.md.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "laser_odom/pose2d.h"

namespace laser_odom {
class CarmenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One FLASER line.
struct CarmenScan {
  double stamp{0.0};          ///< [s] logger timestamp (last field)
  std::vector<float> ranges;  ///< [m] right to left, 1 deg apart for 180 beams
  Pose2D odom;                ///< raw wheel odometry (odom_x odom_y odom_theta)
  int line{0};                ///< line number in the file (1-based)
};

struct CarmenLog {
  std::vector<CarmenScan> scans;  ///< sorted by stamp, strictly increasing
  int out_of_order{0};            ///< lines found out of time order (then sorted)
  int duplicates{0};              ///< lines dropped because their stamp repeats
  int other_lines{0};             ///< non-FLASER lines ignored (comments, ODOM, PARAM, ...)
};

/// Reads `path`. Throws CarmenError naming the file and line for malformed FLASER lines or an
/// unreadable file.
CarmenLog readCarmenLog(const std::string& path);

/// Builds an MRPT scan from a CARMEN scan: beams from -90 deg, 180/N deg apart (right to left),
/// laser at the odometry origin; readings >= `no_return_range` [m] (the sensor's maximum, "no
/// return"), non-finite or <= 0 are invalid.
void toObservation(const CarmenScan& s, double no_return_range,
                   mrpt::obs::CObservation2DRangeScan& obs);
}  // namespace laser_odom
