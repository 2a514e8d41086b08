#include "auriga_bringup/experiment_monitor.h"

#include <cmath>
#include <sstream>

namespace auriga_bringup {

const char* toString(Outcome o) {
  switch (o) {
    case Outcome::kRunning:
      return "running";
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kJackknife:
      return "jackknife";
    case Outcome::kInterUnitCollision:
      return "inter_unit_collision";
    case Outcome::kLeftLane:
      return "left_lane";
    case Outcome::kSafetyStop:
      return "safety_stop";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "?";
}

ExperimentMonitor::ExperimentMonitor(const auriga_trailers::VehicleConfig& vehicle,
                                     const adas_haptics::LanePath& lane,
                                     const MonitorParams& params)
    : vehicle_(vehicle), lane_(lane), p_(params) {
  if (lane_.x.size() < 2) throw auriga_trailers::ConfigError("monitor: lane needs two points");
  if (p_.direction != 1 && p_.direction != -1)
    throw auriga_trailers::ConfigError("monitor: direction must be +1 or -1");
}

double ExperimentMonitor::distanceToLane(double x, double y) const {
  double best = 1e18;
  for (std::size_t i = 0; i + 1 < lane_.x.size(); ++i) {
    const double dx = lane_.x[i + 1] - lane_.x[i], dy = lane_.y[i + 1] - lane_.y[i];
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((x - lane_.x[i]) * dx + (y - lane_.y[i]) * dy) / l2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    best = std::min(best, std::hypot(lane_.x[i] + t * dx - x, lane_.y[i] + t * dy - y));
  }
  return best;
}

void ExperimentMonitor::decide(Outcome o, const std::string& d) {
  if (outcome_ != Outcome::kRunning) return;
  outcome_ = o;
  detail_ = d;
}

void ExperimentMonitor::updatePoses(double t, const std::vector<auriga_trailers::Pose2D>& u) {
  if (start_ < 0) start_ = t;
  units_ = u;
  if (u.size() != vehicle_.trailers.size() + 1) return;
  for (std::size_t i = 1; i < u.size(); ++i) {
    const double beta = std::remainder(u[i - 1].theta - u[i].theta, 2 * M_PI);
    const double lim = vehicle_.trailers[i - 1].hitch_limit;
    if (std::abs(beta) >= lim) {
      std::ostringstream s;
      s << "hitch_" << i << " reached " << beta * 180 / M_PI << " deg (limit " << lim * 180 / M_PI
        << " deg) at t = " << t - start_ << " s";
      decide(p_.direction < 0 ? Outcome::kJackknife : Outcome::kInterUnitCollision, s.str());
    }
  }
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double d = distanceToLane(u[i].x, u[i].y);
    max_lane_distance_ = std::max(max_lane_distance_, d);
    if (d > p_.lane_half_width + p_.lane_tolerance) {
      std::ostringstream s;
      s << (i == 0 ? std::string("tractor") : vehicle_.trailers[i - 1].name) << " is " << d
        << " m from the lane centre (half width " << p_.lane_half_width
        << " m) at t = " << t - start_ << " s";
      decide(Outcome::kLeftLane, s.str());
    }
  }
}

void ExperimentMonitor::updateAdas(double t, bool fault_stop, const std::string& detail) {
  if (!fault_stop) {
    fault_since_ = -1.0;
    return;
  }
  if (fault_since_ < 0) fault_since_ = t;
  fault_detail_ = detail;
}

void ExperimentMonitor::updateFinished(double t, bool finished) {
  if (finished && finished_at_ < 0) finished_at_ = t;
}

Outcome ExperimentMonitor::evaluate(double t) {
  if (start_ < 0) start_ = t;
  if (outcome_ != Outcome::kRunning) return outcome_;
  if (fault_since_ >= 0 && t - fault_since_ >= p_.stop_grace)
    decide(Outcome::kSafetyStop, "ADAS safety stop: " + fault_detail_);
  if (finished_at_ >= 0 && t - finished_at_ >= p_.settle_time)
    decide(Outcome::kCompleted, "reached the end of the lane");
  if (t - start_ >= p_.max_duration) decide(Outcome::kTimeout, "no end after max_duration");
  return outcome_;
}

}  // namespace auriga_bringup
