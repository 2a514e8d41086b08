// Private helper of the simulator's loaders: reads one YAML mapping key by key with range checks
// and refuses keys nobody asked for. Every error names the file, the key, the value and the range.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim_detail {

inline std::string fmt(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

/// The name of a mapping key; a list or a mapping used as a key is refused with ConfigError.
/// `where` names the mapping in the message.
inline std::string keyName(const YAML::Node& key, const std::string& where,
                           const std::string& source) {
  if (key.IsSequence() || key.IsMap())
    throw ConfigError(source + ": '" + (where.empty() ? "(top level)" : where) +
                      "' has a list or a mapping as a key, not a name");
  return key.as<std::string>();
}

class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string path, std::string source)
      : node_(node), path_(std::move(path)), source_(std::move(source)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_, "must be a mapping");
  }

  bool has(const std::string& k) const { return node_ && node_.IsMap() && node_[k]; }
  YAML::Node child(const std::string& k) const { return has(k) ? node_[k] : YAML::Node(); }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& source() const { return source_; }
  void markSeen(const std::string& k) { seen_.insert(k); }

  [[noreturn]] void fail(const std::string& full_key, const std::string& why) const {
    throw ConfigError(source_ + ": '" + full_key + "' " + why);
  }

  /// A number in [lo, hi] (lower bound open when open_lo). `scale` converts to SI (deg -> rad).
  double number(const std::string& k, double def, double lo, double hi, const std::string& unit,
                bool required = false, bool open_lo = false, double scale = 1.0) {
    seen_.insert(k);
    if (!has(k)) {
      if (required) fail(key(k), "is required (" + unit + ")");
      return def * scale;
    }
    return checked(child(k), key(k), lo, hi, unit, open_lo) * scale;
  }

  /// Parses a scalar node as a number in range; used for list elements too.
  double checked(const YAML::Node& n, const std::string& full_key, double lo, double hi,
                 const std::string& unit, bool open_lo = false) const {
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(full_key, "= '" + (n.IsScalar() ? n.Scalar() : std::string("<non-scalar>")) +
                         "' is not a number (" + unit + ")");
    }
    const bool below = open_lo ? !(v > lo) : !(v >= lo);
    if (std::isnan(v) || below || v > hi)
      fail(full_key, "= " + fmt(v) + " is out of range: allowed " + (open_lo ? "(" : "[") +
                         fmt(lo) + ", " + fmt(hi) + "] " + unit);
    return v;
  }

  /// An integer in [lo, hi].
  long integer(const std::string& k, long def, long lo, long hi, bool required = false) {
    const double v = number(k, static_cast<double>(def), static_cast<double>(lo),
                            static_cast<double>(hi), "(integer)", required);
    if (v != std::floor(v)) fail(key(k), "= " + fmt(v) + " must be an integer");
    return static_cast<long>(v);
  }

  std::string text(const std::string& k, const std::string& def, bool required = false) {
    seen_.insert(k);
    if (!has(k)) {
      if (required) fail(key(k), "is required");
      return def;
    }
    const YAML::Node n = child(k);
    if (!n.IsScalar()) fail(key(k), "must be a string");
    return n.Scalar();
  }

  bool flag(const std::string& k, bool def) {
    seen_.insert(k);
    if (!has(k)) return def;
    try {
      return child(k).as<bool>();
    } catch (const YAML::Exception&) {
      fail(key(k), "must be true or false");
    }
  }

  /// Rejects keys that were never asked for: a typo must not silently fall back to a default.
  void rejectUnknown() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = keyName(kv.first, path_, source_);
      if (!seen_.count(k)) {
        std::string allowed;
        for (const auto& s : seen_) allowed += (allowed.empty() ? "" : ", ") + s;
        fail(key(k), "is not a known key (known here: " + allowed + ")");
      }
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> seen_;
};

/// Reads a whole text file; ConfigError when it cannot be opened.
inline std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open " + what + " file");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// Loads a whole file as YAML, with the file named in every error.
inline YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open " + what + " file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  if (!root || !root.IsMap()) throw ConfigError(path + ": the " + what + " file must be a mapping");
  return root;
}

inline YAML::Node parseYamlText(const std::string& text, const std::string& source,
                                const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  if (!root || !root.IsMap())
    throw ConfigError(source + ": the " + what + " file must be a mapping");
  return root;
}

}  // namespace sim_detail
}  // namespace auriga_trailers
