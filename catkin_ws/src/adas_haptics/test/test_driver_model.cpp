// Simulated driver: no roscore.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

TEST(SimDriver, ModesByName) {
  for (const char* m : {"sim", "unaided", "constant", "aggressive", "noisy", "noisy_unaided"})
    EXPECT_EQ(toString(parseDriverMode(m)), std::string(m));
  EXPECT_THROW(parseDriverMode("reckless"), auriga_trailers::ConfigError);
  EXPECT_TRUE(followsLane(DriverMode::kNoisy));
  EXPECT_FALSE(followsLane(DriverMode::kAggressive));
}

TEST(SimDriver, AggressiveSwingsLockToLockFasterThanTheLimitToolAssumesAndHoldsAtRandom) {
  DriverParams p;
  p.mode = DriverMode::kAggressive;
  p.aggressive_hold_min = 1.0;
  p.aggressive_hold_max = 3.0;
  p.seed = 11;
  SimDriver d(p, {}, WheelFeel{}.stiffness);  // no path needed
  SimulatedWheel w(WheelFeel{});
  const double lock = 60 * kDeg;
  double t = 0, peak_rate = 0, pedal = 0;
  int side = 0, swings = 0;
  double since = 0;  // when the wheel reached the current lock
  std::vector<double> holds;
  for (int k = 0; k < 6000; ++k, t += 0.01) {  // 60 s: the driver acts every 10 ms
    const DriverCommand c = d.step(t, {}, w.angle(), w.rate(), 0.44, lock);
    for (int j = 0; j < 10; ++j) {  // the wheel at 1 kHz
      w.advance(c.torque, 0.001);
      peak_rate = std::max(peak_rate, std::abs(w.rate()));
    }
    if (t > 1.0) pedal = std::max(pedal, c.pedal);
    const int now = w.angle() >= lock - 1e-9 ? 1 : (w.angle() <= -lock + 1e-9 ? -1 : 0);
    if (now != 0 && now != side) {
      if (side != 0) {
        holds.push_back(t - since);
        ++swings;
      }
      side = now;
      since = t;
    }
  }
  EXPECT_EQ(pedal, 1.0);
  EXPECT_GT(peak_rate, 4 * 240 * kDeg) << "the wheel's dynamics with full torque";
  ASSERT_GE(swings, 10);
  // Each lock held (plus the swing) within [hold_min, hold_max + swing]; not all alike.
  double lo = 1e9, hi = 0;
  for (double h : holds) {
    EXPECT_GE(h, 1.0 - 0.02);
    EXPECT_LE(h, 3.0 + 0.3);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  EXPECT_GT(hi - lo, 0.5);
  // Same seed, same holds; another seed, other holds.
  auto holdsOf = [&](std::uint64_t seed) {
    DriverParams q = p;
    q.seed = seed;
    SimDriver a(q, {}, WheelFeel{}.stiffness);
    SimulatedWheel ww(WheelFeel{});
    std::vector<double> torques;
    for (int k = 0; k < 1500; ++k) {
      const DriverCommand c = a.step(k * 0.01, {}, ww.angle(), ww.rate(), 0.44, lock);
      ww.advance(c.torque, 0.01);
      torques.push_back(c.torque);
    }
    return torques;
  };
  EXPECT_EQ(holdsOf(11), holdsOf(11));
  EXPECT_NE(holdsOf(11), holdsOf(12));
}

TEST(SimDriver, NoisyDriverOvershootsAndWandersButFollowsTheLaneOnAverage) {
  DriverParams p;
  p.lever = 1;
  p.mode = DriverMode::kNoisy;
  p.noise = 0.0;
  p.overshoot = 0.8;
  p.reaction_delay = 0.0;
  // A lead 1 m right of the lane: the calm driver settles at its wish, the noisy one overshoots
  // it first and settles at the same angle.
  DriverParams calm = p;
  calm.mode = DriverMode::kLaneFollowing;
  SimDriver a(calm, straightAlongX(30), WheelFeel{}.stiffness);
  SimDriver b(p, straightAlongX(30), WheelFeel{}.stiffness);
  double peak_a = 0, peak_b = 0;
  DriverCommand ca, cb;
  for (double t = 0; t < 5.0; t += 0.01) {
    ca = a.step(t, {2.0, -1.0, 0.0}, 0, 0, 0.44, 60 * kDeg);
    cb = b.step(t, {2.0, -1.0, 0.0}, 0, 0, 0.44, 60 * kDeg);
    peak_a = std::max(peak_a, ca.wanted_angle);
    peak_b = std::max(peak_b, cb.wanted_angle);
  }
  EXPECT_GT(peak_b, 1.3 * peak_a);
  EXPECT_NEAR(cb.wanted_angle, ca.wanted_angle, 0.05 * ca.wanted_angle);
  // Hands wandering: with the lead on the lane the wish is zero, the noisy one is not, with
  // about the configured std.
  p.overshoot = 0.0;
  p.noise = 5 * kDeg;
  p.noise_time = 0.2;
  SimDriver c(p, straightAlongX(300), WheelFeel{}.stiffness);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (double t = 0; t < 200.0; t += 0.01, ++n) {
    const double x = c.step(t, {2.0, 0.0, 0.0}, 0, 0, 0.44, 60 * kDeg).wanted_angle;
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 5 * kDeg, 1.0 * kDeg);
  EXPECT_LT(std::abs(mean), 1.0 * kDeg);
}

TEST(SimDriver, NoisyUnaidedSteersTheTractorLikeTheUnaidedDriver) {
  DriverParams p;
  p.lever = -1;
  p.noise = 0.0;
  p.overshoot = 0.0;
  p.mode = DriverMode::kNoisyUnaided;
  SimDriver un(p, straightAlongX(30), WheelFeel{}.stiffness);
  EXPECT_GT(wheelAfter(un, {2.0, 1.0, M_PI}, 2.0), 5 * kDeg);  // as kUnaided above
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
