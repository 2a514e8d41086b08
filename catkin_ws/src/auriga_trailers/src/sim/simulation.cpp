#include "auriga_trailers/sim/simulation.h"

#include <cmath>
#include <limits>

namespace auriga_trailers {
namespace sim {
namespace {
// Independent random streams, one per model, all derived from the one seed.
std::uint64_t stream(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (k + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The plant file checked against the believed vehicle and the parameters (before anything is
// drawn from them).
const VehicleConfig& checkedPlant(const VehicleConfig& believed, const VehicleConfig& plant,
                                  const SimParams& params) {
  if (plant.numTrailers() != believed.numTrailers())
    throw ConfigError("plant vehicle '" + plant.name + "' has " +
                      std::to_string(plant.numTrailers()) + " trailers but the believed vehicle '" +
                      believed.name + "' has " + std::to_string(believed.numTrailers()) +
                      ": the simulator publishes one hitch angle per plant hitch and the ADAS "
                      "expects one per believed hitch; give vehicle files with as many trailers");
  validateSimParams(params, plant, "simulator parameters");
  return plant;
}
}  // namespace

Simulation::Simulation(const VehicleConfig& vehicle, const World& world, const SimParams& params)
    : Simulation(vehicle, vehicle, world, params) {}

Simulation::Simulation(const VehicleConfig& believed, const VehicleConfig& plant,
                       const World& world, const SimParams& params)
    : believed_(believed),
      perturbation_(drawPerturbation(params.plant.perturbation,
                                     checkedPlant(believed, plant, params).numTrailers(),
                                     stream(params.simulation.seed, 5))),
      vehicle_(perturbedVehicle(plant, perturbation_)),
      world_(world),
      params_(params),
      plant_(vehicle_, world_, stream(params.simulation.seed, 0)),
      caster_(world_, params.laser.mount_height),
      odom_(params.odometry, vehicle_.tractor.track_width, params.faults.noise_scale,
            stream(params.simulation.seed, 1)),
      hitch_(params.hitch_sensors, params.faults, vehicle_.numTrailers(),
             stream(params.simulation.seed, 2)),
      laser_(params.laser, params.faults.noise_scale, stream(params.simulation.seed, 3)),
      clock_s_(params.simulation.clock_period),
      odom_s_(params.odometry.period),
      hitch_s_(params.hitch_sensors.period),
      scan_s_(1.0 / params.laser.rate),
      gt_s_(params.simulation.ground_truth_period),
      front_s_(1.0 / params.front_camera.rate),
      rear_s_(1.0 / params.rear_camera.rate),
      hitch_cam_s_(1.0 / params.hitch_cameras.rate),
      drop_rng_(stream(params.simulation.seed, 4)) {
  plant_.reset(world_.start, params.simulation.initial_hitch_angles);
  // Readings at t = 0 so that every accessor is valid before the first step.
  odom_reading_ = odom_.sample(0.0);
  sensed_beta_ = plant_.state().beta;
  for (std::size_t i = 0; i < sensed_beta_.size(); ++i)
    sensed_beta_[i] += perturbation_.hitch_sensor_bias[i];
  hitch_.measure(sensed_beta_, 0.0, hitch_reading_);
  scan_ranges_.assign(laser_.fan().beams, std::numeric_limits<float>::infinity());
}

bool Simulation::setCommand(const Twist2D& c, double stamp) {
  if (!std::isfinite(c.v) || !std::isfinite(c.w)) return false;
  command_ = c;
  command_stamp_ = stamp;
  return true;
}

Twist2D Simulation::activeCommand() const {
  if (time() - command_stamp_ > params_.simulation.cmd_timeout) return {};
  return command_;
}

Pose2D Simulation::laserPose() const {
  return laser_.laserPose(plant_.state().tractor, vehicle_.tractor.body);
}

void Simulation::vehicleSegments(std::vector<Segment>& out, bool include_tractor) const {
  out.clear();
  const auto& poses = plant_.poses();
  if (include_tractor) appendBox(poses[0], vehicle_.tractor.body, out);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const auto& body = vehicle_.trailers[i - 1].body;
    if (body.height > params_.laser.mount_height || include_tractor) appendBox(poses[i], body, out);
  }
}

const StepEvents& Simulation::step() {
  const double dt = params_.simulation.step;
  plant_.step(activeCommand(), dt);
  odom_.integrate(plant_.leftTrack(), plant_.rightTrack(), dt);
  ++steps_;
  const double t = plant_.time();
  const auto& f = params_.faults;
  auto kept = [&](double p) { return p <= 0 || u_(drop_rng_) >= p; };

  events_ = StepEvents{};
  events_.clock = clock_s_.due(t);
  if (odom_s_.due(t)) {
    odom_reading_ = odom_.sample(t);  // the DSP integrates even when a message is lost
    events_.odom = kept(f.dropout_odom) && !f.silent(SensorOutage::Sensor::kOdom, t);
  }
  if (hitch_s_.due(t)) {
    const auto& beta = plant_.state().beta;
    for (std::size_t i = 0; i < beta.size(); ++i)
      sensed_beta_[i] = beta[i] + perturbation_.hitch_sensor_bias[i];
    hitch_.measure(sensed_beta_, t, hitch_reading_);
    events_.hitch = kept(f.dropout_hitch) && !f.silent(SensorOutage::Sensor::kHitch, t);
  }
  if (scan_s_.due(t) && kept(f.dropout_scan) && !f.silent(SensorOutage::Sensor::kScan, t)) {
    if (params_.laser.see_vehicle)
      vehicleSegments(dynamic_, false);
    else
      dynamic_.clear();
    laser_.scan(caster_, laserPose(), dynamic_, scan_ranges_);
    scan_time_ = t;
    events_.scan = true;
  }
  events_.ground_truth = gt_s_.due(t);
  const bool cameras = !f.silent(SensorOutage::Sensor::kCameras, t);
  if (params_.front_camera.enabled && front_s_.due(t))
    events_.front_camera = cameras && kept(f.dropout_camera);
  if (params_.rear_camera.enabled && rear_s_.due(t))
    events_.rear_camera = cameras && kept(f.dropout_camera);
  if (params_.hitch_cameras.enabled && hitch_cam_s_.due(t))
    events_.hitch_cameras = cameras && kept(f.dropout_camera);
  return events_;
}

}  // namespace sim
}  // namespace auriga_trailers
