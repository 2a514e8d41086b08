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
#pragma once

#include <auriga_trailers/kinematics.h>

#include <deque>
#include <string>
#include <vector>

namespace adas_haptics {

using auriga_trailers::Pose2D;

enum class DriverMode { kLaneFollowing, kUnaided, kConstant };
DriverMode parseDriverMode(const std::string& s);  ///< "sim" | "unaided" | "constant"

struct DriverParams {
  DriverMode mode = DriverMode::kLaneFollowing;
  int lever = -1;                ///< +1 forward, -1 reverse
  double reaction_delay = 0.25;  ///< [s] perception to action
  double lookahead = 2.5;        ///< [m] pure-pursuit look-ahead distance
  double max_torque = 0.6;       ///< [N m] strongest the driver turns the wheel
  double torque_rate = 10.0;     ///< [N m/s]
  double arm_stiffness = 0.6;    ///< [N m/rad] of the driver's arm around the wanted angle
  double arm_damping = 0.01;     ///< [N m s/rad]
  double cruise_pedal = 0.6;     ///< [0..1] on straights
  double turn_pedal = 0.35;      ///< [0..1] at full lock
  double start_delay = 0.5;      ///< [s] pedal released at the start (the ADAS needs it)
  double end_distance = 0.5;     ///< [m] before the path's end the driver releases the pedal
  double constant_wheel = 0.0;   ///< [rad] kConstant
  double constant_pedal = 0.0;   ///< [0..1] kConstant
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
  DriverParams p_;
  LanePath path_;
  double k_wheel_;
  std::deque<std::pair<double, Pose2D>> seen_;
  std::size_t seg_ = 0;
  double progress_ = 0.0, cte_ = 0.0;
  double torque_ = 0.0, last_time_ = -1.0, start_time_ = -1.0;
};

}  // namespace adas_haptics
