#include "auriga_trailers/sim/plant.h"

#include <algorithm>
#include <cmath>

namespace auriga_trailers {
namespace sim {

void GaussMarkov::step(double dt, double tau, std::mt19937_64& rng) {
  const double a = std::exp(-dt / tau);
  x_ = a * x_ + std::sqrt(1.0 - a * a) * n_(rng);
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
