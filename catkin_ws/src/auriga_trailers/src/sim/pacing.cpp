#include "auriga_trailers/sim/pacing.h"

#include <limits>

namespace auriga_trailers {
namespace sim {

Pacer::Pacer(double real_time_factor, double max_lag) : rtf_(real_time_factor), max_lag_(max_lag) {}

void Pacer::start(double sim_time, double wall) {
  sim0_ = sim_time;
  wall0_ = wall;
}

std::optional<double> Pacer::sleepUntil(double sim_time, double wall) {
  if (!(rtf_ > 0)) return std::nullopt;
  const double target = wall0_ + (sim_time - sim0_) / rtf_;
  if (wall - target > max_lag_) {
    start(sim_time, wall);
    ++resets_;
    return std::nullopt;
  }
  return target;
}

double achievedRealTimeFactor(double sim_from, double wall_from, double sim_to, double wall_to) {
  if (!(wall_to > wall_from)) return std::numeric_limits<double>::quiet_NaN();
  return (sim_to - sim_from) / (wall_to - wall_from);
}

}  // namespace sim
}  // namespace auriga_trailers
