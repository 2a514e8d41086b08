// Test support (header-only, yaml-cpp and gtest): exhaustive negative tests of a YAML loader.
//
// Takes a real config file as a YAML tree, enumerates every node (leaves and sections,
// recursively, sequences included) and makes one mutated copy of the file per (node, mutation):
//   leaf number     "oops", {oops: 1}, [1, 2], .nan, .inf, -.inf, typo sibling, deletion
//   leaf bool       "oops", {oops: 1}, [1, 2], 2.5, typo sibling, deletion
//   leaf string     "oops", {oops: 1}, [1, 2], typo sibling, deletion
//   integer fields  (listed by the test) value + 0.5
//   list element    deletion and an extra element (they name the list)
//   section         "oops" in place of the mapping/list, a list for a mapping and a mapping for a
//                   list, typo sibling, deletion
// Each mutation is refused by default: the loader must throw its error type with a message that
// contains the source and the field's path in quotes ('trailers[0].length', 'adas.max_speed').
// Exceptions are rules (first match wins) written by the test with the reason: a mutation that is
// legitimately valid (an optional field deleted, free text replaced by "oops"), or a refusal that
// names another field (a cross-field constraint).
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace config_mutations {

/// One step from a node to its child: a mapping key, or an index when `key` is empty.
struct Step {
  std::string key;
  std::size_t index = 0;
  bool isIndex() const { return key.empty(); }
};

struct Mutation {
  std::string field;  ///< path of the mutated node, e.g. trailers[0].length
  std::string kind;   ///< string, map, list, nan, inf, -inf, number, fraction, typo, delete, ...
  std::string named;  ///< the path the refusal must name (the typo key, the list for elements)
  std::string yaml;   ///< the whole mutated file
  std::string what;   ///< short description for failure messages
};

enum class Expect { kRefused, kAccepted, kRefusedNaming };

/// `pattern` matches paths: `*` one key or index, `**` anything, `[*]` any index.
/// `kinds` is a comma-separated list of mutation kinds, or "*".
struct Rule {
  std::string pattern;
  std::string kinds;
  Expect expect;
  std::string reason;  ///< for kAccepted: why the mutation is valid; for kRefusedNaming: the path
};

inline Rule accepted(const std::string& pattern, const std::string& kinds,
                     const std::string& reason) {
  return {pattern, kinds, Expect::kAccepted, reason};
}
inline Rule refusedNaming(const std::string& pattern, const std::string& kinds,
                          const std::string& named) {
  return {pattern, kinds, Expect::kRefusedNaming, named};
}

inline std::regex patternRegex(const std::string& pattern) {
  std::string re;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c == '[' && pattern.compare(i, 3, "[*]") == 0) {
      re += "\\[[0-9]+\\]";
      i += 2;
    } else if (c == '*' && i + 1 < pattern.size() && pattern[i + 1] == '*') {
      re += ".*";
      ++i;
    } else if (c == '*') {
      re += "[^.\\[\\]]+";
    } else if (std::string(".[](){}+?^$|\\").find(c) != std::string::npos) {
      re += '\\';
      re += c;
    } else {
      re += c;
    }
  }
  return std::regex(re);
}

inline bool matches(const std::string& pattern, const std::string& path) {
  return std::regex_match(path, patternRegex(pattern));
}

inline bool kindIn(const std::string& kinds, const std::string& kind) {
  if (kinds == "*") return true;
  std::stringstream s(kinds);
  std::string k;
  while (std::getline(s, k, ','))
    if (k == kind) return true;
  return false;
}

inline std::string join(const std::string& path, const Step& s) {
  if (s.isIndex()) return path + "[" + std::to_string(s.index) + "]";
  return path.empty() ? s.key : path + "." + s.key;
}

/// The node at `steps` under `root` (both share storage: modifying it modifies the tree).
inline YAML::Node at(YAML::Node root, const std::vector<Step>& steps) {
  YAML::Node n = root;
  for (const auto& s : steps) {
    YAML::Node next = s.isIndex() ? n[s.index] : n[s.key];
    n.reset(next);
  }
  return n;
}

inline bool isNumber(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return false;
  try {
    n.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

inline bool isBool(const YAML::Node& n) {
  static const std::set<std::string> words{"true", "false", "True", "False", "TRUE", "FALSE"};
  return n.IsScalar() && n.Tag() != "!" && words.count(n.Scalar());
}

/// A realistic typo of `key` that is not one of its siblings: the last two letters swapped.
inline std::string typoOf(const std::string& key, const YAML::Node& parent) {
  std::string t = key;
  if (t.size() >= 2 && t[t.size() - 1] != t[t.size() - 2])
    std::swap(t[t.size() - 1], t[t.size() - 2]);
  else
    t += "x";
  while (parent[t]) t += "_";
  return t;
}

class Generator {
 public:
  Generator(const std::string& text, std::vector<std::string> integer_fields)
      : root_(YAML::Load(text)), integers_(std::move(integer_fields)) {}

  std::vector<Mutation> all() {
    out_.clear();
    walk(root_, {}, "");
    return out_;
  }

 private:
  void add(const std::vector<Step>& steps, const std::string& field, const std::string& kind,
           const std::string& named, const std::function<void(YAML::Node root)>& edit,
           const std::string& what) {
    YAML::Node copy = YAML::Clone(root_);
    edit(copy);
    out_.push_back({field, kind, named, YAML::Dump(copy), what});
    (void)steps;
  }

  void replace(const std::vector<Step>& steps, const std::string& field, const std::string& kind,
               const YAML::Node& value, const std::string& what) {
    add(
        steps, field, kind, field,
        [&](YAML::Node root) {
          YAML::Node n = at(root, steps);
          n = YAML::Clone(value);
        },
        what);
  }

  static YAML::Node scalar(const std::string& s) { return YAML::Node(s); }
  static YAML::Node oopsMap() {
    YAML::Node m(YAML::NodeType::Map);
    m["oops"] = 1;
    return m;
  }
  static YAML::Node pairList() {
    YAML::Node l(YAML::NodeType::Sequence);
    l.push_back(1);
    l.push_back(2);
    return l;
  }

  void walk(const YAML::Node& node, const std::vector<Step>& steps, const std::string& path) {
    if (!steps.empty()) mutate(node, steps, path);
    if (node.IsMap()) {
      for (const auto& kv : node) {
        auto s = steps;
        s.push_back({kv.first.as<std::string>(), 0});
        walk(kv.second, s, join(path, s.back()));
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        auto s = steps;
        s.push_back({"", i});
        walk(node[i], s, join(path, s.back()));
      }
    }
  }

  void mutate(const YAML::Node& node, const std::vector<Step>& steps, const std::string& path) {
    const std::vector<Step> parent_steps(steps.begin(), steps.end() - 1);
    const Step last = steps.back();
    const std::string parent_path = parent_steps.empty() ? "" : pathOf(parent_steps);
    const bool leaf = node.IsScalar() || node.IsNull() || (node.IsSequence() && node.size() == 0) ||
                      (node.IsMap() && node.size() == 0);

    if (node.IsScalar()) {
      const bool number = isNumber(node), boolean = isBool(node);
      replace(steps, path, "string", scalar("oops"), "'oops' for " + node.Scalar());
      replace(steps, path, "map", oopsMap(), "a mapping for " + node.Scalar());
      replace(steps, path, "list", pairList(), "a list for " + node.Scalar());
      if (number && !boolean) {
        replace(steps, path, "nan", scalar(".nan"), ".nan");
        replace(steps, path, "inf", scalar(".inf"), ".inf");
        replace(steps, path, "-inf", scalar("-.inf"), "-.inf");
        for (const auto& p : integers_) {
          if (matches(p, path)) {
            std::ostringstream v;
            v << node.as<double>() + 0.5;
            replace(steps, path, "fraction", scalar(v.str()), "non-integer " + v.str());
          }
        }
      }
      if (boolean) replace(steps, path, "number", scalar("2.5"), "2.5 for a bool");
    } else if (leaf) {
      // an empty list or mapping: a scalar or the other container in its place
      replace(steps, path, "string", scalar("oops"), "'oops' for an empty container");
      replace(steps, path, node.IsMap() ? "list" : "map", node.IsMap() ? pairList() : oopsMap(),
              "the other container type");
    } else {
      replace(steps, path, "section-string", scalar("oops"), "'oops' for a section");
      if (node.IsMap())
        replace(steps, path, "section-list", pairList(), "a list for a mapping");
      else
        replace(steps, path, "section-map", oopsMap(), "a mapping for a list");
    }

    if (!last.isIndex()) {
      const YAML::Node parent = at(YAML::Clone(root_), parent_steps);
      const std::string typo = typoOf(last.key, parent);
      const std::string typo_path = join(parent_path, Step{typo, 0});
      add(
          steps, path, leaf ? "typo" : "section-typo", typo_path,
          [&](YAML::Node root) {
            YAML::Node p = at(root, parent_steps);
            p[typo] = YAML::Clone(node);
          },
          "sibling typo '" + typo + "'");
      add(
          steps, path, leaf ? "delete" : "section-delete", path,
          [&](YAML::Node root) {
            YAML::Node p = at(root, parent_steps);
            p.remove(last.key);
          },
          "deleted");
    } else if (leaf) {
      // an element of a list of scalars (a point [x, y]): one element fewer or more names the list
      add(
          steps, path, "delete", parent_path,
          [&](YAML::Node root) {
            YAML::Node p = at(root, parent_steps);
            YAML::Node shorter(YAML::NodeType::Sequence);
            for (std::size_t i = 0; i < p.size(); ++i)
              if (i != last.index) shorter.push_back(YAML::Clone(p[i]));
            p = shorter;
          },
          "element deleted");
      if (last.index == 0)
        add(
            steps, path, "extra", parent_path,
            [&](YAML::Node root) {
              YAML::Node p = at(root, parent_steps);
              p.push_back(YAML::Clone(node));
            },
            "one element more");
    }
  }

  std::string pathOf(const std::vector<Step>& steps) const {
    std::string p;
    for (const auto& s : steps) p = join(p, s);
    return p;
  }

  YAML::Node root_;
  std::vector<std::string> integers_;
  std::vector<Mutation> out_;
};

/// Counts per file, for the report.
struct Summary {
  std::set<std::string> fields;
  std::size_t mutations = 0, refused = 0, accepted = 0;
};

/// Runs every mutation of `text` through `load` (which must throw on a refusal) and checks each
/// against `rules`. `is_error` tells the loader's error type apart from anything else.
template <class Error>
Summary check(const std::string& text, const std::string& source,
              const std::function<void(const std::string& yaml)>& load,
              const std::vector<Rule>& rules, const std::vector<std::string>& integer_fields = {}) {
  Summary sum;
  // The unmutated file must load.
  try {
    load(text);
  } catch (const std::exception& e) {
    ADD_FAILURE() << source << ": the real file is refused: " << e.what();
    return sum;
  }
  std::vector<bool> rule_used(rules.size(), false);
  for (const Mutation& m : Generator(text, integer_fields).all()) {
    sum.fields.insert(m.field);
    ++sum.mutations;
    Expect expect = Expect::kRefused;
    std::string named = m.named, reason;
    for (std::size_t i = 0; i < rules.size(); ++i) {
      if (kindIn(rules[i].kinds, m.kind) && matches(rules[i].pattern, m.field)) {
        rule_used[i] = true;
        expect = rules[i].expect;
        if (expect == Expect::kRefusedNaming) named = rules[i].reason;
        reason = rules[i].reason;
        break;
      }
    }
    const std::string label = source + " " + m.field + " [" + m.kind + ": " + m.what + "]";
    try {
      load(m.yaml);
      if (expect == Expect::kAccepted) {
        ++sum.accepted;
      } else {
        ADD_FAILURE() << label << ": accepted, must be refused naming '" << named << "'\n"
                      << m.yaml;
      }
    } catch (const Error& e) {
      const std::string msg = e.what();
      if (expect == Expect::kAccepted) {
        ADD_FAILURE() << label << ": refused, but valid (" << reason << "): " << msg;
        continue;
      }
      ++sum.refused;
      EXPECT_NE(msg.find("'" + named + "'"), std::string::npos)
          << label << ": the message does not name '" << named << "': " << msg;
      EXPECT_NE(msg.find(source), std::string::npos)
          << label << ": the message does not name the file: " << msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": threw something else than the loader's error: " << e.what();
    }
  }
  for (std::size_t i = 0; i < rules.size(); ++i)
    EXPECT_TRUE(rule_used[i]) << source << ": rule '" << rules[i].pattern << "' [" << rules[i].kinds
                              << "] matches no mutation (stale?)";
  return sum;
}

/// One out-of-range value: `value` (YAML) written at `path` (created when absent: an optional
/// key), refused naming `named` (default: `path`).
struct RangeCase {
  std::string path;
  std::string value;
  std::string named;
};

inline std::vector<Step> parsePath(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
    } else if (path[i] == '[') {
      const std::size_t end = path.find(']', i);
      steps.push_back({"", static_cast<std::size_t>(std::stoul(path.substr(i + 1, end - i - 1)))});
      i = end + 1;
    } else {
      const std::size_t end = path.find_first_of(".[", i);
      steps.push_back({path.substr(i, end - i), 0});
      i = end == std::string::npos ? path.size() : end;
    }
  }
  return steps;
}

/// Writes `value` at `path` in a copy of `text` (intermediate mappings created).
inline std::string withValue(const std::string& text, const std::string& path,
                             const std::string& value) {
  YAML::Node root = YAML::Load(text);
  YAML::Node n = root;
  for (const auto& s : parsePath(path)) {
    YAML::Node next = s.isIndex() ? n[s.index] : n[s.key];
    n.reset(next);
  }
  n = YAML::Load(value);
  return YAML::Dump(root);
}

template <class Error>
std::size_t checkRanges(const std::string& text, const std::string& source,
                        const std::function<void(const std::string& yaml)>& load,
                        const std::vector<RangeCase>& cases) {
  for (const auto& c : cases) {
    const std::string named = c.named.empty() ? c.path : c.named;
    const std::string label = source + " " + c.path + " = " + c.value;
    try {
      load(withValue(text, c.path, c.value));
      ADD_FAILURE() << label << ": accepted, must be refused naming '" << named << "'";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("'" + named + "'"), std::string::npos)
          << label << ": the message does not name '" << named << "': " << msg;
      EXPECT_NE(msg.find(source), std::string::npos) << label << ": no file named: " << msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": threw something else than the loader's error: " << e.what();
    }
  }
  return cases.size();
}

/// Reads a whole file.
inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace config_mutations
