// Parameters of the simulator: stepping and pacing, sensor models, faults (config/sim/*.yaml).
// ROS-free. SI units inside; the YAML gives angles in degrees. One struct per component, checked
// by validateSimParams(), which the loader calls and a gtest calls directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim {

/// Stepping, pacing and command handling (section `simulation`).
struct SimulationParams {
  /// [s] fixed plant step. A sensor fires at the first step at or after its nominal time (no
  /// accumulated drift; jitter below one step); the DSP's control period must be a multiple.
  double step = 0.001;
  /// Simulated seconds per wall-clock second; 0 = as fast as possible (headless runs).
  double real_time_factor = 1.0;
  double clock_period = 0.001;               ///< [s] of simulated time between /clock messages
  std::uint64_t seed = 1;                    ///< seed of every random stream: same seed, same run
  double cmd_timeout = 0.2;                  ///< [s] a /cmd_vel older than this counts as zero
  double ground_truth_period = 0.01;         ///< [s] /ground_truth/* period
  double duration = 0.0;                     ///< [s] of simulated time before stopping; 0 = forever
  std::vector<double> initial_hitch_angles;  ///< [rad] beta_1..beta_N at start; empty = zeros
};

/// Track encoders and the DSP's odometry (section `odometry`).
struct OdometryParams {
  double period = 0.03;           ///< [s] the DSP computes odometry every 30 ms
  double tick_distance = 5.0e-4;  ///< [m] of track travel per encoder tick (quantisation)
  /// Std of each track's scale-factor error (calibration), drawn once per run. Dimensionless.
  double scale_error_std = 0.005;
  /// Std of the relative error of the track width the DSP assumes, drawn once. Dimensionless.
  double track_width_error_std = 0.01;
  double speed_noise_std = 0.005;  ///< [m/s] white noise on each measured track speed
  /// Standard deviations written into the message covariance (not used to make noise).
  double reported_v_std = 0.02;  ///< [m/s]
  double reported_w_std = 0.05;  ///< [rad/s]
  /// Pose covariance of dead reckoning, growing with the motion: std of x and y = this fraction
  /// of the distance travelled, std of yaw = reported_heading_drift of the angle turned.
  double reported_position_drift = 0.05;
  double reported_heading_drift = 0.1;
};

/// Draw-wire hitch-angle sensors (section `hitch_sensors`). The wire runs from a point on the
/// front unit (`front_arm` ahead of the hitch, `lateral` to the left) to a point on the trailer
/// (`rear_arm` behind the hitch, `lateral` to the left); its length is measured and inverted.
struct HitchSensorParams {
  double period = 0.01;            ///< [s] /hitch_angles period
  double front_arm = 0.15;         ///< [m]
  double rear_arm = 0.15;          ///< [m]
  double lateral = 0.15;           ///< [m] > 0
  double length_noise_std = 2e-4;  ///< [m] white noise on the wire length
  double resolution = 1e-4;        ///< [m] wire-length quantisation
};

/// SICK LMS 200 at the tractor's front (section `laser`).
struct LaserParams {
  double mount_forward = 0.0;                     ///< [m] ahead of the tractor body's front face
  double mount_height = 0.35;                     ///< [m] beam plane above the ground
  double resolution = 0.5 * auriga_common::kDeg;  ///< [rad] 0.5 or 1 deg
  double rate = 37.5;                             ///< [Hz] <= 75 (1 deg), 37.5 (0.5)
  double range_min = 0.05;                        ///< [m] closer: -inf (REP-117)
  double range_max = 80.0;                        ///< [m] nothing hit: +inf
  double range_noise_std = 0.01;                  ///< [m]
  double range_resolution = 0.01;                 ///< [m] quantisation (cm mode)
  double invalid_probability = 5e-4;              ///< per beam: an erroneous return, reported NaN
  bool see_vehicle = true;                        ///< the trailers' bodies are obstacles too
  std::size_t beams() const;                      ///< 181 or 361 (180 deg field of view)
};

/// A PTZ camera (sections `front_camera`, `rear_camera`). Mount pose of the PTZ base in the
/// unit's frame (tractor for the front, last trailer for the rear), then pan (about z, left
/// positive) and tilt (about the new y, down positive) of the head, and an optical zoom factor
/// that multiplies the focal length (tan(hfov_eff / 2) = tan(hfov / 2) / zoom). Same model as the
/// renderer (camera_renderer.h); commands outside the limits are refused, never clamped.
struct CameraParams {
  bool enabled = true;
  double x = 0.0, y = 0.0, z = 1.0;        ///< [m] PTZ base in the unit's frame
  double yaw = 0.0;                        ///< [rad] base orientation (pi: looking backwards)
  double pan = 0.0;                        ///< [rad] initial pan
  double tilt = 0.0;                       ///< [rad] initial tilt, positive down
  double zoom = 1.0;                       ///< initial zoom factor, >= 1
  double hfov = 1.0;                       ///< [rad] horizontal field of view at zoom 1
  double pan_limit = 3.0;                  ///< [rad] |pan| allowed by the PTZ head
  double tilt_min = -0.5, tilt_max = 1.5;  ///< [rad]
  double zoom_max = 10.0;                  ///< zoom range [1, zoom_max]
  int width = 640, height = 480;           ///< [px]
  double rate = 12.0;                      ///< [Hz] 10-15 Hz like the IP cameras
};

/// Mount of a hitch camera on the unit in front of the hitch, relative to that hitch point.
struct HitchCameraMount {
  double ahead = 0.35;                ///< [m] ahead of the hitch point, along the carrying unit's x
  double y = 0.0;                     ///< [m] left of the unit's centre line
  double z = 0.55;                    ///< [m] above the ground
  double pitch = 0.4363323129985824;  ///< [rad] down from the horizontal (25 deg)
};

/// The hitch cameras (section `hitch_cameras`): camera k (1..N, topics hitch_camera_k/...) is fixed
/// on unit k-1 (the tractor for k = 1) looking backwards at trailer k's front and its marker (the
/// vehicle file's trailers[k-1].marker). Same renderer and camera model as the PTZ cameras, fixed
/// head, rendered only while someone subscribes.
struct HitchCameraParams {
  bool enabled = true;
  double rate = 15.0;                ///< [Hz]
  int width = 640, height = 480;     ///< [px]
  double hfov = 1.7453292519943295;  ///< [rad] horizontal field of view (100 deg)
  HitchCameraMount tractor;          ///< camera of hitch 1, on the tractor
  HitchCameraMount trailer{0.30, 0.0, 0.62, 0.3490658503988659};  ///< hitches 2..N, on trailers
  const HitchCameraMount& mount(std::size_t hitch) const { return hitch == 1 ? tractor : trailer; }
};

enum class HitchFaultMode { kStuck, kNan, kOutOfRange };

/// A hitch sensor that fails from `start` on: stuck at its last value, NaN, or reading `value`
/// (out of range: a broken wire reads beyond the sensor's span).
struct HitchFault {
  std::size_t hitch = 1;  ///< 1..N
  HitchFaultMode mode = HitchFaultMode::kStuck;
  double start = 0.0;  ///< [s] of simulated time
  double value = 0.0;  ///< [rad] reading of kOutOfRange
};

/// A sensor silent from `start` for `duration` (a cable, a driver crash): no message at all.
struct SensorOutage {
  enum class Sensor { kOdom, kHitch, kScan, kCameras } sensor = Sensor::kScan;
  double start = 0.0;     ///< [s] of simulated time
  double duration = 0.0;  ///< [s]
  bool covers(double t) const { return t >= start && t < start + duration; }
};

/// Faults for the reliability tests (section `faults`).
struct FaultParams {
  double noise_scale = 1.0;  ///< multiplies every sensor noise std (0 = noise-free sensors)
  /// Probability that one message is lost, per topic family.
  double dropout_odom = 0.0, dropout_hitch = 0.0, dropout_scan = 0.0, dropout_camera = 0.0;
  std::vector<HitchFault> hitch;
  std::vector<SensorOutage> outages;
  /// True when `s` has an outage at time t.
  bool silent(SensorOutage::Sensor s, double t) const {
    for (const auto& o : outages)
      if (o.sensor == s && o.covers(t)) return true;
    return false;
  }
};

/// The faults injected at simulated time `t` [s], one short text each: "noise x2", "dropout scan
/// 10 %", "hitch 2 stuck since 10 s", "scan outage 6-8 s". Empty when none is (noise_scale 1 is
/// the nominal noise, not a fault).
std::vector<std::string> activeFaults(const FaultParams& faults, double t);

/// One perturbation of the true plant: fixed (min == max) or drawn uniformly in [min, max] once
/// per run from the seed (YAML: a number, or {min: a, max: b}).
struct PerturbationValue {
  double min = 0.0;
  double max = 0.0;
  bool fixed() const { return min == max; }
};

/// How the true train differs from its vehicle file (section `plant.perturbation`): what a
/// mis-measured trailer, a worn motor or a mis-mounted hitch sensor does to a run. Every per-hitch
/// field holds one value for every hitch, or one per hitch i = 1..N (YAML: a list).
struct PlantPerturbation {
  std::vector<PerturbationValue> length_scale{{1.0, 1.0}};   ///< factor on L_i
  std::vector<PerturbationValue> length_offset{{0.0, 0.0}};  ///< [m] added to L_i after the scale
  /// Factor on the hitch offset in front of trailer i, Lh_{i-1}, when it is off-axle (an on-axle
  /// hitch stays on-axle: the pin is over the axle).
  std::vector<PerturbationValue> hitch_offset_scale{{1.0, 1.0}};
  std::vector<PerturbationValue> hitch_offset_offset{{0.0, 0.0}};  ///< [m] added, off-axle only
  PerturbationValue motor_time_constant_factor{1.0, 1.0};  ///< factor on the tractor's motor lag
  /// [rad] bias of hitch sensor i: it measures beta_i + bias_i (a sensor mounted rotated).
  std::vector<PerturbationValue> hitch_sensor_bias{{0.0, 0.0}};

  /// The entry for hitch i (1..N) of a per-hitch field.
  static const PerturbationValue& of(const std::vector<PerturbationValue>& field, std::size_t i) {
    return field.size() == 1 ? field[0] : field.at(i - 1);
  }
};

/// The true plant (section `plant`).
struct PlantParams {
  PlantPerturbation perturbation;
};

struct SimParams {
  SimulationParams simulation;
  OdometryParams odometry;
  HitchSensorParams hitch_sensors;
  LaserParams laser;
  CameraParams front_camera;
  CameraParams rear_camera;
  HitchCameraParams hitch_cameras;
  FaultParams faults;
  PlantParams plant;
};

/// Defaults of the cameras (front on the tractor's top looking ahead, rear overhead on the last
/// trailer looking back and down with part of the trailer in view) for a given vehicle.
void defaultCameraMounts(const VehicleConfig& vehicle, SimParams& params);

/// Parses config/sim YAML text. Missing keys keep their defaults (cameras: defaultCameraMounts);
/// unknown keys and out-of-range values throw ConfigError. Calls validateSimParams.
SimParams parseSimParams(const std::string& yaml_text, const VehicleConfig& vehicle,
                         const std::string& source = "<sim>");
SimParams loadSimParams(const std::string& path, const VehicleConfig& vehicle);

/// Cross-checks that need the vehicle and the whole set: periods are multiples of the step, the
/// DSP's control period is a multiple of the step, hitch-sensor geometry invertible over each
/// hitch's range (plus the largest sensor bias), faults name existing hitches, laser rate allowed
/// at its resolution, every perturbation of the plant leaves a valid vehicle at both ends of its
/// range... `vehicle` is the plant's file (the true train before its perturbation).
/// Throws ConfigError naming the parameter, its value and the allowed range.
void validateSimParams(const SimParams& params, const VehicleConfig& vehicle,
                       const std::string& source = "<sim>");

/// Number of plant steps in `period` (period must be a multiple of step within 1e-9 s).
std::size_t stepsIn(double period, double step);

}  // namespace sim
}  // namespace auriga_trailers
