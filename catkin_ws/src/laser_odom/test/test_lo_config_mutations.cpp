// Exhaustive negative test of config/laser_odom.yaml (no roscore): every key, mutated (wrong type,
// NaN, inf, typo sibling, deletion, a fraction for an integer), is refused with a ParamError naming
// the file and the key, through the same checks as the node's (core + adapter keys), unless a rule
// below says why the mutation is valid. The range cases come from the file's own documentation:
// each "(lo..hi)" in a key's comment, with a value just outside on both sides, and the documented
// range must be the one the code checks. See auriga_common/testing/config_mutations.h.
#include <auriga_common/testing/config_mutations.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <regex>

#include "laser_odom/params.h"
#include "laser_odom/ros_adapter.h"

using laser_odom::ParamError;
using namespace config_mutations;

namespace {

const std::string kFile = std::string(CONFIG_DIR) + "/laser_odom.yaml";

/// Where the mutated copies are written (the loader reads files): the messages must name it.
std::string tempFile() {
  static const std::string f = "/tmp/laser_odom_mutation_" + std::to_string(getpid()) + ".yaml";
  return f;
}

void load(const std::string& yaml) {
  std::ofstream(tempFile()) << yaml;
  laser_odom::IcpOdometryParams core;
  laser_odom::AdapterParams adapter;
  laser_odom::loadParamsYaml(tempFile(), core, adapter);
}

const std::vector<std::string> kIntegers = {
    "icp_max_iterations", "icp_corresponding_points_decimation",
    "scan_decimation",    "refine_iterations",
    "normal_window",      "min_points",
    "min_correspondences"};

TEST(LaserOdomConfigMutations, EveryKeyOfTheShippedFile) {
  const std::vector<Rule> rules = {
      accepted("map_frame,odom_frame,base_frame", "string",
               "free text: 'oops' is a valid frame id"),
      accepted("*", "delete", "optional: the default of params.h / ros_adapter.h applies"),
  };
  std::vector<Rule> expanded;
  for (const auto& r : rules) {
    std::stringstream s(r.pattern);
    std::string p;
    while (std::getline(s, p, ',')) expanded.push_back({p, r.kinds, r.expect, r.reason});
  }
  const Summary s = check<ParamError>(readFile(kFile), tempFile(), load, expanded, kIntegers);
  std::cout << "[mutations] laser_odom.yaml: " << s.fields.size() << " fields, " << s.mutations
            << " mutations (" << s.refused << " refused, " << s.accepted << " valid by rule)"
            << std::endl;
  // every top-level key of the file was mutated
  std::size_t keys = 0;
  std::istringstream in(readFile(kFile));
  for (std::string l; std::getline(in, l);)
    if (std::regex_search(l, std::regex(R"(^\w+:)"))) ++keys;
  EXPECT_GE(keys, 40u);
  EXPECT_EQ(s.fields.size(), keys);
  std::remove(tempFile().c_str());
}

TEST(LaserOdomConfigMutations, DocumentedRangesAreTheCheckedOnes) {
  const std::string text = readFile(kFile);
  // key: value   # ... (lo..hi) ...
  const std::regex line(R"(^(\w+):[^#]*#.*\(([-+0-9.eE]+)\.\.([-+0-9.eE]+)[,)])");
  std::map<std::string, std::pair<double, double>> documented;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line))
      documented[m[1]] = {std::stod(m[2].str()), std::stod(m[3].str())};
  }
  // The documentation matches the core's table (min_correspondences: "<= min_points" only).
  for (const auto& spec : laser_odom::paramSpecs()) {
    if (std::string(spec.key) == "min_correspondences") continue;
    auto it = documented.find(spec.key);
    ASSERT_NE(it, documented.end()) << spec.key << ": no (lo..hi) in its comment";
    EXPECT_DOUBLE_EQ(it->second.first, spec.spec.range.lo) << spec.key;
    EXPECT_DOUBLE_EQ(it->second.second, spec.spec.range.hi) << spec.key;
  }
  // Just outside each documented range, both sides (integers stay integers).
  std::vector<RangeCase> cases;
  for (const auto& [key, range] : documented) {
    const bool integer = std::find(kIntegers.begin(), kIntegers.end(), key) != kIntegers.end();
    double d = 0.01 * std::max({std::abs(range.first), std::abs(range.second), 1.0});
    if (integer) d = std::max(1.0, std::round(d));
    std::ostringstream lo, hi;
    lo << range.first - d;
    hi << range.second + d;
    cases.push_back({key, lo.str(), ""});
    cases.push_back({key, hi.str(), ""});
  }
  // Cross-field and non-numeric cases.
  cases.push_back({"icp_smallest_threshold_dist", "0.6", ""});  // above icp_threshold_dist 0.5
  cases.push_back({"min_correspondences", "41", ""});           // above min_points 40
  cases.push_back({"min_correspondences", "2", ""});
  cases.push_back({"icp_algorithm", "gicp", ""});
  cases.push_back({"map_frame", "/map", ""});
  cases.push_back({"map_frame", "odom", ""});  // the frames must differ
  cases.push_back({"base_frame", "base link", ""});
  cases.push_back({"publish_tf", "maybe", ""});
  const std::size_t n = checkRanges<ParamError>(text, tempFile(), load, cases);
  std::cout << "[mutations] laser_odom.yaml: " << documented.size() << " documented ranges, " << n
            << " range cases" << std::endl;
  EXPECT_GE(documented.size(), 38u);
  std::remove(tempFile().c_str());
}

TEST(LaserOdomConfigMutations, MissingFileIsNamed) {
  laser_odom::IcpOdometryParams core;
  laser_odom::AdapterParams adapter;
  try {
    laser_odom::loadParamsYaml("/nonexistent/laser_odom.yaml", core, adapter);
    ADD_FAILURE();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/laser_odom.yaml"), std::string::npos)
        << e.what();
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
