// Lane-experiment referee, ROS-free: decides when and how a run ends.
//   completed          the driver reached the end of the lane and the vehicle stopped
//   jackknife          reverse: a hitch reached its mechanical limit (true angle, ground truth)
//   inter_unit_collision  forward: the same, pulling (the limits are the collision limits)
//   left_lane          a unit's axle midpoint is farther than half the lane width (+ tolerance)
//                      from the centre line
//   safety_stop        the ADAS stopped the vehicle for a fault for longer than `stop_grace`
//   timeout            `max_duration` of simulated time elapsed
// Only the simulator's ground truth is used here: the referee is not part of the ADAS.
#pragma once

#include <auriga_trailers/kinematics.h>
#include <auriga_trailers/vehicle_config.h>

#include <string>
#include <vector>

#include "adas_haptics/driver_model.h"

namespace auriga_bringup {

enum class Outcome {
  kRunning,
  kCompleted,
  kJackknife,
  kInterUnitCollision,
  kLeftLane,
  kSafetyStop,
  kTimeout
};
const char* toString(Outcome o);

struct MonitorParams {
  int direction = -1;            ///< +1 forward, -1 reverse
  double lane_half_width = 1.5;  ///< [m]
  double lane_tolerance = 0.0;   ///< [m] extra allowed beyond the half width
  double max_duration = 600.0;   ///< [s]
  double stop_grace = 1.0;       ///< [s] a safety stop lasting longer ends the run
  double settle_time = 2.0;      ///< [s] after the driver finished, for the vehicle to stop
};

class ExperimentMonitor {
 public:
  ExperimentMonitor(const auriga_trailers::VehicleConfig& vehicle,
                    const adas_haptics::LanePath& lane, const MonitorParams& params);

  /// Ground-truth axle poses of units 0..N in the map frame at time t [s].
  void updatePoses(double t, const std::vector<auriga_trailers::Pose2D>& units);
  /// The ADAS's state: a stop for a fault (not the pedal latch, not "no direction yet").
  void updateAdas(double t, bool fault_stop, const std::string& detail);
  void updateFinished(double t, bool finished);
  /// Evaluates at time t; once decided the outcome does not change.
  Outcome evaluate(double t);

  Outcome outcome() const { return outcome_; }
  const std::string& detail() const { return detail_; }
  /// [m] the largest distance of any unit from the centre line so far.
  double largestLaneDistance() const { return max_lane_distance_; }

 private:
  double distanceToLane(double x, double y) const;
  void decide(Outcome o, const std::string& detail);

  auriga_trailers::VehicleConfig vehicle_;
  adas_haptics::LanePath lane_;
  MonitorParams p_;
  double start_ = -1.0, fault_since_ = -1.0, finished_at_ = -1.0;
  std::string fault_detail_;
  std::vector<auriga_trailers::Pose2D> units_;
  double max_lane_distance_ = 0.0;
  Outcome outcome_ = Outcome::kRunning;
  std::string detail_;
};

}  // namespace auriga_bringup
