// One randomised drive of the validation campaign, in-process and ROS-free: the simulator core
// (plant with the world's terrain slip and the run's plant mismatch, sensors with their noise),
// the simulated haptic wheel, a simulated driver and the ADAS core, stepped together at the
// simulator's fixed step. The same classes the nodelets run (sim::Simulation, SimulatedWheel,
// SimDriver, AdasTransform), wired as sim_drive.launch wires them:
//   every plant step (1 ms):      the wheel integrates the driver's torque; the plant and its
//                                 sensors advance (hitch angles at 100 Hz, odometry at 33 Hz)
//   every control period (10 ms): the driver acts on what it sees (the leading unit's true pose,
//                                 the wheel, the ADAS's g_m); the ADAS reads the wheel and the
//                                 latest hitch angles and commands the tractor
// with no transport delay (a ROS run adds up to a cycle). The outcome is judged on the plant's
// true hitch angles: a hitch at its mechanical limit ends the drive (`hitch_limit`: a jackknife in
// reverse, an inter-unit collision forward). Lane drives are refereed by ExperimentMonitor.
//
// A drive is one JSON object (one line of campaign_drive's input, see docs/campaign.md); the
// result is one JSON object too. Same spec, same result (the CPU time aside).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace auriga_bringup {
namespace campaign {

struct DriveSpec {
  std::string id;  ///< echoed in the result
  std::uint64_t seed = 1;
  std::string vehicle_file, vehicle_yaml;  ///< the vehicle the ADAS believes (file or YAML text)
  std::string plant_file, plant_yaml;      ///< the true train's file; empty: the believed one
  std::string world_file, world_yaml;
  std::string sim_file;  ///< simulator parameters (plant.perturbation: the mismatch ranges)
  bool mismatch = true;  ///< false: the sim file's plant.perturbation is ignored
  std::string adas_file, wheel_file, driver_file;
  std::string driver = "sim";  ///< a SimDriver mode (driver_model.h)
  /// Overrides of driver.yaml keys (same names and units, e.g. noise_deg, reaction_delay).
  std::map<std::string, double> driver_params;
  int direction = -1;         ///< +1 forward, -1 reverse
  bool assist = true;         ///< false: unaided (the wheel steers the tractor)
  double duration = 60.0;     ///< [s] of simulated time at most
  std::size_t lane = 0;       ///< lane-following drivers: lane index in the world
  double trace_period = 0.0;  ///< [s] > 0: the result carries traces sampled at this period
};

/// Parses one JSON object (yaml-cpp reads JSON). Throws auriga_trailers::ConfigError naming the
/// key on an unknown key or a bad value.
DriveSpec parseDriveSpec(const std::string& json);

struct DriveResult {
  std::string id;
  std::uint64_t seed = 0;
  bool ok = false;      ///< false: the drive could not be set up (`error` says why)
  std::string error;    ///< ConfigError text when not ok
  std::string outcome;  ///< completed | hitch_limit | left_lane | safety_stop | timeout | no_limit
  std::string detail;
  std::string vehicle;  ///< believed vehicle's name
  std::size_t trailers = 0;
  std::string tractor;        ///< differential | ackermann
  std::vector<bool> on_axle;  ///< per hitch
  std::string driver;
  int direction = -1;
  bool assist = true;
  double g_m = 0.0;       ///< [1/m] the ADAS's curvature limit of this direction
  double sim_time = 0.0;  ///< [s] simulated
  std::uint64_t steps = 0;
  std::vector<double> limit_deg;            ///< per hitch
  std::vector<double> min_margin_deg;       ///< per hitch: limit - max |true beta|
  std::vector<double> min_margin_meas_deg;  ///< per hitch: limit - max |measured beta|
  double time_to_violation = -1.0;  ///< [s] first time a true hitch reached its limit (-1: never)
  int violation_hitch = 0;          ///< 1..N (0: none)
  double distance = 0.0;            ///< [m] travelled by the leading unit
  double max_tractor_curvature = 0.0;  ///< [1/m] largest |w/v| of the true tractor while moving
  double max_wheel_rate_deg_s = 0.0;   ///< [deg/s] fastest wheel swing
  double time_at_wheel_limit = 0.0;    ///< [s] the wheel against its stop
  /// [s] moving with a set-point other than the driver's (g_s off the wheel's linear map or v_s
  /// below the pedal's speed): the time the ADAS, not the driver, was steering.
  double time_envelope = 0.0;
  double time_saturated = 0.0;              ///< [s] track-speed saturation scaling the command
  double time_stopped = 0.0;                ///< [s] stopped for a fault (not the pedal latch)
  std::map<std::string, double> stop_time;  ///< [s] per stop reason
  double lane_max_distance = -1.0;          ///< [m] lane drives: farthest unit from the centre
  std::map<std::string, std::vector<double>> perturbation;  ///< drawn (per hitch; motor: one)
  double cpu_time = 0.0;  ///< [s] of this process's CPU for the drive (not deterministic)
  std::map<std::string, std::vector<double>> trace;  ///< t, beta_i, meas_i, wheel, g_s, v...
};

/// Runs the drive. Never throws for a bad spec: the result says `ok = false` and why.
DriveResult runDrive(const DriveSpec& spec);

/// One line of JSON (no newline). With `timing` false the CPU time is left out, so that two runs
/// of the same spec print the same text.
std::string toJson(const DriveResult& r, bool timing = true);

}  // namespace campaign
}  // namespace auriga_bringup
