// ADAS transform (paper sections 2.2-2.3, Figure 2), ROS-free.
//
// Every control period it turns the driver's controls (wheel angle, accelerator, lever) and the
// measured hitch angles into the tractor's (v, w):
//   - the curvature set-point of the leading unit is g_s = g_m * theta / theta_m (equation 1), with
//     g_m scheduled by direction from the off-line limits of this configuration;
//   - the speed set-point is v_s = pedal * max_speed;
//   - forward the tractor leads: (v, w) = (v_s, g_s v_s);
//   - reverse the last trailer is the virtual tractor, driven as if forward by a driver facing
//     backwards: (v_N, w_N) = (-v_s, g_s v_s) in its REP-103 frame (a left turn of the wheel turns
//     it to the driver's left), propagated to the tractor through every hitch with the measured
//     angles (auriga_trailers::SetpointPropagator);
//   - speed saturation scales the whole twist so that no track exceeds its speed: the curvature
//     of every unit is kept (the propagation is homogeneous in speed);
//   - the direction changes only at standstill: a lever change while moving commands zero speed
//     until the tractor has been commanded to stand for `standstill_time`.
// Safety: a stale, non-finite or out-of-range input, a hitch at its limit, or a second publisher
// on the command topic stop the vehicle (zero twist) in the same cycle, with the reason. After a
// stop the vehicle moves again only once the fault is gone and the pedal has been released.
// A wheel pushed past theta_m (a force-feedback bound the driver can lean on) is not a fault: up to
// the wheel's own range (ControlsSample::wheel_range, + wheel_tolerance) g_s is held at +-g_m and
// AdasOutput::wheel_at_limit is raised; only a reading beyond that range, or a non-finite one,
// stops the vehicle.
#pragma once

#include <auriga_trailers/kinematics.h>
#include <auriga_trailers/vehicle_config.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace adas_haptics {

using auriga_trailers::Twist2D;

enum class StopReason : std::uint8_t {  // values match AdasState.msg
  kOk = 0,
  kWheelStale = 1,
  kHitchStale = 2,
  kNonFiniteInput = 3,
  kOutOfRangeInput = 4,
  kHitchAtLimit = 5,
  kSecondPublisher = 6,
  kWaitingPedalRelease = 7,
  kNoDirection = 8,
  kHitchStuck = 9,
};
const char* toString(StopReason r);

enum class Lever : std::int8_t { kReverse = -1, kNeutral = 0, kForward = 1 };

struct AdasParams {
  bool assist = true;            ///< false: unaided baseline, the wheel steers the tractor
  double control_period = 0.01;  ///< [s] cycle of /cmd_vel
  double max_speed = 0.5;        ///< [m/s] leading-unit speed at full pedal
  double wheel_limit = 60.0 * M_PI / 180.0;  ///< [rad] theta_m, the wheel's end stop (60 deg)
  double forward_limit = 0.0;                ///< [1/m] g_m forward (0: computed from the vehicle)
  double backward_limit = 0.0;               ///< [1/m] g_m backward (0: computed from the vehicle)
  double unaided_max_curvature = 1.0;        ///< [1/m] tractor curvature at full lock, unaided
  double controls_timeout = 0.1;             ///< [s] older wheel/pedal data stops the vehicle
  double hitch_timeout = 0.1;                ///< [s] older hitch angles stop the vehicle
  double hitch_stop_margin = 0.0;            ///< [rad] stop when |beta_i| >= limit_i - margin
  double hitch_sensor_range = 1.5707963;     ///< [rad] |beta| beyond it is a sensor fault (90 deg)
  double wheel_tolerance = 0.0349066;  ///< [rad] accepted overshoot past the wheel's range (2 deg)
  double standstill_time = 0.3;        ///< [s] zero command before the direction may change
  double pedal_release = 0.05;         ///< pedal below it counts as released
  /// [rad] a hitch reading that stays bit-identical while the kinematics, driven by the commanded
  /// twist from the reading's last change, predict this much change is a stuck sensor (0: no
  /// check). Real readings jitter with noise and quantisation.
  double hitch_stuck_change = 0.0349066;  // 2 deg
};

/// Checks every field; throws auriga_trailers::ConfigError naming the field, value and range.
void validate(const AdasParams& p, const std::string& source = "adas params");

/// Reads an `adas:` YAML mapping (see config/adas/adas.yaml); angles in degrees there.
AdasParams parseAdasParams(const std::string& yaml_text, const std::string& source = "<yaml>");
AdasParams loadAdasParams(const std::string& path);

struct ControlsSample {
  double stamp = -1.0;       ///< [s] time of the reading (-1: none yet)
  double wheel_angle = 0.0;  ///< [rad] + = left
  double pedal = 0.0;        ///< [0..1]
  int lever = 0;             ///< +1 forward, -1 reverse, 0 neutral
  /// [rad] the largest |wheel_angle| the wheel can report (a force-feedback device's travel);
  /// 0: not stated, theta_m is taken (a wheel whose stop at theta_m is mechanical).
  double wheel_range = 0.0;
};

/// Everything the ADAS decided in one cycle (mirrors AdasState.msg).
struct AdasOutput {
  Twist2D cmd;                  ///< tractor command for /cmd_vel
  int direction = 0;            ///< +1 forward, -1 reverse, 0 none yet
  double g_m = 0.0;             ///< [1/m]
  double v_s = 0.0;             ///< [m/s]
  double g_s = 0.0;             ///< [1/m] driver's frame
  double saturation = 1.0;      ///< factor applied to keep the tracks within their speed
  bool wheel_at_limit = false;  ///< |theta| >= theta_m: g_s is held at +-g_m
  bool stopped = true;
  StopReason reason = StopReason::kNoDirection;
  std::string detail;           ///< e.g. "hitch_2 = nan"
  std::vector<double> margins;  ///< [rad] limit_i - |beta_i|
};

class AdasTransform {
 public:
  /// Throws ConfigError if params are invalid. Limits given as 0 are computed from `vehicle`
  /// with auriga_trailers::computeLimits (both stages), which takes a fraction of a second.
  AdasTransform(const auriga_trailers::VehicleConfig& vehicle, const AdasParams& params);

  void setControls(const ControlsSample& c) { controls_ = c; }
  /// `beta` has one entry per hitch; a different count is an out-of-range input.
  void setHitchAngles(double stamp, const std::vector<double>& beta);
  /// The adapter counts the publishers on the command topic; more than one stops the vehicle.
  void setSecondPublisher(bool present, const std::string& who = "");

  /// One control cycle at time `now` [s]. Allocation-free unless the stop detail changes.
  const AdasOutput& step(double now);

  const AdasOutput& output() const { return out_; }
  const ControlsSample& controls() const { return controls_; }
  const AdasParams& params() const { return params_; }
  double forwardLimit() const { return g_forward_; }
  double backwardLimit() const { return g_backward_; }
  const std::string& leadingUnit(int direction) const;
  const std::vector<double>& hitchAngles() const { return beta_; }
  const std::vector<double>& hitchLimits() const { return limits_; }
  /// [s] time of the hitch angles in use (-1: none yet); controls().stamp likewise.
  double hitchStamp() const { return hitch_stamp_; }

 private:
  StopReason checkInputs(double now, std::string* detail) const;
  /// Accumulates the predicted change of every hitch whose reading has not changed.
  void updateStuckCheck(double now);
  double saturationFactor(const Twist2D& t) const;

  auriga_trailers::VehicleConfig vehicle_;
  AdasParams params_;
  auriga_trailers::SetpointPropagator propagator_;
  auriga_trailers::TrailerChain chain_;
  double g_forward_ = 0.0, g_backward_ = 0.0;
  std::vector<double> limits_;
  std::vector<std::string> hitch_names_;
  std::string tractor_name_ = "tractor";

  ControlsSample controls_;
  double hitch_stamp_ = -1.0;
  std::vector<double> beta_;
  std::size_t hitch_count_received_ = 0;
  std::uint64_t hitch_messages_ = 0, stuck_messages_seen_ = 0;  // a reading is judged on arrival
  std::vector<double> stuck_reading_;                           // [rad] reading last seen changing
  std::vector<double> stuck_predicted_;                         // [rad] predicted change since then
  std::vector<double> stuck_found_;  // [rad] predicted change when found stuck; 0: not stuck
  std::vector<double> stuck_model_;  // [rad] reading + predicted change (scratch)
  std::vector<double> beta_dot_;     // [rad/s] scratch
  double stuck_last_time_ = -1.0;    // [s]
  bool second_publisher_ = false;
  std::string second_publisher_name_;

  int direction_ = 0;
  double zero_since_ = -1.0;  // [s] since when the command has been zero (-1: moving)
  bool latched_ = true;       // a stop is latched until the pedal is released
  AdasOutput out_;
};

}  // namespace adas_haptics
