#include "adas_haptics/closed_loop.h"

#include <auriga_trailers/sim/plant.h>

#include <algorithm>
#include <cmath>

namespace adas_haptics {

using auriga_trailers::VehicleConfig;

AggressiveDriver::AggressiveDriver(const AggressiveDriverParams& p, double theta_m)
    : p_(p), theta_m_(theta_m), rng_(p.seed * 0x9e3779b97f4a7c15ULL + 7) {}

void AggressiveDriver::step(double now, double wheel_angle, double wheel_rate, double* torque,
                            double* pedal, int* lever) {
  *lever = p_.lever;
  if (now < p_.start_delay) {
    *torque = 0.0;
    *pedal = 0.0;
    return;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (now >= next_change_) {
    // A new hold: past a lock (into the end stop), or a random angle; pedal mostly down.
    const double past = theta_m_ + 10.0 * M_PI / 180.0;
    if (u(rng_) < p_.lock_probability)
      wanted_ = u(rng_) < 0.5 ? -past : past;
    else
      wanted_ = (2.0 * u(rng_) - 1.0) * theta_m_;
    pedal_ = u(rng_) < p_.pedal_full_probability ? 1.0 : u(rng_);
    next_change_ = now + p_.hold_min + (p_.hold_max - p_.hold_min) * u(rng_);
  }
  const double t = p_.arm_stiffness * (wanted_ - wheel_angle) - 0.02 * wheel_rate;
  *torque = std::clamp(t, -p_.max_torque, p_.max_torque);
  *pedal = pedal_;
}

VehicleConfig trueVehicle(const VehicleConfig& believed, const PlantMismatch& m) {
  VehicleConfig t = believed;
  for (std::size_t i = 0; i < t.trailers.size() && i < m.length_scale.size(); ++i)
    t.trailers[i].length *= m.length_scale[i];
  for (std::size_t u = 0; u < t.trailers.size() && u < m.offset_scale.size(); ++u) {
    if (u == 0)
      t.tractor.hitch_offset *= m.offset_scale[0];
    else
      t.trailers[u - 1].hitch_offset *= m.offset_scale[u];
  }
  t.tractor.motor_time_constant *= m.motor_lag_scale;
  auriga_trailers::validateVehicleConfig(t, "true vehicle");
  return t;
}

PlantMismatch randomMismatch(std::size_t trailers, double rel, double lag_lo, double lag_hi,
                             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> s(1.0 - rel, 1.0 + rel);
  std::uniform_real_distribution<double> lag(std::log(lag_lo), std::log(lag_hi));
  PlantMismatch m;
  for (std::size_t i = 0; i < trailers; ++i) m.length_scale.push_back(s(rng));
  for (std::size_t i = 0; i < trailers; ++i) m.offset_scale.push_back(s(rng));
  m.motor_lag_scale = std::exp(lag(rng));
  return m;
}

ClosedLoopResult runClosedLoop(const ClosedLoopSetup& s) {
  namespace sim = auriga_trailers::sim;
  sim::World world;
  world.name = "closed_loop";
  world.terrains.push_back(s.terrain);
  world.start = {0.0, 0.0, 0.0};
  sim::Plant plant(s.truth, world, s.seed);
  plant.reset(world.start);
  AdasTransform adas(s.believed, s.adas);
  SimulatedWheel wheel(s.wheel);
  AggressiveDriver driver(s.driver, s.wheel.limit);
  std::mt19937_64 rng(s.seed * 31 + 3);
  std::normal_distribution<double> noise(0.0, 1.0);

  const std::size_t n = s.truth.trailers.size();
  ClosedLoopResult r;
  r.peak_beta.assign(n, 0.0);
  r.min_margin.assign(n, 1e9);
  r.worst_margin = 1e9;
  const double step = 1e-3, period = s.adas.control_period;
  const int per_cycle = std::max(1, static_cast<int>(std::lround(period / step)));
  const int per_odom = 30;
  std::vector<double> reading(n, 0.0);
  double torque = 0.0, pedal = 0.0;
  int lever = 0;
  Twist2D cmd;
  StopReason last_reason = StopReason::kOk;
  const long steps = static_cast<long>(std::lround(s.duration / step));
  for (long k = 0; k < steps; ++k) {
    const double t = k * step;
    if (k % per_cycle == 0) {
      // Sensors, then the driver, then the ADAS: one control cycle.
      for (std::size_t i = 0; i < n; ++i) {
        const double bias = i < s.hitch_bias.size() ? s.hitch_bias[i] : 0.0;
        reading[i] = plant.state().beta[i] + bias + s.hitch_noise * noise(rng);
      }
      adas.setHitchAngles(t, reading);
      driver.step(t, wheel.angle(), wheel.rate(), &torque, &pedal, &lever);
      adas.setControls({t, wheel.angle(), pedal, lever});
      const AdasOutput& o = adas.step(t);
      cmd = o.cmd;
      wheel.setBounds(o.wheel_lower, o.wheel_upper);
      ++r.cycles;
      r.max_predictions = std::max(r.max_predictions, o.predictions);
      if (o.envelope_active) ++r.active_cycles;
      if (!o.envelope_safe) ++r.recovering_cycles;
      if (o.reason == StopReason::kEnvelopeStop) ++r.envelope_stop_cycles;
      if (o.reason == StopReason::kHitchAtLimit && last_reason != StopReason::kHitchAtLimit)
        ++r.hitch_limit_stops;
      if (o.stopped && o.reason != StopReason::kEnvelopeStop &&
          o.reason != StopReason::kHitchAtLimit && t > 1.0)
        ++r.other_stop_cycles;
      if (o.stopped && !o.detail.empty()) r.last_stop_detail = o.detail;
      last_reason = o.reason;
      r.final_curvature_gain = o.curvature_gain;
    }
    if (k % per_odom == 0) {
      // The encoders: what the tracks turned over the last period (slip not seen).
      const double half = 0.5 * s.truth.tractor.track_width;
      const double l = plant.leftTrack(), rt = plant.rightTrack();
      adas.setOdometry({t, 0.5 * (l + rt), (rt - l) / (2.0 * half)});
    }
    wheel.advance(torque, step);
    plant.step(cmd, step);
    const auto& tw = plant.twists();
    r.distance += std::abs((lever < 0 ? tw[n] : tw[0]).v) * step;
    for (std::size_t i = 0; i < n; ++i) {
      const double b = std::abs(plant.state().beta[i]);
      r.peak_beta[i] = std::max(r.peak_beta[i], b);
      const double m = s.truth.trailers[i].hitch_limit - b;
      r.min_margin[i] = std::min(r.min_margin[i], m);
      if (m < r.worst_margin) {
        r.worst_margin = m;
        r.worst_hitch = static_cast<int>(i + 1);
        r.worst_time = t;
      }
    }
  }
  r.contacts = plant.hitchContacts();
  return r;
}

}  // namespace adas_haptics
