#include "auriga_trailers/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace auriga_trailers {

// ------------------------------------------------------------------------------------------------
// TrailerChain
// ------------------------------------------------------------------------------------------------

namespace {
std::vector<double> lengthsOf(const VehicleConfig& c) {
  std::vector<double> l;
  for (const auto& t : c.trailers) l.push_back(t.length);
  return l;
}
std::vector<double> offsetsOf(const VehicleConfig& c) {
  std::vector<double> o{c.tractor.hitch_offset};
  for (std::size_t i = 0; i + 1 < c.trailers.size(); ++i) o.push_back(c.trailers[i].hitch_offset);
  return o;
}
}  // namespace

TrailerChain::TrailerChain(const VehicleConfig& config)
    : TrailerChain(lengthsOf(config), offsetsOf(config)) {}

TrailerChain::TrailerChain(std::vector<double> lengths, std::vector<double> hitch_offsets)
    : lengths_(std::move(lengths)), offsets_(std::move(hitch_offsets)) {
  if (lengths_.empty()) throw std::invalid_argument("TrailerChain: at least one trailer");
  offsets_.resize(lengths_.size(), 0.0);
  for (double l : lengths_)
    if (!(l > 0)) throw std::invalid_argument("TrailerChain: every length must be > 0");
}

Twist2D TrailerChain::nextUnit(const Twist2D& prev, double beta, double length,
                               double prev_offset) {
  const double c = std::cos(beta), s = std::sin(beta);
  return {prev.v * c + prev_offset * prev.w * s, (prev.v * s - prev_offset * prev.w * c) / length};
}

void TrailerChain::propagate(const Twist2D& tractor, const double* beta, Twist2D* units) const {
  units[0] = tractor;
  for (std::size_t i = 1; i <= lengths_.size(); ++i)
    units[i] = nextUnit(units[i - 1], beta[i - 1], lengths_[i - 1], offsets_[i - 1]);
}

void TrailerChain::hitchRates(const Twist2D& tractor, const double* beta, double* beta_dot) const {
  Twist2D prev = tractor;
  for (std::size_t i = 1; i <= lengths_.size(); ++i) {
    const Twist2D next = nextUnit(prev, beta[i - 1], lengths_[i - 1], offsets_[i - 1]);
    beta_dot[i - 1] = prev.w - next.w;
    prev = next;
  }
}

void TrailerChain::poses(const Pose2D& tractor, const double* beta, Pose2D* units) const {
  units[0] = tractor;
  for (std::size_t i = 1; i <= lengths_.size(); ++i) {
    const Pose2D h = hitchPoint(units[i - 1], i - 1);
    const double th = units[i - 1].theta - beta[i - 1];
    units[i] = {h.x - lengths_[i - 1] * std::cos(th), h.y - lengths_[i - 1] * std::sin(th), th};
  }
}

Pose2D TrailerChain::hitchPoint(const Pose2D& p, std::size_t unit) const {
  const double lh = offsets_.at(unit);
  return {p.x - lh * std::cos(p.theta), p.y - lh * std::sin(p.theta), p.theta};
}

SteadyState TrailerChain::steadyStateFromTractor(double g0) const {
  SteadyState s;
  const std::size_t n = lengths_.size();
  s.radii.resize(n + 1);
  s.beta.resize(n);
  const double sign = g0 < 0 ? -1.0 : 1.0;
  if (g0 == 0.0) {
    std::fill(s.radii.begin(), s.radii.end(), std::numeric_limits<double>::infinity());
    std::fill(s.beta.begin(), s.beta.end(), 0.0);
    s.exists = true;
    return s;
  }
  s.radii[0] = 1.0 / std::abs(g0);
  for (std::size_t i = 1; i <= n; ++i) {
    const double r = s.radii[i - 1], lh = offsets_[i - 1], l = lengths_[i - 1];
    const double r2 = r * r + lh * lh - l * l;
    if (r2 < 0) return s;  // exists stays false
    s.radii[i] = std::sqrt(r2);
    s.beta[i - 1] = sign * (std::atan2(lh, r) + std::atan2(l, s.radii[i]));
  }
  s.exists = true;
  return s;
}

SteadyState TrailerChain::steadyStateFromLast(double gN) const {
  SteadyState s;
  const std::size_t n = lengths_.size();
  s.radii.resize(n + 1);
  s.beta.resize(n);
  const double sign = gN < 0 ? -1.0 : 1.0;
  if (gN == 0.0) {
    std::fill(s.radii.begin(), s.radii.end(), std::numeric_limits<double>::infinity());
    std::fill(s.beta.begin(), s.beta.end(), 0.0);
    s.exists = true;
    return s;
  }
  s.radii[n] = 1.0 / std::abs(gN);
  for (std::size_t i = n; i >= 1; --i) {
    const double r = s.radii[i], lh = offsets_[i - 1], l = lengths_[i - 1];
    const double r2 = r * r + l * l - lh * lh;
    if (r2 < 0) return s;
    s.radii[i - 1] = std::sqrt(r2);
    s.beta[i - 1] = sign * (std::atan2(lh, s.radii[i - 1]) + std::atan2(l, r));
  }
  s.exists = true;
  return s;
}

double TrailerChain::lastCurvatureAtSteadyState(double beta_n) const {
  const std::size_t n = lengths_.size();
  const double l = lengths_[n - 1], lh = offsets_[n - 1], b = std::abs(beta_n);
  if (!std::isfinite(beta_n)) return std::numeric_limits<double>::quiet_NaN();
  if (b == 0.0) return 0.0;
  // beta_n = atan2(Lh, R_{N-1}) + phi with phi = atan2(L, R_N) and R_{N-1}^2 = R_N^2 + L^2 - Lh^2:
  // increasing in phi on (0, pi/2); bisection on phi.
  // A steady state needs R_{N-1}^2 >= 0: R_N >= sqrt(Lh^2 - L^2) when the offset is the longer.
  const double phi_max =
      lh > l ? std::atan2(l, std::sqrt(lh * lh - l * l)) : 0.5 * M_PI * (1.0 - 1e-12);
  auto angle = [&](double phi) {
    const double r = l / std::tan(phi);
    return std::atan2(lh, std::sqrt(std::max(0.0, r * r + l * l - lh * lh))) + phi;
  };
  double lo = 0.0, hi = phi_max;
  if (!(angle(hi) >= b)) return std::numeric_limits<double>::quiet_NaN();
  for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (angle(mid) < b ? lo : hi) = mid;
  }
  const double g = std::tan(0.5 * (lo + hi)) / l;  // 1 / R_N
  return beta_n < 0 ? -g : g;
}

// ------------------------------------------------------------------------------------------------
// SetpointPropagator
// ------------------------------------------------------------------------------------------------

SetpointPropagator::SetpointPropagator(const TrailerChain& chain, double on_axle_gain)
    : chain_(chain), gain_(on_axle_gain), rates_(chain.numTrailers(), 0.0) {
  if (!(on_axle_gain > 1.0))
    throw std::invalid_argument("SetpointPropagator: on_axle_gain must exceed 1");
}

Twist2D SetpointPropagator::previousUnit(const Twist2D& unit, double beta, double length,
                                         double prev_offset, double on_axle_gain) {
  const double c = std::cos(beta), s = std::sin(beta);
  Twist2D prev;
  prev.v = unit.v * c + length * unit.w * s;
  if (prev_offset != 0.0) {
    prev.w = (unit.v * s - length * unit.w * c) / prev_offset;
  } else {
    // Curvature of unit i, then the hitch angle that holds it in steady state.
    const double g = unit.v != 0.0 ? unit.w / unit.v : 0.0;
    const double beta_ref = std::atan(length * g);
    prev.w = unit.w + on_axle_gain / length * std::abs(prev.v) * (beta_ref - beta);
  }
  return prev;
}

Twist2D SetpointPropagator::propagate(const Twist2D& last, const double* beta,
                                      Twist2D* units) const {
  const std::size_t n = chain_.numTrailers();
  Twist2D t = last;
  if (units) units[n] = t;
  for (std::size_t i = n; i >= 1; --i) {
    t = previousUnit(t, beta[i - 1], chain_.length(i), chain_.hitchOffset(i - 1), gain_);
    if (units) units[i - 1] = t;
  }
  return t;
}

namespace {
/// A value and its time derivative (forward-mode differentiation along the chain's motion).
struct Dual {
  double x = 0.0, dx = 0.0;
};
Dual operator+(Dual a, Dual b) { return {a.x + b.x, a.dx + b.dx}; }
Dual operator-(Dual a, Dual b) { return {a.x - b.x, a.dx - b.dx}; }
Dual operator*(Dual a, Dual b) { return {a.x * b.x, a.x * b.dx + a.dx * b.x}; }
Dual operator*(double a, Dual b) { return {a * b.x, a * b.dx}; }
}  // namespace

Twist2D SetpointPropagator::propagate(const Twist2D& last, const double* beta,
                                      const Twist2D& tractor, Twist2D* units) const {
  chain_.hitchRates(tractor, beta, rates_.data());
  return propagateWithRates(last, beta, rates_.data(), units);
}

Twist2D SetpointPropagator::propagateWithRates(const Twist2D& last, const double* beta,
                                               const double* rates, Twist2D* units) const {
  const std::size_t n = chain_.numTrailers();
  Dual v{last.v, 0.0}, w{last.w, 0.0};
  if (units) units[n] = last;
  for (std::size_t i = n; i >= 1; --i) {
    const double l = chain_.length(i), lh = chain_.hitchOffset(i - 1);
    const double b = beta[i - 1], b_dot = rates[i - 1];
    const Dual c{std::cos(b), -std::sin(b) * b_dot}, s{std::sin(b), std::cos(b) * b_dot};
    const Dual pv = v * c + l * (w * s);
    Dual pw;
    if (lh != 0.0) {
      pw = (1.0 / lh) * (v * s - l * (w * c));
    } else {
      // beta_ref = atan(L g) with g = w / v, and its rate along the motion.
      Dual g{0.0, 0.0};
      if (v.x != 0.0) g = {w.x / v.x, (w.dx * v.x - w.x * v.dx) / (v.x * v.x)};
      const double lg = l * g.x;
      const Dual ref{std::atan(lg), l * g.dx / (1.0 + lg * lg)};
      const Dual speed = pv.x < 0 ? Dual{-pv.x, -pv.dx} : pv;
      pw = w + (gain_ / l) * (speed * (ref - Dual{b, b_dot}));
      pw.x += ref.dx;  // the feed-forward; its own rate is second order and left out
    }
    v = pv;
    w = pw;
    if (units) units[i - 1] = {v.x, w.x};
  }
  return {v.x, w.x};
}

// ------------------------------------------------------------------------------------------------
// ChainIntegrator
// ------------------------------------------------------------------------------------------------

ChainIntegrator::ChainIntegrator(const TrailerChain& chain) : chain_(chain) {
  const std::size_t m = 3 + chain.numTrailers();
  for (auto* v : {&x_, &k1_, &k2_, &k3_, &k4_, &tmp_}) v->assign(m, 0.0);
  units_.resize(chain.numUnits());
}

void ChainIntegrator::derivative(const double* x, const Twist2D& tractor, double* dx) const {
  dx[0] = tractor.v * std::cos(x[2]);
  dx[1] = tractor.v * std::sin(x[2]);
  dx[2] = tractor.w;
  chain_.hitchRates(tractor, x + 3, dx + 3);
}

void ChainIntegrator::step(ChainState& s, const Twist2D& tractor, double dt) {
  const std::size_t m = x_.size();
  x_[0] = s.tractor.x;
  x_[1] = s.tractor.y;
  x_[2] = s.tractor.theta;
  std::copy(s.beta.begin(), s.beta.end(), x_.begin() + 3);
  derivative(x_.data(), tractor, k1_.data());
  for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + 0.5 * dt * k1_[j];
  derivative(tmp_.data(), tractor, k2_.data());
  for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + 0.5 * dt * k2_[j];
  derivative(tmp_.data(), tractor, k3_.data());
  for (std::size_t j = 0; j < m; ++j) tmp_[j] = x_[j] + dt * k3_[j];
  derivative(tmp_.data(), tractor, k4_.data());
  for (std::size_t j = 0; j < m; ++j)
    x_[j] += dt / 6.0 * (k1_[j] + 2.0 * k2_[j] + 2.0 * k3_[j] + k4_[j]);
  s.tractor = {x_[0], x_[1], x_[2]};
  std::copy(x_.begin() + 3, x_.end(), s.beta.begin());
}

// ------------------------------------------------------------------------------------------------
// TractorActuator
// ------------------------------------------------------------------------------------------------

TractorActuator::TractorActuator(const TractorConfig& config) : config_(config) {}

Twist2D TractorActuator::saturate(const Twist2D& cmd) const {
  if (config_.type == SteeringType::kAckermann) {
    // The steering mechanism bounds the curvature; the drive bounds the speed.
    const double g = cmd.v != 0.0 ? cmd.w / cmd.v : 0.0;
    const double gs = std::clamp(g, -config_.max_curvature, config_.max_curvature);
    const double v = std::clamp(cmd.v, -config_.max_track_speed, config_.max_track_speed);
    return {v, gs * v};
  }
  const double half = 0.5 * config_.track_width;
  const double peak = std::max(std::abs(cmd.v - half * cmd.w), std::abs(cmd.v + half * cmd.w));
  if (peak <= config_.max_track_speed) return cmd;
  const double k = config_.max_track_speed / peak;
  return {cmd.v * k, cmd.w * k};
}

Twist2D TractorActuator::step(const Twist2D& command, double dt) {
  const Twist2D c = saturate(command);
  const double tau = config_.motor_time_constant;
  const double a = tau > 0 ? 1.0 - std::exp(-dt / tau) : 1.0;
  if (config_.type == SteeringType::kAckermann) {
    const double g = c.v != 0.0 ? c.w / c.v : g_;
    v_ += a * (c.v - v_);
    g_ += a * (g - g_);
  } else {
    const double half = 0.5 * config_.track_width;
    left_ += a * (c.v - half * c.w - left_);
    right_ += a * (c.v + half * c.w - right_);
  }
  return output();
}

Twist2D TractorActuator::output() const {
  if (config_.type == SteeringType::kAckermann) return {v_, v_ * g_};
  return {0.5 * (left_ + right_), (right_ - left_) / config_.track_width};
}

void TractorActuator::reset(const Twist2D& t) {
  const double half = 0.5 * config_.track_width;
  left_ = t.v - half * t.w;
  right_ = t.v + half * t.w;
  v_ = t.v;
  g_ = t.v != 0.0 ? t.w / t.v : 0.0;
}

}  // namespace auriga_trailers
