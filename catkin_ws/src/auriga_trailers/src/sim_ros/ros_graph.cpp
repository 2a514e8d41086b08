#include "auriga_trailers/sim_ros/ros_graph.h"

#include <ros/network.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>
#include <iterator>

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

}  // namespace sim_ros
}  // namespace auriga_trailers
