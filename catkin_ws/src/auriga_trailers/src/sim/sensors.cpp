#include "auriga_trailers/sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auriga_trailers {
namespace sim {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

// ------------------------------------------------------------------------------------------------
// Odometry
// ------------------------------------------------------------------------------------------------

OdometrySensor::OdometrySensor(const OdometryParams& p, double track_width, double noise_scale,
                               std::uint64_t seed)
    : p_(p), noise_(noise_scale), rng_(seed) {
  // Calibration errors, drawn once: they are what makes the odometry of a real robot drift even
  // without slip.
  width_ = track_width * (1.0 + noise_ * p_.track_width_error_std * n_(rng_));
  scale_l_ = 1.0 + noise_ * p_.scale_error_std * n_(rng_);
  scale_r_ = 1.0 + noise_ * p_.scale_error_std * n_(rng_);
}

void OdometrySensor::integrate(double left, double right, double dt) {
  const double nl = noise_ * p_.speed_noise_std * n_(rng_);
  const double nr = noise_ * p_.speed_noise_std * n_(rng_);
  dist_l_ += (left + nl) * scale_l_ * dt;
  dist_r_ += (right + nr) * scale_r_ * dt;
}

OdometrySensor::Reading OdometrySensor::sample(double time) {
  const auto ticks_l = static_cast<std::int64_t>(std::floor(dist_l_ / p_.tick_distance));
  const auto ticks_r = static_cast<std::int64_t>(std::floor(dist_r_ / p_.tick_distance));
  const double dl = static_cast<double>(ticks_l - ticks_l_) * p_.tick_distance;
  const double dr = static_cast<double>(ticks_r - ticks_r_) * p_.tick_distance;
  ticks_l_ = ticks_l;
  ticks_r_ = ticks_r;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / width_;
  // exact arc of the period (second-order when the turn is tiny)
  if (std::abs(dth) > 1e-9) {
    const double r = ds / dth;
    pose_.x += r * (std::sin(pose_.theta + dth) - std::sin(pose_.theta));
    pose_.y -= r * (std::cos(pose_.theta + dth) - std::cos(pose_.theta));
  } else {
    pose_.x += ds * std::cos(pose_.theta + 0.5 * dth);
    pose_.y += ds * std::sin(pose_.theta + 0.5 * dth);
  }
  pose_.theta = std::remainder(pose_.theta + dth, 2.0 * M_PI);
  distance_ += std::abs(ds);
  rotation_ += std::abs(dth);
  const double period = time - last_time_;
  last_time_ = time;
  Reading r;
  r.time = time;
  r.pose = pose_;
  r.distance = distance_;
  r.rotation = rotation_;
  if (period > 0) r.twist = {ds / period, dth / period};
  return r;
}

// ------------------------------------------------------------------------------------------------
// Draw-wire hitch sensors
// ------------------------------------------------------------------------------------------------

DrawWire::DrawWire(const HitchSensorParams& p) {
  const double f = p.front_arm, r = p.rear_arm, e = p.lateral;
  const double k = f * r - e * e, m = e * (f + r);
  c_ = f * f + r * r + 2.0 * e * e;
  a_ = std::hypot(k, m);
  phi_ = std::atan2(m, k);
}

double DrawWire::length(double beta) const {
  return std::sqrt(std::max(0.0, c_ + 2.0 * a_ * std::cos(beta + phi_)));
}

double DrawWire::angle(double length) const {
  const double c = (length * length - c_) / (2.0 * a_);
  if (!(c >= -1.0 && c <= 1.0)) return kNaN;
  return std::acos(c) - phi_;
}

HitchSensors::HitchSensors(const HitchSensorParams& p, const FaultParams& f, std::size_t n,
                           std::uint64_t seed)
    : p_(p), faults_(f), wire_(p), rng_(seed), last_(n, 0.0) {}

void HitchSensors::measure(const std::vector<double>& beta, double time, std::vector<double>& out) {
  out.resize(beta.size());
  for (std::size_t i = 0; i < beta.size(); ++i) {
    double l = wire_.length(beta[i]) + faults_.noise_scale * p_.length_noise_std * n_(rng_);
    if (p_.resolution > 0) l = std::round(l / p_.resolution) * p_.resolution;
    double m = wire_.angle(l);
    for (const auto& fault : faults_.hitch) {
      if (fault.hitch != i + 1 || time < fault.start) continue;
      m = fault.mode == HitchFaultMode::kNan          ? kNaN
          : fault.mode == HitchFaultMode::kOutOfRange ? fault.value
                                                      : last_[i];
    }
    out[i] = m;
    last_[i] = m;
  }
}

// ------------------------------------------------------------------------------------------------
// SICK LMS 200
// ------------------------------------------------------------------------------------------------

Lms200::Lms200(const LaserParams& p, double noise_scale, std::uint64_t seed)
    : p_(p), noise_(noise_scale), rng_(seed) {
  fan_.beams = p_.beams();
  fan_.angle_min = -0.5 * M_PI;
  fan_.increment = M_PI / static_cast<double>(fan_.beams - 1);
  fan_.max_range = p_.range_max;
  exact_.resize(fan_.beams);
}

Pose2D Lms200::laserPose(const Pose2D& t, const BodyBox& body) const {
  const double x = body.front + p_.mount_forward;
  return {t.x + x * std::cos(t.theta), t.y + x * std::sin(t.theta), t.theta};
}

void Lms200::scan(const RayCaster& caster, const Pose2D& laser, const std::vector<Segment>& dynamic,
                  std::vector<float>& ranges) {
  caster.cast(laser, fan_, dynamic, exact_.data());
  ranges.resize(fan_.beams);
  const double sigma = noise_ * p_.range_noise_std;
  for (std::size_t i = 0; i < fan_.beams; ++i) {
    double r = exact_[i];
    if (std::isfinite(r)) {
      r += sigma * n_(rng_);
      if (p_.range_resolution > 0) r = std::round(r / p_.range_resolution) * p_.range_resolution;
      if (r < p_.range_min)
        r = -kInf;
      else if (r > p_.range_max)
        r = kInf;
    }
    if (p_.invalid_probability > 0 && u_(rng_) < p_.invalid_probability) r = kNaN;
    ranges[i] = static_cast<float>(r);
  }
}

}  // namespace sim
}  // namespace auriga_trailers
