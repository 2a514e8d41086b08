// Simulated driver: no roscore.
#include <gtest/gtest.h>

#include <cmath>

#include "adas_haptics/driver_model.h"
#include "adas_haptics/wheel_model.h"

using namespace adas_haptics;

namespace {
constexpr double kDeg = M_PI / 180.0;

LanePath straightAlongX(double length) {
  LanePath p;
  for (double x = 0; x <= length; x += 0.25) {
    p.x.push_back(x);
    p.y.push_back(0.0);
  }
  return p;
}

/// Runs the driver on a simulated wheel for `seconds` with the lead fixed at `lead`.
double wheelAfter(SimDriver& d, const Pose2D& lead, double seconds, double* pedal = nullptr) {
  SimulatedWheel w(WheelFeel{});
  double t = 0;
  DriverCommand c;
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k, t += 0.01) {
    c = d.step(t, lead, w.angle(), w.rate(), 0.44, 60 * kDeg);
    w.advance(c.torque, 0.01);
  }
  if (pedal) *pedal = c.pedal;
  return w.angle();
}
}  // namespace

TEST(SimDriver, ConstantModeHoldsTheWheelWithLimitedTorque) {
  DriverParams p;
  p.mode = DriverMode::kConstant;
  p.constant_wheel = 30 * kDeg;
  p.constant_pedal = 0.5;
  SimDriver d(p, {}, WheelFeel{}.stiffness);
  double pedal;
  EXPECT_NEAR(wheelAfter(d, {}, 3.0, &pedal), 30 * kDeg, 1.0 * kDeg);
  EXPECT_DOUBLE_EQ(pedal, 0.5);
}

TEST(SimDriver, PushesAgainstTheStopWhenItWantsMore) {
  DriverParams p;
  p.mode = DriverMode::kConstant;
  p.constant_wheel = 80 * kDeg;
  SimDriver d(p, {}, WheelFeel{}.stiffness);
  EXPECT_DOUBLE_EQ(wheelAfter(d, {}, 2.0), 60 * kDeg);
}

TEST(SimDriver, SteersTowardsTheLaneForwardAndReverse) {
  DriverParams p;
  p.lever = 1;
  // Forward, lead 1 m to the right of the lane heading along it: steer left (+).
  SimDriver fwd(p, straightAlongX(30), WheelFeel{}.stiffness);
  EXPECT_GT(wheelAfter(fwd, {2.0, -1.0, 0.0}, 2.0), 5 * kDeg);
  // Reverse (assisted): the last trailer backs along +x (heading pi), 1 m right of the lane in the
  // driver's view (y = +1 in the map when facing +x backwards): the driver turns right (-).
  p.lever = -1;
  SimDriver rev(p, straightAlongX(30), WheelFeel{}.stiffness);
  EXPECT_LT(wheelAfter(rev, {2.0, 1.0, M_PI}, 2.0), -5 * kDeg);
  // Unaided reverse: the same wish gives the tractor the opposite wheel (car convention).
  p.mode = DriverMode::kUnaided;
  SimDriver un(p, straightAlongX(30), WheelFeel{}.stiffness);
  EXPECT_GT(wheelAfter(un, {2.0, 1.0, M_PI}, 2.0), 5 * kDeg);
}

TEST(SimDriver, ReleasesThePedalAtTheStartAndAtTheEnd) {
  DriverParams p;
  p.lever = 1;
  SimDriver d(p, straightAlongX(10), WheelFeel{}.stiffness);
  DriverCommand c = d.step(0.0, {0, 0, 0}, 0, 0, 0.44, 60 * kDeg);
  EXPECT_EQ(c.pedal, 0.0);
  c = d.step(1.0, {0, 0, 0}, 0, 0, 0.44, 60 * kDeg);
  EXPECT_GT(c.pedal, 0.5);
  for (double t = 1.0; t < 2.0; t += 0.01) c = d.step(t, {9.8, 0, 0}, 0, 0, 0.44, 60 * kDeg);
  EXPECT_TRUE(c.finished);
  EXPECT_EQ(c.pedal, 0.0);
}

TEST(SimDriver, ReactionDelay) {
  DriverParams p;
  p.lever = 1;
  p.reaction_delay = 0.5;
  SimDriver d(p, straightAlongX(30), WheelFeel{}.stiffness);
  for (double t = 0; t < 1.0; t += 0.01) d.step(t, {2.0, 0.0, 0.0}, 0, 0, 0.44, 60 * kDeg);
  // The lead jumps to the right: for 0.5 s the driver still sees it on the lane.
  DriverCommand c;
  for (double t = 1.0; t < 1.4; t += 0.01) c = d.step(t, {2.0, -1.0, 0.0}, 0, 0, 0.44, 60 * kDeg);
  EXPECT_NEAR(c.wanted_angle, 0.0, 1e-6);
  for (double t = 1.4; t < 1.7; t += 0.01) c = d.step(t, {2.0, -1.0, 0.0}, 0, 0, 0.44, 60 * kDeg);
  EXPECT_GT(c.wanted_angle, 5 * kDeg);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
