// The 270 ms pose record and the odometry buffer.
#include <gtest/gtest.h>

#include "laser_odom/pose_recorder.h"

using laser_odom::normalized;
using laser_odom::OdomBuffer;
using laser_odom::Pose2D;
using laser_odom::PoseRecorder;

TEST(PoseRecorder, SamplesEvery270msOnAGridWithInterpolation) {
  PoseRecorder rec(0.27);
  std::vector<laser_odom::RecordedPose> all;
  // 75 Hz stream of a robot moving at 0.5 m/s along x, starting at t = 100 s
  for (int k = 0; k <= 750; ++k) {
    const double t = 100.0 + k / 75.0;
    for (const auto& r : rec.add(t, normalized({0.5 * (t - 100.0), 0.0, 0.1 * (t - 100.0)})))
      all.push_back(r);
  }
  ASSERT_EQ(all.size(), 38u);  // t0 + 0 ... t0 + 37 * 0.27 = 9.99 s <= 10 s
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_NEAR(all[i].stamp, 100.0 + 0.27 * i, 1e-9);
    EXPECT_NEAR(all[i].pose.x, 0.5 * 0.27 * i, 1e-9);  // linear motion: interpolation is exact
    EXPECT_NEAR(all[i].pose.theta, laser_odom::wrapAngle(0.1 * 0.27 * i), 1e-9);
  }
}

TEST(PoseRecorder, SparseInputGivesSeveralSamplesAndIgnoresOldTimes) {
  PoseRecorder rec(0.27);
  EXPECT_EQ(rec.add(0.0, Pose2D()).size(), 1u);
  EXPECT_EQ(rec.add(1.0, Pose2D{1.0, 0, 0}).size(), 3u);  // 0.27, 0.54, 0.81
  EXPECT_TRUE(rec.add(0.5, Pose2D()).empty());
  EXPECT_EQ(rec.add(1.08, Pose2D{1.08, 0, 0}).size(), 1u);
}

TEST(OdomBuffer, InterpolatesAndRefusesOutOfRange) {
  OdomBuffer b(1.0);
  Pose2D p;
  EXPECT_FALSE(b.at(0.0, p));
  EXPECT_TRUE(b.add(10.0, Pose2D{0, 0, 3.1}));
  EXPECT_TRUE(b.add(10.03, Pose2D{0.03, 0.0, -3.1}));  // across +-pi
  EXPECT_FALSE(b.add(10.03, Pose2D()));                // not newer
  EXPECT_FALSE(b.add(10.05, Pose2D{NAN, 0, 0}));
  ASSERT_TRUE(b.at(10.015, p));
  EXPECT_NEAR(p.x, 0.015, 1e-12);
  EXPECT_NEAR(std::abs(p.theta), M_PI, 1e-9);  // the short way round
  EXPECT_FALSE(b.at(10.031, p));
  EXPECT_FALSE(b.at(9.99, p));
  for (int k = 2; k < 100; ++k) b.add(10.0 + 0.03 * k, Pose2D());
  EXPECT_GT(b.oldest(), 10.0 + 0.03 * 99 - 1.0 - 0.031);  // history trimmed to 1 s
}
