// Haptic wheel: simulated dynamics and the evdev driver against a fake kernel. No roscore.
#include <auriga_trailers/vehicle_config.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>

#include "adas_haptics/evdev_wheel.h"
#include "adas_haptics/wheel_model.h"
#include "fake_evdev.h"

using namespace adas_haptics;
using adas_haptics::test_support::FakeEvdev;

namespace {
constexpr double kDeg = M_PI / 180.0;

FakeEvdev wheelDevice(std::vector<int> ff) {
  FakeEvdev d;
  d.abs[ABS_X] = input_absinfo{32768, 0, 65535, 0, 0, 0};
  d.abs[ABS_Y] = input_absinfo{255, 0, 255, 0, 0, 0};
  d.ff_bits = std::move(ff);
  return d;
}

EvdevMapping g29() {
  return loadEvdevMapping(std::string(CONFIG_DIR) + "/adas/devices/logitech_g29.yaml");
}
/// Raw ABS_X value for a wheel angle [rad] under the G29 mapping (900 deg, sign -1).
int rawFor(double angle) {
  return static_cast<int>(std::lround(32767.5 - angle / (900 * kDeg) * 65535));
}
}  // namespace

TEST(SimulatedWheel, SpringHoldsTheDriversTorque) {
  SimulatedWheel w(WheelFeel{});
  w.advance(0.02, 3.0);
  EXPECT_NEAR(w.angle(), 0.02 / 7.12e-2, 1e-4);
  EXPECT_FALSE(w.atLimit());
}

TEST(SimulatedWheel, StepResponseMatchesTheSecondOrderSolution) {
  const WheelFeel f;
  SimulatedWheel w(f);
  const double tau = 0.02, t = 0.1;
  w.advance(tau, t);
  const double wn = std::sqrt(f.stiffness / f.inertia);
  const double z = f.damping / (2 * std::sqrt(f.stiffness * f.inertia));
  const double wd = wn * std::sqrt(1 - z * z);
  const double exact =
      tau / f.stiffness *
      (1 - std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t)));
  EXPECT_NEAR(w.angle(), exact, 0.01 * exact);
}

TEST(SimulatedWheel, EndStopIsMechanical) {
  const WheelFeel f;
  SimulatedWheel w(f);
  w.advance(0.5, 0.5);  // far more than the spring can hold inside 60 deg
  EXPECT_DOUBLE_EQ(w.angle(), f.limit);
  EXPECT_DOUBLE_EQ(w.rate(), 0.0);
  EXPECT_TRUE(w.atLimit());
  EXPECT_NEAR(w.stopTorque(), -(0.5 - f.stiffness * f.limit), 1e-12);
  // Never past it however hard and long the push.
  w.advance(5.0, 1.0);
  EXPECT_DOUBLE_EQ(w.angle(), f.limit);
  // Released: the spring brings it back towards the centre.
  w.advance(0.0, 2.0);
  EXPECT_LT(std::abs(w.angle()), 1 * kDeg);
}

TEST(SimulatedWheel, NewLimitChangesTheFeel) {
  WheelFeel f;
  SimulatedWheel w(f);
  w.advance(0.5, 0.3);
  f.limit = 40 * kDeg;
  w.setFeel(f);
  EXPECT_DOUBLE_EQ(w.angle(), 40 * kDeg);
  w.advance(0.5, 0.3);
  EXPECT_DOUBLE_EQ(w.angle(), 40 * kDeg);
  f.inertia = -1;
  EXPECT_THROW(w.setFeel(f), auriga_trailers::ConfigError);
}

TEST(EvdevWheel, ShippedMappingsLoadAndBadOnesAreRefused) {
  for (const char* d : {"logitech_g29", "logitech_g923", "gamepad"})
    EXPECT_NO_THROW(loadEvdevMapping(std::string(CONFIG_DIR) + "/adas/devices/" + d + ".yaml"))
        << d;
  EXPECT_THROW(parseEvdevMapping("steering_axis: ABS_Q"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("update_rate: 100"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("ff_mode: rumble"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("steering_axs: ABS_X"), auriga_trailers::ConfigError);
  // found by fuzz/fuzz_adas_params: yaml-cpp exceptions, not ConfigError, escaped for these
  EXPECT_THROW(parseEvdevMapping("device: {path: /dev/input/x}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("steering_axis: [ABS_X]"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("ff_mode: [auto]"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("? [steering_axis]\n: ABS_X"), auriga_trailers::ConfigError);
}

TEST(EvdevWheel, ConditionDeviceGetsSpringDamperAndEndStop) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_SPRING, FF_DAMPER});
  EvdevMapping m = g29();
  m.ff_mode = FfMode::kAuto;
  const WheelFeel feel;
  EvdevWheel w(dev, m, feel);
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kCondition);
  ASSERT_EQ(dev.effects.size(), 3u);
  EXPECT_EQ(dev.played.size(), 3u);
  const ff_effect& spring = dev.effects[0];
  const ff_effect& damper = dev.effects[1];
  const ff_effect& stop = dev.effects[2];
  EXPECT_EQ(spring.type, FF_SPRING);
  EXPECT_EQ(damper.type, FF_DAMPER);
  EXPECT_EQ(stop.type, FF_SPRING);
  // Spring coefficient: k over the device's full torque per half-range.
  const double full = m.max_torque / (0.5 * m.steering_range);
  EXPECT_NEAR(spring.u.condition[0].right_coeff, feel.stiffness / full * 0x7fff, 1.0);
  EXPECT_EQ(spring.u.condition[0].deadband, 0);
  EXPECT_EQ(stop.u.condition[0].right_coeff, 0x7fff);
  // The end stop acts only beyond +-theta_m: deadband = 2 theta_m over the half-range.
  EXPECT_NEAR(stop.u.condition[0].deadband, 2 * feel.limit / (0.5 * m.steering_range) * 0xffff,
              1.0);
  // A new limit re-uploads the same effects with the new deadband.
  WheelFeel tighter = feel;
  tighter.limit = 30 * kDeg;
  w.setFeel(tighter);
  EXPECT_EQ(dev.effects.size(), 3u);
  EXPECT_NEAR(dev.effects[2].u.condition[0].deadband,
              2 * tighter.limit / (0.5 * m.steering_range) * 0xffff, 1.0);
}

TEST(EvdevWheel, ConstantForceDeviceRendersSpringAndStopInSoftware) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT});
  EvdevWheel w(dev, g29(), WheelFeel{});
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kConstant);
  ASSERT_EQ(dev.effects.size(), 1u);
  EXPECT_EQ(dev.effects[0].type, FF_CONSTANT);
  // Wheel turned 30 deg left: the torque pushes it back right, with the spring's value.
  dev.push(EV_ABS, ABS_X, rawFor(30 * kDeg));
  w.poll(0.0);
  EXPECT_NEAR(w.reading().angle, 30 * kDeg, 0.1 * kDeg);
  w.updateForce();
  EXPECT_NEAR(w.renderedTorque(), -7.12e-2 * 30 * kDeg, 1e-3);
  const int level_inside = dev.uploads.back().u.constant.level;
  EXPECT_NE(level_inside, 0);
  // Beyond the limit the stop adds a stiff spring: much more torque, same sense.
  dev.push(EV_ABS, ABS_X, rawFor(65 * kDeg));
  w.poll(1.0);
  w.updateForce();
  EXPECT_LT(w.renderedTorque(), -7.12e-2 * 65 * kDeg - 20.0 * 4 * kDeg);
  EXPECT_TRUE(w.reading().at_limit);
  EXPECT_GT(std::abs(dev.uploads.back().u.constant.level), std::abs(level_inside));
  EXPECT_EQ((dev.uploads.back().u.constant.level > 0), (level_inside > 0));
}

TEST(EvdevWheel, AxesPedalAndLeverButtons) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT});
  EvdevWheel w(dev, g29(), WheelFeel{});
  w.open();
  dev.push(EV_ABS, ABS_Y, 255);  // released
  w.poll(0.0);
  EXPECT_NEAR(w.reading().pedal, 0.0, 1e-9);
  dev.push(EV_ABS, ABS_Y, 0);  // fully pressed
  dev.push(EV_KEY, BTN_BASE2, 1);
  w.poll(0.01);
  EXPECT_NEAR(w.reading().pedal, 1.0, 1e-9);
  EXPECT_EQ(w.reading().lever, -1);
  dev.push(EV_KEY, BTN_BASE, 1);
  dev.push(EV_ABS, ABS_Y, 128);
  w.poll(0.02);
  EXPECT_EQ(w.reading().lever, 1);
  EXPECT_NEAR(w.reading().pedal, 127.0 / 255.0, 1e-9);
  dev.push(EV_ABS, ABS_X, rawFor(-20 * kDeg));  // right
  w.poll(0.03);
  EXPECT_NEAR(w.reading().angle, -20 * kDeg, 0.1 * kDeg);
}

TEST(EvdevWheel, GamepadGetsTheLimitInSoftware) {
  FakeEvdev dev;
  dev.abs[ABS_X] = input_absinfo{0, -32768, 32767, 16, 128, 0};
  dev.abs[ABS_RZ] = input_absinfo{0, 0, 255, 0, 0, 0};
  const EvdevMapping m = loadEvdevMapping(std::string(CONFIG_DIR) + "/adas/devices/gamepad.yaml");
  EvdevWheel w(dev, m, WheelFeel{});
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kNone);
  EXPECT_TRUE(dev.effects.empty());
  dev.push(EV_ABS, ABS_X, -32768);  // full left deflection = +60 deg
  w.poll(0.0);
  EXPECT_NEAR(w.reading().angle, 60 * kDeg, 0.01 * kDeg);
  EXPECT_TRUE(w.reading().at_limit);
  WheelFeel tighter;
  tighter.limit = 45 * kDeg;
  w.setFeel(tighter);
  w.poll(0.01);
  EXPECT_NEAR(w.reading().angle, 45 * kDeg, 1e-9);  // clamped in software
}

TEST(EvdevWheel, MissingDeviceAndMissingCapabilitiesAreClearErrors) {
  FakeEvdev absent = wheelDevice({});
  absent.exists = false;
  EvdevWheel a(absent, g29(), WheelFeel{});
  try {
    a.open();
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("G29"), std::string::npos) << e.what();
  }
  FakeEvdev plain = wheelDevice({});
  EvdevMapping m = g29();
  m.ff_mode = FfMode::kCondition;
  EvdevWheel b(plain, m, WheelFeel{});
  EXPECT_THROW(b.open(), DeviceError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
