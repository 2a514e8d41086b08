// yaw <-> quaternion and planar poses <-> geometry_msgs (ros_geometry.h), no roscore: against the
// half-angle formula and round trips over the whole circle.
#include <gtest/gtest.h>

#include <cmath>

#include "auriga_common/ros_geometry.h"

namespace ac = auriga_common;

TEST(RosGeometry, YawIsARotationAboutZ) {
  for (double yaw : {0.0, 0.3, -1.2, M_PI / 2, M_PI, -M_PI + 1e-9, 2.9}) {
    const auto q = ac::yawToQuaternion(yaw);
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
    EXPECT_DOUBLE_EQ(q.z, std::sin(0.5 * yaw));
    EXPECT_DOUBLE_EQ(q.w, std::cos(0.5 * yaw));
  }
}

TEST(RosGeometry, YawRoundTripsOverTheCircle) {
  for (int i = -36; i <= 36; ++i) {
    const double yaw = i * M_PI / 36.0 + 1e-3;
    EXPECT_NEAR(ac::angleDifference(ac::quaternionToYaw(ac::yawToQuaternion(yaw)), yaw), 0.0, 1e-12)
        << yaw;
  }
  // A quaternion that is not normalised (scaled by 2) has the same yaw.
  auto q = ac::yawToQuaternion(1.0);
  q.z *= 2;
  q.w *= 2;
  EXPECT_NEAR(ac::quaternionToYaw(q), 1.0, 1e-12);
}

TEST(RosGeometry, PosesAndTransforms) {
  const ac::Pose2D p{1.5, -2.0, 2.0};
  const auto m = ac::toPoseMsg(p);
  EXPECT_EQ(m.position.z, 0.0);
  const ac::Pose2D back = ac::fromPoseMsg(m);
  EXPECT_DOUBLE_EQ(back.x, 1.5);
  EXPECT_DOUBLE_EQ(back.y, -2.0);
  EXPECT_NEAR(back.theta, 2.0, 1e-12);
  const auto t = ac::toTransformMsg(p);
  EXPECT_DOUBLE_EQ(t.translation.x, 1.5);
  EXPECT_DOUBLE_EQ(t.rotation.z, std::sin(1.0));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
