// Private parameters of the nodelet auriga_trailers/Simulator, read once with their types and
// ranges checked (auriga_common/ros_params.h), and the simulation they describe: the three files
// loaded and the ROS overrides applied, validated together. See simulator_nodelet.cpp for the
// meaning of each parameter.
#pragma once

#include <ros/node_handle.h>

#include <optional>
#include <string>
#include <vector>

#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim_ros {

struct SimulatorRosParams {
  std::string vehicle_file, world_file, sim_file;  ///< required
  /// The true train's YAML (the sim file's plant.perturbation on top); empty: vehicle_file.
  std::string plant_vehicle_file;
  std::string start = "world";  ///< "world" or "lane_end"
  /// Overrides of the sim file (simulation.real_time_factor, .duration, .seed) when set.
  std::optional<double> real_time_factor, duration;
  std::optional<std::uint64_t> seed;
  double cmd_sync = 0.0;             ///< [s] lockstep window of /cmd_vel and sync_topics, [0, 1]
  double cmd_sync_timeout = 0.5;     ///< [s of wall time] longest lockstep hold, (0, 10]
  double start_timeout = 60.0;       ///< [s of wall time] longest start wait, [0, 600]
  double sync_outputs_window = 0.3;  ///< [s] lockstep window of sync_outputs, (0, 5]
  /// Resolved topic names of the lockstep: /cmd_vel first, then ~sync_topics and ~sync_outputs.
  std::string cmd_topic;
  std::vector<std::string> sync_topics, sync_outputs;
  /// ~wait_for_subscribers, resolved; checked against the published topics by the nodelet.
  std::vector<std::string> wait_for_subscribers;
  std::string stats_file;  ///< empty: none
};

/// Reads the parameters of `pnh`, topic names resolved in `nh`. Throws ConfigError naming the
/// parameter, its value and the allowed range or type.
SimulatorRosParams readSimulatorRosParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

/// The simulation a parameter set describes.
struct SimulatorSetup {
  VehicleConfig believed;  ///< vehicle_file: what the ADAS believes
  VehicleConfig vehicle;   ///< the true train: plant_vehicle_file, or vehicle_file
  sim::World world;        ///< `start` is the named start (it becomes `map`)
  sim::SimParams params;
};

/// Loads the three files, applies the overrides and validates the result, naming "<sim_file> +
/// ROS" as the source. Throws ConfigError. ROS-free.
SimulatorSetup loadSimulatorSetup(const SimulatorRosParams& p);

}  // namespace sim_ros
}  // namespace auriga_trailers
