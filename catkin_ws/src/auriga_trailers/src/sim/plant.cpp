#include "auriga_trailers/sim/plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace auriga_trailers {
namespace sim {

void GaussMarkov::step(double dt, double tau, std::mt19937_64& rng) {
  const double a = std::exp(-dt / tau);
  x_ = a * x_ + std::sqrt(1.0 - a * a) * n_(rng);
}

DrawnPerturbation drawPerturbation(const PlantPerturbation& p, std::size_t hitches,
                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // 53 random bits to [0, 1): the same numbers on every standard library.
  auto draw = [&](const PerturbationValue& v) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return v.min + (v.max - v.min) * u;
  };
  DrawnPerturbation d;
  for (std::size_t i = 1; i <= hitches; ++i) {
    d.length_scale.push_back(draw(PlantPerturbation::of(p.length_scale, i)));
    d.length_offset.push_back(draw(PlantPerturbation::of(p.length_offset, i)));
    d.hitch_offset_scale.push_back(draw(PlantPerturbation::of(p.hitch_offset_scale, i)));
    d.hitch_offset_offset.push_back(draw(PlantPerturbation::of(p.hitch_offset_offset, i)));
    d.hitch_sensor_bias.push_back(draw(PlantPerturbation::of(p.hitch_sensor_bias, i)));
  }
  d.motor_time_constant_factor = draw(p.motor_time_constant_factor);
  return d;
}

VehicleConfig perturbedVehicle(const VehicleConfig& plant, const DrawnPerturbation& d) {
  VehicleConfig v = plant;
  const std::size_t n = v.numTrailers();
  if (d.length_scale.size() != n || d.length_offset.size() != n ||
      d.hitch_offset_scale.size() != n || d.hitch_offset_offset.size() != n)
    throw ConfigError(plant.name + ": the perturbation was drawn for another number of hitches");
  for (std::size_t i = 1; i <= n; ++i) {
    v.trailers[i - 1].length = plant.length(i) * d.length_scale[i - 1] + d.length_offset[i - 1];
    const double lh = plant.hitchOffset(i - 1);
    if (lh == 0.0) continue;  // on-axle stays on-axle
    const double perturbed = lh * d.hitch_offset_scale[i - 1] + d.hitch_offset_offset[i - 1];
    if (i == 1)
      v.tractor.hitch_offset = perturbed;
    else
      v.trailers[i - 2].hitch_offset = perturbed;
  }
  v.tractor.motor_time_constant *= d.motor_time_constant_factor;
  validateVehicleConfig(v, plant.name + " (perturbed plant)");
  return v;
}

std::string describe(const DrawnPerturbation& d) {
  std::ostringstream s;
  s.precision(4);
  bool any = d.motor_time_constant_factor != 1.0;
  for (std::size_t i = 0; i < d.length_scale.size(); ++i) {
    any = any || d.length_scale[i] != 1.0 || d.length_offset[i] != 0.0 ||
          d.hitch_offset_scale[i] != 1.0 || d.hitch_offset_offset[i] != 0.0 ||
          d.hitch_sensor_bias[i] != 0.0;
    s << (i ? "; " : "") << "hitch " << i + 1 << ": L x" << d.length_scale[i] << " " << std::showpos
      << d.length_offset[i] << " m, Lh x" << std::noshowpos << d.hitch_offset_scale[i] << " "
      << std::showpos << d.hitch_offset_offset[i] << " m, sensor bias "
      << d.hitch_sensor_bias[i] * 180.0 / M_PI << " deg" << std::noshowpos;
  }
  s << "; motor time constant x" << d.motor_time_constant_factor;
  return any ? s.str() : "none";
}

Plant::Plant(const VehicleConfig& vehicle, const World& world, std::uint64_t seed)
    : vehicle_(vehicle),
      world_(&world),
      chain_(vehicle),
      integrator_(chain_),
      actuator_(vehicle.tractor),
      rng_(seed ^ 0x9e3779b97f4a7c15ULL),
      hitch_noise_(vehicle.numTrailers()) {
  reset(world.start);
}

void Plant::reset(const Pose2D& tractor, const std::vector<double>& beta) {
  state_.tractor = tractor;
  state_.beta.assign(chain_.numTrailers(), 0.0);
  for (std::size_t i = 0; i < beta.size() && i < state_.beta.size(); ++i) state_.beta[i] = beta[i];
  actuator_.reset();
  delivered_ = {};
  left_ = right_ = 0.0;
  time_ = 0.0;
  next_control_ = 0.0;
  contacts_ = 0;
  slip_long_.reset();
  slip_yaw_.reset();
  for (auto& h : hitch_noise_) h.reset();
  poses_.resize(chain_.numUnits());
  twists_.resize(chain_.numUnits());
  updateKinematics();
}

void Plant::updateKinematics() { chain_.poses(state_.tractor, state_.beta.data(), poses_.data()); }

void Plant::step(const Twist2D& command, double dt) {
  const auto& tc = vehicle_.tractor;
  // The DSP's speed loop: samples the command and advances the motors once per control period.
  if (time_ + 1e-9 >= next_control_) {
    delivered_ = actuator_.step(command, tc.control_period);
    next_control_ += tc.control_period;
    const double half = 0.5 * tc.track_width;
    left_ = delivered_.v - half * delivered_.w;
    right_ = delivered_.v + half * delivered_.w;
  }

  // Slip of the tracks on the terrain under the tractor.
  const TerrainType& ground = world_->terrainAt(state_.tractor.x, state_.tractor.y);
  const double s_long = ground.longitudinal_slip + ground.slip_noise * slip_long_.value();
  const double s_yaw = ground.yaw_slip + ground.slip_noise * slip_yaw_.value();
  Twist2D truth{delivered_.v * (1.0 - s_long), delivered_.w * (1.0 - s_yaw)};
  slip_long_.step(dt, ground.slip_correlation_time, rng_);
  slip_yaw_.step(dt, ground.slip_correlation_time, rng_);

  integrator_.step(state_, truth, dt);
  chain_.propagate(truth, state_.beta.data(), twists_.data());
  updateKinematics();

  // Hitch-angle disturbances from the ground under each trailer, then the mechanical stops.
  bool contact = false;
  for (std::size_t i = 1; i <= chain_.numTrailers(); ++i) {
    const TerrainType& t = world_->terrainAt(poses_[i].x, poses_[i].y);
    auto& n = hitch_noise_[i - 1];
    state_.beta[i - 1] += t.hitch_disturbance * n.value() * std::abs(twists_[i].v) * dt;
    n.step(dt, t.hitch_correlation_time, rng_);
    const double lim = vehicle_.trailers[i - 1].hitch_limit;
    if (std::abs(state_.beta[i - 1]) >= lim) {
      state_.beta[i - 1] = std::clamp(state_.beta[i - 1], -lim, lim);
      contact = true;
    }
  }
  if (contact) ++contacts_;
  // Keep the tractor heading in (-pi, pi] so that long runs do not lose precision.
  state_.tractor.theta = std::remainder(state_.tractor.theta, 2.0 * M_PI);
  chain_.propagate(truth, state_.beta.data(), twists_.data());
  updateKinematics();
  time_ += dt;
}

}  // namespace sim
}  // namespace auriga_trailers
