// Planar poses (geometry.h) against values worked out by hand: composition, inverse, a world pose
// seen from a frame (the world -> map transform), points, interpolation across +-pi.
#include <gtest/gtest.h>

#include <cmath>

#include "auriga_common/geometry.h"

namespace ac = auriga_common;

namespace {

void expectPose(const ac::Pose2D& p, double x, double y, double theta) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
  EXPECT_NEAR(ac::angleDifference(p.theta, theta), 0.0, 1e-12) << p.theta << " vs " << theta;
}

TEST(Geometry, ComposeMovesAlongTheFirstFramesAxes) {
  // Frame b 2 m east of a's origin, turned left 90 deg; c 1 m ahead of b: 1 m north of b.
  const ac::Pose2D a_b{2.0, 0.0, M_PI / 2}, b_c{1.0, 0.0, 0.0};
  expectPose(ac::compose(a_b, b_c), 2.0, 1.0, M_PI / 2);
  // c 1 m to b's left: 1 m west of b.
  expectPose(ac::compose(a_b, {0.0, 1.0, M_PI / 4}), 1.0, 0.0, 3 * M_PI / 4);
}

TEST(Geometry, InverseUndoesCompose) {
  const ac::Pose2D p{3.0, -1.5, 2.5}, q{-0.7, 4.0, -1.0};
  expectPose(ac::compose(p, ac::inverse(p)), 0.0, 0.0, 0.0);
  expectPose(ac::compose(ac::inverse(p), ac::compose(p, q)), q.x, q.y, q.theta);
  // The frame 2 m east of the origin facing west sees the origin 2 m ahead.
  expectPose(ac::inverse({2.0, 0.0, M_PI}), 2.0, 0.0, M_PI);
}

TEST(Geometry, BetweenIsAWorldPoseSeenFromAFrame) {
  // `map` at the tractor's start (10, -2) facing west (yaw pi): a pose 2 m further west, facing
  // west, is 2 m ahead in map, heading 0; one 1 m to the start's south is 1 m to its left.
  const ac::Pose2D map{10.0, -2.0, M_PI};
  expectPose(ac::between(map, {8.0, -2.0, M_PI}), 2.0, 0.0, 0.0);
  expectPose(ac::between(map, {10.0, -3.0, M_PI / 2}), 0.0, 1.0, -M_PI / 2);
  const ac::Pose2D w{4.0, 7.0, -3.0};
  expectPose(ac::compose(map, ac::between(map, w)), w.x, w.y, w.theta);
  // The heading is wrapped.
  const ac::Pose2D b = ac::between({0, 0, -3.0}, {0, 0, 3.0});
  EXPECT_GT(b.theta, -M_PI);
  EXPECT_LE(b.theta, M_PI);
  EXPECT_NEAR(b.theta, 6.0 - 2 * M_PI, 1e-12);
}

TEST(Geometry, PointsRoundTrip) {
  const ac::Pose2D f{1.0, 2.0, 0.3};
  const ac::Vec2 p{-4.0, 0.5};
  const ac::Vec2 q = ac::pointInFrame(f, ac::transformPoint(f, p));
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.y, p.y, 1e-12);
  const ac::Vec2 ahead = ac::transformPoint({1.0, 1.0, M_PI / 2}, {2.0, 0.0});
  EXPECT_NEAR(ahead.x, 1.0, 1e-12);
  EXPECT_NEAR(ahead.y, 3.0, 1e-12);
  const ac::Vec2 seen = ac::pointInFrame({10.0, -2.0, M_PI}, {8.0, -2.0});
  EXPECT_NEAR(seen.x, 2.0, 1e-12);
  EXPECT_NEAR(seen.y, 0.0, 1e-12);
}

TEST(Geometry, InterpolationTakesTheShorterArc) {
  const ac::Pose2D p = ac::interpolate({0, 0, 3.0}, {2, 4, -3.0}, 0.5);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(ac::wrapAngle(p.theta)), M_PI, 1e-12);  // through pi, not through 0
  EXPECT_NEAR(ac::normalized({0, 0, 7.0}).theta, 7.0 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(ac::angleDifference(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(ac::angleDifference(-3.1, 3.1), 2 * M_PI - 6.2, 1e-12);
}

TEST(Geometry, TranslationNormIsTheLengthOfTheIncrement) {
  EXPECT_DOUBLE_EQ(ac::translationNorm({3.0, -4.0, 2.0}), 5.0);  // the heading does not count
  const ac::Pose2D d = ac::between({1.0, 1.0, 0.7}, {4.0, 5.0, -0.2});
  EXPECT_NEAR(ac::translationNorm(d), 5.0, 1e-12);  // the same in any frame
  EXPECT_EQ(ac::translationNorm({}), 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
