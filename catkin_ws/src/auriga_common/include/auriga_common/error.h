// The one error type of the stack's configuration and input checks. ROS-free.
#pragma once

#include <stdexcept>
#include <string>

namespace auriga_common {

/// A refused configuration or parameter: a YAML file, a ROS parameter, a device mapping, a log
/// file. The message names the source, the field, the offending value and what is allowed, e.g.
/// `auriga.yaml: 'trailers[0].length' = -1 is out of range: allowed (0, 50] m`.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace auriga_common
