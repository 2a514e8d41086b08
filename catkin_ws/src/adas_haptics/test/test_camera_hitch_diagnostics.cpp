// The CameraHitch nodelet's /diagnostics status per hitch (no master): OK with a confident
// reading, WARN naming why there is none, STALE for missing or late frames.
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include "adas_haptics/camera_hitch_diagnostics.h"

using adas_haptics::CameraHitchHealth;
using diagnostic_msgs::DiagnosticStatus;

namespace {
diagnostic_updater::DiagnosticStatusWrapper status(const CameraHitchHealth& h, double now) {
  diagnostic_updater::DiagnosticStatusWrapper st;
  adas_haptics::fillStatus(h, now, 0.5, 0.5, st);
  return st;
}
std::string value(const diagnostic_updater::DiagnosticStatusWrapper& st, const std::string& k) {
  for (const auto& kv : st.values)
    if (kv.key == k) return kv.value;
  return "<absent>";
}
CameraHitchHealth reading() {
  CameraHitchHealth h;
  h.hitch = 2;
  h.topic = "/hitch_camera_2/image_raw";
  h.mount_known = true;
  h.last_arrival = 10.02;
  h.last_stamp = 10.0;
  h.last_valid = true;
  h.angle = 0.2;
  h.confidence = 0.9;
  h.frames = 150;
  h.readings = 149;
  return h;
}
}  // namespace

TEST(CameraHitchDiagnostics, AConfidentReadingIsOk) {
  const auto st = status(reading(), 10.05);
  EXPECT_EQ(st.level, DiagnosticStatus::OK) << st.message;
  EXPECT_NE(st.message.find("hitch_2"), std::string::npos) << st.message;
  EXPECT_EQ(value(st, "angle [deg]"), "11.46");
  EXPECT_EQ(value(st, "latency [s]"), "0.020");
  EXPECT_EQ(value(st, "frames"), "150");
  EXPECT_EQ(value(st, "readings"), "149");
}

TEST(CameraHitchDiagnostics, NoReadingWarnsWithTheEstimatorsReason) {
  CameraHitchHealth h = reading();
  h.last_valid = false;
  h.last_reason = "no marker 1 in the image (occluded, covered lens, or out of view)";
  auto st = status(h, 10.05);
  EXPECT_EQ(st.level, DiagnosticStatus::WARN);
  EXPECT_NE(st.message.find(h.last_reason), std::string::npos) << st.message;
  EXPECT_EQ(value(st, "angle [deg]"), "none");
  EXPECT_EQ(value(st, "confidence"), "0.00");
  h = reading();
  h.confidence = 0.3;  // a dirty marker: a reading the ADAS does not use
  st = status(h, 10.05);
  EXPECT_EQ(st.level, DiagnosticStatus::WARN);
  EXPECT_NE(st.message.find("not used"), std::string::npos) << st.message;
  h = reading();
  h.mount_known = false;
  EXPECT_EQ(status(h, 10.05).level, DiagnosticStatus::WARN);
}

TEST(CameraHitchDiagnostics, MissingOrLateFramesAreStale) {
  CameraHitchHealth h;
  h.hitch = 1;
  h.topic = "/hitch_camera_1/image_raw";
  auto st = status(h, 3.0);
  EXPECT_EQ(st.level, DiagnosticStatus::STALE);
  EXPECT_NE(st.message.find("no image yet"), std::string::npos) << st.message;
  EXPECT_EQ(value(st, "frame age [s]"), "never");
  // The last image 0.8 s ago: the camera stopped.
  st = status(reading(), 10.82);
  EXPECT_EQ(st.level, DiagnosticStatus::STALE);
  EXPECT_NE(st.message.find("0.80 s ago"), std::string::npos) << st.message;
  // Frames arrive, but 0.6 s after they were taken: late, even with a reading.
  h = reading();
  h.last_arrival = 10.6;
  st = status(h, 10.62);
  EXPECT_EQ(st.level, DiagnosticStatus::STALE);
  EXPECT_NE(st.message.find("late"), std::string::npos) << st.message;
  // Just within the timeout: a reading again.
  h.last_arrival = 10.45;
  EXPECT_EQ(status(h, 10.5).level, DiagnosticStatus::OK);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
