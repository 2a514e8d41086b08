// The configuration toolkit's YAML side (library auriga_common_yaml: yaml-cpp, ROS-free): files
// loaded with their name in every error, and a reader of one mapping ("section") key by key with
// typed, ranged fields, units and the degree -> radian scale, that refuses keys nobody asked for.
//
// Every refusal is a ConfigError of the shape
//   <source>: '<path of the field>' <why>
// e.g. `config/vehicles/auriga_off_on.yaml: 'trailers[0].length' = -1 is out of range: allowed
// (0, 50] m`, so that a user finds the file, the field, the value and what is allowed.
//
// Use (one struct per section, defaults in SI in the struct, the file's unit in the spec):
//   YamlSection top(parseYamlText(text, source, "vehicle"), "", source);
//   YamlSection tr = top.requiredSection("tractor");
//   t.track_width = tr.number("track_width", t.track_width, {"m", Range::leftOpen(0, 10)});
//   t.hitch_limit = tr.required("hitch_limit", {"deg", Range::leftOpen(0, 89.9), kDeg});
//   tr.rejectUnknown();
// or a table of fields (FieldSpec, field_spec.h) read by readFields.
#pragma once

#include <auriga_common/error.h>
#include <auriga_common/field_spec.h>
#include <auriga_common/range.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace auriga_common {

/// The whole text of a file; "<path>: cannot open <what> file" when it cannot be read.
std::string readTextFile(const std::string& path, const std::string& what);

/// YAML text whose top level must be a mapping; "<source>: not valid YAML: ..." or "<source>: the
/// <what> file must be a mapping".
YAML::Node parseYamlText(const std::string& text, const std::string& source,
                         const std::string& what);

/// readTextFile + parseYamlText, the path as the source.
YAML::Node loadYamlFile(const std::string& path, const std::string& what);

/// The name of a mapping key. A list or a mapping used as a key is refused: "<source>: '<where>'
/// has a list or a mapping as a key, not a name" (`where` empty: "(top level)").
std::string yamlKeyName(const YAML::Node& key, const std::string& where, const std::string& source);

class YamlList;

/// Reads one mapping of a file. Missing optional keys keep the default they are given (in SI,
/// unchanged); present keys must have the type and range asked for; rejectUnknown() refuses any
/// key that no call asked for, naming the known ones. A null or absent node is an empty section
/// (every key at its default); anything else than a mapping is refused.
class YamlSection {
 public:
  /// `path`: the section's place in the file ("" for the top level, "tractor", "trailers[0]").
  YamlSection(const YAML::Node& node, std::string path, std::string source);

  /// True when the section is in the file (even empty).
  bool exists() const { return node_.IsDefined() && !node_.IsNull(); }
  bool has(const std::string& key) const;
  /// The raw node of `key` (undefined when absent); it is not marked as read.
  YAML::Node node(const std::string& key) const;
  /// Keys of the mapping in file order (each checked by yamlKeyName).
  std::vector<std::string> keys() const;
  /// The field's full path: "tractor.body" for key "body" of section "tractor".
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  /// Accepts `key` without reading it (a section that another package reads).
  void markSeen(const std::string& key) { seen_.insert(key); }

  /// ConfigError "<source>: '<full_key>' <why>".
  [[noreturn]] void fail(const std::string& full_key, const std::string& why) const;

  /// An optional number: `def` [SI] when absent, else the value in spec.range times spec.scale.
  double number(const std::string& key, double def, const NumberSpec& spec);
  /// A required number: "is required (<unit>)" when absent.
  double required(const std::string& key, const NumberSpec& spec);
  /// An optional integer in [lo, hi]; a fraction: "must be an integer".
  long integer(const std::string& key, long def, long lo, long hi);
  long requiredInteger(const std::string& key, long lo, long hi);
  /// A scalar as text ("must be a string" for a list or a mapping).
  std::string text(const std::string& key, const std::string& def);
  std::string requiredText(const std::string& key);
  /// true or false ("must be true or false").
  bool flag(const std::string& key, bool def);
  /// One of `options`: "= '<value>' is not one of: a, b".
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& options);
  std::string requiredChoice(const std::string& key, const std::vector<std::string>& options);

  /// The mapping under `key` (absent: an empty section).
  YamlSection section(const std::string& key);
  /// The same, "is required" when absent (`what` says what it holds).
  YamlSection requiredSection(const std::string& key, const std::string& what = "");
  /// The list under `key`, with between min_size and max_size elements. Absent: an empty list, or
  /// "is required: <what>" when min_size > 0. Not a list, or a wrong size: "must be <what>".
  YamlList list(const std::string& key, const std::string& what, std::size_t min_size = 0,
                std::size_t max_size = std::numeric_limits<std::size_t>::max());

  /// Refuses keys that were never asked for: a typo must not silently fall back to a default.
  /// "<source>: '<path.key>' is not a known key (known here: a, b, c)".
  void rejectUnknown() const;

 private:
  double checkedNumber(const std::string& key, const NumberSpec& spec);
  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> seen_;
};

/// A list of a file (YamlSection::list): its elements by index, each with its path "list[i]".
class YamlList {
 public:
  YamlList(const YAML::Node& node, std::string path, std::string source);

  std::size_t size() const { return node_.IsSequence() ? node_.size() : 0; }
  bool empty() const { return size() == 0; }
  /// "path[i]"
  std::string key(std::size_t i) const { return path_ + "[" + std::to_string(i) + "]"; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  YAML::Node node(std::size_t i) const { return node_[i]; }

  /// Element i as a mapping ("must be a mapping" otherwise).
  YamlSection section(std::size_t i) const;
  /// Element i as a number in spec.range, times spec.scale.
  double number(std::size_t i, const NumberSpec& spec) const;
  /// Element i as a list (a point [x, y]: what "a point [x, y] in m", sizes 2 and 2).
  YamlList list(std::size_t i, const std::string& what, std::size_t min_size = 0,
                std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;
  /// Every element as a number.
  std::vector<double> numbers(const NumberSpec& spec) const;

  [[noreturn]] void fail(const std::string& full_key, const std::string& why) const;

 private:
  YAML::Node node_;
  std::string path_;
  std::string source_;
};

/// A number node as a number in spec.range times spec.scale; refusals name `full_key`:
/// "= 'x' is not a number (<unit>)", "= v is out of range: allowed [lo, hi] <unit>".
double yamlNumber(const YAML::Node& node, const std::string& full_key, const NumberSpec& spec,
                  const std::string& source);

/// The section named `section` of a file that holds one (`wheel:` in wheel.yaml): its keys, with
/// the path `section` in messages. A file without that key is read as the section itself (its
/// keys at the top level); an empty file or section is an empty section; a key beside the
/// section at the top level is refused as unknown.
YamlSection oneSection(const std::string& text, const std::string& source,
                       const std::string& section);

/// Reads every field of `table` from `section` into `out` (absent: the member keeps its value).
template <class T>
void readFields(YamlSection& section, T& out, const std::vector<FieldSpec<T>>& table) {
  for (const auto& f : table) {
    if (const auto* d = std::get_if<double T::*>(&f.member)) {
      out.** d = section.number(f.key, out.**d, f.spec);
    } else {
      int T::*m = std::get<int T::*>(f.member);
      out.*m = static_cast<int>(section.integer(f.key, out.*m, static_cast<long>(f.spec.range.lo),
                                                static_cast<long>(f.spec.range.hi)));
    }
  }
}

}  // namespace auriga_common
