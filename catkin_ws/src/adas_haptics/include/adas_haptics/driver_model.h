// Simulated drivers, ROS-free: they act on the wheel with a torque and on the pedal and lever,
// with human-like limits (reaction delay, torque and torque-rate limits).
//   kLaneFollowing: looks at the leading unit, as a driver does through the camera of the current
//     direction, and follows the lane centre with a pure-pursuit law; in reverse with the ADAS it
//     steers the last trailer as if driving it forward (facing backwards).
//   kUnaided: the same driver without the ADAS in reverse: it wants the same path for the last
//     trailer but its wheel steers the actual tractor (wheel -> tractor curvature, as in a car),
//     so it gives the tractor the curvature it wants for the last trailer, as if the whole train
//     were rigid. The paper reports that unaided reversing always ended in jackknife.
//   kConstant: holds a fixed wheel angle and pedal (for tests).
//   kAggressive: a driver who tries to break it: full pedal, and the wheel swung from lock to lock
//     with full torque (as fast as the wheel's dynamics let it: far beyond the 240 deg/s of the
//     limit tool), held against the stop for a random time in [aggressive_hold_min,
//     aggressive_hold_max] (drawn from `seed`) each side, whatever the vehicle does. No path.
//   kNoisy, kNoisyUnaided: the lane-following driver (assisted, or unaided as kUnaided) with a
//     human's imperfections on top of its reaction delay: it overshoots a change of the wheel angle
//     it wants (by `overshoot` of the change, fading with `overshoot_time`) and its hands wander
//     (Gauss-Markov noise of std `noise` on the wanted angle, correlation `noise_time`, from
//     `seed`).
#pragma once

#include <auriga_trailers/kinematics.h>

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace adas_haptics {

using auriga_trailers::Pose2D;

enum class DriverMode { kLaneFollowing, kUnaided, kConstant, kAggressive, kNoisy, kNoisyUnaided };
/// "sim" | "unaided" | "constant" | "aggressive" | "noisy" | "noisy_unaided"
DriverMode parseDriverMode(const std::string& s);
const char* toString(DriverMode m);  ///< the name parseDriverMode takes
/// True for the modes that follow a lane (they need a path and the leading unit's pose).
bool followsLane(DriverMode m);

struct DriverParams {
  DriverMode mode = DriverMode::kLaneFollowing;
  int lever = -1;                     ///< +1 forward, -1 reverse
  double reaction_delay = 0.25;       ///< [s] perception to action
  double lookahead = 2.5;             ///< [m] pure-pursuit look-ahead distance
  double max_torque = 0.6;            ///< [N m] strongest the driver turns the wheel
  double torque_rate = 10.0;          ///< [N m/s]
  double arm_stiffness = 0.6;         ///< [N m/rad] of the driver's arm around the wanted angle
  double arm_damping = 0.01;          ///< [N m s/rad]
  double cruise_pedal = 0.6;          ///< [0..1] on straights
  double turn_pedal = 0.35;           ///< [0..1] at full lock
  double start_delay = 0.5;           ///< [s] pedal released at the start (the ADAS needs it)
  double end_distance = 0.5;          ///< [m] before the path's end the driver releases the pedal
  double constant_wheel = 0.0;        ///< [rad] kConstant
  double constant_pedal = 0.0;        ///< [0..1] kConstant
  double aggressive_hold_min = 0.5;   ///< [s] kAggressive: shortest hold at a lock
  double aggressive_hold_max = 8.0;   ///< [s] kAggressive: longest hold at a lock
  double aggressive_pedal = 1.0;      ///< [0..1] kAggressive
  double noise = 4.0 * M_PI / 180.0;  ///< [rad] kNoisy: std of the hands' wander (YAML: noise_deg)
  double noise_time = 0.8;            ///< [s] kNoisy: its correlation time
  double overshoot = 0.5;             ///< kNoisy: overshoot as a fraction of a change of the wish
  double overshoot_time = 0.6;        ///< [s] kNoisy: how fast the overshoot fades
  std::uint64_t seed = 1;             ///< kAggressive, kNoisy: random holds, noise
};
/// Throws auriga_trailers::ConfigError naming the field ('driver.lookahead', as in the file).
void validate(const DriverParams& p, const std::string& source = "driver params");
/// Parses a `driver:` mapping (config/adas/driver.yaml): the human-like limits; mode, lever and
/// the constant-mode values come from the node's parameters. Missing keys keep the defaults;
/// unknown keys, non-numbers and out-of-range values throw ConfigError naming source and field.
DriverParams parseDriverParams(const std::string& yaml_text, const std::string& source = "<yaml>");
DriverParams loadDriverParams(const std::string& path);

struct DriverCommand {
  double torque = 0.0;  ///< [N m] on the wheel
  double pedal = 0.0;   ///< [0..1]
  int lever = 0;
  double wanted_angle = 0.0;  ///< [rad] the wheel angle the driver aims at (may exceed the stop)
  bool finished = false;      ///< the leading unit reached the end of the path
};

/// A polyline to follow, in the map frame, in the order of travel.
struct LanePath {
  std::vector<double> x, y;  ///< [m]
  double length() const;
};

class SimDriver {
 public:
  SimDriver(const DriverParams& params, const LanePath& path, double wheel_stiffness);

  /// `lead` is the leading unit's axle pose (tractor forward, last trailer in reverse) as the
  /// driver perceives it now; `g_m`, `theta_m` the wheel's current mapping (from /adas/state).
  DriverCommand step(double now, const Pose2D& lead, double wheel_angle, double wheel_rate,
                     double g_m, double theta_m);

  double progress() const { return progress_; }    ///< [m] along the path
  double crossTrackError() const { return cte_; }  ///< [m] perceived, + = left of the path

 private:
  double wantedCurvature(const Pose2D& p);  // driver-frame curvature to the look-ahead point
  double aggressiveSide(double now, double wheel_angle, double wheel_rate);
  DriverParams p_;
  LanePath path_;
  double k_wheel_;
  std::deque<std::pair<double, Pose2D>> seen_;
  std::size_t seg_ = 0;
  double progress_ = 0.0, cte_ = 0.0;
  double torque_ = 0.0, last_time_ = -1.0, start_time_ = -1.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double wander_ = 0.0;         // kNoisy: unit-variance Gauss-Markov state of the hands
  double wish_filtered_ = 0.0;  // [rad] kNoisy: the wish the overshoot is measured from
  int side_ = 0;                // kAggressive: +1 left lock, -1 right lock, 0 not started
  double hold_ = 0.0;           // [s] kAggressive: hold of the current lock
  double swing_start_ = -1.0;   // [s] kAggressive: when the current swing began
  double hold_start_ = -1.0;    // [s] kAggressive: when the wheel stopped at the lock (-1: not yet)
};

}  // namespace adas_haptics
