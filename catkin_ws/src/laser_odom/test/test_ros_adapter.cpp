// ROS adapter without a master: scan conversion through MRPT's ROS bridge (REP-117), scan/odometry
// synchronisation and the output messages.
#include <gtest/gtest.h>
#include <tf2/utils.h>

#include "adapter_messages.h"
#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

using laser_odom::normalized;
using laser_odom::Pose2D;

using adapter_messages::makeOdom;
using adapter_messages::makeScan;

TEST(ConvertScan, KeepsBeamOrderAndRep117Validity) {
  std::vector<float> r(361);
  for (size_t i = 0; i < r.size(); ++i) r[i] = 1.0f + 0.01f * i;
  r[10] = std::numeric_limits<float>::quiet_NaN();
  r[11] = std::numeric_limits<float>::infinity();
  r[12] = -std::numeric_limits<float>::infinity();
  r[13] = 30.0f;  // range_max: no return
  r[14] = 0.01f;  // below range_min
  const auto msg = makeScan(1.0, r, -M_PI / 2, M_PI / 360);
  mrpt::obs::CObservation2DRangeScan obs;
  ASSERT_EQ(laser_odom::convertScan(msg, mrpt::poses::CPose3D(0.5, 0, 0.3, 0, 0, 0), obs), "");
  ASSERT_EQ(obs.getScanSize(), 361u);
  for (size_t i = 0; i < r.size(); ++i) {
    const bool valid = !(i >= 10 && i <= 14);
    EXPECT_EQ(obs.getScanRangeValidity(i), valid) << i;
    if (valid) {
      EXPECT_FLOAT_EQ(obs.getScanRange(i), r[i]) << i;
    }
  }
  EXPECT_NEAR(obs.aperture, M_PI, 1e-5);
  EXPECT_NEAR(obs.sensorPose.x(), 0.5, 1e-9);
}

TEST(ConvertScan, AsymmetricAndClockwiseScansGiveTheRightPoints) {
  // 3 beams at -0.2, 0.3, 0.8 rad, ranges 1, 2, 3 m; laser at (0.4, 0.1) rotated 0.5 rad
  const mrpt::poses::CPose3D mount(0.4, 0.1, 0, 0.5, 0, 0);
  for (const bool clockwise : {false, true}) {
    std::vector<float> r = {1.0f, 2.0f, 3.0f};
    sensor_msgs::LaserScan msg = makeScan(1.0, r, -0.2, 0.5);
    if (clockwise) {
      msg = makeScan(1.0, {3.0f, 2.0f, 1.0f}, 0.8, -0.5);
    }
    mrpt::obs::CObservation2DRangeScan obs;
    ASSERT_EQ(laser_odom::convertScan(msg, mount, obs), "");
    laser_odom::ScanPoints pts;
    laser_odom::scanToPoints(obs, 1, 0.0, pts);
    ASSERT_EQ(pts.map.size(), 3u);
    const double a[3] = {-0.2, 0.3, 0.8};
    for (int i = 0; i < 3; ++i) {
      const double ang = 0.5 + a[i];
      EXPECT_NEAR(pts.map.getPointsBufferRef_x()[i], 0.4 + (i + 1) * std::cos(ang), 1e-5);
      EXPECT_NEAR(pts.map.getPointsBufferRef_y()[i], 0.1 + (i + 1) * std::sin(ang), 1e-5);
    }
  }
}

TEST(ConvertScan, BadMessagesAreRefusedWithAReason) {
  mrpt::obs::CObservation2DRangeScan obs;
  EXPECT_NE(laser_odom::convertScan(makeScan(1, {1.0f}, 0, 0.1), {}, obs), "");
  EXPECT_NE(laser_odom::convertScan(makeScan(1, {1.0f, 2.0f}, 0, 0.0), {}, obs), "");
  auto s = makeScan(1, {1.0f, 2.0f}, 0, 0.1);
  s.range_max = 0.01f;
  EXPECT_NE(laser_odom::convertScan(s, {}, obs), "");
}

TEST(LaserOdomRos, WaitsForOdometryAndPublishesConsistentOutputs) {
  laser_odom::IcpOdometryParams p;
  laser_odom::AdapterParams ap;
  laser_odom::LaserOdomRos lo(p, ap);
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;
  std::mt19937 rng(9);
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);
  std::vector<laser_odom::ScanOutputs> outs;
  int recorded = 0;
  Pose2D truth;
  for (int k = 0; k < 120; ++k)  // 1.6 s at 75 Hz, odometry every 30 ms
  {
    const double t = 50.0 + k / 75.0;
    truth = normalized({0.3 * (t - 50.0), 0.0, 0.05 * (t - 50.0)});
    const auto r = synth::simulateRanges(world, truth, m, rng);
    EXPECT_EQ(lo.addScan(makeScan(t, r, -M_PI / 2, M_PI / 360), mount), "");
    // odometry arrives after the scan it must cover
    static double next_odom = 50.0;
    while (next_odom <= t + 0.03) {
      const double to = next_odom;
      EXPECT_EQ(lo.addOdom(makeOdom(to, normalized({0.3 * (to - 50.0), 0.0, 0.05 * (to - 50.0)}))),
                "");
      next_odom += 0.03;
    }
    for (auto& o : lo.processReady()) {
      recorded += static_cast<int>(o.recorded.size());
      outs.push_back(std::move(o));
    }
  }
  for (auto& o : lo.flush()) outs.push_back(std::move(o));
  EXPECT_GE(outs.size(), 118u);
  EXPECT_LE(lo.dropped(), 2);
  EXPECT_EQ(recorded, 6);  // 0, 0.27, ... 1.35 s within 1.59 s
  const auto& o = outs.back();
  EXPECT_EQ(o.odom.header.frame_id, "map");
  EXPECT_EQ(o.odom.child_frame_id, "base_link");
  EXPECT_EQ(o.map_to_odom.header.frame_id, "map");
  EXPECT_EQ(o.map_to_odom.child_frame_id, "odom");
  EXPECT_NEAR(o.map_to_odom.header.stamp.toSec(),
              o.odom.header.stamp.toSec() + ap.transform_tolerance, 1e-6);
  // map->odom composed with odom->base_link gives the published pose
  const Pose2D mo =
      normalized({o.map_to_odom.transform.translation.x, o.map_to_odom.transform.translation.y,
                  tf2::getYaw(o.map_to_odom.transform.rotation)});
  const Pose2D mb = compose(mo, o.estimate.odom);
  EXPECT_NEAR(mb.x, o.odom.pose.pose.position.x, 1e-9);
  EXPECT_NEAR(mb.y, o.odom.pose.pose.position.y, 1e-9);
  // covariance: symmetric, positive on x, y, yaw
  const auto& c = o.odom.pose.covariance;
  EXPECT_GT(c[0], 0.0);
  EXPECT_GT(c[7], 0.0);
  EXPECT_GT(c[35], 0.0);
  EXPECT_DOUBLE_EQ(c[1], c[6]);
  EXPECT_NEAR(o.odom.twist.twist.linear.x, 0.3, 0.05);
  EXPECT_NEAR(o.odom.pose.pose.position.x, truth.x, 0.01);
  // bad odometry is refused with a reason
  nav_msgs::Odometry bad = makeOdom(100.0, Pose2D());
  bad.pose.pose.orientation.w = 0.0;
  EXPECT_NE(lo.addOdom(bad), "");
  EXPECT_NE(lo.addOdom(makeOdom(1.0, Pose2D())), "");  // back in time
}

TEST(AdapterParams, BadFramesAndTimesAreRefused) {
  laser_odom::AdapterParams p;
  EXPECT_TRUE(laser_odom::validate(p).empty());
  p.map_frame = "/map";
  EXPECT_FALSE(laser_odom::validate(p).empty());
  p = laser_odom::AdapterParams();
  p.odom_frame = "map";
  EXPECT_FALSE(laser_odom::validate(p).empty());
  p = laser_odom::AdapterParams();
  p.transform_tolerance = -1.0;
  EXPECT_NE(laser_odom::validate(p).at(0).find("transform_tolerance"), std::string::npos);
}

TEST(LaserOdomRos, StatusIsReportedOnceAtEachChangeOfState) {
  laser_odom::LaserOdomRos lo{laser_odom::IcpOdometryParams(), laser_odom::AdapterParams()};
  using S = laser_odom::MatchStatus;
  const S seq[] = {S::kInitialised, S::kOk,       S::kOk, S::kFallback,
                   S::kFallback,    S::kFallback, S::kOk, S::kDegenerate};
  const bool expected[] = {true, true, false, true, false, false, true, true};
  for (size_t i = 0; i < sizeof(seq) / sizeof(seq[0]); ++i) {
    laser_odom::Estimate e;
    e.stamp = 10.0 + 0.1 * i;
    e.status = seq[i];
    e.detail = seq[i] == S::kFallback ? "scan has 3 valid points (#" + std::to_string(i) + ")" : "";
    const auto o = lo.makeOutputs(e);
    EXPECT_EQ(o.status_changed, expected[i]) << i;
    if (seq[i] == S::kFallback) {
      EXPECT_EQ(o.status.rfind("ODOM_FALLBACK: scan has 3 valid points", 0), 0u) << o.status;
    }
  }
}
