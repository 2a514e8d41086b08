// Sensor models of the simulated Auriga-alpha: track-encoder odometry, draw-wire hitch sensors
// and the SICK LMS 200. ROS-free; each model owns its random stream (same seed, same run).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/sim/ray_caster.h"
#include "auriga_trailers/sim/sim_params.h"

namespace auriga_trailers {
namespace sim {

/// Odometry as the DSP computes it from the track encoders: per-track scale errors and a track
/// width error drawn once, white speed noise, tick quantisation, exact-arc integration every
/// period. It knows nothing of slip, so it drifts from the truth as real odometry does.
class OdometrySensor {
 public:
  struct Reading {
    double time = 0.0;      ///< [s]
    Pose2D pose;            ///< in `odom` (identity at start)
    Twist2D twist;          ///< in base_link, averaged over the last period
    double distance = 0.0;  ///< [m] travelled since the start (sum of |ds|), for the covariance
    double rotation = 0.0;  ///< [rad] turned since the start (sum of |dtheta|)
  };

  OdometrySensor(const OdometryParams& params, double track_width, double noise_scale,
                 std::uint64_t seed);
  /// Accumulates the true track speeds [m/s] over dt [s] (called every plant step).
  void integrate(double left, double right, double dt);
  /// Integrates the ticks counted since the last call into the pose (called every period).
  Reading sample(double time);
  double assumedTrackWidth() const { return width_; }  ///< [m] what the DSP believes
  double leftScale() const { return scale_l_; }
  double rightScale() const { return scale_r_; }

 private:
  OdometryParams p_;
  double noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
  double width_, scale_l_, scale_r_;
  double dist_l_ = 0.0, dist_r_ = 0.0;      // [m] encoder travel, continuous
  std::int64_t ticks_l_ = 0, ticks_r_ = 0;  // consumed ticks
  double last_time_ = 0.0;
  double distance_ = 0.0, rotation_ = 0.0;
  Pose2D pose_;
};

/// Draw-wire hitch sensor geometry: wire length as a function of the hitch angle and inverse.
/// l^2(beta) = C + 2K cos(beta) - 2M sin(beta) with C = f^2 + r^2 + 2e^2, K = f r - e^2,
/// M = e (f + r) (f: front arm, r: rear arm, e: lateral offset); it is monotonic for beta + phi in
/// [0, pi], phi = atan2(M, K).
class DrawWire {
 public:
  explicit DrawWire(const HitchSensorParams& p);
  double length(double beta) const;  ///< [m]
  /// [rad]; NaN when `length` is outside the sensor's geometric range.
  double angle(double length) const;
  double minAngle() const { return -phi_; }        ///< [rad] of the monotonic range
  double maxAngle() const { return M_PI - phi_; }  ///< [rad]

 private:
  double c_, a_, phi_;  // l^2 = c + 2 a cos(beta + phi)
};

/// The hitch sensors of all hitches, with noise, quantisation and faults.
class HitchSensors {
 public:
  HitchSensors(const HitchSensorParams& params, const FaultParams& faults, std::size_t hitches,
               std::uint64_t seed);
  /// Measured beta_1..beta_N [rad] at `time` from the true ones; NaN for a failed sensor.
  void measure(const std::vector<double>& beta, double time, std::vector<double>& out);

 private:
  HitchSensorParams p_;
  FaultParams faults_;
  DrawWire wire_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
  std::vector<double> last_;
};

/// SICK LMS 200: 180 deg in front of the `laser` frame, 181 or 361 beams, ranges with Gaussian
/// noise and quantisation; REP-117 special values: +inf nothing within range_max, -inf closer
/// than range_min, NaN an erroneous return (invalid_probability).
class Lms200 {
 public:
  Lms200(const LaserParams& params, double noise_scale, std::uint64_t seed);
  const Fan& fan() const { return fan_; }
  /// Pose of the `laser` frame in the world for a tractor pose (mount on the body's front).
  Pose2D laserPose(const Pose2D& tractor, const BodyBox& body) const;
  /// One scan: casts against `caster` and `dynamic` (world frame), fills `ranges` (fan().beams).
  void scan(const RayCaster& caster, const Pose2D& laser, const std::vector<Segment>& dynamic,
            std::vector<float>& ranges);

 private:
  LaserParams p_;
  double noise_;
  Fan fan_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
  std::uniform_real_distribution<double> u_{0.0, 1.0};
  std::vector<double> exact_;
};

}  // namespace sim
}  // namespace auriga_trailers
