// One drive of the validation campaign (campaign_drive.h), without ROS: the spec is refused naming
// what is wrong, a bad vehicle or world is a failed drive (not a crash) with the loader's message,
// a drive is deterministic and its outcome is judged on the true train.
#include <gtest/gtest.h>

#include <string>

#include "auriga_bringup/campaign_drive.h"
#include "auriga_trailers/vehicle_config.h"

namespace c = auriga_bringup::campaign;

namespace {
const std::string kConfig = CONFIG_DIR;

std::string spec(const std::string& extra) {
  return "{\"id\": \"t\", \"seed\": 3, \"vehicle_file\": \"" + kConfig +
         "/vehicles/auriga_off_off.yaml\", \"world_file\": \"" + kConfig +
         "/worlds/flat.yaml\", \"sim_file\": \"" + kConfig +
         "/sim/campaign.yaml\", \"adas_file\": \"" + kConfig +
         "/adas/adas.yaml\", \"wheel_file\": \"" + kConfig +
         "/adas/wheel.yaml\", \"driver_file\": \"" + kConfig + "/adas/driver.yaml\"" + extra + "}";
}

void refused(const std::string& json, const std::string& part) {
  try {
    c::parseDriveSpec(json);
    ADD_FAILURE() << "accepted: " << json;
  } catch (const auriga_trailers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(CampaignDrive, BadSpecsAreRefusedNamingTheKey) {
  EXPECT_NO_THROW(c::parseDriveSpec(spec("")));
  refused(spec(", \"drvier\": \"sim\""), "'drvier' is not a known key");
  refused(spec(", \"driver\": \"reckless\""), "'reckless'");
  refused(spec(", \"direction\": \"sideways\""), "'direction'");
  refused(spec(", \"duration\": -1"), "'duration'");
  refused(spec(", \"assist\": 3"), "'assist'");
  refused(spec(", \"vehicle_yaml\": \"name: x\""), "one of 'vehicle_file' and 'vehicle_yaml'");
  refused("{\"id\": 1}", "'vehicle_file'");
  refused("[1, 2]", "JSON object");
}

TEST(CampaignDrive, ABadVehicleIsAFailedDriveWithTheLoadersMessage) {
  auto s = c::parseDriveSpec(spec(""));
  s.vehicle_file.clear();
  s.vehicle_yaml = "tractor: {type: differential, hitch_offset: 0.5}\ntrailers: []\n";
  const auto r = c::runDrive(s);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.outcome, "error");
  EXPECT_NE(r.error.find("drive t: 'tractor.max_curvature'"), std::string::npos) << r.error;
  EXPECT_NE(c::toJson(r).find("\"ok\":false"), std::string::npos);
}

TEST(CampaignDrive, UnaidedAggressiveReversingJackknifesAndIsDeterministic) {
  const auto s =
      c::parseDriveSpec(spec(", \"driver\": \"aggressive\", \"assist\": false, \"duration\": 20"));
  const auto a = c::runDrive(s), b = c::runDrive(s);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.outcome, "hitch_limit");
  EXPECT_GT(a.violation_hitch, 0);
  EXPECT_EQ(a.min_margin_deg[a.violation_hitch - 1], 0.0);
  EXPECT_EQ(c::toJson(a, false), c::toJson(b, false));
  // the mismatch was drawn (campaign.yaml), within its ranges
  ASSERT_EQ(a.perturbation.at("length_scale").size(), 2u);
  for (double x : a.perturbation.at("length_scale")) {
    EXPECT_GE(x, 0.95);
    EXPECT_LE(x, 1.05);
  }
  EXPECT_NE(a.perturbation.at("length_scale")[0], 1.0);
}

TEST(CampaignDrive, WithoutMismatchThePlantIsTheFileAndTracesAreSampled) {
  const auto r = c::runDrive(
      c::parseDriveSpec(spec(", \"driver\": \"constant\", \"duration\": 5, \"mismatch\": false, "
                             "\"trace_period\": 0.5")));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_NEAR(r.sim_time, 5.0, 1e-9);
  EXPECT_EQ(r.perturbation.at("length_scale"), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(r.perturbation.at("hitch_sensor_bias_deg"), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(r.trace.at("t").size(), 11u);  // 0, 0.5, ..., 5
  EXPECT_EQ(r.trace.at("beta_2_deg").size(), 11u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
