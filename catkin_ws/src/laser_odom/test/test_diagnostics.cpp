// laser_odom's /diagnostics status (no master): the adapter fed the synthetic lane run with
// receipt times, as the nodelet feeds it, then odometry silent (ICP_ONLY), then both sensors
// silent; the status written from its health at each stage.
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "adapter_messages.h"
#include "laser_odom/diagnostics.h"
#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

using diagnostic_msgs::DiagnosticStatus;

namespace {

std::map<std::string, std::string> values(const diagnostic_updater::DiagnosticStatusWrapper& st) {
  std::map<std::string, std::string> m;
  for (const auto& kv : st.values) m[kv.key] = kv.value;
  return m;
}

diagnostic_updater::DiagnosticStatusWrapper status(const laser_odom::LaserOdomHealth& h) {
  diagnostic_updater::DiagnosticStatusWrapper st;
  laser_odom::fillStatus(h, st);
  return st;
}

TEST(LaserOdomDiagnostics, MessageRateOverTheNodesClock) {
  EXPECT_DOUBLE_EQ(laser_odom::messageRate(100, 10.0, 137, 11.0), 37.0);
  EXPECT_DOUBLE_EQ(laser_odom::messageRate(0, 0.0, 10, 0.5), 20.0);
  EXPECT_TRUE(std::isnan(laser_odom::messageRate(5, 3.0, 9, 3.0)));  // the clock stands
  EXPECT_TRUE(std::isnan(laser_odom::messageRate(5, NAN, 9, 3.0)));
}

TEST(LaserOdomDiagnostics, StatusFollowsTheSensors) {
  std::mt19937 rng(5);
  synth::LaneMotion motion;
  motion.duration = 8.0;
  const auto samples = synth::simulateMotion(motion, synth::DriftingOdometry(), 0.001, rng);
  laser_odom::LaserOdomRos lo{laser_odom::IcpOdometryParams(), laser_odom::AdapterParams()};
  const synth::World world = synth::laneWorld();
  synth::LaserModel m;
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);

  // nothing yet: waiting
  auto st = status(lo.health());
  EXPECT_EQ(st.level, DiagnosticStatus::WARN);
  EXPECT_EQ(st.message.rfind("WAITING", 0), 0u) << st.message;
  EXPECT_EQ(values(st)["last ICP match, scan stamp [s]"], "none yet");

  // odometry every 30 ms, a scan every 27 ms; odometry silent from 4 s, the laser from 6 s
  laser_odom::LaserOdomHealth at3, at5;
  for (size_t k = 0; k < samples.size() && samples[k].t < 6.0; ++k) {
    const auto& s = samples[k];
    if (k % 30 == 0 && s.t < 4.0) {
      EXPECT_EQ(lo.addOdom(adapter_messages::makeOdom(s.t, s.odom), s.t), "");
      lo.processReady(s.t);
    }
    if (k % 27 == 0) {
      const auto ranges = synth::simulateRanges(world, s.truth, m, rng);
      EXPECT_EQ(
          lo.addScan(adapter_messages::makeScan(s.t, ranges, -M_PI / 2, M_PI / 360), mount, s.t),
          "");
      lo.processReady(s.t);
    }
    if (k == 3000) at3 = lo.health();
    if (k == 5000) at5 = lo.health();
  }

  // both sensors arriving: OK, the ICP match of the last scans
  st = status(at3);
  EXPECT_EQ(st.level, DiagnosticStatus::OK) << st.message;
  EXPECT_EQ(st.message.rfind("OK", 0), 0u) << st.message;
  EXPECT_EQ(at3.mode, "NORMAL");
  EXPECT_EQ(at3.scans, 112u);  // k = 0, 27, ..., 2997
  EXPECT_EQ(at3.odom, 101u);   // k = 0, 30, ..., 3000
  EXPECT_EQ(at3.scans_refused + at3.odom_refused, 0u);
  ASSERT_TRUE(at3.last_icp.has_value());
  EXPECT_NEAR(*at3.last_icp, 2.997, 0.1);  // matched as odometry covers it
  EXPECT_GT(at3.points, 40);
  EXPECT_GT(at3.last_icp_wall, 0.0);
  EXPECT_NEAR(at3.scan_interval, 0.027, 1e-9);
  EXPECT_NEAR(at3.odom_interval, 0.030, 1e-9);
  EXPECT_LE(at3.since_scan, 0.03);

  // odometry silent for a second: scans matched alone, a degraded state
  st = status(at5);
  EXPECT_EQ(at5.mode, "ICP_ONLY");
  EXPECT_EQ(st.level, DiagnosticStatus::WARN) << st.message;
  EXPECT_NE(st.message.find("ICP_ONLY"), std::string::npos) << st.message;
  EXPECT_GT(at5.since_odom, 0.9);
  EXPECT_GT(*at5.last_icp, 4.9);

  // then the laser silent too, for longer than both timeouts: an error that names both
  lo.processReady(7.5);
  const auto late = lo.health();
  st = status(late);
  EXPECT_EQ(st.level, DiagnosticStatus::ERROR) << st.message;
  EXPECT_NE(st.message.find("no scan for"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("no odometry for"), std::string::npos) << st.message;
  EXPECT_NEAR(late.since_scan, 7.5 - 5.994, 1e-6);  // the last scan: k = 5994
  EXPECT_NEAR(std::stod(values(st)["last ICP match [s ago]"]), 7.5 - *late.last_icp, 1e-3);
}

}  // namespace
