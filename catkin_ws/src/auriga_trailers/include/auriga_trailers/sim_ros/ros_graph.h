// Who is connected to this process's topics, from its own slave API (XML-RPC getBusInfo, as
// `rosnode info` asks it: roscpp has no public call for it), and the simulator's two start waits
// built on it: a recorder subscribed, the lockstep's publishers there.
#pragma once

#include <ros/subscriber.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "auriga_trailers/sim/lockstep.h"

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

/// ~wait_for_subscribers: blocks until one node subscribes to every one of `topics` (a recorder;
/// another subscriber of some of them, e.g. robot_state_publisher of /hitch_angles, does not
/// count), or while `keep_going` is true. Says what it waits for every 5 s.
void waitForOneSubscriber(const std::set<std::string>& topics,
                          const std::function<bool()>& keep_going);

/// The lockstep's start wait: blocks until channel i's subscriber `subs[i]` has a publisher for
/// every channel of `lockstep` (its node is loaded), or its start timeout has passed (then it says
/// which are missing and returns all the same), or while `keep_going` is true.
void waitForPublishers(sim::Lockstep lockstep, const std::vector<ros::Subscriber>& subs,
                       const std::function<bool()>& keep_going);

}  // namespace sim_ros
}  // namespace auriga_trailers
