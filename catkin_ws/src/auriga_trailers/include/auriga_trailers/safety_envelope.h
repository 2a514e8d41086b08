// Runtime safety envelope of the leading unit's curvature set-point: a reference governor.
// ROS-free. The method and its justification: docs/safety_envelope.md.
//
// The combination is kinematic (driftless): the hitch angles change only with the distance
// travelled, so standing still freezes them, and the closed loop (set-point propagation, chain,
// tractor actuator) can be predicted in distance from the angles measured now. Every control cycle
// the governor predicts, for a candidate set-point held from now on, the closed loop until it
// settles at the candidate's steady state, and accepts the candidate if every |beta_i| stays
// within limit_i - margin - allowance all the way. It applies the candidate closest to the driver's
// request (bisection between the last accepted set-point and the request). Holding the last
// accepted set-point continues a trajectory already predicted safe, so in the nominal model it
// stays admissible: the envelope never has to jump. When nothing is admissible (the plant differs
// from the model: slip, a mis-measured trailer, a bump) it applies the safest candidate and limits
// the speed so that the vehicle stops before the predicted violation; standing still, nothing
// moves.
//
// Curvatures here are the driver's: g_s of AdasTransform, the leading unit's curvature as the
// driver sees it (forward: the tractor's w / v; reverse: the last trailer's, facing backwards,
// so its REP-103 curvature is -g_s).
#pragma once

#include <limits>
#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {

enum class Direction { kForward, kBackward };
const char* toString(Direction d);

/// One prediction of the closed loop with a set-point held.
struct Prediction {
  bool safe = false;     ///< settled, min_margin >= the clearance, steady state clear of the bound
  bool settled = false;  ///< reached the candidate's steady state within the horizon
  /// [rad] smallest (limit_i - margin - allowance) - |beta_i| over the prediction (negative: a
  /// violation).
  double min_margin = 0.0;
  /// [m] leading-unit travel to the first violation (+inf: none in the prediction).
  double violation_distance = std::numeric_limits<double>::infinity();
  double distance = 0.0;  ///< [m] leading-unit travel predicted
  double steady_margin =
      0.0;              ///< [rad] (limit_i - margin - allowance) - |beta_i| at the steady state
  int worst_hitch = 0;  ///< 1..N: the hitch of min_margin
  int steps = 0;        ///< prediction steps taken
};

/// The nominal closed loop, predicted in distance. Holds scratch buffers: predict() allocates
/// nothing. Not thread-safe (one per thread).
class ClosedLoopPredictor {
 public:
  explicit ClosedLoopPredictor(const VehicleConfig& vehicle);

  /// Predicts with the set-point `g` [1/m, driver's] held, from hitch angles `beta` and the
  /// tractor's current twist `tractor` (the actuator's state: what its motors deliver now), the
  /// leading unit's speed set-point being `speed` [m/s] (> 0). `clearance` [rad]: what min_margin
  /// must reach for `safe` (negative: a recovery from beyond the bound that must not go deeper);
  /// the steady state must be clear of the bound in any case. A violation is a margin below
  /// min(clearance, 0); with `stop_at_violation` the prediction ends at the first.
  Prediction predict(Direction d, double g, const double* beta, const Twist2D& tractor,
                     double speed, double clearance, bool stop_at_violation) const;

  /// Steady-state hitch angles [rad] for set-point g (driver's); false when there is none.
  bool steadyState(Direction d, double g, double* beta) const;
  /// [rad] smallest (limit_i - margin - allowance) - |beta_i| at the steady state of g (-inf:
  /// none).
  double steadyMargin(Direction d, double g) const;
  /// [rad] margin of the state now, with the stop reserve of the hitch rates the tractor's twist
  /// gives them (Prediction::min_margin at its start).
  double currentMargin(const double* beta, const Twist2D& tractor) const;

  const VehicleConfig& vehicle() const { return vehicle_; }
  std::size_t numTrailers() const { return n_; }
  /// [s] from a stop order to standstill assumed by the stop reserve (envelope.stop_time, or
  /// the motor time constant plus two control periods).
  double stopTime() const { return stop_time_; }

 private:
  void rates(const Twist2D& tractor, const double* beta, double* dbeta) const;

  VehicleConfig vehicle_;
  TrailerChain chain_;
  SetpointPropagator propagator_;
  std::size_t n_;
  std::vector<double> limits_;  // [rad] limit_i - margin
  mutable TractorActuator actuator_;
  double stop_time_;
  mutable std::vector<double> beta_, mid_, k1_, k2_, steady_;
};

/// What the governor decided in one cycle.
struct EnvelopeDecision {
  double applied = 0.0;  ///< [1/m] set-point to use (driver's)
  double lower = 0.0;    ///< [1/m] admissible interval now: [lower, upper] contains `applied`
  double upper = 0.0;
  bool active = false;      ///< the envelope, not the driver, sets the curvature (or the speed)
  bool safe = true;         ///< `applied` is predicted safe; false: recovering (speed limited)
  double min_margin = 0.0;  ///< [rad] predicted smallest margin above limit - margin of `applied`
  double predicted_distance = 0.0;  ///< [m] travel until `applied` settles, as predicted
  double speed_limit = std::numeric_limits<double>::infinity();  ///< [m/s] of the leading unit
  bool stop = false;    ///< no admissible set-point and the violation is within stopping reach
  int predictions = 0;  ///< predictions run this cycle
};

/// The reference governor. One per ADAS (holds the last accepted set-point). Not thread-safe.
class SafetyEnvelope {
 public:
  explicit SafetyEnvelope(const VehicleConfig& vehicle);

  /// Forgets the accepted set-point (a direction change, a stop): the next step searches anew.
  void reset();

  /// One cycle. `request`: the driver's set-point [1/m], clamped to +-g_m. `beta`: measured hitch
  /// angles [rad]. `tractor`: the tractor's current twist (what its motors deliver now).
  /// `speed`: the leading unit's speed [m/s] the prediction assumes (the fastest the pedal gives).
  const EnvelopeDecision& step(Direction d, double request, double g_m, const double* beta,
                               const Twist2D& tractor, double speed);

  const EnvelopeDecision& decision() const { return out_; }
  const ClosedLoopPredictor& predictor() const { return predictor_; }
  bool hasAccepted() const { return have_; }
  double accepted() const { return accepted_; }

 private:
  Prediction run(double g, double clearance, bool stop_at_violation);
  void refineBound(double* bound, double toward, double* step_size, int budget);

  ClosedLoopPredictor predictor_;
  EnvelopeConfig cfg_;
  // per-cycle inputs
  Direction dir_ = Direction::kForward;
  const double* beta_ = nullptr;
  Twist2D tractor_;
  double speed_ = 0.0, g_m_ = 0.0;
  // state
  bool have_ = false;
  Direction have_dir_ = Direction::kForward;
  double accepted_ = 0.0;
  double lower_ = 0.0, upper_ = 0.0, lower_step_ = 0.0, upper_step_ = 0.0;
  bool refine_upper_ = false;
  EnvelopeDecision out_;
};

}  // namespace auriga_trailers
