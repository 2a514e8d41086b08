// Exhaustive negative tests of the adas_haptics parameter loaders (no roscore): every field of
// config/adas/{adas,wheel,driver,dashboard,keyboard}.yaml and config/adas/devices/*.yaml, mutated
// (wrong type, NaN, inf, typo sibling, deletion...), must be refused with a ConfigError naming
// the file and the field's path ('adas.max_speed', 'steering_axis'), unless a rule below says why
// the mutation is valid; then a table of out-of-range values per file. See config_mutations.h
// (auriga_trailers/test).
#include <auriga_common/testing/config_mutations.h>
#include <gtest/gtest.h>

#include <iostream>

#include "adas_haptics/adas_core.h"
#include "adas_haptics/dashboard.h"
#include "adas_haptics/driver_model.h"
#include "adas_haptics/evdev_wheel.h"
#include "adas_haptics/keyboard_driver.h"
#include "adas_haptics/wheel_model.h"

using auriga_trailers::ConfigError;
using namespace config_mutations;

namespace {

std::string config(const std::string& rel) { return std::string(CONFIG_DIR) + "/" + rel; }

void run(const std::string& rel,
         const std::function<void(const std::string&, const std::string&)>& parse,
         const std::vector<Rule>& rules, const std::vector<RangeCase>& ranges,
         const std::vector<std::string>& integers = {}, std::size_t min_fields = 1) {
  const std::string path = config(rel), text = readFile(path);
  auto load = [&](const std::string& y) { parse(y, path); };
  const Summary s = check<ConfigError>(text, path, load, rules, integers);
  const std::size_t r = checkRanges<ConfigError>(text, path, load, ranges);
  std::cout << "[mutations] " << rel << ": " << s.fields.size() << " fields, " << s.mutations
            << " mutations (" << s.refused << " refused, " << s.accepted << " valid by rule), " << r
            << " range cases" << std::endl;
  EXPECT_GE(s.fields.size(), min_fields) << rel;
}

/// The rules of a one-section file (`adas:` ...) whose keys are all optional.
std::vector<Rule> optionalSection(const std::string& section, const std::string& header) {
  return {accepted(section + ".*", "delete", "optional: the default of " + header + " applies"),
          accepted(section, "section-delete",
                   "an empty file: every default of " + header + " (documented there)")};
}

TEST(AdasConfigMutations, Adas) {
  run(
      "adas/adas.yaml",
      [](const std::string& y, const std::string& s) { adas_haptics::parseAdasParams(y, s); },
      optionalSection("adas", "adas_core.h"),
      {{"adas.control_period", "0", ""},
       {"adas.control_period", "0.11", ""},
       {"adas.max_speed", "0", ""},
       {"adas.max_speed", "-0.5", ""},
       {"adas.max_speed", "11", ""},
       {"adas.wheel_limit_deg", "0", ""},
       {"adas.wheel_limit_deg", "181", ""},
       {"adas.forward_limit", "-0.1", ""},
       {"adas.backward_limit", "-0.1", ""},
       {"adas.unaided_max_curvature", "0", ""},
       {"adas.controls_timeout", "0", ""},
       {"adas.controls_timeout", "2.1", ""},
       {"adas.hitch_timeout", "0", ""},
       {"adas.hitch_timeout", "2.1", ""},
       {"adas.hitch_stop_margin_deg", "-1", ""},
       {"adas.hitch_stop_margin_deg", "29", ""},
       {"adas.hitch_sensor_range_deg", "0", ""},
       {"adas.hitch_sensor_range_deg", "181", ""},
       {"adas.wheel_tolerance_deg", "-1", ""},
       {"adas.wheel_tolerance_deg", "29", ""},
       {"adas.standstill_time", "-1", ""},
       {"adas.standstill_time", "5.1", ""},
       {"adas.pedal_release", "-0.1", ""},
       {"adas.pedal_release", "1", ""},
       {"adas.hitch_stuck_deg", "-1", ""},
       {"adas.hitch_stuck_deg", "29", ""},
       {"adas.hitch_disagree_deg", "-1", ""},
       {"adas.hitch_disagree_deg", "29", ""},
       {"adas.hitch_disagree_time", "-0.1", ""},
       {"adas.hitch_disagree_time", "5.1", ""},
       {"adas.camera_min_confidence", "0", ""},
       {"adas.camera_min_confidence", "1.1", ""},
       {"adas.camera_timeout", "0", ""},
       {"adas.camera_timeout", "2.1", ""},
       {"adas.hitch_disagree_action", "trust_me", ""},
       {"adas.degraded_speed_factor", "0", ""},
       {"adas.degraded_speed_factor", "1.1", ""},
       {"adas.assist", "maybe", ""}},
      {}, 15);
}

TEST(AdasConfigMutations, Wheel) {
  run(
      "adas/wheel.yaml",
      [](const std::string& y, const std::string& s) { adas_haptics::parseWheelParams(y, s); },
      optionalSection("wheel", "wheel_model.h"),
      {{"wheel.inertia", "0", ""},
       {"wheel.inertia", "1", ""},
       {"wheel.damping", "-0.1", ""},
       {"wheel.damping", "10", ""},
       {"wheel.stiffness", "-0.1", ""},
       {"wheel.stiffness", "100", ""},
       {"wheel.limit_deg", "0", ""},
       {"wheel.limit_deg", "181", ""},
       {"wheel.publish_rate", "49", ""},
       {"wheel.publish_rate", "1001", ""},
       {"wheel.input_timeout", "0", ""},
       {"wheel.input_timeout", "2.1", ""}},
      {}, 6);
}

TEST(AdasConfigMutations, Driver) {
  run(
      "adas/driver.yaml",
      [](const std::string& y, const std::string& s) { adas_haptics::parseDriverParams(y, s); },
      optionalSection("driver", "driver_model.h"),
      {{"driver.reaction_delay", "-0.1", ""},
       {"driver.reaction_delay", "2.1", ""},
       {"driver.lookahead", "0.2", ""},
       {"driver.lookahead", "21", ""},
       {"driver.max_torque", "0", ""},
       {"driver.max_torque", "21", ""},
       {"driver.torque_rate", "0", ""},
       {"driver.arm_stiffness", "0", ""},
       {"driver.arm_stiffness", "100", ""},
       {"driver.arm_damping", "-0.1", ""},
       {"driver.arm_damping", "10", ""},
       {"driver.cruise_pedal", "-0.1", ""},
       {"driver.cruise_pedal", "1.1", ""},
       {"driver.turn_pedal", "-0.1", ""},
       {"driver.turn_pedal", "1.1", ""},
       {"driver.start_delay", "-0.1", ""},
       {"driver.start_delay", "10.1", ""},
       {"driver.end_distance", "-0.1", ""},
       {"driver.aggressive_hold_min", "-0.1", ""},
       {"driver.aggressive_hold_min", "9", "driver.aggressive_hold_max"},  // above the max
       {"driver.aggressive_hold_max", "0.4", ""},                          // below the min
       {"driver.aggressive_hold_max", "601", ""},
       {"driver.aggressive_pedal", "-0.1", ""},
       {"driver.aggressive_pedal", "1.1", ""},
       {"driver.noise_deg", "-1", ""},
       {"driver.noise_deg", "31", ""},
       {"driver.noise_time", "0", ""},
       {"driver.noise_time", "11", ""},
       {"driver.overshoot", "-0.1", ""},
       {"driver.overshoot", "2.1", ""},
       {"driver.overshoot_time", "0", ""},
       {"driver.overshoot_time", "11", ""}},
      {}, 17);
}

TEST(AdasConfigMutations, Dashboard) {
  namespace db = adas_haptics::dashboard;
  run(
      "adas/dashboard.yaml",
      [](const std::string& y, const std::string& s) { db::parseDashboardParams(y, s); },
      optionalSection("dashboard", "dashboard.h"),
      {{"dashboard.rate", "0.5", ""},
       {"dashboard.rate", "61", ""},
       {"dashboard.width", "159", ""},
       {"dashboard.width", "3841", ""},
       {"dashboard.height", "119", ""},
       {"dashboard.height", "2161", ""},
       {"dashboard.view", "sideways", ""},
       {"dashboard.camera_timeout", "0", ""},
       {"dashboard.camera_timeout", "11", ""},
       {"dashboard.state_timeout", "0", ""},
       {"dashboard.state_timeout", "11", ""},
       {"dashboard.hitch_danger_margin_deg", "-1", ""},
       {"dashboard.hitch_danger_margin_deg", "46", ""},
       // cross-field: the warning margin (15) must not be below the danger margin
       {"dashboard.hitch_danger_margin_deg", "20", "dashboard.hitch_warn_margin_deg"},
       {"dashboard.hitch_warn_margin_deg", "4", ""},
       {"dashboard.hitch_warn_margin_deg", "91", ""},
       {"dashboard.wheel_warn_fraction", "0", ""},
       {"dashboard.wheel_warn_fraction", "1.1", ""},
       // cross-field: the danger fraction (0.97) must not be below the warning fraction
       {"dashboard.wheel_warn_fraction", "0.99", "dashboard.wheel_danger_fraction"},
       {"dashboard.wheel_danger_fraction", "0.5", ""},
       {"dashboard.wheel_danger_fraction", "1.1", ""},
       {"dashboard.path_length", "0", ""},
       {"dashboard.path_length", "51", ""},
       {"dashboard.path_step", "0", ""},
       {"dashboard.path_step", "3", ""},  // above path_length / 2
       {"dashboard.path_width", "0", ""},
       {"dashboard.path_width", "2.1", ""}},
      {"dashboard.width", "dashboard.height"}, 13);
}

TEST(AdasConfigMutations, Keyboard) {
  namespace kb = adas_haptics::keyboard;
  run(
      "adas/keyboard.yaml",
      [](const std::string& y, const std::string& s) { kb::parseKeyboardParams(y, s); },
      optionalSection("keyboard", "keyboard_driver.h"),
      {{"keyboard.steer_step_deg", "0", ""},
       {"keyboard.steer_step_deg", "31", ""},
       {"keyboard.release_delay", "0", ""},
       {"keyboard.release_delay", "2.1", ""},
       {"keyboard.return_time", "0", ""},
       {"keyboard.return_time", "5.1", ""},
       {"keyboard.pedal_step", "0", ""},
       {"keyboard.pedal_step", "1.1", ""},
       {"keyboard.publish_rate", "9", ""},
       {"keyboard.publish_rate", "1001", ""}},
      {}, 5);
}

TEST(AdasConfigMutations, Devices) {
  const std::vector<RangeCase> ranges = {
      {"steering_axis", "ABS_Q", ""},
      {"steering_axis", "none", ""},  // the steering axis is required
      {"steering_range_deg", "9", ""},
      {"steering_range_deg", "3601", ""},
      {"steering_sign", "0", ""},
      {"steering_sign", "2", ""},
      {"pedal_axis", "ABS_Q", ""},
      {"pedal_released", "70000", ""},
      {"pedal_pressed", "-70000", ""},
      {"forward_button", "BTN_NOPE", ""},
      {"reverse_button", "99999", ""},
      {"lever_axis", "ABS_Q", ""},
      {"lever_threshold", "0.01", ""},
      {"lever_threshold", "0.96", ""},
      {"ff_mode", "rumble", ""},
      {"max_torque", "0", ""},
      {"max_torque", "51", ""},
      {"update_rate", "499", ""},
      {"update_rate", "10001", ""},
      {"stop_ramp_deg", "0.05", ""},
      {"stop_ramp_deg", "5.1", ""},
      {"stop_damping", "-0.1", ""},
      {"stop_damping", "1.1", ""},
      {"exit_gain", "-0.1", ""},
      {"exit_gain", "1.1", ""},
      {"exit_autocenter", "1.5", ""},
      {"reconnect_period", "0.01", ""},
      {"reconnect_period", "11", ""},
  };
  for (const char* d : {"gamepad", "logitech_g29", "logitech_g923"}) {
    std::vector<Rule> rules = {
        accepted("device", "string", "free text: any device path (opened at run time)"),
        refusedNaming("device", "delete", "device"),  // a mapping names its device
    };
    if (std::string(d) == "gamepad") {
      // The gamepad's pedal runs 0..255, the reverse of the defaults (255..0): deleting one end
      // leaves both ends equal.
      rules.push_back(refusedNaming("pedal_released", "delete", "pedal_released"));
      rules.push_back(refusedNaming("pedal_pressed", "delete", "pedal_pressed"));
    }
    rules.push_back(accepted("*", "delete", "optional: the default of evdev_wheel.h applies"));
    auto all = ranges;
    all.push_back({"pedal_pressed", std::string(d) == "gamepad" ? "0" : "255", ""});  // == released
    run(
        std::string("adas/devices/") + d + ".yaml",
        [](const std::string& y, const std::string& s) { adas_haptics::parseEvdevMapping(y, s); },
        rules, all, {"steering_sign", "pedal_released", "pedal_pressed"}, 10);
  }
}

TEST(AdasConfigMutations, MissingFilesAreNamed) {
  namespace db = adas_haptics::dashboard;
  namespace kb = adas_haptics::keyboard;
  const std::string f = "/nonexistent/params.yaml";
  const std::vector<std::function<void()>> loaders = {
      [&] { adas_haptics::loadAdasParams(f); },   [&] { adas_haptics::loadWheelParams(f); },
      [&] { adas_haptics::loadDriverParams(f); }, [&] { db::loadDashboardParams(f); },
      [&] { kb::loadKeyboardParams(f); },         [&] { adas_haptics::loadEvdevMapping(f); }};
  for (const auto& load : loaders) {
    try {
      load();
      ADD_FAILURE() << "a missing file was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
