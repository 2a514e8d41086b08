// Off-line curvature limits of the leading unit (paper section 2.3), per configuration and motion
// direction. ROS-free.
//
// Stage 1, steady state (exact, from the geometry alone):
//   forward:  the largest tractor curvature g_0 for which every steady-state |beta_i| <=
//   beta_i_max,
//             found recursively from the last hitch: hitch i bounds R_{i-1} from below directly,
//             and hitch i+1's bound on R_i becomes one on R_{i-1} through
//             R_{i-1}^2 = R_i^2 - Lh_{i-1}^2 + L_i^2. Each bound is the root of a monotone
//             function, solved by bisection to 1e-12 m. Ackermann: the stricter of this and
//             max_curvature.
//   backward: the same on the last trailer's curvature g_N, recursively from the tractor, whose own
//             bound (max_curvature; 0 m radius for a differential drive) starts the recursion.
// Stage 2, transient refinement (simulation, TransientConfig):
//   manoeuvre: from rest, straight, the leading unit's speed set-point is `speed` (negative for
//             backward); the wheel swings at `wheel_rate` from 0 to +theta_m, is held while the
//             leading unit travels `settle_distance`, swings to -theta_m and is held again. The
//             set-point curvature is g_m * theta / theta_m (paper equation 1).
//   vehicle:  forward, the set-point drives the tractor; backward, it is the last trailer's and is
//             propagated by SetpointPropagator from the hitch angles sampled every control period.
//             The tractor's command passes through TractorActuator (track-speed saturation that
//             keeps curvature, first-order motors); the chain is integrated with RK4.
//   criterion: every |beta_i| stays <= beta_i_max - margin during the whole manoeuvre, and, for an
//             Ackermann tractor, the commanded |g_0| stays <= max_curvature.
//   refinement: if the steady-state limit fails the criterion, bisection on g_m in
//             [0, steady-state limit] to `tolerance`, returning the largest value that passes.
#pragma once

#include <string>
#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/safety_envelope.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {

/// Result of one test manoeuvre at a given limit.
struct ManoeuvreResult {
  bool passes = false;
  std::vector<double> peak_beta;        ///< [rad] largest |beta_i| reached, per hitch
  double peak_tractor_curvature = 0.0;  ///< [1/m] largest |w_0/v_0| delivered to the tractor
  double peak_commanded_curvature = 0;  ///< [1/m] largest |g_0| commanded to the tractor
  int worst_hitch = 0;                  ///< 1..N: hitch with the smallest margin (0: none)
  double duration = 0.0;                ///< [s] simulated
};

/// The lock-to-lock test with the runtime safety envelope in the loop (safety_envelope.h).
///   manoeuvre: from rest, straight, the leading unit at `transient.speed`; the wheel swings at
///             `envelope.wheel_rate` to +theta_m and is held until the applied set-point is within
///             2 % of +g_m and the hitches have settled, then swings to -theta_m and is held
///             likewise.
///   vehicle:  as in stage 2 (10 ms control cycle, hitch angles sampled every cycle, RK4 chain at
///             transient.integration_step, TractorActuator), with SafetyEnvelope between the wheel
///             and the set-point propagation; the nominal model is the plant.
///   measured: the time and distance from the start of the second swing until the applied set-point
///             is within 2 % of -g_m (lock to lock), and until 90 % of the way; the hitch peaks.
struct EnvelopeResult {
  double limit = 0.0;                   ///< [1/m] g_m of the wheel with the envelope
  bool completed = false;               ///< reached the other lock within 2 % of g_m
  double lock_to_lock_time = 0.0;       ///< [s]
  double lock_to_lock_distance = 0.0;   ///< [m] travelled by the leading unit meanwhile
  double time_to_90 = 0.0;              ///< [s] to 90 % of the way (-0.8 g_m)
  double mean_rate = 0.0;               ///< [1/m per m] 2 g_m / lock_to_lock_distance, per metre
  std::vector<double> peak_beta;        ///< [rad] largest |beta_i| during the test
  double min_margin = 0.0;              ///< [rad] smallest limit_i - |beta_i| during the test
  double peak_tractor_curvature = 0.0;  ///< [1/m] largest |w_0 / v_0| delivered
  double longest_prediction = 0.0;      ///< [m] longest settled prediction of the applied set-point
  int max_predictions = 0;              ///< most predictions in one cycle
  int stops = 0;                        ///< cycles in which the envelope stopped the vehicle
  double duration = 0.0;                ///< [s] simulated
};

struct DirectionLimit {
  double steady_state = 0.0;  ///< [1/m] stage 1
  double limit = 0.0;         ///< [1/m] stage 2 (<= steady_state)
  /// What binds stage 1: 1..N a hitch, 0 the tractor's mechanical curvature bound.
  int steady_binding = 0;
  std::vector<double> steady_beta;  ///< [rad] steady-state hitch angles at `steady_state`
  ManoeuvreResult transient;        ///< the manoeuvre at `limit`
  bool refined = false;             ///< true when stage 2 lowered the limit
  EnvelopeResult envelope;          ///< the wheel's bound and lock to lock with the envelope
};

struct CurvatureLimits {
  DirectionLimit forward;   ///< bounds the tractor's curvature
  DirectionLimit backward;  ///< bounds the last trailer's (virtual tractor's) curvature
};

/// Stage 1 alone. `binding` (optional) receives what binds (see DirectionLimit::steady_binding).
double steadyStateLimit(const VehicleConfig& config, Direction direction, int* binding = nullptr);

/// Runs the test manoeuvre of stage 2 with curvature limit g_m [1/m].
ManoeuvreResult simulateManoeuvre(const VehicleConfig& config, Direction direction, double g_m);

/// Steady-state limit of the envelope: the largest g_m whose steady state keeps every hitch
/// envelope.margin (+ the clearance a new set-point needs) inside its limit.
double envelopeSteadyLimit(const VehicleConfig& config, Direction direction);

/// Runs the lock-to-lock test with the envelope at wheel bound g_m [1/m].
EnvelopeResult simulateEnvelopeLockToLock(const VehicleConfig& config, Direction direction,
                                          double g_m);

/// Both stages, both directions.
/// Both stages, both directions. `envelope_test`: also the envelope's limit and its lock-to-lock
/// test (DirectionLimit::envelope; a few seconds of CPU).
CurvatureLimits computeLimits(const VehicleConfig& config, bool envelope_test = false);
DirectionLimit computeLimit(const VehicleConfig& config, Direction direction,
                            bool envelope_test = false);

/// One JSON object: {"vehicle":..., "forward": {...}, "backward": {...}} with curvatures in 1/m and
/// angles in degrees (keys say so).
std::string toJson(const VehicleConfig& config, const CurvatureLimits& limits);
/// A readable table, with the reference values of the config beside the computed ones if given.
std::string toTable(const VehicleConfig& config, const CurvatureLimits& limits);

}  // namespace auriga_trailers
