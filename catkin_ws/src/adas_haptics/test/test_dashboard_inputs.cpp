// A person at the wheel, ROS-free: the keyboard's keys -> wheel/pedal/lever (documented values in
// keyboard_driver.h and config/adas/keyboard.yaml), read through a real pseudo-terminal, and the
// shipped evdev mappings (config/adas/devices/*.yaml) -> documented wheel and pedal values against
// a fake kernel device. No roscore.
#include <auriga_trailers/vehicle_config.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>

#include "adas_haptics/evdev_wheel.h"
#include "adas_haptics/keyboard_driver.h"
#include "fake_evdev.h"

namespace kb = adas_haptics::keyboard;
using adas_haptics::EvdevIo;
using adas_haptics::EvdevMapping;
using adas_haptics::EvdevWheel;
using adas_haptics::WheelFeel;

namespace {
constexpr double kDeg = M_PI / 180.0;

kb::KeyboardParams shipped() {
  return kb::loadKeyboardParams(std::string(CONFIG_DIR) + "/adas/keyboard.yaml");
}

using FakeDevice = adas_haptics::test_support::FakeEvdev;

EvdevMapping device(const std::string& name) {
  return adas_haptics::loadEvdevMapping(std::string(CONFIG_DIR) + "/adas/devices/" + name +
                                        ".yaml");
}
}  // namespace

TEST(KeyDecoder, ArrowsWasdAndSplitEscapeSequences) {
  kb::KeyDecoder d;
  auto k = d.feed("\x1b[D\x1b[C\x1b[A\x1b[B", 12);
  ASSERT_EQ(k.size(), 4u);
  EXPECT_EQ(k[0], kb::Key::kLeft);
  EXPECT_EQ(k[1], kb::Key::kRight);
  EXPECT_EQ(k[2], kb::Key::kUp);
  EXPECT_EQ(k[3], kb::Key::kDown);
  k = d.feed("aDwS fRnC", 9);
  const kb::Key want[] = {kb::Key::kLeft,    kb::Key::kRight,   kb::Key::kUp,
                          kb::Key::kDown,    kb::Key::kBrake,   kb::Key::kForward,
                          kb::Key::kReverse, kb::Key::kNeutral, kb::Key::kCentre};
  ASSERT_EQ(k.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(k[i], want[i]) << i;
  // An escape sequence cut between two reads, and the application-mode arrows.
  EXPECT_TRUE(d.feed("\x1b", 1).empty());
  EXPECT_TRUE(d.feed("[", 1).empty());
  k = d.feed("D\x1bOC", 4);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0], kb::Key::kLeft);
  EXPECT_EQ(k[1], kb::Key::kRight);
  EXPECT_TRUE(d.feed("xyz\x1b[5~", 7).empty());  // unknown keys ignored
}

TEST(KeyboardDriver, DocumentedWheelPedalAndLeverValues) {
  const kb::KeyboardParams p = shipped();
  EXPECT_NEAR(p.steer_step, 3 * kDeg, 1e-12);
  kb::KeyboardDriver d(p, 60 * kDeg);
  double t = 0;
  d.update(t);
  // Five presses left: 15 deg to the left (+), held (no spring) within release_delay.
  for (int i = 0; i < 5; ++i) d.press(kb::Key::kLeft, t += 0.033);
  EXPECT_NEAR(d.reading().angle, 15 * kDeg, 1e-12);
  d.update(t + 0.5 * p.release_delay);
  EXPECT_NEAR(d.reading().angle, 15 * kDeg, 1e-12);
  // Released: first-order return, e^-1 after one return_time past the release.
  const double released = t + p.release_delay;
  d.update(released + p.return_time);
  EXPECT_NEAR(d.reading().angle, 15 * kDeg * std::exp(-1.0), 1e-9);
  EXPECT_LT(d.reading().rate, 0.0);
  d.update(released + 10 * p.return_time);
  EXPECT_EQ(d.reading().angle, 0.0);  // back at the centre
  t = released + 10 * p.return_time;
  // Right: negative; the bound in software, at_limit raised.
  for (int i = 0; i < 25; ++i) d.press(kb::Key::kRight, t += 0.033);
  EXPECT_NEAR(d.reading().angle, -60 * kDeg, 1e-12);
  EXPECT_TRUE(d.reading().at_limit);
  d.setLimit(40 * kDeg);  // a tighter bound from the ADAS
  EXPECT_NEAR(d.reading().angle, -40 * kDeg, 1e-12);
  d.press(kb::Key::kCentre, t += 0.01);
  EXPECT_EQ(d.reading().angle, 0.0);
  EXPECT_FALSE(d.reading().at_limit);
  // Pedal in steps of 0.1 within its travel; space releases it.
  EXPECT_EQ(d.reading().pedal, 0.0);
  for (int i = 0; i < 3; ++i) d.press(kb::Key::kUp, t += 0.01);
  EXPECT_NEAR(d.reading().pedal, 0.3, 1e-12);
  d.press(kb::Key::kDown, t += 0.01);
  EXPECT_NEAR(d.reading().pedal, 0.2, 1e-12);
  for (int i = 0; i < 20; ++i) d.press(kb::Key::kUp, t += 0.01);
  EXPECT_EQ(d.reading().pedal, 1.0);
  d.press(kb::Key::kBrake, t += 0.01);
  EXPECT_EQ(d.reading().pedal, 0.0);
  for (int i = 0; i < 3; ++i) d.press(kb::Key::kDown, t += 0.01);
  EXPECT_EQ(d.reading().pedal, 0.0);
  // Lever.
  EXPECT_EQ(d.reading().lever, 0);
  d.press(kb::Key::kReverse, t += 0.01);
  EXPECT_EQ(d.reading().lever, -1);
  d.press(kb::Key::kForward, t += 0.01);
  EXPECT_EQ(d.reading().lever, 1);
  d.press(kb::Key::kNeutral, t += 0.01);
  EXPECT_EQ(d.reading().lever, 0);
  // Bad inputs: refused, named; time going back is ignored.
  EXPECT_THROW(d.setLimit(NAN), auriga_trailers::ConfigError);
  EXPECT_THROW(d.setLimit(-1), auriga_trailers::ConfigError);
  d.press(kb::Key::kLeft, t += 0.01);
  d.update(t - 5);
  EXPECT_NEAR(d.reading().angle, 3 * kDeg, 1e-12);
  try {
    kb::parseKeyboardParams("keyboard: {return_time: 0}");
    FAIL();
  } catch (const auriga_trailers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("return_time"), std::string::npos);
  }
  EXPECT_THROW(kb::parseKeyboardParams("keyboard: {turbo: 1}"), auriga_trailers::ConfigError);
  // a mapping or a list where a scalar belongs: refused as ConfigError, not a yaml-cpp exception
  EXPECT_THROW(kb::parseKeyboardParams("keyboard"), auriga_trailers::ConfigError);
  EXPECT_THROW(kb::parseKeyboardParams("keyboard: {[pedal_step]: 0.1}"),
               auriga_trailers::ConfigError);
}

TEST(RawTerminal, ReadsKeysFromARealPseudoTerminalAndRestoresIt) {
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0) << std::strerror(errno);
  termios before{};
  ASSERT_EQ(tcgetattr(slave, &before), 0);
  ASSERT_TRUE(before.c_lflag & ICANON);
  {
    kb::RawTerminal term(name);
    termios raw{};
    ASSERT_EQ(tcgetattr(slave, &raw), 0);
    EXPECT_FALSE(raw.c_lflag & ICANON);  // keys arrive without Enter
    EXPECT_FALSE(raw.c_lflag & ECHO);
    EXPECT_TRUE(raw.c_lflag & ISIG);  // Ctrl-C still stops roslaunch
    char buf[32];
    EXPECT_EQ(term.read(buf, sizeof buf, 0.01), 0u);  // nothing typed: timeout
    ASSERT_EQ(::write(master, "\x1b[Dw", 4), 4);
    std::size_t n = 0;
    for (int i = 0; i < 50 && n < 4; ++i) n += term.read(buf + n, sizeof buf - n, 0.05);
    ASSERT_EQ(n, 4u);
    kb::KeyDecoder d;
    const auto keys = d.feed(buf, n);
    ASSERT_EQ(keys.size(), 2u);
    EXPECT_EQ(keys[0], kb::Key::kLeft);
    EXPECT_EQ(keys[1], kb::Key::kUp);
  }
  termios after{};
  ASSERT_EQ(tcgetattr(slave, &after), 0);
  EXPECT_EQ(after.c_lflag, before.c_lflag);  // restored
  ::close(master);
  ::close(slave);
  // Not a terminal / missing: clear errors naming the path.
  try {
    kb::RawTerminal t("/dev/null");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/null"), std::string::npos) << e.what();
  }
  EXPECT_THROW(kb::RawTerminal("/nonexistent/tty"), std::runtime_error);
}

TEST(EvdevMappings, ShippedDevicesGiveTheDocumentedWheelAndPedalValues) {
  // G29 and G923: 900 deg lock to lock on ABS_X (grows to the right), pedal on ABS_Y 255 up, 0
  // down, BTN_BASE/BTN_BASE2 forward/reverse. The axes, not the force, are under test here
  // (test_wheel.cpp covers the effects), so the fake has no force capability and ff_mode none.
  for (const char* name : {"logitech_g29", "logitech_g923"}) {
    FakeDevice dev;
    dev.abs[ABS_X] = input_absinfo{32768, 0, 65535, 0, 0, 0};
    dev.abs[ABS_Y] = input_absinfo{255, 0, 255, 0, 0, 0};
    EvdevMapping m = device(name);
    m.ff_mode = adas_haptics::FfMode::kNone;
    WheelFeel feel;
    feel.limit = 180 * kDeg;  // the widest bound a wheel feel accepts
    EvdevWheel w(dev, m, feel);
    w.open();
    dev.push(EV_ABS, ABS_X, 20389);  // 170 deg left: 12379 counts of 65535 over 900 deg
    dev.push(EV_ABS, ABS_Y, 255);
    dev.push(EV_SYN, SYN_REPORT, 0);
    w.poll(0.0);
    EXPECT_NEAR(w.reading().angle, 170 * kDeg, 0.05 * kDeg) << name;
    EXPECT_NEAR(w.reading().pedal, 0.0, 1e-9) << name;
    dev.push(EV_ABS, ABS_X, 45146);  // 170 deg right
    dev.push(EV_ABS, ABS_Y, 0);      // accelerator down
    dev.push(EV_SYN, SYN_REPORT, 0);
    w.poll(0.01);
    EXPECT_NEAR(w.reading().angle, -170 * kDeg, 0.05 * kDeg) << name;
    EXPECT_NEAR(w.reading().pedal, 1.0, 1e-9) << name;
    dev.push(EV_ABS, ABS_X, 32768 - 4369);  // 60 deg left = 4369 counts of 65535 over 900 deg
    dev.push(EV_ABS, ABS_Y, 191);           // a quarter pressed
    dev.push(EV_KEY, BTN_BASE2, 1);         // reverse
    dev.push(EV_SYN, SYN_REPORT, 0);
    w.poll(0.02);
    EXPECT_NEAR(w.reading().angle, 60 * kDeg, 0.05 * kDeg) << name;
    EXPECT_NEAR(w.reading().pedal, 64.0 / 255.0, 1e-9) << name;
    EXPECT_EQ(w.reading().lever, -1) << name;
  }
  // Gamepad: left stick +-60 deg (120 deg range), right trigger 0 up / 255 down, A forward, B
  // reverse, limit in software.
  FakeDevice pad;
  pad.abs[ABS_X] = input_absinfo{0, -32768, 32767, 0, 0, 0};
  pad.abs[ABS_RZ] = input_absinfo{0, 0, 255, 0, 0, 0};
  EvdevWheel g(pad, device("gamepad"), WheelFeel{});
  g.open();
  pad.push(EV_ABS, ABS_X, 16384);  // half right: -30 deg
  pad.push(EV_ABS, ABS_RZ, 255);
  pad.push(EV_KEY, BTN_SOUTH, 1);
  pad.push(EV_SYN, SYN_REPORT, 0);
  g.poll(0.0);
  EXPECT_NEAR(g.reading().angle, -30 * kDeg, 0.01 * kDeg);
  EXPECT_NEAR(g.reading().pedal, 1.0, 1e-9);
  EXPECT_EQ(g.reading().lever, 1);
  pad.push(EV_ABS, ABS_RZ, 0);
  pad.push(EV_KEY, BTN_EAST, 1);
  pad.push(EV_SYN, SYN_REPORT, 0);
  g.poll(0.01);
  EXPECT_NEAR(g.reading().pedal, 0.0, 1e-9);
  EXPECT_EQ(g.reading().lever, -1);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
