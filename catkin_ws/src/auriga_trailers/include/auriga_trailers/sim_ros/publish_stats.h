// Messages published per topic by the simulator: written to ~stats_file and logged when it stops,
// so that a recording can be checked against what was sent (test/record_full_rate.test).
// ROS-free bookkeeping (topic names as strings), not thread-safe: one thread counts.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace auriga_trailers {
namespace sim_ros {

class PublishStats {
 public:
  /// `n` more messages published on `topic` (a resolved name, e.g. "/scan").
  void add(const std::string& topic, std::uint64_t n = 1) { counts_[topic] += n; }
  /// Messages published on `topic` so far (0 for a topic never published).
  std::uint64_t count(const std::string& topic) const;
  const std::map<std::string, std::uint64_t>& counts() const { return counts_; }

  /// YAML mapping {topic: count}, one topic a line, sorted by name ("{}" when empty).
  std::string toYaml() const;
  /// One line for the log: "/odom 833, /scan 1875, ...".
  std::string summary() const;
  /// Writes toYaml() to `path` atomically (a temporary file renamed), so that a reader never sees
  /// half a file. Throws std::runtime_error naming the path if it cannot be written.
  void writeYaml(const std::string& path) const;

 private:
  std::map<std::string, std::uint64_t> counts_;
};

}  // namespace sim_ros
}  // namespace auriga_trailers
