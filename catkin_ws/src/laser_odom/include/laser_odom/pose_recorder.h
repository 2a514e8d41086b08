// ROS-free helpers around the core: the odometry buffer that gives T_odom_base at a scan's time,
// and the fixed-period pose record (the paper's pose every 270 ms). Time in double seconds.
#pragma once

#include <algorithm>
#include <deque>
#include <utility>
#include <vector>

#include "laser_odom/pose2d.h"

namespace laser_odom {
/// Time-ordered odometry poses; linear interpolation between neighbours.
class OdomBuffer {
 public:
  /// `duration` [s]: how much history is kept.
  explicit OdomBuffer(double duration = 5.0) : duration_(duration) {}

  /// Adds T_odom_base at `t` [s]. Returns false (and ignores it) when `t` is not newer than the
  /// newest pose or a value is not finite.
  bool add(double t, const Pose2D& pose);

  /// T_odom_base at `t` [s]; false when `t` is outside [oldest, newest]. `gap` [s], when given,
  /// receives the time between the two poses interpolated (0 when `t` is a pose's own time).
  bool at(double t, Pose2D& out, double* gap = nullptr) const;

  /// The newest pose at or before `t` [s]; false when there is none.
  bool before(double t, Pose2D& out) const;

  /// The poses newer than `t` [s], oldest first.
  std::vector<std::pair<double, Pose2D>> after(double t) const;

  bool empty() const { return buf_.empty(); }
  double newest() const { return buf_.empty() ? -1e300 : buf_.back().first; }
  double oldest() const { return buf_.empty() ? 1e300 : buf_.front().first; }
  void clear() { buf_.clear(); }

 private:
  double duration_;
  std::deque<std::pair<double, Pose2D>> buf_;
};

/// The intervals between the stamps of a sensor's last messages: outage detection relative to the
/// sensor's own rate. The typical interval is the 90th percentile of the last `window` intervals:
/// bursts (intervals near 0) and a single long gap do not move it, a sensor whose messages come
/// irregularly gets a timeout above its usual longest silences.
class SensorPeriod {
 public:
  explicit SensorPeriod(size_t window = 50) : window_(window) {}
  /// A message stamped `t` [s] (in time order; older or equal stamps are ignored).
  void add(double t);
  /// [s] the 90th percentile of the last intervals; 0 before the second message.
  double typical() const { return typical_; }
  /// Intervals seen (up to the window).
  size_t intervals() const { return stamps_.empty() ? 0 : stamps_.size() - 1; }
  /// [s] max(`floor`, `factor` x typical()): the silence after which the sensor counts as out.
  double timeout(double floor, double factor) const { return std::max(floor, factor * typical_); }
  void clear();

 private:
  void update();
  size_t window_;
  std::deque<double> stamps_;  ///< the last window + 1 stamps
  double typical_{0.0};
};

/// A pose of the record.
struct RecordedPose {
  double stamp;  ///< [s] on the grid t0 + k * period
  Pose2D pose;   ///< T_map_base
};

/// Samples a time-ordered pose stream on a fixed grid t0 + k * period (t0 = first pose's time),
/// interpolating between the two poses that bracket each grid time.
class PoseRecorder {
 public:
  /// `period` [s] > 0 (validated by IcpOdometryParams::record_period).
  explicit PoseRecorder(double period) : period_(period) {}

  /// Adds the pose at `t` [s] (must be newer than the previous one) and returns the grid poses
  /// that became available (zero, one or more).
  std::vector<RecordedPose> add(double t, const Pose2D& pose);

  void reset() { started_ = false; }
  double period() const { return period_; }

 private:
  double period_;
  bool started_{false};
  double t0_{0.0};
  long next_k_{0};
  double last_t_{0.0};
  Pose2D last_pose_;
};
}  // namespace laser_odom
