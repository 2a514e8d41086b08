// Kinematics of a tractor with N passive single-axle trailers, any mix of on- and off-axle hitches.
// ROS-free. Conventions of ../shared/reference/kinematics.md: REP-103 body frames (x forward,
// y left), unit 0 = tractor, units 1..N = trailers, beta_i = theta_{i-1} - theta_i, and every
// twist is that of the unit's axle midpoint in its own body frame (v < 0 when moving backwards).
#pragma once

#include <auriga_common/geometry.h>

#include <cstddef>
#include <vector>

#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {

/// Linear and angular speed of one unit's axle midpoint.
struct Twist2D {
  double v = 0.0;  ///< [m/s] along the unit's x axis
  double w = 0.0;  ///< [rad/s] yaw rate, positive counter-clockwise
};

/// Pose of a unit's axle midpoint: x, y [m], heading theta [rad] (auriga_common/geometry.h).
using Pose2D = auriga_common::Pose2D;

/// Steady state of the whole chain turning about one centre.
struct SteadyState {
  bool exists = false;        ///< false when some R_i^2 would be negative
  std::vector<double> radii;  ///< [m] R_0..R_N of the axle midpoints
  std::vector<double> beta;   ///< [rad] beta_1..beta_N (index 0 is hitch 1)
};

/// Geometry of the chain: L_i (i = 1..N) and Lh_i (i = 0..N). Immutable, cheap to copy.
class TrailerChain {
 public:
  explicit TrailerChain(const VehicleConfig& config);
  /// `lengths` = L_1..L_N, `hitch_offsets` = Lh_0..Lh_{N-1} (Lh_N does not affect the chain).
  TrailerChain(std::vector<double> lengths, std::vector<double> hitch_offsets);

  std::size_t numTrailers() const { return lengths_.size(); }
  std::size_t numUnits() const { return lengths_.size() + 1; }
  double length(std::size_t i) const { return lengths_[i - 1]; }         ///< L_i, i = 1..N
  double hitchOffset(std::size_t unit) const { return offsets_[unit]; }  ///< Lh_unit, 0..N-1
  bool onAxle(std::size_t i) const { return offsets_[i - 1] == 0.0; }    ///< hitch i on-axle

  /// Physical chain, one hitch: twist of unit i from unit i-1's twist and beta_i.
  static Twist2D nextUnit(const Twist2D& prev, double beta, double length, double prev_offset);

  /// Twists of every unit (`units` has numUnits() entries) from the tractor's twist and the hitch
  /// angles (`beta` has numTrailers() entries). Allocation-free.
  void propagate(const Twist2D& tractor, const double* beta, Twist2D* units) const;

  /// dbeta_i/dt for every hitch. Allocation-free.
  void hitchRates(const Twist2D& tractor, const double* beta, double* beta_dot) const;

  /// Axle-midpoint poses of every unit from the tractor pose and the hitch angles.
  void poses(const Pose2D& tractor, const double* beta, Pose2D* units) const;

  /// Position of the hitch behind `unit` (0..N-1), in the world, given that unit's pose.
  Pose2D hitchPoint(const Pose2D& unit_pose, std::size_t unit) const;

  /// Steady state for a tractor curvature g0 [1/m] (forward study, from the tractor backwards).
  SteadyState steadyStateFromTractor(double g0) const;
  /// Steady state for a last-trailer curvature gN [1/m] (backward study, towards the tractor).
  SteadyState steadyStateFromLast(double gN) const;
  /// The last trailer's curvature gN [1/m] of the steady state whose last hitch angle is
  /// `beta_n` [rad]: in a steady state it depends on that angle alone (and L_N, Lh_{N-1}), the
  /// inverse of steadyStateFromLast(gN).beta[N-1]. NaN when no steady state has that angle.
  double lastCurvatureAtSteadyState(double beta_n) const;

 private:
  std::vector<double> lengths_;  // L_1..L_N
  std::vector<double> offsets_;  // Lh_0..Lh_{N-1}
};

/// Virtual-tractor set-point propagation (paper section 2.2): from a set-point of the last trailer
/// to the tractor's twist, hitch by hitch, using the measured hitch angles.
///
/// Off-axle hitches (Lh_{i-1} != 0) are inverted exactly. Through an on-axle hitch the trailer's
/// yaw rate does not depend on w_{i-1}, so its curvature g_i is reached by steering the hitch angle
/// towards beta_ref = atan(L_i g_i) with the proportional law
///     w_{i-1} = w_i + (k / L_i) |v_{i-1}| (beta_ref - beta_i) + d(beta_ref)/dt,
///     v_{i-1} = v_i cos b + L_i w_i sin b.
/// Linearised, the hitch error decays as exp(-(k -+ cos(beta)) s / L_i) over the distance s
/// travelled (minus sign when pushing), so k > 1 makes the pushed hitch converge and k = 2 gives
/// a decay length of at most L_i whatever the speed.
///
/// The feed-forward d(beta_ref)/dt: beta_ref of an on-axle hitch depends on the hitch angles behind
/// it (through the set-points propagated from the last trailer), which move. Without this term each
/// on-axle loop chases a moving reference with a lag, and loops in cascade (an on-axle hitch at the
/// tractor with hitches behind it, two on-axle hitches) interact: linearised, two on-axle hitches
/// pushed need k_1 > 1 + L_1 / L_2 instead of k > 1, and trains with an on-axle hitch at the
/// tractor and an off-axle one behind jackknife at any k (test_kinematics). With the term, each
/// hitch error decays by its own law whatever the others do (the error dynamics are triangular).
/// The rate is the chain rule over the hitch angles behind, with the hitch rates that the tractor's
/// *current* twist gives them (TrailerChain::hitchRates of the measured angles), not those the
/// set-point would give: those differ exactly by the errors being corrected. The set-point's own
/// rate is not fed forward (it is held over a control cycle), nor the rates of the feed-forward
/// terms (second order).
///
/// Runs on the vehicle every control cycle: no allocation, no exceptions, O(N). Not safe to call
/// concurrently on one object (a scratch buffer of hitch rates).
class SetpointPropagator {
 public:
  SetpointPropagator(const TrailerChain& chain, double on_axle_gain);

  /// `last`: set-point of unit N (its own frame, v < 0 when reversing). `beta`: measured hitch
  /// angles beta_1..beta_N. `tractor`: the tractor's twist now (what its motors deliver, e.g. the
  /// last command through TractorActuator), for the feed-forward. `units`, when non-null, receives
  /// the set-points of units 0..N. Returns the tractor's twist.
  Twist2D propagate(const Twist2D& last, const double* beta, const Twist2D& tractor,
                    Twist2D* units = nullptr) const;

  /// The same with the hitch rates given (`rates`: dbeta_i/dt of the measured angles under the
  /// tractor's current twist, as TrailerChain::hitchRates computes them).
  Twist2D propagateWithRates(const Twist2D& last, const double* beta, const double* rates,
                             Twist2D* units = nullptr) const;

  /// The proportional law alone, without the feed-forward (the former law, kept for comparison:
  /// it fails on the trains named above).
  Twist2D propagate(const Twist2D& last, const double* beta, Twist2D* units = nullptr) const;

  /// One hitch, proportional law without feed-forward: set-point of unit i-1 from unit i's, with
  /// gain k (ignored off-axle).
  static Twist2D previousUnit(const Twist2D& unit, double beta, double length, double prev_offset,
                              double on_axle_gain);

  double onAxleGain() const { return gain_; }
  const TrailerChain& chain() const { return chain_; }

 private:
  TrailerChain chain_;
  double gain_;
  mutable std::vector<double> rates_;  // [rad/s] scratch: hitch rates of the tractor's twist
};

/// State of the whole combination for integration: tractor pose and hitch angles.
struct ChainState {
  Pose2D tractor;
  std::vector<double> beta;  ///< [rad] beta_1..beta_N
};

/// Integrates ChainState under a tractor twist held constant over a step (classic RK4).
/// Holds its own scratch buffers: step() allocates nothing. Not thread-safe.
class ChainIntegrator {
 public:
  explicit ChainIntegrator(const TrailerChain& chain);
  void step(ChainState& state, const Twist2D& tractor, double dt);
  const TrailerChain& chain() const { return chain_; }

 private:
  void derivative(const double* x, const Twist2D& tractor, double* dx) const;
  TrailerChain chain_;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  mutable std::vector<Twist2D> units_;
};

/// First-order actuator of the tractor, as its motor controller delivers it: the commanded twist
/// is saturated by scaling v and w together (curvature kept) so that no track exceeds its speed,
/// the Ackermann curvature is bounded by its mechanism, and each track (differential) or the
/// speed and curvature (Ackermann) follow with the motor time constant.
class TractorActuator {
 public:
  explicit TractorActuator(const TractorConfig& config);
  /// Saturation applied to a command, without dynamics.
  Twist2D saturate(const Twist2D& command) const;
  /// Advances the actuator by dt towards `command` and returns the delivered twist.
  Twist2D step(const Twist2D& command, double dt);
  Twist2D output() const;
  void reset(const Twist2D& twist = {});

 private:
  TractorConfig config_;
  double left_ = 0.0, right_ = 0.0;  // [m/s] differential track speeds
  double v_ = 0.0, g_ = 0.0;         // [m/s], [1/m] Ackermann speed and curvature
};

}  // namespace auriga_trailers
