#include "auriga_trailers/safety_envelope.h"

#include <algorithm>
#include <cmath>

namespace auriga_trailers {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The settled state stays within a few settle tolerances of the steady state (the transient of
/// an exponentially stable, non-normal linear system); its steady state needs this much clearance.
constexpr double kSettleFactor = 4.0;
/// Below it the recovery's speed limit is a stop [m/s].
constexpr double kCreepSpeed = 0.01;
/// [rad] how much deeper than now a recovery may go (the prediction's own error).
constexpr double kRecoverSlack = 0.05 * M_PI / 180.0;
/// [rad] largest change of a hitch angle in one prediction step.
constexpr double kMaxTurn = 0.25 * M_PI / 180.0;
}  // namespace

const char* toString(Direction d) { return d == Direction::kForward ? "forward" : "backward"; }

// ------------------------------------------------------------------------------------------------
// ClosedLoopPredictor
// ------------------------------------------------------------------------------------------------

ClosedLoopPredictor::ClosedLoopPredictor(const VehicleConfig& vehicle)
    : vehicle_(vehicle),
      chain_(vehicle),
      propagator_(chain_, vehicle.reverse.on_axle_gain),
      n_(vehicle.numTrailers()),
      actuator_(vehicle.tractor),
      stop_time_(vehicle.envelope.stop_time > 0
                     ? vehicle.envelope.stop_time
                     : vehicle.tractor.motor_time_constant + 2.0 * vehicle.tractor.control_period) {
  for (const auto& t : vehicle.trailers)
    limits_.push_back(t.hitch_limit - vehicle.envelope.margin - vehicle.envelope.allowance);
  for (auto* v : {&beta_, &mid_, &k1_, &k2_, &steady_}) v->assign(n_, 0.0);
}

bool ClosedLoopPredictor::steadyState(Direction d, double g, double* beta) const {
  if (g == 0.0) {
    std::fill(beta, beta + n_, 0.0);
    return true;
  }
  if (d == Direction::kForward) {
    if (std::abs(g) > vehicle_.tractor.max_curvature) return false;
    const double sign = g < 0 ? -1.0 : 1.0;
    double r = 1.0 / std::abs(g);
    for (std::size_t i = 1; i <= n_; ++i) {
      const double lh = chain_.hitchOffset(i - 1), l = chain_.length(i);
      const double r2 = r * r + lh * lh - l * l;
      if (r2 < 0) return false;
      const double next = std::sqrt(r2);
      beta[i - 1] = sign * (std::atan2(lh, r) + std::atan2(l, next));
      r = next;
    }
    return true;
  }
  // Reverse: the last trailer's REP-103 curvature is -g; from it towards the tractor.
  const double gn = -g, sign = gn < 0 ? -1.0 : 1.0;
  double r = 1.0 / std::abs(gn);
  for (std::size_t i = n_; i >= 1; --i) {
    const double lh = chain_.hitchOffset(i - 1), l = chain_.length(i);
    const double r2 = r * r + l * l - lh * lh;
    if (r2 < 0) return false;
    const double prev = std::sqrt(r2);
    beta[i - 1] = sign * (std::atan2(lh, prev) + std::atan2(l, r));
    r = prev;
  }
  // The tractor must be able to hold its steady curvature.
  return !(1.0 / r > vehicle_.tractor.max_curvature * (1.0 + 1e-9));
}

double ClosedLoopPredictor::steadyMargin(Direction d, double g) const {
  if (!steadyState(d, g, steady_.data())) return -kInf;
  double m = kInf;
  for (std::size_t i = 0; i < n_; ++i) m = std::min(m, limits_[i] - std::abs(steady_[i]));
  return m;
}

void ClosedLoopPredictor::rates(const Twist2D& tractor, const double* beta, double* dbeta) const {
  chain_.hitchRates(tractor, beta, dbeta);
}

double ClosedLoopPredictor::currentMargin(const double* beta, const Twist2D& tractor) const {
  rates(tractor, beta, k1_.data());
  double m = kInf;
  for (std::size_t i = 0; i < n_; ++i) {
    const double out = beta[i] >= 0 ? k1_[i] : -k1_[i];
    m = std::min(m, limits_[i] - std::abs(beta[i]) - stop_time_ * std::max(0.0, out));
  }
  return std::isnan(m) ? -kInf : m;
}

Prediction ClosedLoopPredictor::predict(Direction d, double g, const double* beta,
                                        const Twist2D& tractor, double speed, double clearance,
                                        bool stop_at_violation) const {
  Prediction p;
  const EnvelopeConfig& e = vehicle_.envelope;
  // Margin of a state moving at `rate`: what a hitch moving outwards would still turn while the
  // vehicle stops counts against it, so that a stop ordered at any point of the prediction ends
  // inside the bound.
  auto marginOf = [&](const double* b, const double* rate, int* worst) {
    double m = kInf;
    for (std::size_t i = 0; i < n_; ++i) {
      const double out = b[i] >= 0 ? rate[i] : -rate[i];
      const double mi = limits_[i] - std::abs(b[i]) - stop_time_ * std::max(0.0, out);
      if (!(mi >= m)) {
        m = std::isnan(mi) ? -kInf : mi;
        *worst = static_cast<int>(i + 1);
      }
    }
    return m;
  };
  int worst = 0;
  p.min_margin = kInf;
  if (!(speed > 0) || !std::isfinite(g)) {
    std::fill(k1_.begin(), k1_.end(), 0.0);
    p.min_margin = marginOf(beta, k1_.data(), &worst);
    p.worst_hitch = worst;
    return p;
  }

  // The candidate's steady state must exist and be clear of the bound by more than the settled
  // state can wander from it.
  const bool has_steady = steadyState(d, g, steady_.data());
  double steady_margin = -kInf;
  if (has_steady) {
    steady_margin = kInf;
    for (std::size_t i = 0; i < n_; ++i)
      steady_margin = std::min(steady_margin, limits_[i] - std::abs(steady_[i]));
  }

  // A trajectory below `clearance` is refused; one below the bound itself (or below a negative
  // clearance: a recovery that must not go deeper) is a violation; the steady state always needs
  // to be clear of the bound.
  const double violation_level = std::min(clearance, 0.0);
  const double steady_need = std::max(clearance, 0.0) + kSettleFactor * e.settle_tolerance;
  p.steady_margin = steady_margin;
  const bool forward = d == Direction::kForward;
  const Twist2D lead = forward ? Twist2D{speed, g * speed} : Twist2D{-speed, g * speed};
  std::copy(beta, beta + n_, beta_.begin());
  const double h_max = e.prediction_step / speed;  // [s] per step at the leading unit's speed
  const int max_steps = static_cast<int>(std::ceil(4.0 * e.horizon / e.prediction_step));
  // Curvature error of the tractor that still counts as settled: it would move a hitch by about
  // L_i dg per metre.
  double l_max = 0.0;
  for (std::size_t i = 1; i <= n_; ++i) l_max = std::max(l_max, chain_.length(i));
  const double g_tol = e.settle_tolerance / std::max(l_max, 1e-3);

  // The actuator starts from the tractor's twist now (at rest, the first command sets the
  // curvature: both tracks start with the same lag).
  actuator_.reset(tractor);
  Twist2D cmd;
  const double dt = vehicle_.tractor.control_period;
  for (int k = 0; k < max_steps; ++k) {
    const Twist2D u0 = actuator_.output();
    rates(u0, beta_.data(), k1_.data());
    // This state's margin, with the stop reserve of its rates.
    const double m = marginOf(beta_.data(), k1_.data(), &worst);
    if (m < p.min_margin) {
      p.min_margin = m;
      p.worst_hitch = worst;
    }
    if (m < violation_level && !(p.violation_distance < kInf)) {
      p.violation_distance = p.distance;
      if (stop_at_violation) return p;
    }
    if (k == 0 && steady_margin < steady_need) {
      p.min_margin = std::min(p.min_margin, steady_margin);
      return p;
    }
    // Step: the leading unit's prediction_step, shorter while a hitch turns fast (at most
    // kMaxTurn per step: the tractor's swing when a set-point change is propagated through short
    // hitch offsets is far faster than the leading unit's motion).
    double fastest = 0.0;
    for (std::size_t i = 0; i < n_; ++i) fastest = std::max(fastest, std::abs(k1_[i]));
    const double h = fastest * h_max > kMaxTurn ? kMaxTurn / fastest : h_max;
    // The controller samples every control period dt and holds its command; a step of h holds it
    // for h instead, which changes the loop's average delay by (h - dt) / 2. The command of a step
    // is therefore computed from the state extrapolated by that much (test_safety_envelope:
    // against a 10 ms loop).
    // A loop delay makes the command act on an older state: extrapolated back by as much.
    const double lead_time = 0.5 * (h - dt) - e.loop_delay;
    for (std::size_t i = 0; i < n_; ++i) mid_[i] = beta_[i] + lead_time * k1_[i];
    cmd = forward ? lead : propagator_.propagateWithRates(lead, mid_.data(), k1_.data(), nullptr);
    if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) {
      p.min_margin = -kInf;
      p.violation_distance = std::min(p.violation_distance, p.distance);
      return p;
    }
    // The leading unit's speed follows the saturation that scales the whole twist.
    const Twist2D sat = actuator_.saturate(cmd);
    const double factor = cmd.v != 0.0 ? std::abs(sat.v / cmd.v) : 1.0;
    // Midpoint rule on the hitch angles, the actuator's output taken at the step's middle.
    TractorActuator half = actuator_;
    const Twist2D um = half.step(cmd, 0.5 * h);
    const Twist2D delivered = actuator_.step(cmd, h);
    for (std::size_t i = 0; i < n_; ++i) mid_[i] = beta_[i] + 0.5 * h * k1_[i];
    rates(um, mid_.data(), k2_.data());
    double err = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      beta_[i] += h * k2_[i];
      err = std::max(err, std::abs(beta_[i] - steady_[i]));
    }
    p.distance += speed * factor * h;
    ++p.steps;
    if (err < e.settle_tolerance) {
      const double gc = cmd.v != 0.0 ? cmd.w / cmd.v : 0.0;
      const double gd = delivered.v != 0.0 ? delivered.w / delivered.v : 0.0;
      if (std::abs(gc - gd) < g_tol) {
        p.settled = true;
        break;
      }
    }
    if (p.distance >= e.horizon) break;
  }
  p.min_margin = std::min(p.min_margin, steady_margin);
  p.safe = p.settled && p.min_margin >= clearance && steady_margin >= steady_need;
  return p;
}

// ------------------------------------------------------------------------------------------------
// SafetyEnvelope
// ------------------------------------------------------------------------------------------------

SafetyEnvelope::SafetyEnvelope(const VehicleConfig& vehicle)
    : predictor_(vehicle), cfg_(vehicle.envelope) {}

void SafetyEnvelope::reset() { have_ = false; }

Prediction SafetyEnvelope::run(double g, double clearance, bool stop_at_violation) {
  ++out_.predictions;
  return predictor_.predict(dir_, g, beta_, tractor_, speed_, clearance, stop_at_violation);
}

void SafetyEnvelope::refineBound(double* bound, double toward, double* step_size, int budget) {
  const double from = out_.applied;
  const double side = toward >= from ? 1.0 : -1.0;
  double b = *bound;
  if ((b - from) * side < 0) b = from;
  if ((b - toward) * side > 0) b = toward;
  double step = *step_size > 0 ? *step_size : 0.05 * g_m_;
  const double min_step = 1e-3 * g_m_;
  int used = 0;
  // First make sure that the bound shown is still admissible (the state has moved), then widen it.
  if (b != from && used < budget) {
    ++used;
    if (!run(b, cfg_.accept_margin, true).safe) {
      *bound = from + 0.5 * (b - from);
      *step_size = std::max(min_step, 0.5 * step);
      return;
    }
  }
  while (used < budget && b != toward) {
    const double cand = std::abs(toward - b) <= step ? toward : b + side * step;
    ++used;
    if (run(cand, cfg_.accept_margin, true).safe) {
      b = cand;
      step = std::min(2.0 * step, g_m_);
    } else {
      step = std::max(min_step, 0.5 * step);
      break;
    }
  }
  *bound = b;
  *step_size = step;
}

const EnvelopeDecision& SafetyEnvelope::step(Direction d, double request, double g_m,
                                             const double* beta, const Twist2D& tractor,
                                             double speed) {
  out_ = EnvelopeDecision{};
  dir_ = d;
  beta_ = beta;
  tractor_ = tractor;
  speed_ = speed;
  g_m_ = g_m;
  request = std::clamp(request, -g_m, g_m);
  if (have_ && have_dir_ != d) have_ = false;
  if (have_) accepted_ = std::clamp(accepted_, -g_m, g_m);
  const double accept = cfg_.accept_margin;

  // 1. Is holding the accepted set-point still safe (it is, in the nominal model)?
  bool hold_ok = false;
  Prediction held;
  if (have_) {
    held = run(accepted_, 0.0, false);
    hold_ok = held.safe;
  }
  if (!hold_ok) {
    // A fresh start (or the plant left the predicted trajectory): the request, then straight.
    const double seeds[] = {request, 0.0};
    for (double g : seeds) {
      const Prediction p = run(g, accept, true);
      if (p.safe) {
        accepted_ = g;
        held = p;
        hold_ok = true;
        lower_ = upper_ = g;
        lower_step_ = upper_step_ = 0.0;
        break;
      }
    }
  }

  if (hold_ok) {
    have_ = true;
    have_dir_ = d;
    double applied = accepted_;
    Prediction pa = held;
    if (request != accepted_) {
      const Prediction pr = run(request, accept, true);
      if (pr.safe) {
        applied = request;
        pa = pr;
      } else {
        double ok = accepted_, bad = request;
        for (int it = 0; it < cfg_.iterations; ++it) {
          const double mid = 0.5 * (ok + bad);
          const Prediction p = run(mid, accept, true);
          if (p.safe) {
            ok = mid;
            pa = p;
          } else {
            bad = mid;
          }
        }
        applied = ok;
      }
    }
    accepted_ = applied;
    out_.applied = applied;
    out_.active = applied != request;
    out_.safe = true;
    out_.min_margin = pa.min_margin;
    out_.predicted_distance = pa.distance;
    // 2. The admissible interval, for the wheel's end stops: on the side the request was cut, the
    // cut; the other sides are tracked over the cycles with a small budget of predictions.
    if (out_.active) {
      if (request > applied) {
        upper_ = applied;
        upper_step_ = 0.0;
      } else {
        lower_ = applied;
        lower_step_ = 0.0;
      }
    }
    // One side per cycle (each end stop is refreshed every other cycle, at 50 Hz).
    refine_upper_ = !refine_upper_;
    if (refine_upper_ && !(out_.active && request > applied))
      refineBound(&upper_, g_m, &upper_step_, 2);
    else if (!refine_upper_ && !(out_.active && request < applied))
      refineBound(&lower_, -g_m, &lower_step_, 2);
  } else {
    // 3. Nothing admissible: the plant has left the model's trajectory (slip, a mis-measured
    // trailer, a bump) and the state is at or past the bound. First a set-point whose prediction
    // does not go deeper than the state is now and settles clear of the bound: the vehicle may go
    // on with it (recovering). Else the one that keeps the violation farthest away, and a speed
    // that stops the vehicle before it; standing still, nothing moves.
    const double now_margin = predictor_.currentMargin(beta_, tractor_);
    // Not deeper than now, and never deeper than envelope.recovery_depth into the margin (a plant
    // that keeps drifting from the model must not walk the floor down with it).
    const double floor = std::max(-cfg_.recovery_depth, std::min(0.0, now_margin) - kRecoverSlack);
    const double a = have_ ? accepted_ : request;
    // Small steps back from the accepted set-point first: near the bound, unwinding makes the
    // hitches go deeper before they come back (non-minimum phase), by about the step's size.
    const double cands[] = {request,  a,        0.99 * a, 0.97 * a, 0.94 * a,
                            0.88 * a, 0.75 * a, 0.5 * a,  0.0};
    double best_g = request, ok_g = 0.0, ok_lo = kInf, ok_hi = -kInf;
    bool ok_found = false;
    Prediction best, ok_p;
    best.violation_distance = -1.0;
    best.min_margin = -kInf;
    for (double g : cands) {
      const Prediction p = run(g, floor, true);
      if (p.safe) {
        ok_lo = std::min(ok_lo, g);
        ok_hi = std::max(ok_hi, g);
        if (!ok_found || std::abs(g - request) < std::abs(ok_g - request)) {
          ok_g = g;
          ok_p = p;
          ok_found = true;
        }
      }
      // Farther from the violation is better (a prediction that neither violates nor settles
      // counts as far as it went).
      const double reach_p =
          p.violation_distance < kInf ? p.violation_distance : (p.settled ? kInf : p.distance);
      const double reach_b = best.violation_distance < kInf ? best.violation_distance
                                                            : (best.settled ? kInf : best.distance);
      const bool better =
          reach_p > reach_b || (reach_p == reach_b && p.min_margin > best.min_margin);
      if (better) {
        best = p;
        best_g = g;
      }
    }
    have_ = false;
    out_.active = true;
    out_.safe = false;
    if (ok_found) {
      accepted_ = ok_g;
      lower_ = ok_lo;
      upper_ = ok_hi;
      out_.applied = ok_g;
      out_.min_margin = ok_p.min_margin;
      out_.predicted_distance = ok_p.distance;
    } else {
      accepted_ = best_g;
      lower_ = upper_ = best_g;
      out_.applied = best_g;
      out_.min_margin = best.min_margin;
      out_.predicted_distance = best.distance;
      const double reach = best.violation_distance < kInf ? best.violation_distance
                                                          : (best.settled ? kInf : best.distance);
      out_.speed_limit =
          reach < kInf ? std::max(0.0, reach - cfg_.prediction_step) / predictor_.stopTime() : kInf;
      out_.stop = out_.speed_limit < kCreepSpeed;
    }
  }
  out_.lower = std::min(lower_, out_.applied);
  out_.upper = std::max(upper_, out_.applied);
  return out_;
}

}  // namespace auriga_trailers
