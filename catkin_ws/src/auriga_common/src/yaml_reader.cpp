#include "auriga_common/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace auriga_common {
namespace {

std::string withUnit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

/// " (m)", " (integer)"; nothing for no unit.
std::string inParentheses(const std::string& unit) {
  if (unit.empty()) return "";
  return unit.front() == '(' ? " " + unit : " (" + unit + ")";
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open " + what + " file");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

YAML::Node parseYamlText(const std::string& text, const std::string& source,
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

YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  return parseYamlText(readTextFile(path, what), path, what);
}

std::string yamlKeyName(const YAML::Node& key, const std::string& where,
                        const std::string& source) {
  if (!key.IsScalar())
    throw ConfigError(source + ": '" + (where.empty() ? "(top level)" : where) +
                      "' has a list or a mapping as a key, not a name");
  return key.Scalar();
}

double yamlNumber(const YAML::Node& n, const std::string& full_key, const NumberSpec& spec,
                  const std::string& source) {
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(source + ": '" + full_key + "' = '" +
                      (n.IsScalar() ? n.Scalar() : std::string("<non-scalar>")) +
                      "' is not a number" + inParentheses(spec.unit));
  }
  if (!spec.range.contains(v))
    throw ConfigError(source + ": '" + full_key + "' = " + formatNumber(v) +
                      " is out of range: allowed " + withUnit(spec.range.str(), spec.unit));
  return v * spec.scale;
}

// --- YamlSection ---------------------------------------------------------------------------------

YamlSection::YamlSection(const YAML::Node& node, std::string path, std::string source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    fail(path_.empty() ? "(top level)" : path_, "must be a mapping");
}

bool YamlSection::has(const std::string& k) const {
  const YAML::Node& n = node_;
  return n.IsMap() && n[k].IsDefined();
}

YAML::Node YamlSection::node(const std::string& k) const {
  const YAML::Node& n = node_;
  return has(k) ? n[k] : YAML::Node(YAML::NodeType::Undefined);
}

std::vector<std::string> YamlSection::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(yamlKeyName(kv.first, path_, source_));
  return out;
}

void YamlSection::fail(const std::string& full_key, const std::string& why) const {
  throw ConfigError(source_ + ": '" + full_key + "' " + why);
}

double YamlSection::checkedNumber(const std::string& k, const NumberSpec& spec) {
  return yamlNumber(node(k), key(k), spec, source_);
}

double YamlSection::number(const std::string& k, double def, const NumberSpec& spec) {
  seen_.insert(k);
  return has(k) ? checkedNumber(k, spec) : def;
}

double YamlSection::required(const std::string& k, const NumberSpec& spec) {
  seen_.insert(k);
  if (!has(k)) fail(key(k), "is required" + inParentheses(spec.unit));
  return checkedNumber(k, spec);
}

long YamlSection::integer(const std::string& k, long def, long lo, long hi) {
  seen_.insert(k);
  if (!has(k)) return def;
  const double v = checkedNumber(
      k, {"(integer)", Range::closed(static_cast<double>(lo), static_cast<double>(hi))});
  if (v != std::floor(v)) fail(key(k), "= " + formatNumber(v) + " must be an integer");
  return static_cast<long>(v);
}

long YamlSection::requiredInteger(const std::string& k, long lo, long hi) {
  seen_.insert(k);
  if (!has(k)) fail(key(k), "is required (integer)");
  return integer(k, 0, lo, hi);
}

std::string YamlSection::text(const std::string& k, const std::string& def) {
  seen_.insert(k);
  if (!has(k)) return def;
  const YAML::Node n = node(k);
  if (!n.IsScalar()) fail(key(k), "must be a string");
  return n.Scalar();
}

std::string YamlSection::requiredText(const std::string& k) {
  seen_.insert(k);
  if (!has(k)) fail(key(k), "is required");
  return text(k, "");
}

bool YamlSection::flag(const std::string& k, bool def) {
  seen_.insert(k);
  if (!has(k)) return def;
  try {
    return node(k).as<bool>();
  } catch (const YAML::Exception&) {
    fail(key(k), "must be true or false");
  }
}

std::string YamlSection::choice(const std::string& k, const std::string& def,
                                const std::vector<std::string>& options) {
  const std::string v = text(k, def);
  for (const auto& o : options)
    if (v == o) return v;
  fail(key(k), "= '" + v + "' is not one of: " + joined(options));
}

std::string YamlSection::requiredChoice(const std::string& k,
                                        const std::vector<std::string>& options) {
  seen_.insert(k);
  if (!has(k)) fail(key(k), "is required (one of: " + joined(options) + ")");
  return choice(k, "", options);
}

YamlSection YamlSection::section(const std::string& k) {
  seen_.insert(k);
  return YamlSection(node(k), key(k), source_);
}

YamlSection YamlSection::requiredSection(const std::string& k, const std::string& what) {
  seen_.insert(k);
  if (!has(k)) fail(key(k), what.empty() ? "is required" : "is required (" + what + ")");
  return section(k);
}

YamlList YamlSection::list(const std::string& k, const std::string& what, std::size_t min_size,
                           std::size_t max_size) {
  seen_.insert(k);
  if (!has(k)) {
    if (min_size > 0) fail(key(k), "is required: " + what);
    return YamlList(YAML::Node(YAML::NodeType::Sequence), key(k), source_);
  }
  const YAML::Node n = node(k);
  if (!n.IsSequence() || n.size() < min_size || n.size() > max_size)
    fail(key(k), "must be " + what);
  return YamlList(n, key(k), source_);
}

void YamlSection::rejectUnknown() const {
  for (const auto& k : keys()) {
    if (!seen_.count(k)) {
      std::string known;
      for (const auto& s : seen_) known += (known.empty() ? "" : ", ") + s;
      fail(key(k), "is not a known key (known here: " + known + ")");
    }
  }
}

// --- YamlList ------------------------------------------------------------------------------------

YamlList::YamlList(const YAML::Node& node, std::string path, std::string source)
    : node_(node), path_(std::move(path)), source_(std::move(source)) {}

void YamlList::fail(const std::string& full_key, const std::string& why) const {
  throw ConfigError(source_ + ": '" + full_key + "' " + why);
}

YamlSection YamlList::section(std::size_t i) const {
  const YAML::Node n = node(i);
  if (!n.IsMap()) fail(key(i), "must be a mapping");
  return YamlSection(n, key(i), source_);
}

double YamlList::number(std::size_t i, const NumberSpec& spec) const {
  return yamlNumber(node(i), key(i), spec, source_);
}

YamlList YamlList::list(std::size_t i, const std::string& what, std::size_t min_size,
                        std::size_t max_size) const {
  const YAML::Node n = node(i);
  if (!n.IsSequence() || n.size() < min_size || n.size() > max_size)
    fail(key(i), "must be " + what);
  return YamlList(n, key(i), source_);
}

std::vector<double> YamlList::numbers(const NumberSpec& spec) const {
  std::vector<double> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(number(i, spec));
  return out;
}

// --- one-section files ---------------------------------------------------------------------------

YamlSection oneSection(const std::string& text, const std::string& source,
                       const std::string& section) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return YamlSection(YAML::Node(), section, source);
  if (!root.IsMap())
    throw ConfigError(source + ": the file must be a mapping ('" + section + ":' and its keys)");
  const YAML::Node& croot = root;
  if (!croot[section]) return YamlSection(root, section, source);
  for (const auto& kv : croot) {
    const std::string k = yamlKeyName(kv.first, "", source);
    if (k != section)
      throw ConfigError(source + ": '" + k + "' is not a known key (known here: " + section + ")");
  }
  return YamlSection(croot[section], section, source);
}

}  // namespace auriga_common
