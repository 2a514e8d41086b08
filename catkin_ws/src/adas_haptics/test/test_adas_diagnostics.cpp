// The ADAS transform's /diagnostics status (no master): a safety stop is an error naming its
// reason, waiting for the driver a warning, running OK, the envelope's recovery a warning.
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include "adas_haptics/adas_diagnostics.h"

using adas_haptics::AdasOutput;
using adas_haptics::StopReason;
using diagnostic_msgs::DiagnosticStatus;

namespace {
diagnostic_updater::DiagnosticStatusWrapper status(const AdasOutput& o) {
  diagnostic_updater::DiagnosticStatusWrapper st;
  adas_haptics::fillStatus(o, true, st);
  return st;
}
std::string value(const diagnostic_updater::DiagnosticStatusWrapper& st, const std::string& k) {
  for (const auto& kv : st.values)
    if (kv.key == k) return kv.value;
  return "<absent>";
}
}  // namespace

TEST(AdasDiagnostics, LevelsFollowTheStopReason) {
  AdasOutput o;  // standing, no direction yet
  EXPECT_EQ(status(o).level, DiagnosticStatus::WARN);
  o.reason = StopReason::kWaitingPedalRelease;
  EXPECT_EQ(status(o).level, DiagnosticStatus::WARN);
  o.reason = StopReason::kHitchStale;
  o.detail = "hitch angles 0.45 s old";
  const auto st = status(o);
  EXPECT_EQ(st.level, DiagnosticStatus::ERROR);
  EXPECT_NE(st.message.find(adas_haptics::toString(StopReason::kHitchStale)), std::string::npos)
      << st.message;
  EXPECT_NE(st.message.find("0.45 s old"), std::string::npos) << st.message;
  o.stopped = false;
  o.reason = StopReason::kOk;
  o.direction = -1;
  o.g_m = 0.4;
  o.g_s = 0.2;
  EXPECT_EQ(status(o).level, DiagnosticStatus::OK);
  EXPECT_EQ(value(status(o), "direction"), "reverse");
  EXPECT_EQ(value(status(o), "g_s [1/m]"), "0.200");
}

TEST(AdasDiagnostics, TheEnvelopeSaysWhenItSteersOrRecovers) {
  AdasOutput o;
  o.stopped = false;
  o.reason = StopReason::kOk;
  o.direction = 1;
  o.envelope_active = true;
  auto st = status(o);
  EXPECT_EQ(st.level, DiagnosticStatus::OK);
  EXPECT_NE(st.message.find("envelope"), std::string::npos) << st.message;
  EXPECT_EQ(value(st, "envelope active"), "true");
  o.envelope_safe = false;
  EXPECT_EQ(status(o).level, DiagnosticStatus::WARN);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
