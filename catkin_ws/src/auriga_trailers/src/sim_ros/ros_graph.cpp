#include "auriga_trailers/sim_ros/ros_graph.h"

#include <ros/console.h>
#include <ros/network.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <thread>

namespace auriga_trailers {
namespace sim_ros {

std::map<std::string, std::set<std::string>> subscriberNodes() {
  std::map<std::string, std::set<std::string>> nodes;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port))
    return nodes;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue args, result;
  args[0] = ros::this_node::getName();
  if (!client.execute("getBusInfo", args, result) || result.getType() != result.TypeArray ||
      result.size() < 3 || result[2].getType() != result.TypeArray)
    return nodes;
  XmlRpc::XmlRpcValue& info = result[2];
  for (int i = 0; i < info.size(); ++i) {
    XmlRpc::XmlRpcValue& c = info[i];  // [id, caller id, direction, transport, topic, ...]
    if (c.getType() == c.TypeArray && c.size() >= 5 && c[1].getType() == c.TypeString &&
        c[2].getType() == c.TypeString && c[4].getType() == c.TypeString &&
        static_cast<std::string>(c[2]) == "o")
      nodes[static_cast<std::string>(c[4])].insert(static_cast<std::string>(c[1]));
  }
  return nodes;
}

std::set<std::string> commonSubscribers(const std::set<std::string>& topics,
                                        const std::map<std::string, std::set<std::string>>& nodes) {
  const std::set<std::string> none;
  auto of = [&](const std::string& topic) -> const std::set<std::string>& {
    const auto it = nodes.find(topic);
    return it == nodes.end() ? none : it->second;
  };
  if (topics.empty()) return {};
  std::set<std::string> common = of(*topics.begin());
  for (const auto& topic : topics) {
    std::set<std::string> both;
    const auto& n = of(topic);
    std::set_intersection(common.begin(), common.end(), n.begin(), n.end(),
                          std::inserter(both, both.end()));
    common.swap(both);
  }
  return common;
}

std::string subscriberCounts(const std::set<std::string>& topics,
                             const std::map<std::string, std::set<std::string>>& nodes) {
  std::string out;
  for (const auto& topic : topics) {
    const auto it = nodes.find(topic);
    out += (out.empty() ? "" : ", ") + topic + " (" +
           std::to_string(it == nodes.end() ? 0 : it->second.size()) + " subscribers)";
  }
  return out;
}

void waitForOneSubscriber(const std::set<std::string>& topics,
                          const std::function<bool()>& keep_going) {
  using Clock = std::chrono::steady_clock;
  auto last_log = Clock::now();
  while (!topics.empty() && keep_going()) {
    const auto nodes = subscriberNodes();
    const auto common = commonSubscribers(topics, nodes);
    if (!common.empty()) {
      ROS_INFO_STREAM("simulator: " << *common.begin() << " subscribes to the " << topics.size()
                                    << " topics waited for, starting");
      return;
    }
    if (Clock::now() - last_log > std::chrono::seconds(5)) {
      ROS_INFO_STREAM("simulator: waiting for one node to subscribe to "
                      << subscriberCounts(topics, nodes));
      last_log = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void waitForPublishers(sim::Lockstep lockstep, const std::vector<ros::Subscriber>& subs,
                       const std::function<bool()>& keep_going) {
  using Clock = std::chrono::steady_clock;
  auto last_log = Clock::now();
  while (keep_going()) {
    std::vector<bool> has(subs.size());
    for (std::size_t i = 0; i < subs.size(); ++i) has[i] = subs[i].getNumPublishers() > 0;
    const sim::Lockstep::Start s = lockstep.start(has, sim::SharedLockstep::wallNow());
    std::string missing;
    for (std::size_t i : s.missing)
      missing += (missing.empty() ? "" : ", ") + lockstep.channels()[i].topic;
    if (s.timed_out) {
      ROS_WARN(
          "simulator: no publisher of %s after %.0f s of wall time: starting without them (the "
          "lockstep waits for each once it has arrived)",
          missing.c_str(), lockstep.startTimeout());
      return;
    }
    if (s.go) {
      ROS_INFO("simulator: every topic of the lockstep has a publisher, starting");
      return;
    }
    if (Clock::now() - last_log > std::chrono::seconds(5)) {
      ROS_INFO("simulator: waiting for a publisher of %s (lockstep)", missing.c_str());
      last_log = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace sim_ros
}  // namespace auriga_trailers
