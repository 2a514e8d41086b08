// The vehicle plant: the tractor's motor controller (DSP speed loop, first-order motors, track
// saturation) from the kinematics core, slip of the tracks and hitch-angle disturbances from the
// terrain under each unit, and the exact trailer kinematics of the core. ROS-free.
//
// Model, per fixed step dt (SimulationParams::step):
//  * every control_period (10 ms on the Auriga's DSP) the controller samples the command and
//    TractorActuator advances by one control period (saturation keeping the curvature, first-order
//    tracks); the delivered track speeds are held until the next period;
//  * terrain under the tractor's axle: true v = v_tracks (1 - s_long - n_long),
//    true w = w_tracks (1 - s_yaw - n_yaw), with mean slips of the terrain and n_* zero-mean
//    Gauss-Markov processes of std slip_noise (a skid-steer's yaw slip is what makes its odometry
//    drift);
//  * ChainIntegrator (RK4) integrates the tractor pose and the hitch angles under the true twist;
//  * terrain under each trailer's axle adds d_i |v_i| dt to beta_i, d_i Gauss-Markov of std
//    hitch_disturbance (bumps of irregular soil);
//  * a hitch angle that reaches its limit stays at it (the mechanical stop) and counts a contact.
// The plant's vehicle is the true train: its file may differ from the one the ADAS believes, and
// `plant.perturbation` (sim_params.h) changes it further per run (perturbedVehicle below).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim {

/// First-order Gauss-Markov process of unit variance (exact discretisation).
class GaussMarkov {
 public:
  double value() const { return x_; }
  void step(double dt, double tau, std::mt19937_64& rng);
  void reset(double x = 0.0) { x_ = x; }

 private:
  double x_ = 0.0;
  std::normal_distribution<double> n_{0.0, 1.0};
};

/// The perturbation of one run, drawn from its seed: every per-hitch vector has one entry per
/// hitch i = 1..N (index i - 1).
struct DrawnPerturbation {
  std::vector<double> length_scale, length_offset;              ///< L_i -> L_i * scale + offset
  std::vector<double> hitch_offset_scale, hitch_offset_offset;  ///< off-axle Lh_{i-1} likewise
  double motor_time_constant_factor = 1.0;
  std::vector<double> hitch_sensor_bias;  ///< [rad]
};

/// Draws every value of `p` for `hitches` hitches, uniformly in its range (a fixed value is its
/// own draw). Each value takes one draw from the stream whatever its range, in a fixed order, so
/// that making one field random does not change the others.
DrawnPerturbation drawPerturbation(const PlantPerturbation& p, std::size_t hitches,
                                   std::uint64_t seed);

/// The true train: `plant` with the drawn lengths, off-axle hitch offsets and motor time constant
/// (bodies, limits and everything else as in its file). Validated like a loaded vehicle; throws
/// ConfigError when a value leaves the loader's ranges (validateSimParams checks the ranges'
/// ends first).
VehicleConfig perturbedVehicle(const VehicleConfig& plant, const DrawnPerturbation& d);

/// One line for logs: "L x1.012 +0 m, ... " per hitch; "none" when the identity.
std::string describe(const DrawnPerturbation& d);

class Plant {
 public:
  /// `world` must outlive the plant. `seed` seeds the terrain's random streams.
  Plant(const VehicleConfig& vehicle, const World& world, std::uint64_t seed);

  /// Puts the vehicle at `tractor` (world frame) with hitch angles `beta` [rad] (empty = 0), at
  /// rest, at time 0.
  void reset(const Pose2D& tractor, const std::vector<double>& beta = {});

  /// Advances by dt [s] with the controller's command `command` (tractor v [m/s], w [rad/s]);
  /// the controller samples it at its own period.
  void step(const Twist2D& command, double dt);

  double time() const { return time_; }                           ///< [s]
  const ChainState& state() const { return state_; }              ///< tractor pose in world
  const std::vector<Pose2D>& poses() const { return poses_; }     ///< units 0..N, world frame
  const std::vector<Twist2D>& twists() const { return twists_; }  ///< units 0..N, own frame
  /// Delivered track speeds (what the encoders turn with) [m/s]; for Ackermann, the rear wheels.
  double leftTrack() const { return left_; }
  double rightTrack() const { return right_; }
  /// Number of steps during which some hitch sat at its mechanical stop.
  std::uint64_t hitchContacts() const { return contacts_; }
  const TrailerChain& chain() const { return chain_; }
  const VehicleConfig& vehicle() const { return vehicle_; }

 private:
  void updateKinematics();

  VehicleConfig vehicle_;
  const World* world_;
  TrailerChain chain_;
  ChainIntegrator integrator_;
  TractorActuator actuator_;
  ChainState state_;
  std::vector<Pose2D> poses_;
  std::vector<Twist2D> twists_;
  Twist2D delivered_;  // actuator output held between control periods
  double left_ = 0.0, right_ = 0.0;
  double time_ = 0.0;
  double next_control_ = 0.0;
  std::uint64_t contacts_ = 0;
  std::mt19937_64 rng_;
  GaussMarkov slip_long_, slip_yaw_;
  std::vector<GaussMarkov> hitch_noise_;
};

}  // namespace sim
}  // namespace auriga_trailers
