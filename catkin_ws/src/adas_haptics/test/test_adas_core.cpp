// ADAS transform core: no roscore.
#include <auriga_trailers/kinematics.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "adas_haptics/adas_core.h"

using namespace adas_haptics;
using auriga_trailers::VehicleConfig;

namespace {
constexpr double kDeg = M_PI / 180.0;

VehicleConfig vehicle(const char* name) {
  return auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name +
                                            ".yaml");
}

AdasParams fastParams() {
  AdasParams p;
  p.forward_limit = 0.44;
  p.backward_limit = 0.40;
  return p;
}

/// Feeds fresh, valid inputs at time t.
void feed(AdasTransform& a, double t, double wheel, double pedal, int lever,
          std::vector<double> beta = {0.0, 0.0}) {
  a.setControls({t, wheel, pedal, lever});
  a.setHitchAngles(t, beta);
}

/// Brings the ADAS from its start-up latch to running in `lever`'s direction at time ~0.5 s.
double start(AdasTransform& a, int lever) {
  double t = 0.0;
  for (; t < 0.5; t += 0.01) {
    feed(a, t, 0.0, 0.0, lever);
    a.step(t);
  }
  return t;
}

/// The plant of the core (chain kinematics, motors with their lag, track saturation) driven by
/// the ADAS's command for one 10 ms cycle in 1 ms steps. The tractor's body turns `1 - yaw_slip`
/// and moves `1 - long_slip` times what its tracks say (a skid-steer on paved ground).
struct Plant {
  explicit Plant(const VehicleConfig& v) : chain(v), integ(chain), act(v.tractor) {}
  Plant(const Plant&) = delete;  // integ refers to chain
  void drive(const AdasOutput& o) {
    for (int j = 0; j < 10; ++j) {
      const auriga_trailers::Twist2D tracks = act.step(o.cmd, 1e-3);
      body = {tracks.v * (1 - long_slip), tracks.w * (1 - yaw_slip)};
      integ.step(s, body, 1e-3);
    }
  }
  auriga_trailers::TrailerChain chain;
  auriga_trailers::ChainIntegrator integ;
  auriga_trailers::TractorActuator act;
  auriga_trailers::ChainState s{{0, 0, 0}, {0, 0}};
  double yaw_slip = 0.0, long_slip = 0.0;
  auriga_trailers::Twist2D body;  ///< the tractor's twist of the last step
};
}  // namespace

TEST(AdasCore, ParamsFileLoadsAndBadValuesAreRefused) {
  const AdasParams p = loadAdasParams(std::string(CONFIG_DIR) + "/adas/adas.yaml");
  EXPECT_NEAR(p.wheel_limit, 60 * kDeg, 1e-9);
  EXPECT_TRUE(p.assist);
  EXPECT_THROW(parseAdasParams("adas: {max_speed: -1}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {max_sped: 1}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {controls_timeout: 0}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {assist: maybe}"), auriga_trailers::ConfigError);
  try {
    parseAdasParams("adas: {wheel_limit_deg: 270}", "x.yaml");
    FAIL();
  } catch (const auriga_trailers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("wheel_limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("270"), std::string::npos) << e.what();
  }
}

// Found by fuzz/fuzz_adas_params: a scalar document or a list key threw yaml-cpp's BadSubscript or
// TypedBadConversion instead of ConfigError.
TEST(AdasCore, ScalarDocumentsAndListKeysAreConfigErrors) {
  EXPECT_THROW(parseAdasParams("5"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {? [max_speed]: 1}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {? {a: 1}: 1}"), auriga_trailers::ConfigError);
}

TEST(AdasCore, LimitsAreComputedFromTheVehicleWhenNotGiven) {
  // Without the envelope: the paper's lock-to-lock refinement (its Table 1: 0.44 and 0.45).
  AdasParams paper;
  paper.envelope = false;
  AdasTransform a(vehicle("auriga_off_on"), paper);
  EXPECT_NEAR(a.forwardLimit(), 0.46, 0.02);
  EXPECT_NEAR(a.backwardLimit(), 0.40, 0.02);
  // With it (the default): the steady state that keeps margin + allowance + lock slack.
  AdasTransform e(vehicle("auriga_off_on"), AdasParams{});
  EXPECT_NEAR(e.forwardLimit(), 0.431, 0.002);
  EXPECT_NEAR(e.backwardLimit(), 0.545, 0.002);
}

TEST(AdasCore, WheelToCurvatureMapForward) {
  AdasTransform a(vehicle("auriga_off_off"), fastParams());
  double t = start(a, 1);
  for (double wheel : {0.0, 20 * kDeg, -45 * kDeg, 60 * kDeg}) {
    feed(a, t, wheel, 0.5, 1);
    const AdasOutput& o = a.step(t);
    ASSERT_FALSE(o.stopped) << toString(o.reason) << " " << o.detail;
    EXPECT_DOUBLE_EQ(o.g_m, 0.44);
    EXPECT_NEAR(o.g_s, 0.44 * wheel / (60 * kDeg), 1e-12);
    EXPECT_NEAR(o.v_s, 0.25, 1e-12);
    EXPECT_NEAR(o.cmd.v, 0.25, 1e-12);
    EXPECT_NEAR(o.cmd.w, 0.25 * o.g_s, 1e-12);
    t += 0.01;
  }
  // Controls that state no range (a wheel whose stop at theta_m is mechanical): within the
  // tolerance past the stop bounded at g_m, never beyond.
  feed(a, t, 61 * kDeg, 0.5, 1);
  EXPECT_NEAR(a.step(t).g_s, 0.44, 1e-12);
  // Beyond it: an out-of-range input stops the vehicle in this very cycle.
  feed(a, t + 0.01, 70 * kDeg, 0.5, 1);
  const AdasOutput& o = a.step(t + 0.01);
  EXPECT_TRUE(o.stopped);
  EXPECT_EQ(o.reason, StopReason::kOutOfRangeInput);
  EXPECT_EQ(o.cmd.v, 0.0);
  EXPECT_EQ(o.cmd.w, 0.0);
}

TEST(AdasCore, ReverseSetpointIsTheLastTrailersAndPropagatesExactlyOffAxle) {
  const VehicleConfig v = vehicle("auriga_off_off");
  AdasTransform a(v, fastParams());
  double t = start(a, -1);
  const auriga_trailers::TrailerChain chain(v);
  const std::vector<double> beta{10 * kDeg, -15 * kDeg};
  feed(a, t, 30 * kDeg, 0.4, -1, beta);
  const AdasOutput& o = a.step(t);
  ASSERT_FALSE(o.stopped) << o.detail;
  EXPECT_EQ(a.leadingUnit(-1), "sprayer");
  std::vector<auriga_trailers::Twist2D> u(3);
  chain.propagate({o.cmd.v / o.saturation, o.cmd.w / o.saturation}, beta.data(), u.data());
  EXPECT_NEAR(u[2].v, -0.2, 1e-9);              // pushed backwards at v_s
  EXPECT_NEAR(u[2].w, 0.2 * 0.40 * 0.5, 1e-9);  // + wheel = + yaw (the driver's left)
}

TEST(AdasCore, EveryFaultStopsWithinOneCycleAndSaysWhy) {
  struct Fault {
    const char* name;
    std::function<void(AdasTransform&, double)> inject;
    StopReason reason;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Fault> faults = {
      {"stale controls",
       [](AdasTransform& a, double t) {
         a.setHitchAngles(t, {0, 0});
         a.setControls({t - 0.2, 0, 0.5, 1});
       },
       StopReason::kWheelStale},
      {"stale hitch",
       [](AdasTransform& a, double t) {
         a.setControls({t, 0, 0.5, 1});
         a.setHitchAngles(t - 0.2, {0, 0});
       },
       StopReason::kHitchStale},
      {"NaN hitch",
       [nan](AdasTransform& a, double t) {
         feed(a, t, 0, 0.5, 1, {0, nan});
       },
       StopReason::kNonFiniteInput},
      {"NaN wheel", [nan](AdasTransform& a, double t) { feed(a, t, nan, 0.5, 1); },
       StopReason::kNonFiniteInput},
      {"inf pedal", [](AdasTransform& a, double t) { feed(a, t, 0, INFINITY, 1); },
       StopReason::kNonFiniteInput},
      {"pedal > 1", [](AdasTransform& a, double t) { feed(a, t, 0, 1.5, 1); },
       StopReason::kOutOfRangeInput},
      {"lever 3", [](AdasTransform& a, double t) { feed(a, t, 0, 0.5, 3); },
       StopReason::kOutOfRangeInput},
      {"one hitch missing", [](AdasTransform& a, double t) { feed(a, t, 0, 0.5, 1, {0.1}); },
       StopReason::kOutOfRangeInput},
      {"hitch beyond sensor",
       [](AdasTransform& a, double t) {
         feed(a, t, 0, 0.5, 1, {0, 2.0});
       },
       StopReason::kOutOfRangeInput},
      {"hitch at limit",
       [](AdasTransform& a, double t) {
         feed(a, t, 0, 0.5, 1, {68.0 * kDeg, 0});
       },
       StopReason::kHitchAtLimit},
      {"second publisher",
       [](AdasTransform& a, double t) {
         feed(a, t, 0, 0.5, 1);
         a.setSecondPublisher(true, "/rogue");
       },
       StopReason::kSecondPublisher},
      {"wheel beyond its range",
       [](AdasTransform& a, double t) {
         a.setHitchAngles(t, {0, 0});
         a.setControls({t, 453 * kDeg, 0.5, 1, 450 * kDeg});
       },
       StopReason::kOutOfRangeInput},
      {"NaN wheel range",
       [nan](AdasTransform& a, double t) {
         a.setHitchAngles(t, {0, 0});
         a.setControls({t, 0.1, 0.5, 1, nan});
       },
       StopReason::kNonFiniteInput},
      {"negative wheel range",
       [](AdasTransform& a, double t) {
         a.setHitchAngles(t, {0, 0});
         a.setControls({t, 0.1, 0.5, 1, -1.0});
       },
       StopReason::kOutOfRangeInput},
  };
  for (const auto& f : faults) {
    AdasTransform a(vehicle("auriga_off_off"), fastParams());
    double t = start(a, 1);
    feed(a, t, 0.1, 0.5, 1);
    ASSERT_FALSE(a.step(t).stopped) << f.name;
    ASSERT_GT(a.output().cmd.v, 0.0);
    t += 0.01;
    f.inject(a, t);
    const AdasOutput& o = a.step(t);
    EXPECT_TRUE(o.stopped) << f.name;
    EXPECT_EQ(o.reason, f.reason) << f.name << ": " << toString(o.reason);
    EXPECT_EQ(o.cmd.v, 0.0) << f.name;
    EXPECT_EQ(o.cmd.w, 0.0) << f.name;
    EXPECT_FALSE(o.detail.empty()) << f.name;
    // The fault clears: still stopped until the pedal is released, then it runs again.
    a.setSecondPublisher(false);
    t += 0.01;
    feed(a, t, 0.1, 0.5, 1);
    EXPECT_EQ(a.step(t).reason, StopReason::kWaitingPedalRelease) << f.name;
    EXPECT_EQ(a.output().cmd.v, 0.0);
    t += 0.01;
    feed(a, t, 0.1, 0.0, 1);
    a.step(t);
    t += 0.01;
    feed(a, t, 0.1, 0.5, 1);
    EXPECT_FALSE(a.step(t).stopped) << f.name << " " << a.output().detail;
  }
}

TEST(AdasCore, WheelLeantPastItsBoundSaturatesUpToTheWheelsRange) {
  // A force-feedback wheel of 900 deg lock to lock (travel +-450 deg) with a 60 deg bound.
  const double range = 450 * kDeg;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AdasParams p = fastParams();
  p.hitch_stuck_change = 0.0;  // the hitch readings are held at 0 here: no plant moves them
  for (int lever : {1, -1}) {
    AdasTransform a(vehicle("auriga_off_on"), p);
    double t = start(a, lever);
    const double g_m = lever > 0 ? 0.44 : 0.40;
    auto leanAt = [&](double wheel) -> const AdasOutput& {
      t += 0.01;
      a.setHitchAngles(t, {0, 0});
      a.setControls({t, wheel, 0.5, lever, range});
      return a.step(t);
    };
    // 70 deg on the 60 deg bound, both ways, and far past it: g_s = +-g_m, moving, no stop.
    for (double wheel : {70 * kDeg, -70 * kDeg, 200 * kDeg, 450 * kDeg, -451 * kDeg}) {
      for (int k = 0; k < 50; ++k) {
        const AdasOutput& o = leanAt(wheel);
        ASSERT_FALSE(o.stopped) << wheel / kDeg << " deg: " << toString(o.reason) << " "
                                << o.detail;
        EXPECT_EQ(o.reason, StopReason::kOk);
        EXPECT_TRUE(o.wheel_at_limit);
        EXPECT_DOUBLE_EQ(o.g_s, std::copysign(g_m, wheel));
        EXPECT_NEAR(std::abs(o.v_s), 0.25, 1e-12);
        EXPECT_NE(o.cmd.v, 0.0);
        EXPECT_EQ(o.cmd.v > 0, lever > 0);
      }
    }
    // Exactly at the bound: saturated too; inside: not.
    EXPECT_TRUE(leanAt(60 * kDeg).wheel_at_limit);
    EXPECT_FALSE(leanAt(59.9 * kDeg).wheel_at_limit);
    EXPECT_NEAR(a.output().g_s, g_m * 59.9 / 60, 1e-12);
    // Beyond the wheel's range (+ the 2 deg tolerance): a fault, named, in this very cycle.
    const AdasOutput& beyond = leanAt(452.5 * kDeg);
    EXPECT_TRUE(beyond.stopped);
    EXPECT_EQ(beyond.reason, StopReason::kOutOfRangeInput);
    EXPECT_NE(beyond.detail.find("range +-450"), std::string::npos) << beyond.detail;
    EXPECT_EQ(beyond.cmd.v, 0.0);
    EXPECT_EQ(beyond.cmd.w, 0.0);
    // Back on the bound with the pedal down: standing until the pedal is released.
    EXPECT_EQ(leanAt(70 * kDeg).reason, StopReason::kWaitingPedalRelease);
    EXPECT_EQ(a.output().cmd.v, 0.0);
    // A non-finite reading is a fault too.
    t += 0.01;
    a.setHitchAngles(t, {0, 0});
    a.setControls({t, 0.0, 0.0, lever, range});
    a.step(t);
    EXPECT_FALSE(leanAt(70 * kDeg).stopped);
    const AdasOutput& bad = leanAt(nan);
    EXPECT_TRUE(bad.stopped);
    EXPECT_EQ(bad.reason, StopReason::kNonFiniteInput);
    EXPECT_EQ(bad.cmd.v, 0.0);
  }
}

TEST(AdasCore, DirectionChangesOnlyAtStandstill) {
  AdasTransform a(vehicle("auriga_off_off"), fastParams());
  double t = start(a, 1);
  feed(a, t, 0, 0.8, 1);
  EXPECT_GT(a.step(t).cmd.v, 0);
  // Lever to reverse while moving: zero speed, still forward.
  t += 0.01;
  feed(a, t, 0, 0.8, -1);
  EXPECT_EQ(a.step(t).direction, 1);
  EXPECT_EQ(a.output().cmd.v, 0.0);
  // After standstill_time of zero command, reverse takes over.
  for (int k = 0; k < 40; ++k) {
    t += 0.01;
    feed(a, t, 0, 0.8, -1);
    a.step(t);
  }
  EXPECT_EQ(a.output().direction, -1);
  EXPECT_LT(a.output().cmd.v, 0.0);
  EXPECT_DOUBLE_EQ(a.output().g_m, 0.40);
}

TEST(AdasCore, SaturationKeepsCurvatureAndNoInputExceedsTheVehicle) {
  const VehicleConfig v = vehicle("auriga_off_on");
  AdasParams p = fastParams();
  p.max_speed = 1.0;
  AdasTransform a(v, p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wheel(-62 * kDeg, 62 * kDeg), pedal(0, 1), b1(-1.1, 1.1),
      b2(-0.7, 0.7);
  int lever = 1;
  double t = start(a, 1);
  const double half = 0.5 * v.tractor.track_width;
  int moving = 0;
  for (int k = 0; k < 20000; ++k) {
    t += 0.01;
    if (k % 500 == 0) lever = -lever;
    feed(a, t, wheel(rng), k % 50 == 0 ? 0.0 : pedal(rng), lever, {b1(rng), b2(rng)});
    const AdasOutput& o = a.step(t);
    ASSERT_TRUE(std::isfinite(o.cmd.v) && std::isfinite(o.cmd.w));
    ASSERT_LE(std::abs(o.cmd.v) + half * std::abs(o.cmd.w), v.tractor.max_track_speed + 1e-9);
    ASSERT_LE(std::abs(o.g_s), o.g_m + 1e-12);
    if (o.cmd.v != 0.0) {
      ++moving;
      if (o.direction > 0) {
        ASSERT_NEAR(o.cmd.w / o.cmd.v, o.g_s, 1e-9);  // curvature kept
      }
    }
  }
  EXPECT_GT(moving, 1000);
}

TEST(AdasCore, ConstantReverseCommandGivesTheLastTrailerItsCurvature) {
  // Closed loop with the plant of the core (motors with their lag, track saturation).
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    AdasTransform a(v, fastParams());
    Plant plant(v);
    auto& s = plant.s;
    double t = start(a, -1);
    const double wheel = 30 * kDeg;
    std::vector<auriga_trailers::Twist2D> u(3);
    for (int k = 0; k < 6000; ++k) {  // 60 s
      t += 0.01;
      feed(a, t, wheel, 0.5, -1, s.beta);
      const AdasOutput& o = a.step(t);
      ASSERT_FALSE(o.stopped) << name << " " << o.detail;
      plant.drive(o);
    }
    plant.chain.propagate(plant.act.output(), s.beta.data(), u.data());
    const double wanted = -0.40 * 0.5;  // vehicle frame: the driver's left while pushing
    EXPECT_NEAR(u[2].w / u[2].v, wanted, 0.02 * std::abs(wanted)) << name;
  }
}

TEST(AdasCore, AStuckHitchSensorStopsAndStaysStoppedUntilItsReadingMoves) {
  // Closed loop, constant reverse command: hitch 2's reading freezes at t_fault while the real
  // hitch angles keep building up.
  const VehicleConfig v = vehicle("auriga_off_off");
  AdasTransform a(v, fastParams());
  Plant plant(v);
  auto& s = plant.s;
  double t = start(a, -1);
  const double t_fault = t + 1.0;
  std::vector<double> reading;
  double found = -1.0;
  auto run = [&](double until, double pedal, bool frozen) {
    for (; t < until; t += 0.01) {
      if (!frozen || reading.empty()) reading = s.beta;
      std::vector<double> r = s.beta;
      if (frozen) r[1] = reading[1];
      feed(a, t, 30 * kDeg, pedal, -1, r);
      const AdasOutput& o = a.step(t);
      if (found < 0 && o.reason == StopReason::kHitchStuck) found = t;
      plant.drive(o);
    }
    return a.output();
  };
  const AdasOutput& before = run(t_fault, 0.5, false);
  ASSERT_FALSE(before.stopped) << before.detail;
  reading.clear();
  run(t_fault + 3.0, 0.5, true);
  ASSERT_GT(found, 0.0) << "a frozen hitch_2 under a turning vehicle was not found";
  EXPECT_LT(found - t_fault, 1.5);
  EXPECT_TRUE(a.output().stopped);
  EXPECT_EQ(a.output().reason, StopReason::kHitchStuck);
  EXPECT_NE(a.output().detail.find("hitch_2"), std::string::npos) << a.output().detail;
  EXPECT_EQ(a.output().cmd.v, 0.0);
  // Releasing the pedal does not clear it: the sensor is still stuck.
  const AdasOutput& released = run(t + 1.0, 0.0, true);
  EXPECT_EQ(released.reason, StopReason::kHitchStuck);
  run(t + 1.0, 0.5, true);
  EXPECT_EQ(a.output().cmd.v, 0.0);
  // The reading moves again (sensor repaired/reconnected): latched until the pedal is released.
  const AdasOutput& back = run(t + 0.1, 0.5, false);
  EXPECT_EQ(back.reason, StopReason::kWaitingPedalRelease) << back.detail;
  run(t + 0.1, 0.0, false);
  const AdasOutput& resumed = run(t + 0.5, 0.5, false);
  EXPECT_FALSE(resumed.stopped) << resumed.detail;
  EXPECT_LT(resumed.cmd.v, 0.0);
}

TEST(AdasCore, AConstantReadingIsNotStuckWhenNoChangeIsPredicted) {
  // Standing still, or driving straight with the trailers aligned: the readings may stay
  // bit-identical for ever.
  AdasTransform a(vehicle("auriga_off_on"), fastParams());
  double t = start(a, -1);
  for (; t < 20.0; t += 0.01) {
    feed(a, t, 0.0, t < 10.0 ? 0.0 : 0.6, -1, {0.0, 0.0});
    const AdasOutput& o = a.step(t);
    ASSERT_NE(o.reason, StopReason::kHitchStuck) << "t = " << t << ": " << o.detail;
  }
  EXPECT_FALSE(a.output().stopped) << a.output().detail;
}

TEST(AdasCore, HitchMessagesInBurstsAreNotAStuckSensor) {
  // A late link delivers the hitch angles every 0.25 s (within hitch_timeout): between messages
  // the reading does not change, but each new one does.
  const VehicleConfig v = vehicle("auriga_off_off");
  AdasParams p = fastParams();
  p.hitch_timeout = 0.3;
  AdasTransform a(v, p);
  Plant plant(v);
  auto& s = plant.s;
  double t = start(a, -1);
  for (int k = 0; k < 1000; ++k, t += 0.01) {  // 10 s
    a.setControls({t, 30 * kDeg, 0.5, -1});
    if (k % 25 == 0) a.setHitchAngles(t, s.beta);
    const AdasOutput& o = a.step(t);
    ASSERT_FALSE(o.stopped) << "t = " << t << ": " << o.detail;
    plant.drive(o);
  }
}

namespace {
/// Reverses at a constant wheel (30 of 60 deg, half pedal) on a plant whose tractor turns
/// `1 - yaw_slip` and moves `1 - long_slip` times what its tracks say (a skid-steer on paved
/// ground), for `seconds`; returns the last trailer's curvature at the end over the ADAS's g_s, in
/// the driver's frame (1: exact).
double reverseOnSlippingGround(const VehicleConfig& believed, const VehicleConfig& truth,
                               AdasParams p, double yaw_slip, double long_slip, double seconds,
                               double* gain = nullptr) {
  AdasTransform a(believed, p);
  Plant plant(truth);
  plant.yaw_slip = yaw_slip;
  plant.long_slip = long_slip;
  std::vector<auriga_trailers::Twist2D> units(plant.chain.numUnits());
  double g_s = 0.0, ratio = 0.0;
  const int steps = static_cast<int>(seconds / p.control_period);
  for (int k = 0; k < steps; ++k) {
    const double t = k * p.control_period;
    a.setControls({t, 30 * kDeg, k < 50 ? 0.0 : 0.5, -1});
    a.setHitchAngles(t, plant.s.beta);
    const AdasOutput& o = a.step(t);
    EXPECT_FALSE(o.stopped && k > 60) << "t = " << t << ": " << o.detail;
    if (o.stopped && k > 60) return NAN;
    g_s = o.g_s;
    if (gain) *gain = o.curvature_gain;
    plant.drive(o);
    plant.chain.propagate(plant.body, plant.s.beta.data(), units.data());
    const auriga_trailers::Twist2D& last = units.back();
    ratio = last.v != 0.0 ? -(last.w / last.v) / g_s : 0.0;  // driver's frame: -w/v
  }
  return ratio;
}
}  // namespace

TEST(SlipCompensation, LastTrailerTurnsAsCommandedOnSlippingGround) {
  // The lane world's paved ground: the tractor turns 8 % and moves 2 % less than its tracks.
  // With the compensation the last trailer's settled curvature is within 2 % of g_s; without it,
  // short by more than 2.5 % (what the compensation is for). 60 s at 0.25 m/s: 15 m.
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    AdasParams on;
    double gain = 1.0;
    const double with = reverseOnSlippingGround(v, v, on, 0.08, 0.02, 60.0, &gain);
    EXPECT_NEAR(with, 1.0, 0.02) << name << " gain " << gain;
    EXPECT_GT(gain, 1.01) << name;
    AdasParams off;
    off.slip_adaptation = 0.0;
    const double without = reverseOnSlippingGround(v, v, off, 0.08, 0.02, 60.0);
    EXPECT_LT(without, 0.975) << name;
    std::printf("[slip] %s: last trailer / g_s = %.4f compensated (gain %.4f), %.4f without\n",
                name, with, gain, without);
  }
}

TEST(SlipCompensation, ChangesNothingWithoutSlip) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    double gain = 0.0;
    const double r = reverseOnSlippingGround(v, v, AdasParams{}, 0.0, 0.0, 60.0, &gain);
    EXPECT_NEAR(r, 1.0, 0.005) << name;
    EXPECT_NEAR(gain, 1.0, 0.01) << name;
  }
}

TEST(SlipCompensation, MisMeasuredTrailerLengths) {
  // The true trailers 5 % longer than the vehicle file says, and slip: the compensation closes
  // the loop through the believed geometry (tan(beta_N) = L_N g_N for an on-axle last hitch), so
  // the error left is about the length's, 5 %: identify_lengths finds the true lengths.
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    VehicleConfig truth = v;
    for (auto& t : truth.trailers) t.length *= 1.05;
    const double r = reverseOnSlippingGround(v, truth, AdasParams{}, 0.08, 0.02, 60.0);
    EXPECT_NEAR(r, 1.0, 0.055) << name;
    std::printf("[slip] %s, trailers 5 %% longer than believed: last trailer / g_s = %.4f\n", name,
                r);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(AdasEnvelope, AggressiveWheelNeverBringsAHitchIntoTheMargin) {
  // The envelope on, both Auriga configurations reversing at full pedal on the nominal plant
  // (RK4 chain, the motors' lag) while the wheel is swung lock to lock at 600 deg/s and held
  // 1-4 s: no hitch comes within the vehicle file's envelope.margin of its limit, the vehicle
  // keeps moving, and the envelope says when it steers and narrows the wheel's end stops.
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    AdasParams p;
    p.envelope = true;
    AdasTransform a(v, p);
    const auriga_trailers::TrailerChain chain(v);
    auriga_trailers::ChainIntegrator plant(chain);
    auriga_trailers::TractorActuator motors(v.tractor);
    auriga_trailers::ChainState s;
    s.beta.assign(v.trailers.size(), 0.0);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double wheel = 0.0, target = 0.0, hold_until = 0.0, worst = 1e9, moving = 0.0;
    int active = 0, narrowed = 0, stops = 0;
    const double rate = 600 * kDeg * p.control_period;
    for (int k = 0; k < 4000; ++k) {
      const double t = k * p.control_period;
      if (t >= hold_until) {
        target = (target > 0 ? -1.0 : 1.0) * p.wheel_limit;
        hold_until = t + 1.0 + 3.0 * u(rng);
      }
      wheel += std::clamp(target - wheel, -rate, rate);
      a.setControls({t, wheel, k < 50 ? 0.0 : 1.0, -1});
      a.setHitchAngles(t, s.beta);
      const AdasOutput& o = a.step(t);
      if (k >= 50) {
        active += o.envelope_active;
        narrowed += o.wheel_upper < p.wheel_limit - 1e-6 || o.wheel_lower > -p.wheel_limit + 1e-6;
        stops += o.stopped;
        moving += std::abs(o.cmd.v) > 1e-3 ? p.control_period : 0.0;
      }
      for (int j = 0; j < 10; ++j) plant.step(s, motors.step(o.cmd, 1e-3), 1e-3);
      for (std::size_t i = 0; i < s.beta.size(); ++i)
        worst = std::min(worst, v.trailers[i].hitch_limit - std::abs(s.beta[i]));
    }
    EXPECT_GE(worst, v.envelope.margin - 0.05 * kDeg) << name << ": " << worst / kDeg << " deg";
    EXPECT_EQ(stops, 0) << name;
    EXPECT_GT(moving, 35.0) << name;
    EXPECT_GT(active, 0) << name;
    EXPECT_GT(narrowed, 0) << name;
  }
}

namespace {

/// Closed loop with both sensors: draw-wire readings every cycle (noise 0.1 deg), camera readings
/// of the true angles at 15 Hz (noise 0.3 deg, confidence 0.9), arriving `camera_delay` after the
/// image was taken, stamped with the time it was taken. From `t_fault` on, hitch `stuck`'s
/// draw-wire reading stays where it was (0: none). Returns the time HITCH_DISAGREE was first
/// given (-1: never), and in `exceeded` the first time the frozen reading was more than the
/// threshold away from the truth.
struct CrossCheckRun {
  double found = -1.0, exceeded = -1.0;
  int stops = 0;
  std::string detail;
};

CrossCheckRun crossCheck(const char* name, double duration, double t_fault, int stuck,
                         double camera_delay, unsigned seed) {
  const VehicleConfig v = vehicle(name);
  AdasParams p = fastParams();
  p.hitch_stuck_change = 0.0;  // the cross-check alone
  AdasTransform a(v, p);
  Plant plant(v);
  std::mt19937 rng(seed);
  std::normal_distribution<double> wire_noise(0.0, 0.1 * kDeg), cam_noise(0.0, 0.3 * kDeg);
  double t = start(a, -1);
  struct Frame {
    double stamp;
    std::vector<double> beta;
  };
  std::vector<Frame> pending;
  double next_frame = t;
  std::vector<double> frozen;
  CrossCheckRun r;
  const double t_end = t + duration;
  for (; t < t_end; t += 0.01) {
    // The driver sweeps the wheel slowly while reversing, then forwards.
    const double wheel = 35 * kDeg * std::sin(0.25 * t);
    std::vector<double> wire = plant.s.beta;
    for (double& b : wire) b += wire_noise(rng);
    if (stuck > 0 && t >= t_fault) {
      if (frozen.empty()) frozen = wire;
      wire[stuck - 1] = frozen[stuck - 1];
      if (r.exceeded < 0 &&
          std::abs(frozen[stuck - 1] - plant.s.beta[stuck - 1]) > p.hitch_disagree)
        r.exceeded = t;
    }
    a.setControls({t, wheel, 0.6, -1});
    a.setHitchAngles(t, wire);
    if (t >= next_frame) {
      Frame f{t, plant.s.beta};
      for (double& b : f.beta) b += cam_noise(rng);
      pending.push_back(f);
      next_frame += 1.0 / 15.0;
    }
    while (!pending.empty() && pending.front().stamp + camera_delay <= t) {
      a.setCameraHitchAngles(pending.front().stamp, pending.front().beta,
                             std::vector<double>(v.numTrailers(), 0.9));
      pending.erase(pending.begin());
    }
    const AdasOutput& o = a.step(t);
    if (o.reason == StopReason::kHitchDisagree) {
      ++r.stops;
      if (r.found < 0) {
        r.found = t;
        r.detail = o.detail;
      }
    }
    plant.drive(o);
  }
  return r;
}

}  // namespace

TEST(AdasCore, AStuckDrawWireSensorDisagreesWithTheCameraAndStops) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    for (int stuck = 1; stuck <= 2; ++stuck) {
      const CrossCheckRun r = crossCheck(name, 12.0, 4.0, stuck, 0.08, 7u + stuck);
      ASSERT_GT(r.exceeded, 0.0) << name << ": the frozen hitch_" << stuck << " never drifted";
      ASSERT_GT(r.found, 0.0) << name << ": stuck hitch_" << stuck << " not found";
      std::printf("%s: stuck hitch_%d found %.2f s after it was off by more than 3 deg: %s\n", name,
                  stuck, r.found - r.exceeded, r.detail.c_str());
      EXPECT_LT(r.found - r.exceeded, 0.5) << name;
      EXPECT_GE(r.found, r.exceeded) << name;
      EXPECT_NE(r.detail.find("hitch_" + std::to_string(stuck)), std::string::npos) << r.detail;
      EXPECT_NE(r.detail.find("camera"), std::string::npos) << r.detail;
    }
  }
}

TEST(AdasCore, AgreeingNoisyDelayedReadingsGiveNoDisagreement) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"})
    for (double delay : {0.0, 0.07, 0.2}) {
      const CrossCheckRun r = crossCheck(name, 60.0, 0.0, 0, delay, 3u);
      EXPECT_EQ(r.stops, 0) << name << ", camera " << delay << " s late: " << r.detail;
    }
}

TEST(AdasCore, CameraReadingsOfLowConfidenceOrTooLateAreNotUsed) {
  const VehicleConfig v = vehicle("auriga_off_on");
  AdasParams p = fastParams();
  p.hitch_stuck_change = 0.0;
  AdasTransform a(v, p);
  double t = start(a, -1);
  for (; t < 3.0; t += 0.01) {
    feed(a, t, 0.0, 0.0, -1, {0.0, 0.0});
    // 20 deg away, but not confident: no opinion.
    a.setCameraHitchAngles(t, {0.35, 0.35}, {0.3, 0.1});
    // Confident, but of an image older than the draw-wire history: nothing to compare with.
    a.setCameraHitchAngles(t - 5.0, {0.35, 0.35}, {1.0, 1.0});
    // NaN where the camera saw nothing.
    a.setCameraHitchAngles(t, {std::nan(""), std::nan("")}, {1.0, 1.0});
    ASSERT_NE(a.step(t).reason, StopReason::kHitchDisagree) << a.output().detail;
  }
  // A confident disagreement for 0.3 s stops; agreeing again clears it (pedal released).
  for (double t0 = t; t < t0 + 0.3; t += 0.01) {
    feed(a, t, 0.0, 0.0, -1, {0.0, 0.0});
    a.setCameraHitchAngles(t, {0.0, 0.35}, {1.0, 1.0});
    a.step(t);
  }
  EXPECT_EQ(a.output().reason, StopReason::kHitchDisagree);
  EXPECT_NE(a.output().detail.find("hitch_2"), std::string::npos) << a.output().detail;
  feed(a, t, 0.0, 0.0, -1, {0.0, 0.0});
  a.setCameraHitchAngles(t, {0.0, 0.01}, {1.0, 1.0});
  EXPECT_NE(a.step(t).reason, StopReason::kHitchDisagree) << a.output().detail;
}

namespace {
/// A draw-wire fault of hitch 2 from t_fault on.
enum class WireFault {
  kStuck,  ///< the reading stays where it was
  kNaN,    ///< the reading is NaN
  kBias,   ///< the reading goes on moving, 6 deg off (a slipped cable drum: a bare disagreement)
};

struct DegradedRun {
  int disagree_stops = 0, other_stops = 0;      ///< cycles stopped after the fault, by reason
  int on_camera = 0, degraded = 0, cycles = 0;  ///< cycles after the fault
  double worst_speed_ratio = 0.0;               ///< largest v_s / (pedal max_speed) while degraded
  double worst_used_error = 0.0;  ///< [rad] largest |angle used - truth| of hitch 2 on the camera
  double min_margin = 1e9;        ///< [rad] smallest true margin of every hitch
  std::string source_seen;        ///< hitch sources seen after the fault, in order of change
  std::string detail;             ///< the last stop or degraded detail
};

/// Reverses off/on with the camera at 15 Hz, 80 ms late, 0.3 deg noise; the draw-wire 100 Hz,
/// 0.1 deg noise; hitch 2's draw-wire fails at 3 s. The camera goes silent at `camera_off` (< 0:
/// never).
DegradedRun degradedRun(DisagreeAction action, WireFault fault, double duration,
                        double camera_off = -1.0) {
  const VehicleConfig v = vehicle("auriga_off_on");
  AdasParams p = fastParams();
  p.hitch_stuck_change = 0.0;
  p.hitch_disagree_action = action;
  AdasTransform a(v, p);
  Plant plant(v);
  std::mt19937 rng(11u);
  std::normal_distribution<double> wire_noise(0.0, 0.1 * kDeg), cam_noise(0.0, 0.3 * kDeg);
  double t = start(a, -1);
  const double t_fault = t + 3.0;
  struct Frame {
    double stamp;
    std::vector<double> beta;
  };
  std::vector<Frame> pending;
  double next_frame = t;
  std::vector<double> frozen;
  DegradedRun r;
  std::string last_source;
  const double pedal = 0.6;
  for (const double t_end = t + duration; t < t_end; t += 0.01) {
    const double wheel = 35 * kDeg * std::sin(0.25 * t);
    std::vector<double> wire = plant.s.beta;
    for (double& b : wire) b += wire_noise(rng);
    const bool failed = t >= t_fault;
    if (failed) {
      if (frozen.empty()) frozen = wire;
      if (fault == WireFault::kStuck) wire[1] = frozen[1];
      if (fault == WireFault::kNaN) wire[1] = std::nan("");
      if (fault == WireFault::kBias) wire[1] += 6 * kDeg;
    }
    a.setControls({t, wheel, pedal, -1});
    a.setHitchAngles(t, wire);
    if (t >= next_frame && (camera_off < 0 || t < t_fault + camera_off)) {
      Frame f{t, plant.s.beta};
      for (double& b : f.beta) b += cam_noise(rng);
      pending.push_back(f);
    }
    if (t >= next_frame) next_frame += 1.0 / 15.0;
    while (!pending.empty() && pending.front().stamp + 0.08 <= t) {
      a.setCameraHitchAngles(pending.front().stamp, pending.front().beta, {0.9, 0.9});
      pending.erase(pending.begin());
    }
    const AdasOutput& o = a.step(t);
    for (std::size_t i = 0; i < plant.s.beta.size(); ++i)
      r.min_margin = std::min(r.min_margin, v.trailers[i].hitch_limit - std::abs(plant.s.beta[i]));
    if (!failed) continue;
    ++r.cycles;
    const std::string src = toString(o.hitch_source);
    if (src != last_source) r.source_seen += (r.source_seen.empty() ? "" : ",") + src;
    last_source = src;
    if (o.reason == StopReason::kHitchDisagree) ++r.disagree_stops;
    if (o.stopped && o.reason != StopReason::kHitchDisagree) ++r.other_stops;
    if (o.hitch_source == HitchSource::kCamera) {
      ++r.on_camera;
      r.worst_used_error =
          std::max(r.worst_used_error, std::abs(a.hitchAnglesUsed()[1] - plant.s.beta[1]));
    }
    if (o.degraded) {
      ++r.degraded;
      r.worst_speed_ratio = std::max(r.worst_speed_ratio, o.v_s / (pedal * p.max_speed));
    }
    if (!o.detail.empty()) r.detail = o.detail;
    if (o.degraded) r.detail = o.degraded_detail;
    plant.drive(o);
  }
  return r;
}
}  // namespace

TEST(AdasDegraded, ActionParsesAndIsValidated) {
  AdasParams p =
      parseAdasParams("adas: {hitch_disagree_action: camera, degraded_speed_factor: 0.5}");
  EXPECT_EQ(p.hitch_disagree_action, DisagreeAction::kCamera);
  EXPECT_DOUBLE_EQ(p.degraded_speed_factor, 0.5);
  EXPECT_EQ(parseAdasParams("adas: {hitch_disagree_action: draw_wire}").hitch_disagree_action,
            DisagreeAction::kDrawWire);
  EXPECT_EQ(parseAdasParams("adas: {}").hitch_disagree_action, DisagreeAction::kStop);
  try {
    parseAdasParams("adas: {hitch_disagree_action: trust_me}", "f.yaml");
    FAIL() << "accepted";
  } catch (const auriga_trailers::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("f.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("adas.hitch_disagree_action"), std::string::npos) << m;
    EXPECT_NE(m.find("trust_me"), std::string::npos) << m;
    EXPECT_NE(m.find("stop, camera, draw_wire"), std::string::npos) << m;
  }
  // Degraded mode needs the cross-check.
  EXPECT_THROW(parseAdasParams("adas: {hitch_disagree_action: camera, hitch_disagree_deg: 0}"),
               auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {degraded_speed_factor: 0}"), auriga_trailers::ConfigError);
  EXPECT_THROW(parseAdasParams("adas: {degraded_speed_factor: 1.1}"), auriga_trailers::ConfigError);
}

TEST(AdasDegraded, StopByDefaultOnEveryDrawWireFault) {
  for (WireFault f : {WireFault::kStuck, WireFault::kNaN, WireFault::kBias}) {
    const DegradedRun r = degradedRun(DisagreeAction::kStop, f, 8.0);
    EXPECT_EQ(r.degraded, 0) << static_cast<int>(f);
    EXPECT_EQ(r.on_camera, 0) << static_cast<int>(f);
    EXPECT_GT(r.disagree_stops + r.other_stops, r.cycles / 2) << static_cast<int>(f) << r.detail;
    EXPECT_NE(r.source_seen.find("none"), std::string::npos) << r.source_seen;
    EXPECT_GT(r.min_margin, 0.0);
  }
}

TEST(AdasDegraded, CameraActionContinuesOnTheCameraWhenTheDrawWireIsShownFaulty) {
  for (WireFault f : {WireFault::kStuck, WireFault::kNaN}) {
    const DegradedRun r = degradedRun(DisagreeAction::kCamera, f, 20.0);
    std::printf(
        "camera action, %s: %d of %d cycles on the camera, %d stopped (%d disagree), "
        "worst angle used %.2f deg off, speed ratio %.2f, sources %s: %s\n",
        f == WireFault::kStuck ? "stuck" : "NaN", r.on_camera, r.cycles,
        r.disagree_stops + r.other_stops, r.disagree_stops, r.worst_used_error / kDeg,
        r.worst_speed_ratio, r.source_seen.c_str(), r.detail.c_str());
    // Stuck: stopped only while the disagreement builds up (0.1 s + frames); NaN: never.
    EXPECT_GT(r.on_camera, r.cycles * 9 / 10);
    EXPECT_EQ(r.other_stops, 0) << r.detail;
    EXPECT_LE(r.disagree_stops, f == WireFault::kNaN ? 0 : 60) << r.detail;
    EXPECT_LE(r.worst_speed_ratio, 0.3 + 1e-9);
    EXPECT_GT(r.worst_speed_ratio, 0.29);
    EXPECT_LT(r.worst_used_error, 1.5 * kDeg);
    EXPECT_GT(r.min_margin, 0.0);
    EXPECT_NE(r.detail.find("hitch_2 from the camera"), std::string::npos) << r.detail;
  }
}

TEST(AdasDegraded, CameraActionStopsOnABareDisagreementAndWhenTheCameraGoes) {
  // Both readings move, 6 deg apart: which one is wrong is not known.
  DegradedRun r = degradedRun(DisagreeAction::kCamera, WireFault::kBias, 8.0);
  EXPECT_EQ(r.on_camera, 0) << r.detail;
  EXPECT_GT(r.disagree_stops, r.cycles / 2) << r.detail;
  // On the camera after a NaN draw-wire; the camera goes silent 2 s later: stopped within the
  // camera's timeout (0.3 s) plus a frame and its delay.
  r = degradedRun(DisagreeAction::kCamera, WireFault::kNaN, 8.0, 2.0);
  EXPECT_GT(r.on_camera, 150);
  EXPECT_LT(r.on_camera, 200 + 30 + 8 + 7) << "still on the camera after it went silent";
  EXPECT_GT(r.other_stops, r.cycles / 2) << r.detail;
  EXPECT_NE(r.detail.find("hitch_2 = nan"), std::string::npos) << r.detail;
}

TEST(AdasDegraded, DrawWireActionSetsADisagreeingCameraAsideButNotAFrozenDrawWire) {
  DegradedRun r = degradedRun(DisagreeAction::kDrawWire, WireFault::kBias, 10.0);
  std::printf(
      "draw_wire action, bias: %d of %d cycles degraded, %d stopped, speed ratio %.2f: "
      "%s\n",
      r.degraded, r.cycles, r.disagree_stops + r.other_stops, r.worst_speed_ratio,
      r.detail.c_str());
  EXPECT_GT(r.degraded, r.cycles * 9 / 10);
  EXPECT_EQ(r.disagree_stops + r.other_stops, 0) << r.detail;
  EXPECT_EQ(r.on_camera, 0);
  EXPECT_LE(r.worst_speed_ratio, 0.3 + 1e-9);
  EXPECT_NE(r.detail.find("hitch_2 camera set aside"), std::string::npos) << r.detail;
  EXPECT_EQ(r.source_seen, "draw_wire");
  // A frozen draw-wire reading while the camera's moves is evidence against the draw-wire.
  r = degradedRun(DisagreeAction::kDrawWire, WireFault::kStuck, 10.0);
  EXPECT_GT(r.disagree_stops, r.cycles / 2) << r.detail;
  EXPECT_EQ(r.on_camera, 0);
}
