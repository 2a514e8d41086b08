#include "auriga_trailers/curvature_limits.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace auriga_trailers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRad2Deg = 180.0 / M_PI;

/// Smallest r >= r_lo with angle(r) <= limit, for angle() non-increasing in r (NaN = no steady
/// state, treated as too sharp). Bisection to 1e-12 m.
double minRadius(const std::function<double(double)>& angle, double limit, double r_lo) {
  auto ok = [&](double r) {
    const double a = angle(r);
    return !std::isnan(a) && a <= limit;
  };
  if (ok(r_lo)) return r_lo;
  double hi = std::max(1.0, 2.0 * r_lo);
  while (!ok(hi)) hi *= 2.0;
  double lo = r_lo;
  while (hi - lo > 1e-12 * std::max(1.0, hi)) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}

double sqrtOrNan(double x) {
  return x < 0 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(x);
}

std::string num(double x, int precision = 4) {
  if (std::isinf(x)) return "null";
  std::ostringstream s;
  s << std::setprecision(precision) << std::fixed << x;
  return s.str();
}

}  // namespace

double steadyStateLimit(const VehicleConfig& c, Direction direction, int* binding) {
  const TrailerChain chain(c);
  const std::size_t n = chain.numTrailers();
  const double g_mech = c.tractor.max_curvature;
  int bind = 0;
  double req = 0.0;  // required lower bound on the current unit's radius [m]

  if (direction == Direction::kForward) {
    // From the last hitch towards the tractor: a bound on R_{i-1} at each step.
    for (std::size_t i = n; i >= 1; --i) {
      const double l = chain.length(i), lh = chain.hitchOffset(i - 1);
      const double lim = c.trailers[i - 1].hitch_limit;
      auto beta = [&](double r) {
        return std::atan2(lh, r) + std::atan2(l, sqrtOrNan(r * r + lh * lh - l * l));
      };
      const double inherited = std::sqrt(std::max(0.0, req * req - lh * lh + l * l));
      const double own = minRadius(beta, lim, 0.0);
      if (own >= inherited) bind = static_cast<int>(i);
      req = std::max(own, inherited);
    }
    const double g = req > 0 ? 1.0 / req : kInf;
    if (g_mech <= g) {
      bind = 0;
      if (binding) *binding = bind;
      return g_mech;
    }
    if (binding) *binding = bind;
    return g;
  }

  // Backward: from the tractor's mechanical bound towards the last trailer.
  req = std::isfinite(g_mech) ? 1.0 / g_mech : 0.0;
  bind = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const double l = chain.length(i), lh = chain.hitchOffset(i - 1);
    const double lim = c.trailers[i - 1].hitch_limit;
    auto beta = [&](double r) {
      return std::atan2(lh, sqrtOrNan(r * r + l * l - lh * lh)) + std::atan2(l, r);
    };
    const double inherited = std::sqrt(std::max(0.0, req * req - l * l + lh * lh));
    const double own = minRadius(beta, lim, 0.0);
    if (own > inherited) bind = static_cast<int>(i);
    req = std::max(own, inherited);
  }
  if (binding) *binding = bind;
  return req > 0 ? 1.0 / req : kInf;
}

ManoeuvreResult simulateManoeuvre(const VehicleConfig& c, Direction direction, double g_m) {
  const TrailerChain chain(c);
  const std::size_t n = chain.numTrailers();
  const TransientConfig& t = c.transient;
  ChainIntegrator integrator(chain);
  TractorActuator actuator(c.tractor);
  const SetpointPropagator propagator(chain, c.reverse.on_axle_gain);

  ChainState state;
  state.beta.assign(n, 0.0);
  std::vector<Twist2D> units(n + 1);
  ManoeuvreResult r;
  r.peak_beta.assign(n, 0.0);

  const double dt = c.tractor.control_period;
  const int substeps = std::max(1, static_cast<int>(std::lround(dt / t.integration_step)));
  const double h = dt / substeps;
  const double sign = direction == Direction::kForward ? 1.0 : -1.0;
  const double theta_m = t.wheel_limit;
  const double max_time = 20.0 * (t.settle_distance + 1.0) / t.speed;

  // Phases: 0 swing to +theta_m, 1 hold, 2 swing to -theta_m, 3 hold.
  int phase = 0;
  double wheel = 0.0, travelled = 0.0, time = 0.0;
  bool diverged = false;
  while (phase < 4 && time < max_time && !diverged) {
    const double target = phase < 2 ? theta_m : -theta_m;
    const double step = t.wheel_rate * dt;
    wheel += std::clamp(target - wheel, -step, step);
    if ((phase == 0 || phase == 2) && wheel == target) {
      ++phase;
      travelled = 0.0;
    }
    const double g_s = g_m * wheel / theta_m;
    const Twist2D lead{sign * t.speed, sign * t.speed * g_s};
    const Twist2D cmd = direction == Direction::kForward
                            ? lead
                            : propagator.propagate(lead, state.beta.data(), actuator.output());
    if (cmd.v != 0.0)
      r.peak_commanded_curvature = std::max(r.peak_commanded_curvature, std::abs(cmd.w / cmd.v));
    for (int k = 0; k < substeps; ++k) {
      const Twist2D out = actuator.step(cmd, h);
      integrator.step(state, out, h);
      if (std::abs(out.v) > 1e-3)
        r.peak_tractor_curvature = std::max(r.peak_tractor_curvature, std::abs(out.w / out.v));
      for (std::size_t i = 0; i < n; ++i) {
        const double b = std::abs(state.beta[i]);
        if (!(b < M_PI / 2)) diverged = true;  // jackknife (or NaN)
        r.peak_beta[i] = std::max(r.peak_beta[i], std::isnan(b) ? kInf : b);
      }
      chain.propagate(out, state.beta.data(), units.data());
      travelled += std::abs(direction == Direction::kForward ? out.v : units[n].v) * h;
    }
    time += dt;
    if ((phase == 1 || phase == 3) && travelled >= t.settle_distance) ++phase;
  }
  r.duration = time;
  r.passes = !diverged && phase == 4;
  double worst = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double margin = c.trailers[i].hitch_limit - r.peak_beta[i];
    if (margin < worst) {
      worst = margin;
      r.worst_hitch = static_cast<int>(i + 1);
    }
    if (margin < t.margin) r.passes = false;
  }
  if (c.tractor.type == SteeringType::kAckermann &&
      r.peak_commanded_curvature > c.tractor.max_curvature * (1.0 + 1e-9))
    r.passes = false;
  return r;
}

double envelopeSteadyLimit(const VehicleConfig& c, Direction direction) {
  const ClosedLoopPredictor predictor(c);
  const EnvelopeConfig& e = c.envelope;
  const double need = e.accept_margin + 4.0 * e.settle_tolerance + e.lock_slack;
  double hi = steadyStateLimit(c, direction);
  if (!std::isfinite(hi)) hi = 1e3;
  if (predictor.steadyMargin(direction, hi) >= need) return hi;
  double lo = 0.0;
  if (predictor.steadyMargin(direction, lo) < need) return 0.0;
  while (hi - lo > 1e-9 * std::max(1.0, hi)) {
    const double mid = 0.5 * (lo + hi);
    (predictor.steadyMargin(direction, mid) >= need ? lo : hi) = mid;
  }
  return lo;
}

EnvelopeResult simulateEnvelopeLockToLock(const VehicleConfig& c, Direction direction, double g_m) {
  const TrailerChain chain(c);
  const std::size_t n = chain.numTrailers();
  const TransientConfig& t = c.transient;
  const EnvelopeConfig& e = c.envelope;
  ChainIntegrator integrator(chain);
  TractorActuator actuator(c.tractor);
  const SetpointPropagator propagator(chain, c.reverse.on_axle_gain);
  const double dt = c.tractor.control_period;
  SafetyEnvelope envelope(c);
  const ClosedLoopPredictor& model = envelope.predictor();

  ChainState state;
  state.beta.assign(n, 0.0);
  std::vector<Twist2D> units(n + 1);
  std::vector<double> steady(n, 0.0);
  EnvelopeResult r;
  r.limit = g_m;
  r.peak_beta.assign(n, 0.0);
  r.min_margin = kInf;
  if (!(g_m > 0)) return r;

  const int substeps = std::max(1, static_cast<int>(std::lround(dt / t.integration_step)));
  const double h = dt / substeps;
  const bool forward = direction == Direction::kForward;
  const double theta_m = t.wheel_limit, speed = t.speed;
  // A hold that has not settled within three horizons will not (the test reports it incomplete).
  const double max_phase_distance = 3.0 * e.horizon;
  const double max_time = 4.0 * max_phase_distance / speed;
  const double tol = 0.02 * g_m;

  // Phases: 0 swing to +theta_m, 1 hold until there, 2 swing to -theta_m, 3 hold until there.
  int phase = 0;
  double wheel = 0.0, time = 0.0, phase_start = 0.0, phase_distance = 0.0;
  bool diverged = false, reached90 = false;
  while (phase < 4 && !diverged) {
    const double target = phase < 2 ? theta_m : -theta_m;
    const double step = e.wheel_rate * dt;
    wheel += std::clamp(target - wheel, -step, step);
    const double request = g_m * wheel / theta_m;
    const Twist2D now = actuator.output();
    const EnvelopeDecision& dec =
        envelope.step(direction, request, g_m, state.beta.data(), now, speed);
    r.max_predictions = std::max(r.max_predictions, dec.predictions);
    if (dec.safe) r.longest_prediction = std::max(r.longest_prediction, dec.predicted_distance);
    double v_lead = std::min(speed, dec.speed_limit);
    if (dec.stop) {
      v_lead = 0.0;
      ++r.stops;
    }
    const Twist2D lead =
        forward ? Twist2D{v_lead, dec.applied * v_lead} : Twist2D{-v_lead, dec.applied * v_lead};
    const Twist2D cmd = forward ? lead : propagator.propagate(lead, state.beta.data(), now);
    for (int k = 0; k < substeps; ++k) {
      const Twist2D out = actuator.step(cmd, h);
      integrator.step(state, out, h);
      if (std::abs(out.v) > 1e-3)
        r.peak_tractor_curvature = std::max(r.peak_tractor_curvature, std::abs(out.w / out.v));
      for (std::size_t i = 0; i < n; ++i) {
        const double b = std::abs(state.beta[i]);
        if (!(b < M_PI / 2)) diverged = true;
        r.peak_beta[i] = std::max(r.peak_beta[i], std::isnan(b) ? kInf : b);
        r.min_margin = std::min(r.min_margin, c.trailers[i].hitch_limit - r.peak_beta[i]);
      }
      chain.propagate(out, state.beta.data(), units.data());
      phase_distance += std::abs(forward ? out.v : units[n].v) * h;
    }
    time += dt;
    // Settled at the applied set-point: the hitches within half a degree of its steady state.
    bool settled = model.steadyState(direction, dec.applied, steady.data());
    for (std::size_t i = 0; settled && i < n; ++i)
      settled = std::abs(state.beta[i] - steady[i]) < 0.5 * M_PI / 180.0;
    const bool there = std::abs(dec.applied - (phase < 2 ? g_m : -g_m)) <= tol;
    if ((phase == 0 || phase == 2) && wheel == target) {
      ++phase;
      if (phase == 1) phase_distance = 0.0;
    }
    if (phase >= 2 && !reached90 && dec.applied <= -0.8 * g_m) {
      reached90 = true;
      r.time_to_90 = time - phase_start;
    }
    if (phase == 3 && there && !r.completed) {
      r.completed = true;
      r.lock_to_lock_time = time - phase_start;
      r.lock_to_lock_distance = phase_distance;
    }
    if ((phase == 1 || phase == 3) && there && settled) {
      ++phase;
      if (phase == 2) {
        phase_start = time;
        phase_distance = 0.0;
      }
    }
    if ((phase == 1 || phase == 3) && phase_distance > max_phase_distance) break;
    if (time > max_time) break;
  }
  if (diverged) r.completed = false;
  r.duration = time;
  if (r.completed && r.lock_to_lock_distance > 0) r.mean_rate = 2.0 * g_m / r.lock_to_lock_distance;
  return r;
}

DirectionLimit computeLimit(const VehicleConfig& c, Direction direction, bool envelope_test) {
  DirectionLimit d;
  d.steady_state = steadyStateLimit(c, direction, &d.steady_binding);
  if (std::isfinite(d.steady_state)) {
    const TrailerChain chain(c);
    const SteadyState s = direction == Direction::kForward
                              ? chain.steadyStateFromTractor(d.steady_state)
                              : chain.steadyStateFromLast(d.steady_state);
    d.steady_beta = s.beta;
  } else {
    // Unbounded (a differential tractor whose hitches never bind): nothing to simulate.
    d.limit = d.steady_state;
    return d;
  }
  d.limit = d.steady_state;
  if (envelope_test) {
    const double g_env = envelopeSteadyLimit(c, direction);
    d.envelope = simulateEnvelopeLockToLock(c, direction, g_env);
  }
  d.transient = simulateManoeuvre(c, direction, d.limit);
  if (d.transient.passes) return d;
  double lo = 0.0, hi = d.steady_state;
  while (hi - lo > c.transient.tolerance) {
    const double mid = 0.5 * (lo + hi);
    (simulateManoeuvre(c, direction, mid).passes ? lo : hi) = mid;
  }
  d.limit = lo;
  d.refined = true;
  d.transient = simulateManoeuvre(c, direction, lo);
  return d;
}

CurvatureLimits computeLimits(const VehicleConfig& c, bool envelope_test) {
  return {computeLimit(c, Direction::kForward, envelope_test),
          computeLimit(c, Direction::kBackward, envelope_test)};
}

std::string toJson(const VehicleConfig& c, const CurvatureLimits& l) {
  std::ostringstream o;
  auto angles = [&](const std::vector<double>& a) {
    std::string s = "[";
    for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + num(a[i] * kRad2Deg, 3);
    return s + "]";
  };
  auto dir = [&](const DirectionLimit& d) {
    std::ostringstream s;
    s << "{\"steady_state\": " << num(d.steady_state) << ", \"limit\": " << num(d.limit)
      << ", \"steady_state_binding\": "
      << (d.steady_binding == 0 ? std::string("\"tractor\"")
                                : "\"hitch_" + std::to_string(d.steady_binding) + "\"")
      << ", \"refined\": " << (d.refined ? "true" : "false")
      << ", \"steady_state_hitch_deg\": " << angles(d.steady_beta)
      << ", \"transient_peak_hitch_deg\": " << angles(d.transient.peak_beta)
      << ", \"transient_binding\": "
      << (d.transient.worst_hitch ? "\"hitch_" + std::to_string(d.transient.worst_hitch) + "\""
                                  : std::string("null"))
      << ", \"transient_peak_tractor_curvature\": " << num(d.transient.peak_tractor_curvature);
    const EnvelopeResult& e = d.envelope;
    if (e.limit > 0) {
      const double frac = d.steady_state > 0 && std::isfinite(d.steady_state)
                              ? e.limit / d.steady_state
                              : std::numeric_limits<double>::quiet_NaN();
      s << ", \"envelope\": {\"limit\": " << num(e.limit)
        << ", \"fraction_of_steady_state\": " << (std::isnan(frac) ? "null" : num(frac, 3))
        << ", \"margin_deg\": " << num(c.envelope.margin * kRad2Deg, 2)
        << ", \"allowance_deg\": " << num(c.envelope.allowance * kRad2Deg, 2)
        << ", \"lock_slack_deg\": " << num(c.envelope.lock_slack * kRad2Deg, 2)
        << ", \"wheel_rate_deg_s\": " << num(c.envelope.wheel_rate * kRad2Deg, 0)
        << ", \"speed\": " << num(c.transient.speed, 3)
        << ", \"completed\": " << (e.completed ? "true" : "false")
        << ", \"lock_to_lock_time\": " << num(e.lock_to_lock_time, 2)
        << ", \"lock_to_lock_distance\": " << num(e.lock_to_lock_distance, 2)
        << ", \"time_to_90\": " << num(e.time_to_90, 2)
        << ", \"mean_rate_per_m\": " << num(e.mean_rate)
        << ", \"peak_hitch_deg\": " << angles(e.peak_beta)
        << ", \"min_margin_deg\": " << num(e.min_margin * kRad2Deg, 3)
        << ", \"peak_tractor_curvature\": " << num(e.peak_tractor_curvature)
        << ", \"horizon\": " << num(c.envelope.horizon, 1)
        << ", \"longest_prediction\": " << num(e.longest_prediction, 2)
        << ", \"max_predictions_per_cycle\": " << e.max_predictions << ", \"stops\": " << e.stops
        << "}";
    }
    s << "}";
    return s.str();
  };
  std::string limits = "[";
  for (std::size_t i = 0; i < c.trailers.size(); ++i)
    limits += (i ? ", " : "") + num(c.trailers[i].hitch_limit * kRad2Deg, 3);
  o << "{\"vehicle\": \"" << c.name
    << "\", \"units\": \"1/m, deg\", \"hitch_limits_deg\": " << limits << "]"
    << ", \"forward\": " << dir(l.forward) << ", \"backward\": " << dir(l.backward) << "}";
  return o.str();
}

std::string toTable(const VehicleConfig& c, const CurvatureLimits& l) {
  std::ostringstream o;
  const std::size_t n = c.trailers.size();
  o << "Curvature limits of the leading unit: " << c.name << " (" << n << " trailer"
    << (n > 1 ? "s" : "") << ", hitches:";
  for (std::size_t i = 1; i <= n; ++i) o << ' ' << (c.onAxle(i) ? "on" : "off");
  o << ")\n";
  const bool ref = !std::isnan(c.reference.forward) || !std::isnan(c.reference.backward);
  o << "  direction  leading unit   steady state  limit [1/m]  binding   ";
  if (ref) o << "reference  diff     ";
  o << "peak hitch angles [deg] (limits)\n";
  auto row = [&](const char* name, const char* lead, const DirectionLimit& d, double reference) {
    o << "  " << std::left << std::setw(9) << name << "  " << std::setw(13) << lead << "  "
      << std::right << std::setw(12) << num(d.steady_state) << "  " << std::setw(11) << num(d.limit)
      << "  " << std::left << std::setw(8)
      << (d.refined ? "transient"
                    : (d.steady_binding ? "hitch " + std::to_string(d.steady_binding) : "tractor"))
      << "  ";
    if (ref)
      o << std::right << std::setw(9) << (std::isnan(reference) ? "-" : num(reference, 2)) << "  "
        << std::setw(6) << (std::isnan(reference) ? "-" : num(d.limit - reference, 3)) << "   ";
    for (std::size_t i = 0; i < d.transient.peak_beta.size(); ++i)
      o << (i ? ", " : "") << num(d.transient.peak_beta[i] * kRad2Deg, 1) << " ("
        << num(c.trailers[i].hitch_limit * kRad2Deg, 1) << ")";
    o << "\n";
  };
  row("forward", "tractor", l.forward, c.reference.forward);
  row("backward", c.trailers.back().name.c_str(), l.backward, c.reference.backward);
  if (l.backward.limit == 0.0)
    o << "  NOTE: no backward limit > 0 passes the transient test: the virtual-tractor loop does "
         "not\n"
         "  stay within the hitch limits for any fixed bound (the safety envelope below may:\n"
         "  docs/safety_envelope.md, docs/limitations.md).\n";
  o << "  (steady state: stage 1, exact; limit: after the transient refinement; peaks during the\n"
       "   lock-to-lock manoeuvre at the limit, "
    << num(c.transient.speed, 2) << " m/s, wheel " << num(c.transient.wheel_rate * kRad2Deg, 0)
    << " deg/s)\n";
  if (l.forward.envelope.limit > 0 || l.backward.envelope.limit > 0) {
    o << "With the safety envelope (margin " << num(c.envelope.margin * kRad2Deg, 1)
      << " deg, allowance " << num(c.envelope.allowance * kRad2Deg, 1) << " deg, lock slack "
      << num(c.envelope.lock_slack * kRad2Deg, 1) << " deg; the wheel swung at "
      << num(c.envelope.wheel_rate * kRad2Deg, 0) << " deg/s, " << num(c.transient.speed, 2)
      << " m/s):\n"
      << "  direction  g_m [1/m]  of steady  lock to lock [s]  [m]     to 90 % [s]  "
         "min margin [deg]  longest prediction [m]  peak hitch angles [deg]\n";
    auto erow = [&](const char* name, const DirectionLimit& d) {
      const EnvelopeResult& e = d.envelope;
      if (!(e.limit > 0)) return;
      const double frac = d.steady_state > 0 && std::isfinite(d.steady_state)
                              ? 100.0 * e.limit / d.steady_state
                              : std::numeric_limits<double>::quiet_NaN();
      o << "  " << std::left << std::setw(9) << name << "  " << std::right << std::setw(9)
        << num(e.limit) << "  " << std::setw(7) << (std::isnan(frac) ? "-" : num(frac, 0)) << " %  "
        << std::setw(16) << (e.completed ? num(e.lock_to_lock_time, 1) : std::string("not reached"))
        << "  " << std::setw(6) << num(e.lock_to_lock_distance, 1) << "  " << std::setw(11)
        << num(e.time_to_90, 1) << "  " << std::setw(16) << num(e.min_margin * kRad2Deg, 2) << "  "
        << std::setw(22) << num(e.longest_prediction, 1) << "  ";
      for (std::size_t i = 0; i < e.peak_beta.size(); ++i)
        o << (i ? ", " : "") << num(e.peak_beta[i] * kRad2Deg, 1);
      o << "\n";
    };
    erow("forward", l.forward);
    erow("backward", l.backward);
  }
  return o.str();
}

}  // namespace auriga_trailers
