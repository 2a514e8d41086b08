// Vehicle YAML loading and validation: no roscore.
#include <gtest/gtest.h>

#include <cmath>

#include "auriga_trailers/vehicle_config.h"

using namespace auriga_trailers;

namespace {

const char* kMinimal = R"(
tractor:
  type: differential
  max_curvature: .inf
  hitch_offset: 0.6
trailers:
  - name: load_carrier
    length: 1.0
    hitch_offset: 0.3
    hitch_limit: 68.0
)";

/// Replaces the first occurrence of `from` in the minimal file.
std::string variant(const std::string& from, const std::string& to) {
  std::string s = kMinimal;
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("variant: '" + from + "' not found");
  return s.replace(pos, from.size(), to);
}

/// Expects parsing to fail with a message containing every fragment.
void expectRejected(const std::string& yaml, const std::vector<std::string>& fragments) {
  try {
    parseVehicleConfig(yaml, "test.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.yaml"), std::string::npos) << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << msg << "\nmissing: " << f;
  }
}

}  // namespace

TEST(VehicleConfig, MinimalFileIsValidWithDefaults) {
  const VehicleConfig c = parseVehicleConfig(kMinimal);
  EXPECT_EQ(c.tractor.type, SteeringType::kDifferential);
  EXPECT_TRUE(std::isinf(c.tractor.max_curvature));
  EXPECT_DOUBLE_EQ(c.tractor.hitch_offset, 0.6);
  ASSERT_EQ(c.trailers.size(), 1u);
  EXPECT_EQ(c.trailers[0].name, "load_carrier");
  EXPECT_NEAR(c.trailers[0].hitch_limit, 68.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.reverse.on_axle_gain, 2.0);
  EXPECT_NEAR(c.transient.wheel_limit, M_PI / 3, 1e-6);
  EXPECT_NEAR(c.transient.wheel_rate, 240.0 * M_PI / 180.0, 1e-4);
  EXPECT_TRUE(std::isnan(c.reference.forward));
  EXPECT_FALSE(c.onAxle(1));
}

TEST(VehicleConfig, ShippedVehiclesLoad) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig c =
        loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name + ".yaml");
    EXPECT_EQ(c.name, name);
    ASSERT_EQ(c.trailers.size(), 2u);
    EXPECT_NEAR(c.trailers[0].hitch_limit * 180 / M_PI, 68.0, 1e-9);
    EXPECT_NEAR(c.trailers[1].hitch_limit * 180 / M_PI, 43.6, 1e-9);
  }
  // off/on differs from off/off only by trailer 1's axle position.
  const auto a = loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/auriga_off_off.yaml");
  const auto b = loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/auriga_off_on.yaml");
  EXPECT_DOUBLE_EQ(a.tractor.hitch_offset, b.tractor.hitch_offset);
  EXPECT_NEAR(a.trailers[0].length + a.trailers[0].hitch_offset, b.trailers[0].length, 1e-9);
  EXPECT_EQ(b.trailers[0].hitch_offset, 0.0);
  EXPECT_GT(a.trailers[0].hitch_offset, 0.0);
  EXPECT_DOUBLE_EQ(a.trailers[1].length, b.trailers[1].length);
  EXPECT_TRUE(b.onAxle(2));
  EXPECT_FALSE(a.onAxle(2));
}

TEST(VehicleConfig, AckermannNeedsFiniteBoundAndWheelbase) {
  std::string y = variant("type: differential", "type: ackermann");
  expectRejected(y, {"tractor.max_curvature", ".inf", "ackermann"});
  y = variant("type: differential\n  max_curvature: .inf", "type: ackermann\n  max_curvature: 0.4");
  expectRejected(y, {"tractor.wheelbase"});
  y = variant("type: differential\n  max_curvature: .inf",
              "type: ackermann\n  max_curvature: 0.4\n  wheelbase: 2.5");
  const VehicleConfig c = parseVehicleConfig(y);
  EXPECT_EQ(c.tractor.type, SteeringType::kAckermann);
  EXPECT_DOUBLE_EQ(c.tractor.max_curvature, 0.4);
}

TEST(VehicleConfig, InvalidFilesAreRejectedWithKeyValueAndRange) {
  expectRejected("", {"mapping"});
  expectRejected("[1, 2]", {"mapping"});
  expectRejected("tractor: {type: differential", {"not valid YAML"});
  expectRejected(variant("type: differential", "type: tracked"),
                 {"tractor.type", "tracked", "differential, ackermann"});
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: -0.6"),
                 {"tractor.hitch_offset", "-0.6", "allowed [0, 20]"});
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: abc"),
                 {"tractor.hitch_offset", "abc", "not a number"});
  expectRejected(variant("hitch_offset: 0.6\n", ""), {"tractor.hitch_offset", "required"});
  expectRejected(variant("max_curvature: .inf", "max_curvature: 0"),
                 {"tractor.max_curvature", "= 0", "(0, .inf]"});
  expectRejected(variant("max_curvature: .inf", "max_curvature: .nan"), {"tractor.max_curvature"});
  expectRejected(variant("length: 1.0", "length: 0.0"), {"trailers[0].length", "= 0", "(0, 50]"});
  expectRejected(variant("length: 1.0", "length: -1"), {"trailers[0].length", "-1"});
  expectRejected(variant("hitch_limit: 68.0", "hitch_limit: 95"),
                 {"trailers[0].hitch_limit", "95", "deg"});
  expectRejected(variant("hitch_limit: 68.0", "hitch_limit: 0"), {"trailers[0].hitch_limit"});
  expectRejected(variant("    hitch_limit: 68.0\n", ""), {"trailers[0].hitch_limit", "required"});
  expectRejected(variant("  - name: load_carrier\n", "  - length_x: 2\n"),
                 {"trailers[0].name", "required"});
  expectRejected(variant("trailers:\n  - name: load_carrier\n    length: 1.0\n    hitch_offset: "
                         "0.3\n    hitch_limit: 68.0\n",
                         "trailers: []\n"),
                 {"trailers", "non-empty"});
  expectRejected(std::string(kMinimal) +
                     "  - name: load_carrier\n    length: 1\n    hitch_offset: "
                     "0\n    hitch_limit: 40\n",
                 {"trailers[1].name", "used twice"});
  expectRejected(variant("hitch_offset: 0.3", "hitch_offset: 0.3\n    hitch_limt: 3"),
                 {"trailers[0].hitch_limt", "not a known key"});
  expectRejected(std::string(kMinimal) + "tractr: {}\n", {"'tractr'", "not a known key"});
  expectRejected(std::string(kMinimal) + "reverse: {on_axle_gain: 0.8}\n",
                 {"reverse.on_axle_gain", "0.8"});
  expectRejected(std::string(kMinimal) + "transient: {speed: 3.0}\n",
                 {"transient.speed", "max_track_speed"});
  expectRejected(std::string(kMinimal) + "transient: {wheel_rate: -5}\n", {"transient.wheel_rate"});
  expectRejected(std::string(kMinimal) + "transient: {tolerance: 0}\n", {"transient.tolerance"});
  expectRejected(
      variant("hitch_offset: 0.6", "hitch_offset: 0.6\n  body: {front: 0.1, rear: -0.2}"),
      {"tractor.body", "no length"});
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: 0.6\n  body: {width: 0}"),
                 {"tractor.body.width"});
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: 0.6\n  track_width: 0"),
                 {"tractor.track_width"});
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: 0.6\n  control_period: 0.0"),
                 {"tractor.control_period"});
}

TEST(VehicleConfig, MissingFileIsAClearError) {
  try {
    loadVehicleConfig("/nonexistent/vehicle.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/vehicle.yaml"), std::string::npos);
  }
}

// Found by fuzz/fuzz_vehicle_config: a list or a mapping as a key threw yaml-cpp's
// TypedBadConversion, which compute_limits (it catches ConfigError) did not survive.
TEST(VehicleConfig, ListOrMappingKeysAreConfigErrors) {
  expectRejected(variant("hitch_offset: 0.6", "hitch_offset: 0.6\n  [x]: 1"),
                 {"'tractor'", "a list or a mapping as a key"});
  expectRejected(variant("hitch_limit: 68.0", "hitch_limit: 68.0\n    ? {a: 1}\n    : 2"),
                 {"'trailers[0]'", "a list or a mapping as a key"});
  expectRejected(std::string(kMinimal) + "? [reverse]\n: {}\n",
                 {"'(top level)'", "a list or a mapping as a key"});
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
