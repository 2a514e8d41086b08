// The haptic wheel's /diagnostics status (no master): the simulated wheel driven against its
// bound, driver input going stale, an evdev device not open, open and lost, each written into a
// DiagnosticStatus.
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include <map>

#include "adas_haptics/wheel_diagnostics.h"
#include "adas_haptics/wheel_model.h"

using adas_haptics::WheelHealth;
using diagnostic_msgs::DiagnosticStatus;

namespace {

diagnostic_updater::DiagnosticStatusWrapper status(const WheelHealth& h) {
  diagnostic_updater::DiagnosticStatusWrapper st;
  adas_haptics::fillStatus(h, st);
  return st;
}

std::string value(const diagnostic_updater::DiagnosticStatusWrapper& st, const std::string& k) {
  for (const auto& kv : st.values)
    if (kv.key == k) return kv.value;
  return "<absent>";
}

TEST(WheelDiagnostics, SimulatedWheelAtItsBoundIsSaturatedNotAFault) {
  adas_haptics::WheelFeel feel;  // the paper's feel
  feel.limit = 30.0 * M_PI / 180.0;
  adas_haptics::SimulatedWheel wheel(feel);
  WheelHealth h;
  h.input_timeout = 0.2;
  h.limit = feel.limit;
  h.range = feel.limit;
  auto st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::OK);
  EXPECT_NE(st.message.find("no driver input yet"), std::string::npos) << st.message;
  // a driver pushing hard for 2 s: the wheel ends against its bound
  for (int k = 0; k < 2000; ++k) wheel.advance(5.0, 1e-3);
  h.input_age = 0.01;
  h.angle = wheel.angle();
  h.rate = wheel.rate();
  h.at_limit = wheel.atLimit();
  ASSERT_TRUE(h.at_limit) << "the wheel did not reach its bound: angle " << wheel.angle();
  st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::OK) << st.message;
  EXPECT_NE(st.message.find("at the bound +-30.0 deg"), std::string::npos) << st.message;
  EXPECT_EQ(value(st, "at the bound"), "yes");
  EXPECT_EQ(value(st, "angle [deg]"), "30.00");
}

TEST(WheelDiagnostics, StaleDriverInputWithholdsTheControls) {
  WheelHealth h;
  h.input_timeout = 0.2;
  h.input_age = 0.35;
  h.withheld = 12;
  const auto st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(st.message, "no driver input for 0.35 s; wheel/controls withheld (the ADAS stops)");
  EXPECT_EQ(value(st, "wheel/controls withheld (periods)"), "12");
}

TEST(WheelDiagnostics, EvdevDeviceLostAndBack) {
  WheelHealth h;
  h.backend = "evdev";
  h.device = "/dev/input/by-id/usb-Logitech_G29-event-joystick";
  auto st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(st.message.rfind("device not open", 0), 0u) << st.message;
  EXPECT_EQ(value(st, "device state"), "not opened yet");
  h.device_open = h.device_ever_open = true;
  st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::OK);
  h.device_open = false;
  h.losses = 1;
  h.device_event = h.device + ": No such device";
  st = status(h);
  EXPECT_EQ(st.level, DiagnosticStatus::ERROR);
  EXPECT_EQ(st.message,
            "device lost: " + h.device_event + "; wheel/controls withheld (the ADAS stops)");
  EXPECT_EQ(value(st, "device state"), "lost");
  EXPECT_EQ(value(st, "device losses"), "1");
  EXPECT_EQ(value(st, "driver input age [s]"), "<absent>");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
