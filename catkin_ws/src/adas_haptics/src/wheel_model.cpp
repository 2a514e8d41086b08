#include "adas_haptics/wheel_model.h"

#include <auriga_trailers/vehicle_config.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "param_check.h"

namespace adas_haptics {

void validate(const WheelFeel& f, const std::string& src) {
  auto check = [&](bool ok, const char* key, double v, const char* range) {
    if (ok) return;
    std::ostringstream s;
    s << src << ": '" << key << "' = " << v << " is out of range: " << range;
    throw auriga_trailers::ConfigError(s.str());
  };
  check(f.inertia > 0 && f.inertia < 1, "wheel.inertia", f.inertia, "(0, 1) kg m^2");
  check(f.damping >= 0 && f.damping < 10, "wheel.damping", f.damping, "[0, 10) kg m^2/s");
  check(f.stiffness >= 0 && f.stiffness < 100, "wheel.stiffness", f.stiffness,
        "[0, 100) kg m^2/s^2");
  check(f.limit > 0 && f.limit <= M_PI, "wheel.limit_deg", f.limit * 180 / M_PI, "(0, 180] deg");
}

WheelParams parseWheelParams(const std::string& text, const std::string& src) {
  WheelParams p;
  const YAML::Node n = detail::sectionOf(text, src, "wheel");
  for (const auto& kv : n) {
    const std::string k = detail::keyName(kv.first, src, "wheel");
    const std::string field = "wheel." + k;
    double* target = k == "inertia"         ? &p.feel.inertia
                     : k == "damping"       ? &p.feel.damping
                     : k == "stiffness"     ? &p.feel.stiffness
                     : k == "limit_deg"     ? &p.feel.limit
                     : k == "publish_rate"  ? &p.publish_rate
                     : k == "input_timeout" ? &p.input_timeout
                                            : nullptr;
    if (!target)
      throw auriga_trailers::ConfigError(src + ": '" + field +
                                         "' is not a known key (inertia, damping, stiffness, "
                                         "limit_deg, publish_rate, input_timeout)");
    *target = detail::number(kv.second, src, field) * (k == "limit_deg" ? M_PI / 180.0 : 1.0);
  }
  validate(p.feel, src);
  detail::check(p.publish_rate >= 50 && p.publish_rate <= 1000, src, "wheel.publish_rate",
                p.publish_rate, "[50, 1000] Hz");
  detail::check(p.input_timeout > 0 && p.input_timeout <= 2, src, "wheel.input_timeout",
                p.input_timeout, "(0, 2] s");
  return p;
}

WheelParams loadWheelParams(const std::string& path) {
  return parseWheelParams(detail::readFile(path, "wheel parameter"), path);
}

SimulatedWheel::SimulatedWheel(const WheelFeel& feel, double step) : feel_(feel), step_(step) {
  validate(feel_);
  if (!(step_ > 0 && step_ <= 0.01))
    throw auriga_trailers::ConfigError("simulated wheel: 'step' must be in (0, 0.01] s");
  clearBounds();
}

void SimulatedWheel::setFeel(const WheelFeel& feel) {
  validate(feel);
  feel_ = feel;
  clearBounds();  // the new +-theta_m (narrower bounds come again with the next setBounds)
}

void SimulatedWheel::clearBounds() { setBounds(-feel_.limit, feel_.limit); }

void SimulatedWheel::setBounds(double lower, double upper) {
  if (!std::isfinite(lower)) lower = -feel_.limit;
  if (!std::isfinite(upper)) upper = feel_.limit;
  lower = std::clamp(lower, -feel_.limit, feel_.limit);
  upper = std::clamp(upper, -feel_.limit, feel_.limit);
  if (lower > upper) lower = upper = 0.5 * (lower + upper);
  lower_ = lower;
  upper_ = upper;
  // A stop that moved onto the wheel pushes it along (and stops its motion into the stop).
  if (angle_ > upper_) {
    angle_ = upper_;
    rate_ = std::min(rate_, 0.0);
  } else if (angle_ < lower_) {
    angle_ = lower_;
    rate_ = std::max(rate_, 0.0);
  }
}

void SimulatedWheel::reset(double angle, double rate) {
  angle_ = std::clamp(angle, lower_, upper_);
  rate_ = rate;
  carry_ = 0.0;
  at_limit_ = false;
  stop_torque_ = 0.0;
}

void SimulatedWheel::integrateStep(double torque) {
  const double accel = (torque - feel_.damping * rate_ - feel_.stiffness * angle_) / feel_.inertia;
  rate_ += step_ * accel;
  angle_ += step_ * rate_;
  at_limit_ = false;
  stop_torque_ = 0.0;
  if (angle_ >= upper_ || angle_ <= lower_) {
    const bool upper = angle_ >= upper_;
    const double side = upper ? 1.0 : -1.0;
    angle_ = upper ? upper_ : lower_;
    if (rate_ * side > 0) rate_ = 0.0;  // inelastic: the outward motion stops dead
    // The stop holds whatever net torque pushes outward.
    const double push = torque - feel_.stiffness * angle_;
    if (push * side > 0) {
      at_limit_ = true;
      stop_torque_ = -push;
    }
  }
}

void SimulatedWheel::advance(double torque, double dt) {
  carry_ += dt;
  while (carry_ >= step_ - 1e-12) {
    integrateStep(torque);
    carry_ -= step_;
  }
}

}  // namespace adas_haptics
