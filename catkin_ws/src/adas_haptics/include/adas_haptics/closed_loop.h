// The whole assisted vehicle in one process, ROS-free, for tests and validation campaigns:
//   driver model -> simulated haptic wheel (rendering the ADAS's end stops) -> AdasTransform of
//   the vehicle the ADAS *believes* -> sim::Plant of the *true* vehicle (its own lengths, hitch
//   offsets and motor lag; slip of the terrain under the tractor; mechanical stops at the hitch
//   limits) -> hitch sensors (bias, noise) and track odometry -> back to the ADAS.
// Everything is stepped at 1 ms of simulated time: the plant and the wheel every step, the ADAS
// and the driver every control period (10 ms), the hitch sensors every 10 ms, the odometry every
// 30 ms, as the lockstep simulation does through ROS.
#pragma once

#include <auriga_trailers/sim/world.h>
#include <auriga_trailers/vehicle_config.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "adas_haptics/adas_core.h"
#include "adas_haptics/wheel_model.h"

namespace adas_haptics {

/// A driver who tries to break the envelope: holds the pedal down and swings the wheel as fast as
/// it turns (bang-bang torque), from lock to lock and to random angles, with random holds.
struct AggressiveDriverParams {
  std::uint64_t seed = 1;
  int lever = -1;           ///< +1 forward, -1 reverse
  double max_torque = 0.6;  ///< [N m] (the paper's wheel then turns at well over 600 deg/s)
  double arm_stiffness = 20.0;  ///< [N m/rad] towards the wanted angle (saturates at max_torque)
  double hold_min = 0.3;        ///< [s] shortest hold of a wanted angle
  double hold_max = 8.0;        ///< [s] longest
  double lock_probability = 0.7;   ///< a hold aims past a lock (pushing into the end stop)
  double pedal_full_probability = 0.8;  ///< a hold has the pedal fully down; else a random pedal
  double start_delay = 0.5;  ///< [s] pedal up at the start (the ADAS waits for a release)
};

class AggressiveDriver {
 public:
  /// `theta_m` [rad]: the wheel's outer bound (the driver aims past it to push into the stops).
  AggressiveDriver(const AggressiveDriverParams& p, double theta_m);
  /// Torque on the wheel [N m], pedal, lever at time `now` [s].
  void step(double now, double wheel_angle, double wheel_rate, double* torque, double* pedal,
            int* lever);
  double wanted() const { return wanted_; }

 private:
  AggressiveDriverParams p_;
  double theta_m_;
  std::mt19937_64 rng_;
  double next_change_ = -1.0, wanted_ = 0.0, pedal_ = 1.0;
};

/// A plant that differs from the model: the true vehicle from the believed one.
struct PlantMismatch {
  std::vector<double> length_scale;  ///< L_i true / believed, per trailer (empty: 1)
  std::vector<double> offset_scale;  ///< Lh_i true / believed, units 0..N-1 (empty: 1)
  double motor_lag_scale = 1.0;      ///< motor time constant true / believed
};
auriga_trailers::VehicleConfig trueVehicle(const auriga_trailers::VehicleConfig& believed,
                                           const PlantMismatch& m);
/// Draws a mismatch: every length and hitch offset scaled by U(1 - rel, 1 + rel), the motor lag
/// by exp(U(ln lag_lo, ln lag_hi)).
PlantMismatch randomMismatch(std::size_t trailers, double rel, double lag_lo, double lag_hi,
                             std::mt19937_64& rng);

struct ClosedLoopSetup {
  auriga_trailers::VehicleConfig believed;  ///< what the ADAS is given
  auriga_trailers::VehicleConfig truth;     ///< what the plant is
  AdasParams adas;
  WheelFeel wheel;
  auriga_trailers::sim::TerrainType terrain;  ///< everywhere (slip under the tractor)
  std::vector<double> hitch_bias;             ///< [rad] added to each reading (empty: none)
  double hitch_noise = 0.0;                   ///< [rad] std of white noise on each reading
  AggressiveDriverParams driver;
  double duration = 60.0;  ///< [s]
  std::uint64_t seed = 1;  ///< terrain and sensor noise
};

struct ClosedLoopResult {
  std::vector<double> peak_beta;   ///< [rad] largest true |beta_i|
  std::vector<double> min_margin;  ///< [rad] smallest true limit_i - |beta_i|
  double worst_margin = 0.0;       ///< [rad] smallest of min_margin
  int worst_hitch = 0;             ///< 1..N
  double worst_time = 0.0;         ///< [s] when
  std::uint64_t contacts = 0;      ///< plant steps with a hitch at its mechanical stop
  int envelope_stop_cycles = 0;    ///< ADAS cycles in ENVELOPE_STOP
  int recovering_cycles = 0;       ///< ADAS cycles with no admissible set-point
  int hitch_limit_stops = 0;       ///< times the ADAS entered HITCH_AT_LIMIT
  int other_stop_cycles = 0;       ///< cycles stopped for another reason (after the start)
  int active_cycles = 0;           ///< cycles in which the envelope set the curvature
  int cycles = 0;
  int max_predictions = 0;         ///< most envelope predictions in one cycle
  double distance = 0.0;           ///< [m] travelled by the leading unit
  double final_curvature_gain = 1.0;
  std::string last_stop_detail;
};

/// Runs one drive. Throws ConfigError if the setup is invalid (e.g. no usable limit).
ClosedLoopResult runClosedLoop(const ClosedLoopSetup& setup);

}  // namespace adas_haptics
