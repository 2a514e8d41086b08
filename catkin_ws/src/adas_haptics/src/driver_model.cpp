#include "adas_haptics/driver_model.h"

#include <auriga_trailers/vehicle_config.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "param_check.h"

namespace adas_haptics {

namespace {
constexpr DriverMode kModes[] = {DriverMode::kLaneFollowing, DriverMode::kUnaided,
                                 DriverMode::kConstant,      DriverMode::kAggressive,
                                 DriverMode::kNoisy,         DriverMode::kNoisyUnaided};
constexpr double kDeg = M_PI / 180.0;

// 53 random bits to [0, 1): the same numbers on every standard library.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

const char* toString(DriverMode m) {
  switch (m) {
    case DriverMode::kLaneFollowing:
      return "sim";
    case DriverMode::kUnaided:
      return "unaided";
    case DriverMode::kConstant:
      return "constant";
    case DriverMode::kAggressive:
      return "aggressive";
    case DriverMode::kNoisy:
      return "noisy";
    case DriverMode::kNoisyUnaided:
      return "noisy_unaided";
  }
  return "?";
}

DriverMode parseDriverMode(const std::string& s) {
  std::string known;
  for (DriverMode m : kModes) {
    if (s == toString(m)) return m;
    known += std::string(known.empty() ? "" : ", ") + toString(m);
  }
  throw auriga_trailers::ConfigError("driver mode '" + s + "' is not one of " + known);
}

bool followsLane(DriverMode m) {
  return m == DriverMode::kLaneFollowing || m == DriverMode::kUnaided || m == DriverMode::kNoisy ||
         m == DriverMode::kNoisyUnaided;
}

void validate(const DriverParams& p, const std::string& src) {
  auto check = [&](bool ok, const char* key, double v, const char* range) {
    if (ok) return;
    std::ostringstream s;
    s << src << ": '" << key << "' = " << v << " is out of range: " << range;
    throw auriga_trailers::ConfigError(s.str());
  };
  check(p.lever == 1 || p.lever == -1, "lever", p.lever, "+1 (forward) or -1 (reverse)");
  check(p.reaction_delay >= 0 && p.reaction_delay <= 2, "driver.reaction_delay", p.reaction_delay,
        "[0, 2] s");
  check(p.lookahead > 0.2 && p.lookahead <= 20, "driver.lookahead", p.lookahead, "(0.2, 20] m");
  check(p.max_torque > 0 && p.max_torque <= 20, "driver.max_torque", p.max_torque, "(0, 20] N m");
  check(p.torque_rate > 0 && std::isfinite(p.torque_rate), "driver.torque_rate", p.torque_rate,
        "(0, inf) N m/s");
  check(p.arm_stiffness > 0 && p.arm_stiffness < 100, "driver.arm_stiffness", p.arm_stiffness,
        "(0, 100) N m/rad");
  check(p.arm_damping >= 0 && p.arm_damping < 10, "driver.arm_damping", p.arm_damping,
        "[0, 10) N m s/rad");
  check(p.cruise_pedal >= 0 && p.cruise_pedal <= 1, "driver.cruise_pedal", p.cruise_pedal,
        "[0, 1]");
  check(p.turn_pedal >= 0 && p.turn_pedal <= 1, "driver.turn_pedal", p.turn_pedal, "[0, 1]");
  check(p.start_delay >= 0 && p.start_delay <= 10, "driver.start_delay", p.start_delay,
        "[0, 10] s");
  check(p.end_distance >= 0 && std::isfinite(p.end_distance), "driver.end_distance", p.end_distance,
        "[0, inf) m");
  check(std::abs(p.constant_wheel) <= M_PI, "constant_wheel", p.constant_wheel, "[-180, 180] deg");
  check(p.constant_pedal >= 0 && p.constant_pedal <= 1, "constant_pedal", p.constant_pedal,
        "[0, 1]");
  check(p.aggressive_hold_min >= 0 && p.aggressive_hold_min <= 600, "driver.aggressive_hold_min",
        p.aggressive_hold_min, "[0, 600] s");
  check(p.aggressive_hold_max >= p.aggressive_hold_min && p.aggressive_hold_max <= 600,
        "driver.aggressive_hold_max", p.aggressive_hold_max, "[aggressive_hold_min, 600] s");
  check(p.aggressive_pedal >= 0 && p.aggressive_pedal <= 1, "driver.aggressive_pedal",
        p.aggressive_pedal, "[0, 1]");
  check(p.noise >= 0 && p.noise <= 30 * kDeg, "driver.noise_deg", p.noise / kDeg, "[0, 30] deg");
  check(p.noise_time > 0 && p.noise_time <= 10, "driver.noise_time", p.noise_time, "(0, 10] s");
  check(p.overshoot >= 0 && p.overshoot <= 2, "driver.overshoot", p.overshoot, "[0, 2]");
  check(p.overshoot_time > 0 && p.overshoot_time <= 10, "driver.overshoot_time", p.overshoot_time,
        "(0, 10] s");
}

DriverParams parseDriverParams(const std::string& text, const std::string& src) {
  DriverParams p;
  struct Key {
    const char* name;
    double* field;
    double scale = 1.0;  // YAML unit -> SI
  };
  const Key keys[] = {{"reaction_delay", &p.reaction_delay},
                      {"lookahead", &p.lookahead},
                      {"max_torque", &p.max_torque},
                      {"torque_rate", &p.torque_rate},
                      {"arm_stiffness", &p.arm_stiffness},
                      {"arm_damping", &p.arm_damping},
                      {"cruise_pedal", &p.cruise_pedal},
                      {"turn_pedal", &p.turn_pedal},
                      {"start_delay", &p.start_delay},
                      {"end_distance", &p.end_distance},
                      {"aggressive_hold_min", &p.aggressive_hold_min},
                      {"aggressive_hold_max", &p.aggressive_hold_max},
                      {"aggressive_pedal", &p.aggressive_pedal},
                      {"noise_deg", &p.noise, kDeg},
                      {"noise_time", &p.noise_time},
                      {"overshoot", &p.overshoot},
                      {"overshoot_time", &p.overshoot_time}};
  for (const auto& kv : detail::sectionOf(text, src, "driver")) {
    const std::string k = detail::keyName(kv.first, src, "driver");
    const Key* key = nullptr;
    for (const auto& c : keys)
      if (k == c.name) key = &c;
    if (!key) {
      std::string known;
      for (const auto& c : keys) known += std::string(known.empty() ? "" : ", ") + c.name;
      throw auriga_trailers::ConfigError(src + ": 'driver." + k +
                                         "' is not a known key (known: " + known + ")");
    }
    *key->field = detail::number(kv.second, src, "driver." + k) * key->scale;
  }
  validate(p, src);
  return p;
}

DriverParams loadDriverParams(const std::string& path) {
  return parseDriverParams(detail::readFile(path, "driver parameter"), path);
}

double LanePath::length() const {
  double s = 0;
  for (std::size_t i = 1; i < x.size(); ++i) s += std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
  return s;
}

SimDriver::SimDriver(const DriverParams& params, const LanePath& path, double wheel_stiffness)
    : p_(params),
      path_(path),
      k_wheel_(wheel_stiffness),
      rng_(params.seed ^ 0x5851f42d4c957f2dULL) {
  validate(p_);
  if (followsLane(p_.mode) && (path_.x.size() < 2 || path_.x.size() != path_.y.size()))
    throw auriga_trailers::ConfigError("driver: the lane path needs at least two points");
}

double SimDriver::aggressiveSide(double now, double wheel_angle, double wheel_rate) {
  auto next = [&](int side) {
    side_ = side;
    hold_ =
        p_.aggressive_hold_min + (p_.aggressive_hold_max - p_.aggressive_hold_min) * uniform(rng_);
    swing_start_ = now;
    hold_start_ = -1.0;
  };
  if (side_ == 0) next(uniform(rng_) < 0.5 ? 1 : -1);
  // At the lock: the wheel has stopped on the side it is pushed to (the stop holds it, wherever the
  // bound is), or a swing that takes more than 1 s counts as arrived.
  if (hold_start_ < 0 &&
      ((wheel_angle * side_ > 0 && std::abs(wheel_rate) < 0.05) || now - swing_start_ > 1.0))
    hold_start_ = now;
  if (hold_start_ >= 0 && now - hold_start_ >= hold_) next(-side_);
  return side_;
}

double SimDriver::wantedCurvature(const Pose2D& p) {
  // Closest point, searching forward from the last segment (progress is monotonic).
  const std::size_t n = path_.x.size();
  double best = 1e18, s_best = 0, s_acc = 0;
  std::size_t best_seg = seg_;
  for (std::size_t i = 0; i < seg_; ++i)
    s_acc += std::hypot(path_.x[i + 1] - path_.x[i], path_.y[i + 1] - path_.y[i]);
  for (std::size_t i = seg_; i + 1 < n && i < seg_ + 50; ++i) {
    const double dx = path_.x[i + 1] - path_.x[i], dy = path_.y[i + 1] - path_.y[i];
    const double len = std::hypot(dx, dy);
    double t = len > 0 ? ((p.x - path_.x[i]) * dx + (p.y - path_.y[i]) * dy) / (len * len) : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = path_.x[i] + t * dx - p.x, ey = path_.y[i] + t * dy - p.y;
    const double d = std::hypot(ex, ey);
    if (d < best) {
      best = d;
      best_seg = i;
      s_best = s_acc + t * len;
      cte_ = len > 0 ? (dx * (p.y - path_.y[i]) - dy * (p.x - path_.x[i])) / len : 0;
    }
    s_acc += len;
  }
  seg_ = best_seg;
  progress_ = s_best;
  // Look-ahead point at s + Ld along the path.
  double target_s = progress_ + p_.lookahead, s = 0, gx = path_.x.back(), gy = path_.y.back();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double len = std::hypot(path_.x[i + 1] - path_.x[i], path_.y[i + 1] - path_.y[i]);
    if (s + len >= target_s && len > 0) {
      const double t = (target_s - s) / len;
      gx = path_.x[i] + t * (path_.x[i + 1] - path_.x[i]);
      gy = path_.y[i] + t * (path_.y[i + 1] - path_.y[i]);
      break;
    }
    s += len;
  }
  // The driver's frame: facing the direction of travel (backwards on the last trailer).
  const double heading = p.theta + (p_.lever < 0 ? M_PI : 0.0);
  const double dx = gx - p.x, dy = gy - p.y;
  const double ld = std::max(0.5, std::hypot(dx, dy));
  const double alpha = std::atan2(dy, dx) - heading;
  return 2.0 * std::sin(alpha) / ld;
}

DriverCommand SimDriver::step(double now, const Pose2D& lead, double wheel_angle, double wheel_rate,
                              double g_m, double theta_m) {
  DriverCommand c;
  c.lever = p_.lever;
  if (start_time_ < 0) start_time_ = now;
  const double dt = last_time_ < 0 ? 0.0 : std::max(0.0, now - last_time_);
  last_time_ = now;

  // Perception delay: act on the pose seen reaction_delay ago.
  seen_.emplace_back(now, lead);
  while (seen_.size() > 1 && seen_[1].first <= now - p_.reaction_delay) seen_.pop_front();
  const Pose2D perceived = seen_.front().second;

  double wanted = 0.0, pedal = 0.0;
  bool full_torque = false;
  if (p_.mode == DriverMode::kConstant) {
    wanted = p_.constant_wheel;
    pedal = p_.constant_pedal;
  } else if (p_.mode == DriverMode::kAggressive) {
    wanted = aggressiveSide(now, wheel_angle, wheel_rate) * theta_m;
    pedal = p_.aggressive_pedal;
    full_torque = true;
  } else {
    const double kappa = wantedCurvature(perceived);  // driver's frame, + = left
    const bool steers_tractor =
        p_.mode == DriverMode::kUnaided || p_.mode == DriverMode::kNoisyUnaided;
    if (steers_tractor && p_.lever < 0) {
      // Wheel -> tractor curvature (car convention); the driver gives the tractor the vehicle-
      // frame curvature it wants for the last trailer (-kappa: it faces backwards).
      wanted = theta_m * (-kappa) / g_m;
    } else {
      wanted = theta_m * kappa / g_m;
    }
    if (p_.mode == DriverMode::kNoisy || p_.mode == DriverMode::kNoisyUnaided) {
      // Overshoot of a change of the wish (a lead term that fades), hands wandering around it.
      const double wish = std::clamp(wanted, -1.2 * theta_m, 1.2 * theta_m);
      wish_filtered_ += (wish - wish_filtered_) * (1.0 - std::exp(-dt / p_.overshoot_time));
      if (dt > 0) {  // first-order Gauss-Markov, exact discretisation
        const double a = std::exp(-dt / p_.noise_time);
        wander_ = a * wander_ + std::sqrt(1.0 - a * a) * normal_(rng_);
      }
      wanted = wish + p_.overshoot * (wish - wish_filtered_) + p_.noise * wander_;
    }
    const double lock = std::min(1.0, std::abs(wanted) / theta_m);
    pedal = p_.cruise_pedal - (p_.cruise_pedal - p_.turn_pedal) * lock;
    if (progress_ >= path_.length() - p_.end_distance) {
      c.finished = true;
      pedal = 0.0;
    }
  }
  if (now - start_time_ < p_.start_delay) pedal = 0.0;

  // The arm: holds the spring at the wanted angle and corrects the error; limited like a human.
  const double target = std::clamp(wanted, -1.2 * theta_m, 1.2 * theta_m);
  double tau = k_wheel_ * std::clamp(target, -theta_m, theta_m) +
               p_.arm_stiffness * (target - wheel_angle) - p_.arm_damping * wheel_rate;
  if (full_torque) tau = wanted > 0 ? p_.max_torque : -p_.max_torque;  // no arm: all it has
  tau = std::clamp(tau, -p_.max_torque, p_.max_torque);
  const double step = p_.torque_rate * dt;
  torque_ += std::clamp(tau - torque_, -step, step);
  c.torque = torque_;
  c.pedal = pedal;
  c.wanted_angle = wanted;
  return c;
}

}  // namespace adas_haptics
