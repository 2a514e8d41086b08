// Pacing of the simulation against wall time, ROS-free: simulated time runs at `real_time_factor`
// times wall time (0: as fast as possible). Wall time is passed in as seconds of a monotonic
// clock, so that tests drive it without one.
#pragma once

#include <cstdint>
#include <optional>

namespace auriga_trailers {
namespace sim {

class Pacer {
 public:
  /// `max_lag` [s of wall time]: when the simulation is further behind its schedule, it goes on
  /// from where it is instead of catching up in a burst that would starve the nodes that run on
  /// /clock.
  explicit Pacer(double real_time_factor, double max_lag = 0.1);

  /// The schedule starts: simulated time `sim_time` at wall time `wall`.
  void start(double sim_time, double wall);

  /// After simulating up to `sim_time` at wall time `wall`: the wall time to sleep until before
  /// the next step, or nothing (as fast as possible, or behind by more than max_lag: the schedule
  /// is moved to now).
  std::optional<double> sleepUntil(double sim_time, double wall);

  double realTimeFactor() const { return rtf_; }
  /// Times the schedule was moved because the simulation fell behind.
  std::uint64_t lagResets() const { return resets_; }

 private:
  double rtf_, max_lag_;
  double sim0_ = 0.0, wall0_ = 0.0;
  std::uint64_t resets_ = 0;
};

/// Simulated seconds per wall second between two samples (NaN when no wall time has passed).
double achievedRealTimeFactor(double sim_from, double wall_from, double sim_to, double wall_to);

}  // namespace sim
}  // namespace auriga_trailers
