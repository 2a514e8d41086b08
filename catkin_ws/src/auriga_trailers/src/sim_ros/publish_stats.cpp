#include "auriga_trailers/sim_ros/publish_stats.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace auriga_trailers {
namespace sim_ros {

std::uint64_t PublishStats::count(const std::string& topic) const {
  const auto it = counts_.find(topic);
  return it == counts_.end() ? 0 : it->second;
}

std::string PublishStats::toYaml() const {
  if (counts_.empty()) return "{}\n";
  std::ostringstream s;
  for (const auto& [topic, n] : counts_) s << '"' << topic << "\": " << n << '\n';
  return s.str();
}

std::string PublishStats::summary() const {
  std::ostringstream s;
  for (const auto& [topic, n] : counts_) s << (s.tellp() > 0 ? ", " : "") << topic << ' ' << n;
  return s.str();
}

void PublishStats::writeYaml(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << toYaml();
    f.close();
    if (!f) throw std::runtime_error("cannot write the publish counts to '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
}

}  // namespace sim_ros
}  // namespace auriga_trailers
