// Vehicle description of an N-trailer combination, loaded from one YAML file per configuration.
// ROS-free. SI units inside (m, s, rad); the YAML gives angles in degrees, converted on load.
#pragma once

#include <auriga_common/error.h>
#include <auriga_common/units.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace auriga_trailers {

/// Thrown by the loader. The message names the key, the offending value and the allowed range.
using ConfigError = auriga_common::ConfigError;

enum class SteeringType { kDifferential, kAckermann };

/// Box used for drawing, collision checks and ray casting, in the unit's body frame.
struct BodyBox {
  double front = 0.0;   ///< [m] from the axle midpoint to the front face, positive ahead
  double rear = 0.0;    ///< [m] from the axle midpoint to the rear face, positive behind
  double width = 0.0;   ///< [m]
  double height = 0.0;  ///< [m]
};

struct TractorConfig {
  SteeringType type = SteeringType::kDifferential;
  /// [1/m] mechanical bound of |w/v|; +inf for a differential drive (it can turn on the spot).
  double max_curvature = std::numeric_limits<double>::infinity();
  double hitch_offset = 0.0;     ///< [m] axle midpoint to its rear hitch, positive behind
  double wheelbase = 0.0;        ///< [m] Ackermann only: front to rear axle
  double track_width = 0.55;     ///< [m] effective track of the differential model
  double max_track_speed = 1.0;  ///< [m/s] per track; the vehicle's top speed in a straight line
  double motor_time_constant = 0.10;  ///< [s] first-order lag of each track's speed loop
  double control_period = 0.01;       ///< [s] the motor controller's speed loop period
  BodyBox body{0.62, 0.62, 0.75, 0.84};
};

/// A square fiducial (ArUco, dictionary DICT_4X4_50) printed on a trailer's front, seen by the
/// hitch camera of the unit in front of it (adas_haptics/camera_hitch.h). Optional: a trailer
/// without `marker` in its YAML has no camera measurement of its front hitch.
struct MarkerConfig {
  bool present = false;  ///< false when the YAML has no `marker` section
  int id = 0;            ///< ArUco id in DICT_4X4_50, 0..49
  double size = 0.2;     ///< [m] side of the black square (the 6 x 6 cells, border included)
  double x = 0.0;        ///< [m] centre in the trailer's frame (axle midpoint), positive ahead
  double y = 0.0;        ///< [m] positive left
  double z = 0.3;        ///< [m] above the ground
  double yaw = 0.0;      ///< [rad] direction the printed side faces, about z (0: forwards, +x)
};

struct TrailerConfig {
  std::string name;
  double length = 0.0;        ///< [m] L_i: front hitch to this trailer's axle
  double hitch_offset = 0.0;  ///< [m] Lh_i: axle to the rear hitch; 0 = next trailer on-axle
  double hitch_limit = 0.0;   ///< [rad] beta_i_max, limit of the hitch in front of this trailer
  BodyBox body;               ///< defaults derived from length and hitch_offset when absent
  MarkerConfig marker;        ///< fiducial on its front (optional)
};

/// Settings of the off-line transient refinement of the curvature limits (curvature_limits.h).
struct TransientConfig {
  double speed = 0.5;  ///< [m/s] leading-unit speed during the test manoeuvres
  double wheel_rate = 240.0 * auriga_common::kDeg;  ///< [rad/s] fastest wheel swing a driver makes
  double wheel_limit =
      60.0 * auriga_common::kDeg;  ///< [rad] theta_m, the haptic wheel's bound (60 deg)
  double settle_distance = 15.0;   ///< [m] travelled at each lock before the next swing
  double margin = 0.0;             ///< [rad] required clearance below every hitch limit
  double tolerance = 1e-3;         ///< [1/m] bisection tolerance of the refined limit
  double integration_step = 1e-3;  ///< [s] plant integration step (RK4)
};

/// Set-point propagation in reverse (kinematics.h, SetpointPropagator).
struct ReverseConfig {
  /// Dimensionless gain k*L of the on-axle proportional law w_{i-1} = w_i + k|v| (beta_ref-beta),
  /// with k = on_axle_gain / L_i. Must exceed 1 for the pushed hitch to converge (kinematics.md).
  double on_axle_gain = 2.0;
};

/// Runtime safety envelope (safety_envelope.h): a reference governor on the leading unit's
/// curvature set-point that predicts the closed loop from the measured hitch angles. Run by the
/// ADAS every control cycle and by compute_limits for the lock-to-lock test.
struct EnvelopeConfig {
  double margin = 2.0 * M_PI / 180.0;  ///< [rad] clearance kept below every hitch limit
  /// [rad] kept inside the margin by the prediction, for what it does not model: the hitch
  /// sensors' error (a draw-wire sensor's noise grows towards its end of travel) and the control
  /// loop's timing. The predicted hitches keep margin + allowance; the measured ones, margin.
  double allowance = 1.5 * M_PI / 180.0;
  double prediction_step = 0.025;  ///< [m] leading-unit travel per prediction step
  double horizon = 40.0;           ///< [m] longest prediction; not settled by then: refused
  double settle_tolerance = 0.05 * M_PI / 180.0;  ///< [rad] settled: |beta_i - steady_i| below
  /// [rad] extra clearance a new set-point needs; holding one needs none (room for the drift of
  /// consecutive predictions along a fast transient).
  double accept_margin = 0.3 * M_PI / 180.0;
  /// [rad] the wheel's bound g_m is the steady state that keeps margin + allowance + lock_slack:
  /// room for a plant that differs from the model (its steady state at full lock lies deeper
  /// than the model's), so that holding full lock stays admissible.
  double lock_slack = 1.5 * M_PI / 180.0;
  /// [rad] how far into margin + allowance a recovery may let the measured state go when the
  /// plant has left the model's trajectory (0: never; stopped more often). Nominally nothing
  /// enters it; at most the allowance keeps it out of the margin.
  double recovery_depth = 0.5 * M_PI / 180.0;
  int iterations = 6;  ///< bisection steps per cycle towards the request
  /// [s] from a stop order to standstill: a hitch moving outwards at rate r needs r * stop_time
  /// of margin more (0: tractor.motor_time_constant + two control periods).
  double stop_time = 0.0;
  /// [s] delay of the control loop beyond its sampling: from the hitch angles' measurement to the
  /// command acting on the motors (transport, a lockstep simulator's window). The prediction
  /// computes each command from the state this much older.
  double loop_delay = 0.0;
  double wheel_rate = 600.0 * M_PI / 180.0;  ///< [rad/s] driver's swing in the lock-to-lock test
};

/// Optional values reported elsewhere for this configuration (e.g. the paper's Table 1), printed
/// beside the computed ones for comparison. NaN when absent.
struct ReferenceLimits {
  double forward = std::numeric_limits<double>::quiet_NaN();   ///< [1/m]
  double backward = std::numeric_limits<double>::quiet_NaN();  ///< [1/m]
};

struct VehicleConfig {
  std::string name;  ///< defaults to the file's stem
  std::string description;
  TractorConfig tractor;
  std::vector<TrailerConfig> trailers;  ///< from the tractor backwards, at least one
  TransientConfig transient;
  ReverseConfig reverse;
  EnvelopeConfig envelope;
  ReferenceLimits reference;

  std::size_t numTrailers() const { return trailers.size(); }
  /// L_i for hitch i = 1..N.
  double length(std::size_t i) const { return trailers.at(i - 1).length; }
  /// Lh_{i} of unit i = 0..N (0: the tractor).
  double hitchOffset(std::size_t unit) const {
    return unit == 0 ? tractor.hitch_offset : trailers.at(unit - 1).hitch_offset;
  }
  /// True when trailer i (1..N) is hitched on the axle of unit i-1.
  bool onAxle(std::size_t i) const { return hitchOffset(i - 1) == 0.0; }
};

/// Parses and validates a vehicle description given as YAML text. `source` names it in errors.
/// Throws ConfigError on the first invalid or unknown key; never returns a half-valid config.
VehicleConfig parseVehicleConfig(const std::string& yaml_text,
                                 const std::string& source = "<yaml>");

/// Reads `path` and parses it (name defaults to the file's stem).
VehicleConfig loadVehicleConfig(const std::string& path);

/// Checks a config built in code with the same rules as the loader. Throws ConfigError.
void validateVehicleConfig(const VehicleConfig& config, const std::string& source = "<config>");

}  // namespace auriga_trailers
