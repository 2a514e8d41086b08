#include "auriga_trailers/sim_ros/simulator_params.h"

#include <auriga_common/ros_params.h>

#include <algorithm>

namespace auriga_trailers {
namespace sim_ros {

namespace pp = auriga_common::ros_params;
using auriga_common::Range;

SimulatorRosParams readSimulatorRosParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  SimulatorRosParams p;
  p.vehicle_file = pp::required(pnh, "vehicle_file", "path of a YAML file");
  p.world_file = pp::required(pnh, "world_file", "path of a YAML file");
  p.sim_file = pp::required(pnh, "sim_file", "path of a YAML file");
  pp::get(pnh, "plant_vehicle_file", p.plant_vehicle_file);
  pp::get(pnh, "start", p.start);
  double v = 0.0;
  if (pp::get(pnh, "real_time_factor", v)) p.real_time_factor = v;
  if (pp::get(pnh, "duration", v)) p.duration = v;
  int seed = 0;
  if (pp::get(pnh, "seed", seed, Range::closed(0, 2147483647.0)))
    p.seed = static_cast<std::uint64_t>(seed);
  pp::get(pnh, "stats_file", p.stats_file);
  pp::get(pnh, "cmd_sync", p.cmd_sync, Range::closed(0, 1), "s");
  pp::get(pnh, "cmd_sync_timeout", p.cmd_sync_timeout, Range::leftOpen(0, 10), "s of wall time");
  pp::get(pnh, "start_timeout", p.start_timeout, Range::closed(0, 600), "s of wall time");
  pp::get(pnh, "sync_outputs_window", p.sync_outputs_window, Range::leftOpen(0, 5), "s");

  p.cmd_topic = nh.resolveName("cmd_vel");
  std::vector<std::string> seen{p.cmd_topic};
  for (auto* list : {&p.sync_topics, &p.sync_outputs}) {
    const std::string param = list == &p.sync_topics ? "sync_topics" : "sync_outputs";
    std::vector<std::string> names;
    pp::get(pnh, param, names);
    for (const auto& name : names) {
      const std::string topic = nh.resolveName(name);
      if (std::find(seen.begin(), seen.end(), topic) != seen.end())
        throw ConfigError("parameter '" + pnh.resolveName(param) + "' names '" + topic +
                          "' twice (cmd_vel is always waited for)");
      seen.push_back(topic);
      list->push_back(topic);
    }
  }
  std::vector<std::string> wait;
  pp::get(pnh, "wait_for_subscribers", wait);
  for (const auto& name : wait) p.wait_for_subscribers.push_back(nh.resolveName(name));
  return p;
}

SimulatorSetup loadSimulatorSetup(const SimulatorRosParams& p) {
  SimulatorSetup s;
  s.believed = loadVehicleConfig(p.vehicle_file);
  s.vehicle = p.plant_vehicle_file.empty() || p.plant_vehicle_file == p.vehicle_file
                  ? s.believed
                  : loadVehicleConfig(p.plant_vehicle_file);
  s.world = sim::loadWorld(p.world_file);
  s.world.start = sim::namedStart(s.world, s.vehicle, p.start);
  s.params = sim::loadSimParams(p.sim_file, s.vehicle);
  if (p.real_time_factor) s.params.simulation.real_time_factor = *p.real_time_factor;
  if (p.duration) s.params.simulation.duration = *p.duration;
  if (p.seed) s.params.simulation.seed = *p.seed;
  sim::validateSimParams(s.params, s.vehicle, "simulator parameters (" + p.sim_file + " + ROS)");
  return s;
}

}  // namespace sim_ros
}  // namespace auriga_trailers
