// Reader of CARMEN logs (FLASER lines with odometry, PARAM lines), ROS-free. See
// ../shared/data/README.md.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <map>
#include <optional>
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
  std::vector<float> ranges;  ///< [m] right to left, `CarmenLaserGeometry` apart
  Pose2D odom;                ///< raw wheel odometry (odom_x odom_y odom_theta)
  int line{0};                ///< line number in the file (1-based)
};

/// Where the beams of the front laser point, in the laser's frame (0 = ahead, counter-clockwise).
struct CarmenLaserGeometry {
  int beams{0};             ///< readings per FLASER line
  double start_angle{0.0};  ///< [rad] first beam (the robot's right)
  double increment{0.0};    ///< [rad] between consecutive beams (> 0: right to left)
  std::string source;       ///< where the geometry comes from, for the user
  double aperture() const { return increment * static_cast<double>(beams - 1); }  ///< [rad]
};

struct CarmenOptions {
  /// [rad] field of view of the FLASER readings (first to last beam, centred ahead) when the log
  /// does not say it; refused when the log's PARAM lines give another one.
  std::optional<double> fov;
};

struct CarmenLog {
  std::vector<CarmenScan> scans;  ///< sorted by stamp, strictly increasing
  CarmenLaserGeometry geometry;   ///< of every FLASER line
  Pose2D laser_pose;              ///< T_base_laser (PARAM robot_frontlaser_*offset; 0 if absent)
  std::map<std::string, std::string> params;  ///< PARAM name -> value
  int out_of_order{0};       ///< lines with a stamp older than an earlier line's (then sorted)
  int duplicates{0};         ///< lines dropped because their stamp repeats
  int other_lines{0};        ///< other lines ignored (comments, ODOM, RLASER, ROBOTLASER1, ...)
  double max_backstep{0.0};  ///< [s] largest amount a stamp goes back from an earlier line's
};

/// Reads `path`. Throws CarmenError naming the file and line for malformed FLASER or PARAM lines,
/// FLASER lines of different beam counts, a geometry the log's parameters contradict (or that
/// `options.fov` contradicts), an unknown geometry (a beam count other than CARMEN's 180, 181,
/// 360, 361 with neither PARAM lines nor `options.fov`), no FLASER line, or an unreadable file.
///
/// The geometry, first rule that applies:
/// - `options.fov` F: the readings span F, centred ahead (first beam at -F/2, F/(N-1) apart);
/// - PARAM laser_front_laser_fov F and laser_front_laser_resolution R (deg; also
///   laser_laser1_fov/resolution): first beam at -F/2, R apart; N must be F/R + 1 (the whole
///   field) or F/R (CARMEN's convention: the last beam dropped);
/// - CARMEN's convention for an LMS: 181 (361) readings are 180 deg in 1 (0.5) deg steps from
///   -90 deg; 180 (360) readings the same without the last beam (179 deg, 179.5 deg).
CarmenLog readCarmenLog(const std::string& path, const CarmenOptions& options = {});

/// Builds an MRPT scan from a CARMEN scan with the log's geometry and mounting: readings >=
/// `no_return_range` [m] (the sensor's maximum, "no return"), non-finite or <= 0 are invalid.
void toObservation(const CarmenScan& s, const CarmenLaserGeometry& g, const Pose2D& laser_pose,
                   double no_return_range, mrpt::obs::CObservation2DRangeScan& obs);
}  // namespace laser_odom
