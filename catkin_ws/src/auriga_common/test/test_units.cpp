#include <gtest/gtest.h>

#include "auriga_common/units.h"

namespace ac = auriga_common;

TEST(Units, DegreesRoundTrip) {
  EXPECT_DOUBLE_EQ(ac::deg2rad(180.0), M_PI);
  EXPECT_DOUBLE_EQ(ac::rad2deg(M_PI / 2), 90.0);
  EXPECT_DOUBLE_EQ(60 * ac::kDeg, M_PI / 3);
}

TEST(Units, WrapAngleIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(ac::wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(ac::wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(ac::wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(ac::wrapAngle(-7.0), -7.0 + 2 * M_PI, 1e-12);
  EXPECT_NEAR(ac::wrapAngle(100.0), std::remainder(100.0, 2 * M_PI), 1e-12);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
