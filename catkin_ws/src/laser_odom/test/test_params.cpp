// Parameter validation: defaults and the shipped YAML are valid; every bad value is refused with a
// message naming the parameter, its value and the allowed range.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "laser_odom/icp_odometry.h"
#include "laser_odom/params.h"

using laser_odom::IcpOdometryParams;
using laser_odom::ParamError;

namespace {
std::string writeTemp(const std::string& text) {
  char name[] = "/tmp/laser_odom_paramsXXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  std::ofstream(name) << text;
  return name;
}
}  // namespace

TEST(Params, DefaultsAndShippedYamlAreValid) {
  EXPECT_TRUE(laser_odom::validate(IcpOdometryParams()).empty());
  const auto p = laser_odom::loadParamsYaml(std::string(CONFIG_DIR) + "/laser_odom.yaml");
  EXPECT_TRUE(laser_odom::validate(p).empty());
  EXPECT_NEAR(p.record_period, 0.27, 1e-12);
  EXPECT_FALSE(laser_odom::describe(p).empty());
}

TEST(Params, EveryOutOfRangeValueIsRefusedWithItsName) {
  for (const auto& s : laser_odom::paramSpecs()) {
    const double lo = s.spec.range.lo, hi = s.spec.range.hi;
    for (const double yaml_value : {lo - 1.0 - std::abs(lo), hi + 1.0 + std::abs(hi)}) {
      IcpOdometryParams p;
      if (auto d = std::get_if<double IcpOdometryParams::*>(&s.member))
        p.** d = yaml_value * s.spec.scale;
      else
        p.*std::get<int IcpOdometryParams::*>(s.member) = static_cast<int>(yaml_value);
      const auto errors = laser_odom::validate(p);
      ASSERT_FALSE(errors.empty()) << s.key << " = " << yaml_value;
      bool named = false;
      for (const auto& e : errors)
        named |= e.find(std::string("'") + s.key + "'") != std::string::npos &&
                 e.find("is out of range: allowed") != std::string::npos;
      EXPECT_TRUE(named) << s.key << ": " << errors.front();
      EXPECT_THROW(laser_odom::IcpOdometry{p}, ParamError) << s.key;
    }
  }
  IcpOdometryParams p;
  p.point_sigma = std::nan("");
  EXPECT_FALSE(laser_odom::validate(p).empty());
}

TEST(Params, InconsistentCombinationsAndBadAlgorithmAreRefused) {
  IcpOdometryParams p;
  p.icp_algorithm = "gicp";
  ASSERT_EQ(laser_odom::validate(p).size(), 1u);
  EXPECT_NE(laser_odom::validate(p)[0].find("icp_algorithm"), std::string::npos);
  p = IcpOdometryParams();
  p.icp_smallest_threshold_dist = 0.6;
  p.icp_threshold_dist = 0.5;
  EXPECT_FALSE(laser_odom::validate(p).empty());
  p = IcpOdometryParams();
  p.min_correspondences = p.min_points + 1;
  EXPECT_FALSE(laser_odom::validate(p).empty());
}

TEST(Params, YamlRefusesUnknownKeysNonIntegersAndNonNumbers) {
  auto expectRefused = [](const std::string& yaml, const std::string& needle) {
    const std::string f = writeTemp(yaml);
    try {
      laser_odom::loadParamsYaml(f);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    std::remove(f.c_str());
  };
  expectRefused("icp_threshold_distance: 0.5\n", "icp_threshold_distance");
  expectRefused("icp_max_iterations: 2.5\n", "must be an integer");
  expectRefused("icp_max_iterations: 1e12\n", "icp_max_iterations");
  expectRefused("point_sigma: abc\n", "not a number");
  expectRefused("record_period: -0.27\n", "record_period");
  expectRefused("keyframe_rot: 120\n", "keyframe_rot");  // deg
  expectRefused("- a list\n", "must be a mapping");
  // a mapping where a string belongs, a list as a key: refused as ParamError, not yaml-cpp's
  // TypedBadConversion
  expectRefused("icp_algorithm: {lm: 1}\n", "icp_algorithm");
  expectRefused("icp_max_iterations: 10\n? [a, b]\n: 1\n", "not a name");
  EXPECT_THROW(laser_odom::loadParamsYaml("/nonexistent/laser_odom.yaml"), ParamError);
  // degrees at the edge, radians inside
  const std::string f = writeTemp("keyframe_rot: 20\nicp_algorithm: lm\n");
  const auto p = laser_odom::loadParamsYaml(f);
  EXPECT_NEAR(p.keyframe_rot, 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(p.icp_algorithm, "lm");
  std::remove(f.c_str());
}

TEST(VehicleBounds, TheDefaultsAreTheAurigaTractorsOfConfigVehicles) {
  // max_speed, max_yaw_rate and max_acceleration come from the vehicle files without a build
  // dependency on the package that owns them: the defaults (params.h and config/laser_odom.yaml)
  // must be what those files give
  const auto shipped = laser_odom::loadParamsYaml(std::string(CONFIG_DIR) + "/laser_odom.yaml");
  for (const char* v : {"auriga_off_on", "auriga_off_off"}) {
    IcpOdometryParams p;
    const std::string file = std::string(CONFIG_DIR) + "/vehicles/" + v + ".yaml";
    const std::string said = laser_odom::applyVehicleFile(file, p);
    EXPECT_NE(said.find("tractor.max_track_speed"), std::string::npos) << said;
    EXPECT_NE(said.find("tractor.track_width"), std::string::npos) << said;
    EXPECT_NE(said.find("tractor.motor_time_constant"), std::string::npos) << said;
    EXPECT_DOUBLE_EQ(p.max_speed, 1.0) << v;                   // max_track_speed 1.0 m/s
    EXPECT_NEAR(p.max_yaw_rate, 2.0 * 1.0 / 0.55, 1e-9) << v;  // track_width 0.55 m
    EXPECT_NEAR(p.max_acceleration, 1.0 / 0.10, 1e-9) << v;    // motor_time_constant 0.1 s
    const IcpOdometryParams d;
    EXPECT_DOUBLE_EQ(d.max_speed, p.max_speed) << v;
    EXPECT_NEAR(d.max_yaw_rate, p.max_yaw_rate, 1e-9) << v;
    EXPECT_DOUBLE_EQ(d.max_acceleration, p.max_acceleration) << v;
    EXPECT_DOUBLE_EQ(shipped.max_speed, p.max_speed) << v;
    EXPECT_NEAR(shipped.max_yaw_rate * 180.0 / M_PI, p.max_yaw_rate * 180.0 / M_PI, 0.01) << v;
    EXPECT_DOUBLE_EQ(shipped.max_acceleration, p.max_acceleration) << v;
  }
}

TEST(VehicleBounds, AVehicleFileSetsThemAndABadOneIsRefusedByName) {
  const std::string fast = writeTemp(
      "tractor:\n  type: differential\n  track_width: 0.5\n  max_track_speed: 2.0\n"
      "  motor_time_constant: 0.5\n");
  const std::string yaml = writeTemp("vehicle_file: " + fast + "\nmax_speed: 0.3\n");
  const auto p = laser_odom::loadParamsYaml(yaml);
  EXPECT_EQ(p.vehicle_file, fast);
  EXPECT_DOUBLE_EQ(p.max_speed, 2.0);  // the vehicle file's, not the key's
  EXPECT_NEAR(p.max_yaw_rate, 8.0, 1e-12);
  EXPECT_NEAR(p.max_acceleration, 4.0, 1e-12);
  EXPECT_NE(laser_odom::describe(p).find("vehicle_file: " + fast), std::string::npos);
  const std::string car =
      writeTemp("tractor:\n  type: ackermann\n  max_curvature: 0.25\n  max_track_speed: 4.0\n");
  IcpOdometryParams q;
  laser_odom::applyVehicleFile(car, q);
  EXPECT_NEAR(q.max_yaw_rate, 1.0, 1e-12);     // 4 m/s x 0.25 1/m
  EXPECT_DOUBLE_EQ(q.max_acceleration, 10.0);  // no motor_time_constant: the parameter's
  auto refused = [](const std::string& text, const std::string& needle) {
    const std::string f = writeTemp(text);
    IcpOdometryParams r;
    try {
      laser_odom::applyVehicleFile(f, r);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
    std::remove(f.c_str());
  };
  refused("name: x\n", "'tractor' is required");
  refused("tractor:\n  track_width: 0.5\n", "tractor.max_track_speed");
  refused("tractor:\n  max_track_speed: fast\n", "tractor.max_track_speed");
  refused("tractor:\n  max_track_speed: -1\n", "tractor.max_track_speed");
  EXPECT_THROW(laser_odom::loadParamsYaml(writeTemp("vehicle_file: /nonexistent.yaml\n")),
               ParamError);
  // a vehicle faster than the allowed range of max_speed is refused by the range check
  const std::string rocket = writeTemp("tractor:\n  max_track_speed: 80\n");
  EXPECT_THROW(laser_odom::loadParamsYaml(writeTemp("vehicle_file: " + rocket + "\n")), ParamError);
  for (const auto& f : {fast, yaml, car, rocket}) std::remove(f.c_str());
}
