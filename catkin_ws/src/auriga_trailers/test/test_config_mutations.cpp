// Exhaustive negative tests of the vehicle, world and simulator loaders (no roscore): every field
// of every shipped file, mutated (wrong type, NaN, inf, typo sibling, deletion...), must be
// refused with a ConfigError naming the file and the field's path, unless a rule below says why
// the mutation is valid. Then a table of out-of-range values per file. See config_mutations.h.
#include <auriga_common/testing/config_mutations.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

using auriga_trailers::ConfigError;
using namespace config_mutations;

namespace {

std::string config(const std::string& rel) { return std::string(CONFIG_DIR) + "/" + rel; }

void report(const std::string& file, const Summary& s, std::size_t ranges) {
  std::cout << "[mutations] " << file << ": " << s.fields.size() << " fields, " << s.mutations
            << " mutations (" << s.refused << " refused, " << s.accepted << " valid by rule), "
            << ranges << " range cases" << std::endl;
}

// --- vehicles ---------------------------------------------------------------------------------

const std::vector<Rule> kVehicleRules = {
    accepted("name", "string", "free text: the configuration's name"),
    accepted("description", "string", "free text"),
    accepted("trailers[*].name", "string", "free text ('oops' is still unique)"),
    accepted("tractor.max_curvature", "inf",
             "+inf is the documented value of a differential tractor (turns on the spot)"),
    accepted("name,description", "delete", "optional: the name defaults to the file's stem"),
    accepted("tractor.track_width,tractor.max_track_speed,tractor.motor_time_constant,"
             "tractor.control_period",
             "delete", "optional: the default of vehicle_config.h applies"),
    accepted("tractor.body", "section-delete", "optional: the default box applies"),
    accepted("tractor.body.*", "delete", "optional: the default box's side applies"),
    accepted("trailers[*].body", "section-delete",
             "optional: a box derived from length and hitch_offset"),
    accepted("trailers[*].body.*", "delete", "optional: the derived box's side applies"),
    accepted("trailers[*].marker", "section-delete",
             "optional: no fiducial, the hitch is not measured by camera"),
    accepted("trailers[*].marker.id", "delete", "optional: id 0 (ids must stay unique)"),
    accepted("transient,reverse,reference_limits,envelope", "section-delete",
             "optional sections: the defaults of vehicle_config.h apply"),
    accepted("transient.*,reverse.*,reference_limits.*,envelope.*", "delete",
             "optional: the default of vehicle_config.h applies (reference limits: none)"),
};

// A pattern list "a,b" is several rules: expand them (Rule.pattern holds one pattern).
std::vector<Rule> expand(const std::vector<Rule>& rules) {
  std::vector<Rule> out;
  for (const auto& r : rules) {
    std::stringstream s(r.pattern);
    std::string p;
    while (std::getline(s, p, ',')) out.push_back({p, r.kinds, r.expect, r.reason});
  }
  return out;
}

const std::vector<RangeCase> kVehicleRanges = {
    {"tractor.max_curvature", "0", ""},
    {"tractor.max_curvature", "-1", ""},
    {"tractor.hitch_offset", "-0.1", ""},
    {"tractor.hitch_offset", "20.5", ""},
    {"tractor.wheelbase", "-1", ""},
    {"tractor.wheelbase", "21", ""},
    {"tractor.track_width", "0", ""},
    {"tractor.track_width", "10.5", ""},
    {"tractor.max_track_speed", "0", ""},
    {"tractor.max_track_speed", "51", ""},
    // cross-field: the transient test speed must not exceed the top speed
    {"tractor.max_track_speed", "0.4", "transient.speed"},
    {"tractor.motor_time_constant", "-0.01", ""},
    {"tractor.motor_time_constant", "5.5", ""},
    {"tractor.control_period", "0", ""},
    {"tractor.control_period", "1.5", ""},
    // cross-field: the integration step (1 ms by default) must not exceed the control period
    {"tractor.control_period", "0.0005", "transient.integration_step"},
    {"tractor.body.front", "-20.5", ""},
    {"tractor.body.front", "20.5", ""},
    {"tractor.body.front", "-0.62", ""},  // front + rear = 0: no length
    {"tractor.body.rear", "-20.5", ""},
    {"tractor.body.rear", "-0.7", "tractor.body.rear"},
    {"tractor.body.width", "0", ""},
    {"tractor.body.width", "10.5", ""},
    {"tractor.body.height", "0", ""},
    {"tractor.body.height", "10.5", ""},
    {"trailers[0].length", "0", ""},
    {"trailers[0].length", "-1", ""},
    {"trailers[0].length", "50.5", ""},
    {"trailers[0].hitch_offset", "-0.01", ""},
    {"trailers[0].hitch_offset", "20.5", ""},
    {"trailers[0].hitch_limit", "0", ""},
    {"trailers[0].hitch_limit", "-10", ""},
    {"trailers[0].hitch_limit", "90", ""},
    {"trailers[1].hitch_limit", "89.95", ""},
    {"trailers[0].body.width", "0", ""},
    {"trailers[1].body.height", "0", ""},
    {"trailers[1].body.front", "-0.45", ""},   // front + rear = 0
    {"trailers[1].name", "load_carrier", ""},  // used twice
    {"transient.speed", "0", ""},
    {"transient.speed", "1.5", ""},  // above tractor.max_track_speed = 1
    {"transient.wheel_rate", "0", ""},
    {"transient.wheel_rate", "1.0e6", ""},
    {"transient.wheel_limit", "0", ""},
    {"transient.wheel_limit", "181", ""},
    {"transient.settle_distance", "0", ""},
    {"transient.settle_distance", "1001", ""},
    {"transient.margin", "-1", ""},
    {"transient.margin", "46", ""},
    {"transient.tolerance", "0", ""},
    {"transient.tolerance", "0.2", ""},
    {"transient.integration_step", "0", ""},
    {"transient.integration_step", "0.02", ""},  // above tractor.control_period = 0.01
    {"reverse.on_axle_gain", "1", ""},
    {"reverse.on_axle_gain", "0.5", ""},
    {"reverse.on_axle_gain", "101", ""},
    {"reference_limits.forward", "-0.1", ""},
    {"reference_limits.forward", "1001", ""},
    {"reference_limits.backward", "-0.1", ""},
    {"reference_limits.backward", "1001", ""},
    {"tractor.type", "ackermann", "tractor.max_curvature"},  // .inf is invalid for ackermann
};

TEST(ConfigMutations, Vehicles) {
  for (const char* f : {"vehicles/auriga_off_off.yaml", "vehicles/auriga_off_on.yaml"}) {
    const std::string path = config(f), text = readFile(path);
    auto load = [&](const std::string& y) { auriga_trailers::parseVehicleConfig(y, path); };
    const Summary s = check<ConfigError>(text, path, load, expand(kVehicleRules));
    const std::size_t r = checkRanges<ConfigError>(text, path, load, kVehicleRanges);
    report(f, s, r);
    EXPECT_GE(s.fields.size(), 40u);
  }
}

// --- worlds -------------------------------------------------------------------------------------

const std::vector<Rule> kWorldRules = {
    accepted("name,description,zones[*].name,lanes[*].name", "string", "free text"),
    accepted("name,description", "delete", "optional: the name defaults to the file's stem"),
    accepted("zones[*].name,lanes[*].name", "delete", "optional: a default name"),
    accepted("terrains.*.*", "delete", "optional: no slip, no noise (world.h defaults)"),
    accepted("terrains.*", "section-typo", "terrain names are free: a sibling is one terrain more"),
    accepted("lanes[*].cone", "section-delete", "optional: the default cone"),
    accepted("lanes[*].cone.*", "delete", "optional: the default cone's size"),
    accepted("trees[*].radius,walls[*].height", "delete", "optional: the default size (world.h)"),
    accepted("zones,lanes,cones,trees,walls", "section-delete",
             "optional lists: a world without them is valid"),
    // Deleting a terrain makes its users refer to an unknown terrain: they are the ones named.
    refusedNaming("terrains.paved", "section-delete", "default_terrain"),
    refusedNaming("terrains.irregular", "section-delete", "zones[0].terrain"),
    refusedNaming("terrains.ideal", "section-delete", "terrains"),  // none left
};

const std::vector<RangeCase> kWorldRanges = {
    {"start.x", "10001", ""},
    {"start.y", "-10001", ""},
    {"start.yaw", "361", ""},
    {"start.yaw", "-361", ""},
    {"terrains.paved.longitudinal_slip", "-0.6", ""},
    {"terrains.paved.longitudinal_slip", "0.95", ""},
    {"terrains.paved.yaw_slip", "-0.6", ""},
    {"terrains.paved.yaw_slip", "0.95", ""},
    {"terrains.paved.slip_noise", "-0.1", ""},
    {"terrains.paved.slip_noise", "0.6", ""},
    {"terrains.paved.slip_correlation_time", "0", ""},
    {"terrains.paved.slip_correlation_time", "101", ""},
    {"terrains.irregular.hitch_disturbance", "-1", ""},
    {"terrains.irregular.hitch_disturbance", "91", ""},
    {"terrains.irregular.hitch_correlation_time", "0", ""},
    {"terrains.irregular.hitch_correlation_time", "101", ""},
    {"default_terrain", "gravel", ""},
    {"zones[0].terrain", "gravel", ""},
    {"zones[0].polygon", "[[17.0, 6.0], [23.0, 6.0]]", ""},  // fewer than 3 points
    {"zones[0].polygon[0][0]", "10001", ""},
    {"lanes[0].width", "0.4", ""},
    {"lanes[0].width", "51", ""},
    {"lanes[0].cone_spacing", "0.1", ""},
    {"lanes[0].cone_spacing", "101", ""},
    {"lanes[0].cone.radius", "0", ""},
    {"lanes[0].cone.radius", "6", ""},
    {"lanes[0].cone.height", "0", ""},
    {"lanes[0].start.yaw", "361", ""},
    {"lanes[0].path", "[]", ""},
    {"lanes[0].path[0].straight", "0", ""},
    {"lanes[0].path[0].straight", "10001", ""},
    {"lanes[0].path[1].arc", "0", ""},
    {"lanes[0].path[1].angle", "0", ""},  // an arc must turn
    {"lanes[0].path[1].angle", "361", ""},
    {"cones[0].x", "-10001", ""},
    {"cones[0].radius", "0", ""},
    {"cones[0].height", "6", ""},
    {"trees[0].radius", "0", ""},
    {"trees[0].radius", "5.5", ""},
    {"trees[0].height", "0", ""},
    {"trees[0].height", "101", ""},
    {"trees[0].crown_radius", "-1", ""},
    {"trees[0].crown_radius", "21", ""},
    {"walls[0].to", "[-12.0, -6.0]", ""},  // equal to 'from': zero length
    {"walls[0].from[1]", "10001", ""},
    {"walls[0].height", "0", ""},
    {"walls[0].height", "101", ""},
    {"walls[0].thickness", "0", ""},
    {"walls[0].thickness", "11", ""},
};

TEST(ConfigMutations, Worlds) {
  for (const char* f : {"worlds/flat.yaml", "worlds/lane.yaml"}) {
    const std::string path = config(f), text = readFile(path);
    auto load = [&](const std::string& y) { auriga_trailers::sim::parseWorld(y, path); };
    // Rules that only the lane's terrains use are dropped for the flat world and vice versa.
    std::vector<Rule> rules;
    for (const auto& r : expand(kWorldRules)) {
      const bool lane_only = r.pattern == "terrains.paved" || r.pattern == "terrains.irregular" ||
                             r.pattern.rfind("zones", 0) == 0 || r.pattern.rfind("lanes", 0) == 0 ||
                             r.pattern.rfind("cones", 0) == 0 || r.pattern.rfind("trees", 0) == 0;
      const bool flat_only = r.pattern == "terrains.ideal";
      if ((lane_only && std::string(f) == "worlds/flat.yaml") ||
          (flat_only && std::string(f) == "worlds/lane.yaml"))
        continue;
      rules.push_back(r);
    }
    const Summary s = check<ConfigError>(text, path, load, rules);
    std::size_t r = 0;
    if (std::string(f) == "worlds/lane.yaml")
      r = checkRanges<ConfigError>(text, path, load, kWorldRanges);
    report(f, s, r);
  }
}

// --- simulator ----------------------------------------------------------------------------------

const std::vector<Rule> kSimRules = {
    // A range {min, max} needs both ends (the first rule that matches wins).
    {"plant.perturbation.*.min", "delete", Expect::kRefused, ""},
    {"plant.perturbation.*.max", "delete", Expect::kRefused, ""},
    // A list gives one value per hitch: [1, 2] is valid for the two-trailer test vehicle where
    // both values are in range...
    accepted("plant.perturbation.length_scale,plant.perturbation.hitch_offset_scale,"
             "plant.perturbation.hitch_sensor_bias_deg",
             "list,section-list", "a list of one value per hitch (1 and 2 are in range)"),
    // ...and refused naming the element that is not ([-1, 1] m).
    refusedNaming("plant.perturbation.length_offset", "list,section-list",
                  "plant.perturbation.length_offset[1]"),
    refusedNaming("plant.perturbation.hitch_offset_offset", "list,section-list",
                  "plant.perturbation.hitch_offset_offset[1]"),
    accepted("**", "delete,section-delete",
             "every key is optional: missing keys keep the defaults (sim/default.yaml header)"),
};

// The rules of `rules` that some mutation of `text` meets (a file without ranges has no .min to
// delete): the engine fails on a rule that matches nothing, which guards the rules of the files
// that do have them.
std::vector<Rule> applicable(const std::vector<Rule>& rules, const std::string& text) {
  const auto mutations = Generator(text, {}).all();
  std::vector<Rule> out;
  for (const auto& r : expand(rules))
    for (const auto& m : mutations)
      if (kindIn(r.kinds, m.kind) && matches(r.pattern, m.field)) {
        out.push_back(r);
        break;
      }
  return out;
}

// Every shipped simulator file, config/sim/*.yaml.
std::vector<std::string> simFiles() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(config("sim")))
    if (e.path().extension() == ".yaml") out.push_back("sim/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<RangeCase> kSimRanges = {
    {"simulation.step", "0", ""},
    {"simulation.step", "0.011", ""},
    {"simulation.step", "0.003", ""},  // tractor.control_period 0.01 is not a multiple
    {"simulation.real_time_factor", "-1", ""},
    {"simulation.real_time_factor", "1001", ""},
    {"simulation.clock_period", "0", ""},
    {"simulation.clock_period", "0.2", ""},
    {"simulation.clock_period", "0.0005", ""},  // below the step
    {"simulation.seed", "-1", ""},
    {"simulation.seed", "4294967296", ""},
    {"simulation.cmd_timeout", "0", ""},
    {"simulation.cmd_timeout", "11", ""},
    {"simulation.ground_truth_period", "0", ""},
    {"simulation.ground_truth_period", "1.5", ""},
    {"simulation.duration", "-1", ""},
    {"simulation.duration", "1.0e8", ""},
    {"simulation.initial_hitch_angles", "oops", ""},
    {"simulation.initial_hitch_angles", "[0.0]", ""},  // one per trailer
    {"simulation.initial_hitch_angles", "[0.0, 95.0]", "simulation.initial_hitch_angles[1]"},
    {"simulation.initial_hitch_angles", "[0.0, 50.0]", "simulation.initial_hitch_angles[1]"},
    {"simulation.initial_hitch_angles", "[.nan, 0.0]", "simulation.initial_hitch_angles[0]"},
    {"odometry.period", "0", ""},
    {"odometry.period", "1.5", ""},
    {"odometry.tick_distance", "0", ""},
    {"odometry.tick_distance", "0.06", ""},
    {"odometry.scale_error_std", "-0.1", ""},
    {"odometry.scale_error_std", "0.2", ""},
    {"odometry.track_width_error_std", "-0.1", ""},
    {"odometry.track_width_error_std", "0.3", ""},
    {"odometry.speed_noise_std", "-0.1", ""},
    {"odometry.speed_noise_std", "1.5", ""},
    {"odometry.reported_v_std", "0", ""},
    {"odometry.reported_v_std", "11", ""},
    {"odometry.reported_w_std", "0", ""},
    {"odometry.reported_w_std", "11", ""},
    {"odometry.reported_position_drift", "-0.1", ""},
    {"odometry.reported_position_drift", "1.1", ""},
    {"odometry.reported_heading_drift", "-0.1", ""},
    {"odometry.reported_heading_drift", "1.1", ""},
    {"hitch_sensors.period", "0", ""},
    {"hitch_sensors.period", "1.5", ""},
    {"hitch_sensors.front_arm", "0", ""},
    {"hitch_sensors.front_arm", "2.5", ""},
    {"hitch_sensors.rear_arm", "0", ""},
    {"hitch_sensors.rear_arm", "2.5", ""},
    {"hitch_sensors.lateral", "0", ""},
    {"hitch_sensors.lateral", "2.5", ""},
    {"hitch_sensors.lateral", "0.01", ""},  // the draw wire is not invertible over +-68 deg
    {"hitch_sensors.length_noise_std", "-0.1", ""},
    {"hitch_sensors.length_noise_std", "0.02", ""},
    {"hitch_sensors.resolution", "-0.1", ""},
    {"hitch_sensors.resolution", "0.02", ""},
    {"laser.mount_forward", "-2.5", ""},
    {"laser.mount_forward", "2.5", ""},
    {"laser.mount_height", "0", ""},
    {"laser.mount_height", "5.5", ""},
    {"laser.resolution", "0.25", ""},
    {"laser.resolution", "0.7", ""},  // the LMS 200 has 0.5 or 1 deg
    {"laser.resolution", "1.5", ""},
    {"laser.rate", "0", ""},
    {"laser.rate", "76", ""},
    {"laser.rate", "50", ""},  // above 37.5 Hz at 0.5 deg
    {"laser.range_min", "-0.1", ""},
    {"laser.range_min", "81", ""},
    {"laser.range_min", "80", ""},  // not below range_max
    {"laser.range_max", "0", ""},
    {"laser.range_max", "81", ""},
    {"laser.range_noise_std", "-0.1", ""},
    {"laser.range_noise_std", "1.5", ""},
    {"laser.range_resolution", "-0.1", ""},
    {"laser.range_resolution", "0.2", ""},
    {"laser.invalid_probability", "-0.1", ""},
    {"laser.invalid_probability", "1.1", ""},
    {"front_camera.rate", "0", ""},
    {"front_camera.rate", "61", ""},
    {"rear_camera.rate", "0", ""},
    {"rear_camera.rate", "61", ""},
    {"front_camera.enabled", "maybe", ""},
    {"front_camera.x", "51", ""},
    {"front_camera.y", "-51", ""},
    {"front_camera.z", "-1", ""},
    {"front_camera.z", "21", ""},
    {"front_camera.yaw", "361", ""},
    {"front_camera.pan", "361", ""},
    {"front_camera.pan", "200", ""},  // beyond pan_limit (3 rad)
    {"front_camera.tilt", "91", ""},
    {"front_camera.tilt", "-40", ""},                      // below tilt_min (-0.5 rad)
    {"front_camera.tilt_min", "20", "front_camera.tilt"},  // tilt 10 deg below the new minimum
    {"front_camera.tilt_min", "-91", ""},
    {"front_camera.tilt_max", "91", ""},
    {"front_camera.zoom", "0.5", ""},
    {"front_camera.zoom", "20", ""},  // beyond zoom_max 10
    {"front_camera.zoom_max", "0.5", ""},
    {"front_camera.zoom_max", "101", ""},
    {"front_camera.hfov", "0.5", ""},
    {"front_camera.hfov", "171", ""},
    {"front_camera.pan_limit", "-1", ""},
    {"front_camera.pan_limit", "361", ""},
    {"front_camera.width", "8", ""},
    {"front_camera.width", "5000", ""},
    {"front_camera.width", "640.5", ""},
    {"rear_camera.height", "8", ""},
    {"faults.noise_scale", "-1", ""},
    {"faults.noise_scale", "101", ""},
    {"faults.dropout.odom", "-0.1", ""},
    {"faults.dropout.odom", "1.1", ""},
    {"faults.dropout.hitch_angles", "1.1", ""},
    {"faults.dropout.scan", "1.1", ""},
    {"faults.dropout.cameras", "1.1", ""},
    {"faults.hitch_sensors", "[{hitch: 3, mode: stuck}]", "faults.hitch_sensors[0].hitch"},
    {"faults.hitch_sensors", "[{hitch: 0, mode: stuck}]", "faults.hitch_sensors[0].hitch"},
    {"faults.hitch_sensors", "[{hitch: 1.5, mode: stuck}]", "faults.hitch_sensors[0].hitch"},
    {"faults.hitch_sensors", "[{mode: stuck}]", "faults.hitch_sensors[0].hitch"},
    {"faults.hitch_sensors", "[{hitch: 1, mode: frozen}]", "faults.hitch_sensors[0].mode"},
    {"faults.hitch_sensors", "[{hitch: 1}]", "faults.hitch_sensors[0].mode"},
    {"faults.hitch_sensors", "[{hitch: 1, mode: nan, start: -1}]", "faults.hitch_sensors[0].start"},
    {"faults.hitch_sensors", "[{hitch: 1, mode: nan, strat: 1}]", "faults.hitch_sensors[0].strat"},
    {"faults.hitch_sensors", "[oops]", "faults.hitch_sensors[0]"},
    {"plant.perturbation.length_scale", "0.4", ""},
    {"plant.perturbation.length_scale", "2.5", ""},
    {"plant.perturbation.length_scale", "{min: 1.05, max: 0.95}", ""},
    {"plant.perturbation.length_scale", "{min: 0.95, max: 2.5}",
     "plant.perturbation.length_scale.max"},
    {"plant.perturbation.length_scale", "{min: 0.95}", "plant.perturbation.length_scale.max"},
    {"plant.perturbation.length_scale", "[1.0, 1.0, 1.0]", ""},  // one per hitch: two
    {"plant.perturbation.length_scale", "[]", ""},
    {"plant.perturbation.length_offset", "-0.7", ""},  // the sprayer's 0.625 m would be < 0
    {"plant.perturbation.length_offset", "1.5", ""},
    {"plant.perturbation.hitch_offset_scale", "0.4", ""},
    {"plant.perturbation.hitch_offset_offset", "-1.0", ""},  // 0.979 m off-axle would be < 0
    {"plant.perturbation.motor_time_constant_factor", "0.05", ""},
    {"plant.perturbation.motor_time_constant_factor", "11", ""},
    {"plant.perturbation.motor_time_constant_factor", "[1.0, 2.0]", ""},
    {"plant.perturbation.hitch_sensor_bias_deg", "11", ""},
    {"plant.perturbation.hitch_sensor_bias_deg", "[0.5, -11]",
     "plant.perturbation.hitch_sensor_bias_deg[1]"},
    {"plant.perturbation.mean_length", "1.0", ""},
    {"plant.vehicle", "oops", ""},
};

TEST(ConfigMutations, SimulatorParameters) {
  const auto vehicle = auriga_trailers::loadVehicleConfig(config("vehicles/auriga_off_on.yaml"));
  const auto files = simFiles();
  EXPECT_GE(files.size(), 2u);  // default.yaml and campaign.yaml at least
  for (const auto& f : files) {
    const std::string path = config(f), text = readFile(path);
    auto load = [&](const std::string& y) {
      auriga_trailers::sim::parseSimParams(y, vehicle, path);
    };
    const Summary s =
        check<ConfigError>(text, path, load, applicable(kSimRules, text), {"simulation.seed"});
    // The ranges are written into the complete file (the others keep the defaults for the rest).
    const std::size_t r =
        f == "sim/default.yaml" ? checkRanges<ConfigError>(text, path, load, kSimRanges) : 0;
    report(f, s, r);
    if (f == "sim/default.yaml") {
      EXPECT_GE(s.fields.size(), 50u);
    }
  }
}

TEST(ConfigMutations, MissingFilesAreNamed) {
  for (const auto& f : {std::string("/nonexistent/v.yaml")}) {
    try {
      auriga_trailers::loadVehicleConfig(f);
      ADD_FAILURE();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
    try {
      auriga_trailers::sim::loadWorld(f);
      ADD_FAILURE();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
    const auto vehicle = auriga_trailers::loadVehicleConfig(config("vehicles/auriga_off_on.yaml"));
    try {
      auriga_trailers::sim::loadSimParams(f, vehicle);
      ADD_FAILURE();
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
