// Private helpers of the parameter loaders of adas_haptics (adas, wheel, driver, dashboard,
// keyboard): the message of a refused parameter, naming the source, the field (its path in the
// file, e.g. 'wheel.limit_deg'), its value and the allowed range; one-section YAML files.
#pragma once

#include <auriga_trailers/vehicle_config.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

namespace adas_haptics {
namespace detail {

inline std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// Throws ConfigError "<source>: '<field>' = <value> outside <range>" unless `ok`.
inline void check(bool ok, const std::string& source, const std::string& field, double value,
                  const std::string& range) {
  if (!ok)
    throw auriga_trailers::ConfigError(source + ": '" + field + "' = " + num(value) + " outside " +
                                       range);
}

/// The name of a mapping key; a list or a mapping used as a key is refused, naming `where`.
inline std::string keyName(const YAML::Node& key, const std::string& source,
                           const std::string& where) {
  if (!key.IsScalar())
    throw auriga_trailers::ConfigError(source + ": '" + where +
                                       "' has a list or a mapping as a key, not a name");
  return key.Scalar();
}

/// The mapping `section` of a one-section parameter file (`wheel:` in wheel.yaml). A file without
/// that key is read as the section itself (its keys at the top level). An empty file or section
/// is an empty mapping (every default). Anything beside the section at the top level is an
/// unknown key. Errors name the source and the path.
inline YAML::Node sectionOf(const std::string& text, const std::string& source,
                            const std::string& section) {
  using auriga_trailers::ConfigError;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ConfigError(source + ": the file must be a mapping ('" + section + ":' and its keys)");
  const YAML::Node& croot = root;
  if (!croot[section]) return root;
  for (const auto& kv : croot) {
    const std::string k = keyName(kv.first, source, "(top level)");
    if (k != section)
      throw ConfigError(source + ": '" + k + "' is not a known key (known here: " + section + ")");
  }
  const YAML::Node n = croot[section];
  if (n.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!n.IsMap()) throw ConfigError(source + ": '" + section + "' must be a mapping");
  return n;
}

/// A YAML value as a number; a string, a list or a mapping is refused naming `field`.
inline double number(const YAML::Node& v, const std::string& source, const std::string& field) {
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw auriga_trailers::ConfigError(source + ": '" + field + "' = '" +
                                       (v.IsScalar() ? v.Scalar() : "<list or mapping>") +
                                       "' is not a number");
  }
}

/// A whole text file; ConfigError "<path>: cannot open <what> file" when it cannot be read.
inline std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw auriga_trailers::ConfigError(path + ": cannot open " + what + " file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace detail
}  // namespace adas_haptics
