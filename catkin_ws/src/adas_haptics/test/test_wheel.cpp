// Haptic wheel: simulated dynamics and the evdev driver against a fake kernel, fed with
// evtest-format recordings of a G29-class wheel and a gamepad (test/evdev/*.txt). No roscore.
#include <auriga_trailers/vehicle_config.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>

#include "adas_haptics/adas_core.h"
#include "adas_haptics/evdev_wheel.h"
#include "adas_haptics/wheel_model.h"
#include "fake_evdev.h"

using namespace adas_haptics;
using adas_haptics::test_support::EvdevRecording;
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

EvdevMapping device(const std::string& name) {
  return loadEvdevMapping(std::string(CONFIG_DIR) + "/adas/devices/" + name + ".yaml");
}
EvdevMapping g29() { return device("logitech_g29"); }

EvdevRecording recording(const std::string& name) {
  return EvdevRecording::load(std::string(EVDEV_DIR) + "/" + name);
}

/// The angle [rad] of a condition effect's axis position `x` (-0x7fff..0x7fff = the travel).
double conditionAngle(double x, const EvdevMapping& m) {
  return m.steering_sign * x / 0x7fff * 0.5 * m.steering_range;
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
  EXPECT_THROW(parseEvdevMapping("device: x\nstop_ramp_deg: 0"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("device: x\nexit_gain: 1.5"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("device: x\nreconnect_period: 0"), auriga_trailers::ConfigError);
  // a mapping or a list where a scalar belongs: refused as ConfigError, not a yaml-cpp exception
  EXPECT_THROW(parseEvdevMapping("device: {path: /dev/input/x}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("steering_axis: [ABS_X]"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("ff_mode: [auto]"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseEvdevMapping("? [steering_axis]\n: ABS_X"), auriga_trailers::ConfigError);
}

TEST(EvdevWheel, ConditionEffectsFollowTheKernelsScaling) {
  // G923 on hid-logitech-hidpp: spring, damper and constant force.
  FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_SPRING, FF_DAMPER, FF_GAIN, FF_AUTOCENTER});
  const EvdevMapping m = device("logitech_g923");
  const WheelFeel feel;
  EvdevWheel w(dev, m, feel);
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kCondition);
  EXPECT_NEAR(w.range(), 450 * kDeg, 1e-9);  // 900 deg lock to lock
  ASSERT_EQ(dev.effects.size(), 4u);         // spring, damper, stop spring, constant (the stop)
  EXPECT_EQ(dev.played.size(), 4u);
  const ff_effect& spring = dev.effects[0];
  const ff_effect& damper = dev.effects[1];
  const ff_effect& stop = dev.effects[2];
  EXPECT_EQ(spring.type, FF_SPRING);
  EXPECT_EQ(damper.type, FF_DAMPER);
  EXPECT_EQ(stop.type, FF_SPRING);
  EXPECT_EQ(dev.effects[3].type, FF_CONSTANT);
  // A coefficient 0x7fff is the device's full torque after half the travel (450 deg): the paper's
  // k = 0.0712 N m/rad on a 2.2 N m wheel is 25 % of that.
  const double full = m.max_torque / (450 * kDeg);
  EXPECT_NEAR(spring.u.condition[0].right_coeff, feel.stiffness / full * 0x7fff, 1.0);
  EXPECT_EQ(spring.u.condition[0].left_coeff, spring.u.condition[0].right_coeff);
  EXPECT_EQ(spring.u.condition[0].deadband, 0);
  EXPECT_EQ(spring.u.condition[0].center, 0);
  EXPECT_EQ(spring.u.condition[0].right_saturation, 0xffff);
  // The stop: full coefficient and saturation, dead zone = center +- deadband (PID Dead Band:
  // the half width over the half travel) = exactly [-60, 60] deg.
  const auto& c = stop.u.condition[0];
  EXPECT_EQ(c.right_coeff, 0x7fff);
  EXPECT_EQ(c.left_coeff, 0x7fff);
  EXPECT_EQ(c.right_saturation, 0xffff);
  EXPECT_EQ(c.left_saturation, 0xffff);
  const double db = c.deadband / 65535.0 * 0x7fff;  // in center units
  EXPECT_NEAR(conditionAngle(c.center - db, m), 60 * kDeg, 0.01 * kDeg);
  EXPECT_NEAR(conditionAngle(c.center + db, m), -60 * kDeg, 0.01 * kDeg);
  // The second axis of the condition gets no force.
  EXPECT_EQ(stop.u.condition[1].right_coeff, 0);
  EXPECT_EQ(stop.u.condition[1].left_coeff, 0);
  // The device's own centring is off and the gain full while we render.
  EXPECT_EQ(dev.autocenter, 0);
  EXPECT_EQ(dev.gain, 0xffff);

  // An asymmetric bound (the ADAS's envelope): the same stop effect, updated in place, with its
  // dead zone exactly on [-20, 50] deg; the right end (-20 deg) is the raw axis' upper side.
  const std::size_t before = dev.uploads.size();
  w.setLimits(-20 * kDeg, 50 * kDeg);
  ASSERT_EQ(dev.uploads.size(), before + 1);
  EXPECT_EQ(dev.uploads.back().id, stop.id);
  const auto& c2 = dev.effects[2].u.condition[0];
  const double db2 = c2.deadband / 65535.0 * 0x7fff;
  EXPECT_NEAR(conditionAngle(c2.center - db2, m), 50 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(conditionAngle(c2.center + db2, m), -20 * kDeg, 0.02 * kDeg);
  // The same bound again, or a new feel with the same k, b and bound: nothing is sent.
  w.setLimits(-20 * kDeg, 50 * kDeg);
  EXPECT_EQ(dev.uploads.size(), before + 1);
  WheelFeel tighter = feel;
  tighter.limit = 30 * kDeg;
  w.setFeel(tighter);  // spring and damper unchanged: only the stop
  ASSERT_EQ(dev.uploads.size(), before + 2);
  EXPECT_EQ(dev.uploads.back().id, stop.id);
  EXPECT_EQ(dev.effects.size(), 4u);
  EXPECT_THROW(w.setLimits(10 * kDeg, -10 * kDeg), auriga_trailers::ConfigError);
  EXPECT_THROW(w.setLimits(NAN, 10 * kDeg), auriga_trailers::ConfigError);

  // Past the bound the device's stop spring is joined by the software stop on FF_CONSTANT: the
  // full torque 1 deg past the bound, pushing back (the raw axis grows to the right: +level).
  dev.frame({{EV_ABS, ABS_X, rawFor(31.1 * kDeg)}});
  w.poll(0.0);
  w.updateForce();
  EXPECT_TRUE(w.reading().at_limit);
  EXPECT_NEAR(w.reading().angle, 31.1 * kDeg, 0.02 * kDeg);
  EXPECT_EQ(dev.effects[3].u.constant.level, 0x7fff);
  dev.frame({{EV_ABS, ABS_X, rawFor(29 * kDeg)}});
  w.poll(1.0);
  w.updateForce();
  EXPECT_FALSE(w.reading().at_limit);
  EXPECT_EQ(dev.effects[3].u.constant.level, 0);  // inside: the device's spring alone
}

TEST(EvdevWheel, ConstantStopReachesTheFullTorqueWithinOneDegree) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_GAIN, FF_AUTOCENTER});
  const EvdevMapping m = g29();
  EvdevWheel w(dev, m, WheelFeel{});
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kConstant);
  ASSERT_EQ(dev.effects.size(), 1u);
  EXPECT_EQ(dev.effects[0].type, FF_CONSTANT);
  EXPECT_EQ(dev.effects[0].direction, 0x4000);
  double t = 0.0;
  auto at = [&](double angle) {
    dev.frame({{EV_ABS, ABS_X, rawFor(angle)}});
    t += 1.0;  // far apart: no rate
    w.poll(t);
    w.updateForce();
    return dev.effects[0].u.constant.level;
  };
  // Inside: the paper's spring, pushing back towards the centre (30 deg left -> to the right).
  at(30 * kDeg);
  EXPECT_NEAR(w.renderedTorque(), -7.12e-2 * 30 * kDeg, 2e-4);
  EXPECT_GT(dev.effects[0].u.constant.level, 0);  // the raw axis grows to the right
  EXPECT_FALSE(w.reading().at_limit);
  // Half a degree past the bound: half the stop's torque on top of the spring.
  at(60.5 * kDeg);
  EXPECT_TRUE(w.reading().at_limit);
  EXPECT_NEAR(w.renderedTorque(), -(0.5 * m.max_torque + 7.12e-2 * 60.5 * kDeg), 0.02);
  // One degree past it, and beyond: the device's full torque.
  EXPECT_EQ(at(61.01 * kDeg), 0x7fff);
  EXPECT_NEAR(w.renderedTorque(), -m.max_torque, 1e-12);
  EXPECT_EQ(at(70 * kDeg), 0x7fff);
  EXPECT_EQ(at(300 * kDeg), 0x7fff);
  EXPECT_NEAR(w.reading().angle, 300 * kDeg, 0.05 * kDeg);  // the reading is not clamped
  EXPECT_EQ(at(-61.01 * kDeg), -0x7fff);
  // A new bound moves the stop at once, without anything uploaded for it.
  w.setLimits(-40 * kDeg, 40 * kDeg);
  EXPECT_EQ(at(41.01 * kDeg), 0x7fff);
  EXPECT_LT(std::abs(at(39 * kDeg)), 0x7fff / 10);
}

TEST(EvdevWheel, ForceIsUploadedOnlyWhenItsLevelChanges) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT});
  EvdevWheel w(dev, g29(), WheelFeel{});
  w.open();
  EXPECT_EQ(w.forceUploads(), 1u);  // the effect itself, at level 0
  dev.frame({{EV_ABS, ABS_X, rawFor(30 * kDeg)}});
  w.poll(0.0);
  w.updateForce();
  const std::size_t after_turn = w.forceUploads();
  EXPECT_EQ(after_turn, 2u);
  // Held still for 0.2 s at 1 kHz: the level does not change, nothing is sent.
  for (int k = 1; k <= 200; ++k) {
    w.poll(k * 1e-3);
    w.updateForce();
  }
  EXPECT_EQ(w.forceUploads(), after_turn);
  // Leaning on the stop with the encoder jittering by a count: saturated, nothing is sent.
  dev.frame({{EV_ABS, ABS_X, rawFor(65 * kDeg)}});
  w.poll(0.3);
  w.updateForce();
  const std::size_t leaning = w.forceUploads();
  for (int k = 1; k <= 100; ++k) {
    dev.frame({{EV_ABS, ABS_X, rawFor(65 * kDeg) + (k % 2)}});
    w.poll(0.3 + k * 1e-3);
    w.updateForce();
  }
  EXPECT_EQ(w.forceUploads(), leaning);
}

TEST(EvdevWheel, GainAndAutocentreAreSetAtOpenAndLeftAsConfiguredAtCloseAndOnError) {
  EvdevMapping m = g29();
  m.exit_gain = 0.75;
  m.exit_autocenter = 0.25;
  {
    FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_GAIN, FF_AUTOCENTER});
    EvdevWheel w(dev, m, WheelFeel{});
    w.open();
    ASSERT_EQ(dev.ff_writes.size(), 2u);
    EXPECT_EQ(dev.autocenter, 0);
    EXPECT_EQ(dev.gain, 0xffff);
    w.close();
    EXPECT_EQ(dev.removed, std::vector<int>{0});
    EXPECT_EQ(dev.autocenter, 16384);
    EXPECT_EQ(dev.gain, 49151);
    EXPECT_EQ(dev.closes, 1);
  }
  {
    // The second upload fails: open() undoes what it had set and closes the device.
    FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_SPRING, FF_DAMPER, FF_GAIN, FF_AUTOCENTER});
    dev.fail_upload_at = 1;
    EvdevMapping c = device("logitech_g923");
    c.exit_gain = 0.75;
    c.exit_autocenter = 0.25;
    EvdevWheel w(dev, c, WheelFeel{});
    try {
      w.open();
      FAIL() << "open succeeded";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("EVIOCSFF"), std::string::npos) << e.what();
      EXPECT_EQ(e.error(), EIO);
    }
    EXPECT_FALSE(w.isOpen());
    EXPECT_EQ(dev.closes, 1);
    EXPECT_EQ(dev.autocenter, 16384);
    EXPECT_EQ(dev.gain, 49151);
    EXPECT_TRUE(dev.effects.empty());  // the one uploaded was removed again
  }
  {
    // The destructor closes too.
    FakeEvdev dev = wheelDevice({FF_CONSTANT, FF_GAIN, FF_AUTOCENTER});
    { EvdevWheel(dev, m, WheelFeel{}).open(); }
    EXPECT_EQ(dev.gain, 49151);
    EXPECT_EQ(dev.autocenter, 16384);
  }
  {
    // No force in use (a gamepad): gain and autocentre are left alone.
    FakeEvdev dev;
    dev.abs[ABS_X] = input_absinfo{0, -32768, 32767, 16, 128, 0};
    dev.abs[ABS_RZ] = input_absinfo{0, 0, 255, 0, 0, 0};
    dev.ff_bits = {FF_RUMBLE, FF_GAIN};
    EvdevWheel w(dev, device("gamepad"), WheelFeel{});
    w.open();
    w.close();
    EXPECT_TRUE(dev.ff_writes.empty());
  }
}

TEST(EvdevWheel, AFrameIsAppliedAtItsSynReportAndOpenStartsFromTheDevicesState) {
  FakeEvdev dev = wheelDevice({FF_CONSTANT});
  dev.abs[ABS_Y].value = 128;   // the pedal is half down when the driver starts
  dev.keys_down = {BTN_BASE2};  // and the reverse button held
  EvdevWheel w(dev, g29(), WheelFeel{});
  w.open();
  EXPECT_NEAR(w.reading().pedal, 127.0 / 255.0, 1e-9);  // EVIOCGABS, not "released"
  EXPECT_EQ(w.reading().lever, 0);                      // a held button is not a press
  dev.push(EV_ABS, ABS_X, rawFor(-20 * kDeg));
  w.poll(0.0);
  EXPECT_NEAR(w.reading().angle, 0.0, 0.02 * kDeg);  // half a frame: not applied
  dev.push(EV_SYN, SYN_REPORT, 0);
  w.poll(0.001);
  EXPECT_NEAR(w.reading().angle, -20 * kDeg, 0.02 * kDeg);
  dev.frame({{EV_KEY, BTN_BASE2, 0}});
  dev.frame({{EV_KEY, BTN_BASE, 1}, {EV_ABS, ABS_Y, 0}});
  w.poll(0.002);
  EXPECT_EQ(w.reading().lever, 1);
  EXPECT_NEAR(w.reading().pedal, 1.0, 1e-9);
  dev.frame({{EV_KEY, BTN_BASE, 0}});
  dev.frame({{EV_KEY, BTN_BASE, 1}});  // a second press clears the direction
  w.poll(0.003);
  EXPECT_EQ(w.reading().lever, 0);
}

TEST(EvdevWheel, GamepadGetsTheBoundInSoftware) {
  FakeEvdev dev;
  dev.abs[ABS_X] = input_absinfo{0, -32768, 32767, 16, 128, 0};
  dev.abs[ABS_RZ] = input_absinfo{0, 0, 255, 0, 0, 0};
  const EvdevMapping m = device("gamepad");
  EvdevWheel w(dev, m, WheelFeel{});
  w.open();
  EXPECT_EQ(w.mode(), FfMode::kNone);
  EXPECT_TRUE(dev.effects.empty());
  EXPECT_NEAR(w.range(), 60 * kDeg, 1e-9);
  dev.frame({{EV_ABS, ABS_X, -32768}});  // full left deflection = +60 deg
  w.poll(0.0);
  EXPECT_NEAR(w.reading().angle, 60 * kDeg, 0.01 * kDeg);
  EXPECT_TRUE(w.reading().at_limit);
  WheelFeel tighter;
  tighter.limit = 45 * kDeg;
  w.setFeel(tighter);
  w.poll(0.01);
  EXPECT_NEAR(w.reading().angle, 45 * kDeg, 1e-9);  // held at the bound in software
  EXPECT_TRUE(w.reading().at_limit);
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
    EXPECT_EQ(e.error(), ENOENT);
  }
  FakeEvdev plain = wheelDevice({});
  EvdevMapping m = g29();
  m.ff_mode = FfMode::kCondition;
  EvdevWheel b(plain, m, WheelFeel{});
  EXPECT_THROW(b.open(), DeviceError);
}

// ------------------------------------------------------------------------------------------------
// Recorded event streams (test/evdev/*.txt) replayed through the fake kernel at 1 kHz
// ------------------------------------------------------------------------------------------------

TEST(EvdevReplay, G29LeanedPastItsBoundReadsOnWithTheFullTorqueAgainstTheDriver) {
  EvdevRecording rec = recording("g29_lean_past_bound.txt");
  EXPECT_EQ(rec.name, "Logitech G29 Driving Force Racing Wheel");
  FakeEvdev dev = rec.device();
  const EvdevMapping m = g29();
  EvdevWheel w(dev, m, WheelFeel{});
  double max_angle = 0.0, first_past = -1.0;
  std::size_t uploads_holding = 0, before_hold = 0;
  for (int k = 0; k <= 2100; ++k) {
    const double t = k * 1e-3;
    rec.playUntil(t, dev);
    const auto st = w.service(t);
    ASSERT_NE(st.event, EvdevWheel::Event::kLost) << st.message;
    ASSERT_TRUE(w.isOpen());
    const WheelReading& r = w.reading();
    max_angle = std::max(max_angle, r.angle);
    // The first reading 1 deg past the bound already gets the device's full torque.
    if (first_past < 0 && r.angle > 61 * kDeg) {
      first_past = t;
      EXPECT_EQ(dev.effects[0].u.constant.level, 0x7fff) << "at " << r.angle / kDeg << " deg";
    }
    if (k == 1350) before_hold = w.forceUploads();
    if (k == 1800) uploads_holding = w.forceUploads() - before_hold;
    if (k == 1500) {  // leaning on the bound
      EXPECT_NEAR(r.angle, 70 * kDeg, 0.05 * kDeg);
      EXPECT_TRUE(r.at_limit);
      EXPECT_EQ(r.lever, -1);
      EXPECT_NEAR(r.pedal, 127.0 / 255.0, 1e-9);
      EXPECT_NEAR(w.renderedTorque(), -m.max_torque, 1e-12);
      EXPECT_NEAR(r.stop_torque, -m.max_torque, 0.01);
      EXPECT_NEAR(w.range(), 450 * kDeg, 1e-9);
    }
  }
  EXPECT_GT(first_past, 0.0);
  EXPECT_NEAR(max_angle, 70 * kDeg, 0.05 * kDeg);
  EXPECT_EQ(uploads_holding, 0u) << "the saturated level was sent again while held";
  // Back inside at 50 deg, still: the spring alone, no stop, not at the bound.
  EXPECT_NEAR(w.reading().angle, 50 * kDeg, 0.05 * kDeg);
  EXPECT_FALSE(w.reading().at_limit);
  EXPECT_NEAR(w.renderedTorque(), -7.12e-2 * 50 * kDeg, 1e-3);
  EXPECT_EQ(w.reading().stop_torque, 0.0);
}

TEST(EvdevReplay, SynDroppedResyncsTheAxesAndButtonsFromTheDevice) {
  EvdevRecording rec = recording("g29_syn_dropped.txt");
  FakeEvdev dev = rec.device();
  EvdevWheel w(dev, g29(), WheelFeel{});
  int k = 0;
  auto runTo = [&](double until) {
    for (; k * 1e-3 <= until + 1e-9; ++k) {
      rec.playUntil(k * 1e-3, dev);
      ASSERT_NE(w.service(k * 1e-3).event, EvdevWheel::Event::kLost);
    }
  };
  runTo(0.105);
  EXPECT_NEAR(w.reading().angle, 20 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(w.reading().pedal, 30.0 / 255.0, 1e-9);
  EXPECT_EQ(w.reading().lever, 0);
  EXPECT_EQ(w.resyncs(), 0u);
  // After SYN_DROPPED ... SYN_REPORT: everything as the device has it now, including what only
  // the dropped events said (the pedal at 145, the forward button held since 0.15 s). The tail
  // of the frame alone would have left the pedal at 225 and no direction.
  runTo(0.205);
  EXPECT_EQ(w.resyncs(), 1u);
  EXPECT_NEAR(w.reading().angle, 38 * kDeg, 0.02 * kDeg);
  EXPECT_NEAR(w.reading().pedal, 110.0 / 255.0, 1e-9);
  EXPECT_EQ(w.reading().lever, 1);
  EXPECT_EQ(w.reading().rate, 0.0);  // no rate across the jump
  // The next full frames are applied as usual.
  runTo(0.225);
  EXPECT_NEAR(w.reading().angle, 40 * kDeg, 0.02 * kDeg);
  EXPECT_EQ(w.resyncs(), 1u);
}

TEST(EvdevReplay, UnpluggedWheelStopsTheAdasWithStaleControlsAndComesBackOnItsOwn) {
  EvdevRecording rec = recording("g29_unplug.txt");
  FakeEvdev dev = rec.device();
  const EvdevMapping m = g29();
  EvdevWheel w(dev, m, WheelFeel{});
  // The ADAS as shipped (controls_timeout 0.2 s), with the curvature limits given.
  AdasParams p = loadAdasParams(std::string(CONFIG_DIR) + "/adas/adas.yaml");
  p.forward_limit = 0.44;
  p.backward_limit = 0.40;
  AdasTransform adas(
      auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/auriga_off_on.yaml"),
      p);
  std::vector<std::pair<double, EvdevWheel::Event>> events;
  std::vector<std::string> messages;
  double stale_at = -1.0, reopened_at = -1.0, moving_again_at = -1.0;
  bool moved_before = false, moved_while_waiting = false;
  std::size_t writes_at_loss = 0, writes_before_reopen = 0;
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * 1e-3;
    rec.playUntil(t, dev);
    const auto st = w.service(t);
    if (st.event != EvdevWheel::Event::kNone) {
      events.emplace_back(t, st.event);
      messages.push_back(st.message);
    }
    if (st.event == EvdevWheel::Event::kLost) writes_at_loss = dev.ff_writes.size();
    if (st.event == EvdevWheel::Event::kOpened && t > 1.0) {
      writes_before_reopen = dev.ff_writes.size() - 2;
      reopened_at = t;
      EXPECT_NEAR(w.reading().pedal, 127.0 / 255.0, 1e-9) << "the pedal read from the device";
      EXPECT_EQ(w.reading().lever, 0) << "the direction must be selected again";
      EXPECT_NEAR(w.reading().angle, 30 * kDeg, 0.05 * kDeg);
    }
    // The nodelet publishes a reading only while the device is open (wheel/controls).
    if (w.isOpen()) {
      const WheelReading& r = w.reading();
      adas.setControls({t, r.angle, r.pedal, r.lever, w.range()});
    }
    if (k % 10 == 0) {
      adas.setHitchAngles(t, {0.0, 0.0});
      const AdasOutput& o = adas.step(t);
      if (t > 0.5 && t < 1.0) moved_before |= !o.stopped && o.cmd.v < -0.1;
      if (t >= 1.0 && stale_at < 0 && o.reason == StopReason::kWheelStale) stale_at = t;
      if (reopened_at > 0 && t < 3.1) moved_while_waiting |= o.cmd.v != 0.0;
      if (t > 3.5 && moving_again_at < 0 && !o.stopped && o.cmd.v < -0.1) moving_again_at = t;
      if (stale_at > 0 && t < 2.5) {
        EXPECT_EQ(o.cmd.v, 0.0) << "moving at " << t << " s";
      }
    }
  }
  EXPECT_TRUE(moved_before);
  // Lost at the pull, with ENODEV named; attempts every 0.5 s; open again at the first attempt
  // after it is back (2.3 s -> 2.5 s).
  ASSERT_GE(events.size(), 5u);
  EXPECT_EQ(events[0].second, EvdevWheel::Event::kOpened);
  EXPECT_EQ(events[1].second, EvdevWheel::Event::kLost);
  EXPECT_NEAR(events[1].first, 1.0, 1e-9);
  EXPECT_NE(messages[1].find("No such device"), std::string::npos) << messages[1];
  EXPECT_NE(messages[1].find(m.device), std::string::npos) << messages[1];
  EXPECT_EQ(events[2].second, EvdevWheel::Event::kOpenFailed);
  EXPECT_NEAR(events[2].first, 1.5, 1.5e-3);
  EXPECT_EQ(events[3].second, EvdevWheel::Event::kOpenFailed);
  EXPECT_EQ(events[4].second, EvdevWheel::Event::kOpened);
  EXPECT_NEAR(reopened_at, 2.5, 1.5e-3);
  EXPECT_NE(messages[4].find("after the loss"), std::string::npos) << messages[4];
  // The ADAS saw stale controls within its timeout and stopped.
  EXPECT_GT(stale_at, 1.0);
  EXPECT_LE(stale_at, 1.0 + p.controls_timeout + p.control_period + 1e-9);
  // Nothing written to the gone device; gain and autocentre set again on the new one, the
  // effect uploaded again (a new device numbers its effects from 0).
  EXPECT_EQ(writes_before_reopen, writes_at_loss);
  EXPECT_EQ(dev.ff_writes.size(), writes_at_loss + 2);
  EXPECT_EQ(dev.gain, 0xffff);
  EXPECT_EQ(dev.autocenter, 0);
  EXPECT_EQ(dev.effects.size(), 1u);
  EXPECT_EQ(dev.effects.begin()->first, 0);
  // Back, with the pedal still down: standing until released and reverse selected again.
  EXPECT_FALSE(moved_while_waiting);
  EXPECT_GT(moving_again_at, 3.5);
  EXPECT_LT(moving_again_at, 3.7);
}

TEST(EvdevReplay, GamepadHeldAtTheBoundResyncsAfterAnOverflowAndReconnects) {
  EvdevRecording rec = recording("gamepad_drop_unplug.txt");
  FakeEvdev dev = rec.device();
  const EvdevMapping m = device("gamepad");
  EvdevWheel w(dev, m, WheelFeel{});
  std::vector<EvdevWheel::Event> events;
  int k = 0;
  auto runTo = [&](double until) {
    for (; k * 1e-3 <= until + 1e-9; ++k) {
      rec.playUntil(k * 1e-3, dev);
      const auto st = w.service(k * 1e-3);
      if (st.event != EvdevWheel::Event::kNone) events.push_back(st.event);
    }
  };
  runTo(0.15);
  EXPECT_EQ(w.mode(), FfMode::kNone);
  EXPECT_EQ(w.reading().lever, 1);
  runTo(0.35);
  EXPECT_NEAR(w.reading().angle, 60 * kDeg, 1e-9);  // full left: at the bound
  EXPECT_TRUE(w.reading().at_limit);
  EXPECT_NEAR(w.reading().pedal, 128.0 / 255.0, 1e-9);
  runTo(0.45);
  EXPECT_EQ(w.resyncs(), 1u);
  EXPECT_NEAR(w.reading().angle, -1.0 * (-29000 + 0.5) / 65535 * 120 * kDeg, 1e-6);
  EXPECT_FALSE(w.reading().at_limit);
  EXPECT_NEAR(w.reading().pedal, 200.0 / 255.0, 1e-9);
  EXPECT_EQ(w.reading().lever, -1);  // B pressed while the queue overflowed
  runTo(1.05);
  EXPECT_FALSE(w.isOpen());
  runTo(2.05);
  EXPECT_TRUE(w.isOpen());
  const std::vector<EvdevWheel::Event> want = {EvdevWheel::Event::kOpened, EvdevWheel::Event::kLost,
                                               EvdevWheel::Event::kOpenFailed,
                                               EvdevWheel::Event::kOpened};
  EXPECT_EQ(events, want);
  EXPECT_NEAR(w.reading().angle, -30 * kDeg, 0.01 * kDeg);  // the stick moved while away
  EXPECT_NEAR(w.reading().pedal, 0.0, 1e-9);
  EXPECT_EQ(w.reading().lever, 0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
