// Who is connected to this process's topics, from its own slave API (XML-RPC getBusInfo, as
// `rosnode info` asks it: roscpp has no public call for it).
#pragma once

#include <map>
#include <set>
#include <string>

namespace auriga_trailers {
namespace sim_ros {

/// Topic -> names of the nodes connected to it as subscribers of this process's publishers. Empty
/// when the slave API cannot be asked (ROS not initialised, no XML-RPC server yet).
std::map<std::string, std::set<std::string>> subscriberNodes();

/// The nodes that subscribe to every one of `topics` (empty `topics`: none). Pure.
std::set<std::string> commonSubscribers(const std::set<std::string>& topics,
                                        const std::map<std::string, std::set<std::string>>& nodes);

/// "topic (n subscribers), ..." for a log line. Pure.
std::string subscriberCounts(const std::set<std::string>& topics,
                             const std::map<std::string, std::set<std::string>>& nodes);

}  // namespace sim_ros
}  // namespace auriga_trailers
