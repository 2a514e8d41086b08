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
// Safety envelope (assisted, on by default; docs/safety_envelope.md): between the wheel and the
// propagation a reference governor (auriga_trailers::SafetyEnvelope) predicts the closed loop from
// the measured hitch angles every cycle and applies the set-point closest to the driver's that
// keeps every hitch `envelope.margin` inside its limit; the admissible interval it finds is the
// wheel's end stop (wheel_lower/upper). With nothing admissible (the plant is not the model) it
// slows the vehicle to stop before the predicted violation (ENVELOPE_STOP, not latched). g_m is
// then the envelope's steady-state limit (auriga_trailers::envelopeSteadyLimit) instead of the
// paper's lock-to-lock refinement.
// Slip compensation (assisted, reverse): the virtual tractor's curvature is closed on the measured
// hitch angles. In a steady state the last trailer's curvature follows from the last hitch angle
// alone (TrailerChain::lastCurvatureAtSteadyState); while the train is settled (every hitch
// turning less than slip_settle_rate per metre over 0.5 m windows of the last trailer's travel)
// an integrator adapts a gain on the set-point sent to the propagation until that curvature is
// g_s. A skid-steer that turns less than its tracks say (slip) or a mis-measured tractor leaves
// the last trailer short of g_s without it.
// Safety: a stale, non-finite or out-of-range input, a hitch at its limit, or a second publisher
// on the command topic stop the vehicle (zero twist) in the same cycle, with the reason. After a
// stop the vehicle moves again only once the fault is gone and the pedal has been released.
// A wheel pushed past theta_m (a force-feedback bound the driver can lean on) is not a fault: up to
// the wheel's own range (ControlsSample::wheel_range, + wheel_tolerance) g_s is held at +-g_m and
// AdasOutput::wheel_at_limit is raised; only a reading beyond that range, or a non-finite one,
// stops the vehicle.
// Hitch sensing: the draw-wire angles are cross-checked against the camera's
// (setCameraHitchAngles, HITCH_DISAGREE); with hitch_disagree_action camera or draw_wire one source
// shown faulty is set aside and the vehicle goes on on the other at degraded_speed_factor of the
// pedal's speed (AdasOutput::hitch_source, degraded); the default stops.
#pragma once

#include <auriga_trailers/kinematics.h>
#include <auriga_trailers/safety_envelope.h>
#include <auriga_trailers/vehicle_config.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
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
  kEnvelopeStop = 10,   ///< no admissible set-point: stopped before the predicted violation
  kHitchDisagree = 11,  ///< a draw-wire reading and a confident camera reading disagree
};
const char* toString(StopReason r);

/// What the ADAS does when a hitch's two sources part (adas.hitch_disagree_action).
enum class DisagreeAction : std::uint8_t {
  kStop,      ///< any disagreement or draw-wire fault stops the vehicle (default)
  kCamera,    ///< a draw-wire sensor shown faulty (non-finite, out of range, stuck, or frozen
              ///< while disagreeing with a camera reading that moved more than half of
              ///< hitch_disagree) is replaced by a confident, fresh camera reading at
              ///< degraded_speed_factor of the speed; a bare disagreement still stops
  kDrawWire,  ///< a bare disagreement disregards the camera of that hitch, the vehicle continues on
              ///< the draw-wire at degraded_speed_factor; a draw-wire shown faulty still stops
};
const char* toString(DisagreeAction a);
/// "stop", "camera" or "draw_wire"; throws auriga_trailers::ConfigError naming `source`.
DisagreeAction parseDisagreeAction(const std::string& name, const std::string& source);

/// Which source the hitch angles in use come from (AdasState.hitch_source).
enum class HitchSource : std::uint8_t {
  kDrawWire,  ///< every hitch from its draw-wire sensor
  kCamera,    ///< at least one hitch from its camera (the others from the draw-wire)
  kNone,      ///< stopped for a hitch-sensing fault: no source trusted
};
/// "draw_wire", "camera", "none" (the strings of AdasState.hitch_source).
const char* toString(HitchSource s);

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
  /// Safety envelope (assisted only): a reference governor keeps every hitch the vehicle file's
  /// envelope.margin inside its limit whatever the wheel does.
  bool envelope = true;
  /// [1/m] slip compensation in reverse: adaptation of the set-point's gain per metre of the last
  /// trailer's travel and per unit of its relative curvature error at steady state (0: none).
  double slip_adaptation = 0.5;
  /// largest |1 - gain| (the gain stops there, and says so).
  double slip_limit = 0.15;
  /// [rad/m] the train counts as settled while every hitch turns less than this per metre.
  double slip_settle_rate = 0.0261799;  // 1.5 deg/m
  /// [1/m] below this |g_s| the gain is not adapted (straight: the error is not observable).
  double slip_min_curvature = 0.05;
  /// [s] odometry older than this is not used for the travel (the motor model's speed is).
  double odom_timeout = 0.1;
  /// Cross-check of the draw-wire hitch angles against the camera's (setCameraHitchAngles): a
  /// hitch whose draw-wire reading, taken at the camera frame's stamp, differs from a confident
  /// camera reading by more than `hitch_disagree` for `hitch_disagree_time` stops the vehicle
  /// (HITCH_DISAGREE) until they agree again. 0: no cross-check.
  double hitch_disagree = 3.0 * M_PI / 180.0;  ///< [rad]
  double hitch_disagree_time = 0.1;            ///< [s] of continued disagreement
  double camera_min_confidence = 0.5;          ///< camera readings below it are not used
  double camera_timeout = 0.3;  ///< [s] older camera readings are not used (no cross-check)
  /// What a disagreement or a faulty draw-wire sensor does (DisagreeAction); kStop by default.
  DisagreeAction hitch_disagree_action = DisagreeAction::kStop;
  /// Degraded mode (kCamera or kDrawWire acting): the speed set-point is this fraction of the
  /// pedal's, (0, 1].
  double degraded_speed_factor = 0.3;
};

/// Checks every field; throws auriga_trailers::ConfigError naming the field, value and range.
void validate(const AdasParams& p, const std::string& source = "adas params");

/// Reads an `adas:` YAML mapping (see config/adas/adas.yaml); angles in degrees there.
AdasParams parseAdasParams(const std::string& yaml_text, const std::string& source = "<yaml>");
AdasParams loadAdasParams(const std::string& path);

/// The tractor's odometry (track encoders): what its tracks turn with, slip not seen.
struct OdometrySample {
  double stamp = -1.0;  ///< [s] (-1: none yet)
  double v = 0.0;       ///< [m/s]
  double w = 0.0;       ///< [rad/s]
};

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
  Twist2D cmd;                   ///< tractor command for /cmd_vel
  int direction = 0;             ///< +1 forward, -1 reverse, 0 none yet
  double g_m = 0.0;              ///< [1/m]
  double v_s = 0.0;              ///< [m/s] speed set-point applied (pedal, envelope's speed limit)
  double g_s = 0.0;              ///< [1/m] curvature set-point applied, driver's frame
  double g_request = 0.0;        ///< [1/m] what the wheel asks: g_m theta / theta_m
  double saturation = 1.0;       ///< factor applied to keep the tracks within their speed
  bool envelope_active = false;  ///< the envelope, not the driver, sets g_s (or limits v_s)
  bool envelope_safe = true;     ///< false: nothing admissible, recovering (speed limited)
  double g_lower = 0.0;          ///< [1/m] admissible set-points now: [g_lower, g_upper]
  double g_upper = 0.0;
  double wheel_lower = 0.0;  ///< [rad] the wheel angles of g_lower, g_upper (the end stops)
  double wheel_upper = 0.0;
  double predicted_margin = 0.0;  ///< [rad] smallest predicted margin above limit - margin
  double speed_limit = std::numeric_limits<double>::infinity();  ///< [m/s] envelope's, lead
  int predictions = 0;                   ///< envelope predictions this cycle
  double curvature_gain = 1.0;           ///< slip compensation: set-point sent = gain x g_s
  bool curvature_gain_at_limit = false;  ///< the gain sits at 1 +- slip_limit
  bool wheel_at_limit = false;           ///< |theta| >= theta_m: the request is held at +-g_m
  bool stopped = true;
  /// Source of the hitch angles in use; degraded: one source was set aside
  /// (hitch_disagree_action), the speed is degraded_speed_factor of the pedal's.
  HitchSource hitch_source = HitchSource::kDrawWire;
  bool degraded = false;
  std::string degraded_detail;  ///< which hitch, which source set aside and why (empty: none)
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
  /// The camera's hitch angles (one entry per hitch; NaN or confidence 0 where it has none) of
  /// the image taken at `stamp` [s]. Optional: without them there is no cross-check.
  void setCameraHitchAngles(double stamp, const std::vector<double>& beta,
                            const std::vector<double>& confidence);
  /// The tractor's odometry (optional: the slip estimator uses it while fresh).
  void setOdometry(const OdometrySample& o) { odom_ = o; }
  /// The adapter counts the publishers on the command topic; more than one stops the vehicle.
  void setSecondPublisher(bool present, const std::string& who = "");

  /// One control cycle at time `now` [s]. Allocation-free unless the stop detail or the degraded
  /// mode's detail changes.
  const AdasOutput& step(double now);

  const AdasOutput& output() const { return out_; }
  const ControlsSample& controls() const { return controls_; }
  const AdasParams& params() const { return params_; }
  double forwardLimit() const { return g_forward_; }
  double backwardLimit() const { return g_backward_; }
  const std::string& leadingUnit(int direction) const;
  /// The draw-wire readings as received.
  const std::vector<double>& hitchAngles() const { return beta_; }
  /// The hitch angles the ADAS uses this cycle: the draw-wire's, or the camera's for a hitch in
  /// degraded mode on the camera.
  const std::vector<double>& hitchAnglesUsed() const { return used_; }
  const std::vector<double>& hitchLimits() const { return limits_; }
  /// The envelope's governor (null when the envelope is off).
  const auriga_trailers::SafetyEnvelope* envelope() const { return envelope_.get(); }
  /// The ADAS's model of the tractor's twist now: the commands sent through the motor lag, with
  /// the estimated curvature gain (what the tractor delivers if the estimate is right).
  auriga_trailers::Twist2D deliveredEstimate() const;
  /// [s] time of the hitch angles in use (-1: none yet); controls().stamp likewise.
  double hitchStamp() const { return hitch_stamp_; }

 private:
  /// `hitch_fault`: set when the reason is a hitch-sensing fault (stale, non-finite, out of
  /// range, stuck, disagreeing).
  StopReason checkInputs(double now, std::string* detail, bool* hitch_fault) const;
  /// Degraded mode: decides per hitch which source is used (on_camera_, camera_ignored_) and
  /// fills used_ and out_.degraded / degraded_detail.
  void selectSources(double now);
  /// Accumulates the predicted change of every hitch whose reading has not changed.
  void updateStuckCheck(double now);
  /// The draw-wire reading of hitch i at time t, interpolated in the recent history (NaN when
  /// t is outside it).
  double drawWireAt(std::size_t i, double t) const;
  double saturationFactor(const Twist2D& t) const;
  /// Runs the envelope for this cycle; false when it cannot (no direction, invalid inputs).
  void runEnvelope(double g_request, bool inputs_ok);
  /// Advances the slip compensation by one cycle (the last cycle's command and travel).
  void updateSlipEstimate(double now, bool moving);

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
  // Draw-wire history for the cross-check: a ring of (stamp, beta_1..beta_N).
  static constexpr std::size_t kHistory = 64;
  std::vector<double> hist_stamp_, hist_beta_;  // kHistory, kHistory * N
  std::size_t hist_next_ = 0, hist_size_ = 0;
  std::vector<double> disagree_since_;  // [s] camera stamp when hitch i began to disagree; -1
  std::vector<double> disagree_wire_, disagree_camera_;  // [rad] values of the last comparison
  std::vector<bool> disagree_found_;
  double camera_stamp_ = -1.0;  // [s]
  // Degraded mode: the last usable camera reading per hitch, the range of the confident camera
  // readings since the draw-wire reading last changed (frozen while the camera's moves).
  std::vector<double> cam_beta_, cam_stamp_;                            // [rad], [s] (-1: none)
  std::vector<double> frozen_value_, frozen_cam_min_, frozen_cam_max_;  // [rad]
  std::vector<bool> wire_frozen_;     // frozen while the camera moved, and disagreeing
  std::vector<bool> on_camera_;       // this cycle: hitch i from its camera
  std::vector<bool> camera_ignored_;  // this cycle: the camera of hitch i set aside
  std::vector<double> used_;          // [rad] hitch angles in use
  bool second_publisher_ = false;
  std::string second_publisher_name_;

  std::unique_ptr<auriga_trailers::SafetyEnvelope> envelope_;
  auriga_trailers::TractorActuator motors_;  // model of the tracks, fed with the commands sent
  OdometrySample odom_;
  double gain_ = 1.0;                // slip compensation: set-point sent / g_s (reverse)
  std::vector<double> slip_anchor_;  // [rad] hitch angles at the start of the travel window
  double slip_travel_ = 0.0;         // [m] of the last trailer since the window's start
  int slip_settled_windows_ = 0;     // consecutive windows with every hitch settled
  double slip_last_time_ = -1.0;     // [s]
  bool envelope_stop_ = false;       // this cycle: nothing admissible within stopping reach

  int direction_ = 0;
  double zero_since_ = -1.0;  // [s] since when the command has been zero (-1: moving)
  bool latched_ = true;       // a stop is latched until the pedal is released
  AdasOutput out_;
};

}  // namespace adas_haptics
