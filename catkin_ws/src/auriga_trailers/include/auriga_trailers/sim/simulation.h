// The whole simulated vehicle in its world, without ROS: plant, sensors at their rates, faults,
// command watchdog. The nodelet calls step() in its own thread and publishes what it reports.
// Plant mismatch: the simulated (true) train is the plant's vehicle file with the run's
// `plant.perturbation` drawn from the seed; the vehicle the ADAS believes only has to have as many
// hitches (one hitch-angle sensor each). Ground truth, bodies and sensors follow the true train.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "auriga_trailers/sim/plant.h"
#include "auriga_trailers/sim/ray_caster.h"
#include "auriga_trailers/sim/sensors.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"

namespace auriga_trailers {
namespace sim {

/// Fires at the first step at or after each multiple of its period (no accumulated drift).
class Schedule {
 public:
  Schedule() = default;
  explicit Schedule(double period) : period_(period), next_(period) {}
  bool due(double time) {
    if (time + 1e-9 < next_) return false;
    next_ += period_;
    if (next_ <= time) next_ = time + period_;  // never fire twice in one step
    return true;
  }
  double period() const { return period_; }

 private:
  double period_ = 1.0, next_ = 1.0;
};

/// What one step produced (true = a fresh reading to publish; dropped messages are false).
struct StepEvents {
  bool clock = false;
  bool odom = false;
  bool hitch = false;
  bool scan = false;
  bool ground_truth = false;
  bool front_camera = false;  ///< time to render and publish a frame (renderer lives outside)
  bool rear_camera = false;
  bool hitch_cameras = false;  ///< time for a frame of every hitch camera
};

class Simulation {
 public:
  /// Throws ConfigError when the parameters do not fit the vehicle. The plant is `vehicle`
  /// (perturbed by params.plant).
  Simulation(const VehicleConfig& vehicle, const World& world, const SimParams& params);
  /// `believed`: the vehicle file the ADAS uses; `plant`: the true train's file (perturbed by
  /// params.plant, which is validated against it). Throws ConfigError when the plant's number of
  /// hitches differs from the believed vehicle's, naming both.
  Simulation(const VehicleConfig& believed, const VehicleConfig& plant, const World& world,
             const SimParams& params);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Latest command (tractor v [m/s], w [rad/s]) received at simulated time `stamp` [s]. A
  /// non-finite command is refused (returns false) and the previous one ages out.
  bool setCommand(const Twist2D& command, double stamp);

  /// Advances one step and returns which outputs are due.
  const StepEvents& step();

  double time() const { return plant_.time(); }
  const Plant& plant() const { return plant_; }
  const World& world() const { return world_; }
  const SimParams& params() const { return params_; }
  /// The true (simulated) train, perturbed.
  const VehicleConfig& vehicle() const { return vehicle_; }
  /// The vehicle the ADAS believes (only its number of hitches is used here).
  const VehicleConfig& believedVehicle() const { return believed_; }
  /// The perturbation drawn for this run (identity when plant.perturbation is the default).
  const DrawnPerturbation& perturbation() const { return perturbation_; }
  /// The command the controller is being given (zero when stale).
  Twist2D activeCommand() const;

  const OdometrySensor::Reading& odometry() const { return odom_reading_; }
  const std::vector<double>& hitchAngles() const { return hitch_reading_; }  ///< [rad] or NaN
  const std::vector<float>& scan() const { return scan_ranges_; }
  double scanTime() const { return scan_time_; }
  const Lms200& laser() const { return laser_; }
  Pose2D laserPose() const;  ///< world frame
  /// The trailers' (and optionally tractor's) bodies as segments in the world (for the caster).
  void vehicleSegments(std::vector<Segment>& out, bool include_tractor) const;
  const RayCaster& caster() const { return caster_; }
  std::uint64_t stepCount() const { return steps_; }

 private:
  VehicleConfig believed_;
  DrawnPerturbation perturbation_;
  VehicleConfig vehicle_;
  World world_;
  SimParams params_;
  Plant plant_;
  RayCaster caster_;
  OdometrySensor odom_;
  HitchSensors hitch_;
  Lms200 laser_;
  Schedule clock_s_, odom_s_, hitch_s_, scan_s_, gt_s_, front_s_, rear_s_, hitch_cam_s_;
  std::mt19937_64 drop_rng_;
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  Twist2D command_;
  double command_stamp_ = -1e9;
  StepEvents events_;
  OdometrySensor::Reading odom_reading_;
  std::vector<double> hitch_reading_;
  std::vector<double> sensed_beta_;  // true angles + sensor bias (scratch)
  std::vector<float> scan_ranges_;
  double scan_time_ = 0.0;
  std::vector<Segment> dynamic_;
  std::uint64_t steps_ = 0;
};

}  // namespace sim
}  // namespace auriga_trailers
