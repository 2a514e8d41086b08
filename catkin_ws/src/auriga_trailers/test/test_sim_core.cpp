// Simulation core without ROS: plant vs analytic circles, odometry drift statistics, LMS 200
// against a known wall, ray caster vs brute force, draw-wire sensors, faults, loaders, URDF.
#include <auriga_common/units.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "auriga_trailers/sim/ray_caster.h"
#include "auriga_trailers/sim/sensors.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/simulation.h"
#include "auriga_trailers/sim/urdf.h"
#include "auriga_trailers/sim/world.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;

namespace {

const std::string kConfig = CONFIG_DIR;
using auriga_common::kDeg;

at::VehicleConfig vehicle(const std::string& name) {
  return at::loadVehicleConfig(kConfig + "/vehicles/" + name + ".yaml");
}

/// An empty world of one terrain type with the given slips.
sim::World flatWorld(double long_slip = 0.0, double yaw_slip = 0.0, double noise = 0.0) {
  sim::World w;
  sim::TerrainType t;
  t.name = "test";
  t.longitudinal_slip = long_slip;
  t.yaw_slip = yaw_slip;
  t.slip_noise = noise;
  w.terrains.push_back(t);
  return w;
}

sim::SimParams idealSensors(const at::VehicleConfig& v) {
  sim::SimParams p;
  sim::defaultCameraMounts(v, p);
  p.faults.noise_scale = 0.0;
  p.laser.invalid_probability = 0.0;
  p.laser.range_resolution = 0.0;
  p.hitch_sensors.resolution = 0.0;
  return p;
}

void expectConfigError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "accepted";
  } catch (const at::ConfigError& e) {
    for (const auto& s : parts)
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what() << " / " << s;
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Plant
// ------------------------------------------------------------------------------------------------

TEST(Plant, TractorAndTrailersFollowAnalyticCircles) {
  for (const std::string name : {"auriga_off_off", "auriga_off_on"}) {
    const auto v = vehicle(name);
    const sim::World w = flatWorld();
    sim::Plant plant(v, w, 1);
    const at::Twist2D cmd{0.4, 0.4 * 0.3};  // curvature 0.3 1/m, inside every limit
    const double dt = 0.001;
    for (int i = 0; i < 60000; ++i) plant.step(cmd, dt);  // 60 s: motors and hitches settled
    // The delivered twist is the command (no saturation at these speeds).
    EXPECT_NEAR(plant.twists()[0].v, cmd.v, 1e-9);
    EXPECT_NEAR(plant.twists()[0].w, cmd.w, 1e-9);
    const at::Pose2D p0 = plant.state().tractor;
    const double r = cmd.v / cmd.w;
    const double cx = p0.x - r * std::sin(p0.theta), cy = p0.y + r * std::cos(p0.theta);
    const at::TrailerChain chain(v);
    const auto ss = chain.steadyStateFromTractor(cmd.w / cmd.v);
    ASSERT_TRUE(ss.exists);
    for (int k = 0; k < 10; ++k) {
      for (int i = 0; i < 1000; ++i) plant.step(cmd, dt);
      const double t = 1.0 * (k + 1);
      const auto& p = plant.state().tractor;
      EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), r, 1e-6) << name;
      EXPECT_NEAR(std::remainder(p.theta - p0.theta - cmd.w * t, 2 * M_PI), 0.0, 1e-6) << name;
      for (std::size_t u = 1; u <= v.numTrailers(); ++u) {
        const auto& q = plant.poses()[u];
        EXPECT_NEAR(std::hypot(q.x - cx, q.y - cy), ss.radii[u], 2e-4) << name << " unit " << u;
        EXPECT_NEAR(plant.state().beta[u - 1], ss.beta[u - 1], 2e-4) << name << " hitch " << u;
      }
    }
    EXPECT_EQ(plant.hitchContacts(), 0u);
  }
}

TEST(Plant, TrackSaturationKeepsCurvatureAndSpeedLoopRunsAtControlPeriod) {
  const auto v = vehicle("auriga_off_off");
  const sim::World w = flatWorld();
  sim::Plant plant(v, w, 1);
  const at::Twist2D cmd{1.0, 1.0};  // the outer track would need 1.275 m/s
  for (int i = 0; i < 3000; ++i) {
    plant.step(cmd, 0.001);
    EXPECT_LE(std::max(std::abs(plant.leftTrack()), std::abs(plant.rightTrack())), 1.0 + 1e-9);
  }
  const auto& t = plant.twists()[0];
  EXPECT_NEAR(t.w / t.v, 1.0, 1e-9);
  EXPECT_NEAR(std::max(std::abs(plant.leftTrack()), std::abs(plant.rightTrack())), 1.0, 1e-6);
  // straight line: 1 m/s reached
  sim::Plant straight(v, w, 1);
  for (int i = 0; i < 2000; ++i) straight.step({2.0, 0.0}, 0.001);
  EXPECT_NEAR(straight.twists()[0].v, 1.0, 1e-6);
  // zero-order hold of the DSP: the delivered speed changes only every control period (10 ms)
  sim::Plant hold(v, w, 1);
  std::vector<double> speeds;
  for (int i = 0; i < 30; ++i) {
    hold.step({0.5, 0.0}, 0.001);
    speeds.push_back(hold.leftTrack());
  }
  for (int i = 1; i < 30; ++i)
    if (i % 10 != 0) {
      EXPECT_EQ(speeds[i], speeds[i - 1]) << i;
    }
  EXPECT_GT(speeds[10], speeds[9]);
  // first-order motors: after one time constant about 63 % of the step
  sim::Plant lag(v, w, 1);
  for (int i = 0; i < 100; ++i) lag.step({0.5, 0.0}, 0.001);
  EXPECT_NEAR(lag.leftTrack() / 0.5, 1.0 - std::exp(-1.0), 0.01);
}

TEST(Plant, AckermannTractorIsBoundedByItsSteeringAndFollowsItsCircle) {
  const auto v = at::parseVehicleConfig(R"(
tractor: {type: ackermann, max_curvature: 0.5, hitch_offset: 0.8, wheelbase: 1.2,
          max_track_speed: 2.0}
trailers:
  - {name: cart, length: 1.5, hitch_offset: 0.0, hitch_limit: 80.0}
)",
                                        "ackermann.yaml");
  const sim::World w = flatWorld();
  sim::Plant plant(v, w, 1);
  const at::Twist2D cmd{0.5, 0.5};  // asks for 1 1/m, the steering allows 0.5 1/m
  for (int i = 0; i < 20000; ++i) plant.step(cmd, 0.001);
  const auto& t = plant.twists()[0];
  EXPECT_NEAR(t.v, 0.5, 1e-6);
  EXPECT_NEAR(t.w / t.v, 0.5, 1e-6);
  // on its circle of radius 2 m: the trailer settles on the steady state of the core
  const at::TrailerChain chain(v);
  const auto ss = chain.steadyStateFromTractor(0.5);
  ASSERT_TRUE(ss.exists);
  for (int i = 0; i < 40000; ++i) plant.step(cmd, 0.001);
  EXPECT_NEAR(plant.state().beta[0], ss.beta[0], 1e-3);
}

TEST(Plant, SlipReducesTheTrueTwistAndIrregularSoilShakesTheHitches) {
  const auto v = vehicle("auriga_off_off");
  const sim::World w = flatWorld(0.1, 0.2);
  sim::Plant plant(v, w, 1);
  for (int i = 0; i < 3000; ++i) plant.step({0.5, 0.25}, 0.001);
  EXPECT_NEAR(plant.twists()[0].v, 0.5 * 0.9, 1e-6);
  EXPECT_NEAR(plant.twists()[0].w, 0.25 * 0.8, 1e-6);

  sim::World rough = flatWorld();
  rough.terrains[0].hitch_disturbance = 5 * kDeg;
  sim::Plant a(v, rough, 1), b(v, flatWorld(), 1);
  double dev = 0;
  for (int i = 0; i < 20000; ++i) {
    a.step({0.5, 0.0}, 0.001);
    b.step({0.5, 0.0}, 0.001);
    dev = std::max(dev, std::abs(a.state().beta[0] - b.state().beta[0]));
  }
  EXPECT_GT(dev, 0.2 * kDeg);  // visibly disturbed
  EXPECT_LT(dev, 20 * kDeg);   // but not thrown against the stops
}

// ------------------------------------------------------------------------------------------------
// Odometry
// ------------------------------------------------------------------------------------------------

TEST(Odometry, IdealEncodersWithoutSlipFollowTheTruth) {
  const auto v = vehicle("auriga_off_off");
  auto p = idealSensors(v);
  p.odometry.tick_distance = 1e-5;
  sim::World w = flatWorld();
  sim::Simulation s(v, w, p);
  for (int i = 0; i < 19980; ++i) {  // ends on an odometry sample (every 30 ms)
    s.setCommand({0.5, 0.5 * std::sin(i * 1e-3)}, s.time());
    s.step();
  }
  // odom starts at the map origin = the start pose (identity here)
  const auto& o = s.odometry().pose;
  const auto& t = s.plant().state().tractor;
  EXPECT_NEAR(o.x, t.x, 5e-3);
  EXPECT_NEAR(o.y, t.y, 5e-3);
  EXPECT_NEAR(std::remainder(o.theta - t.theta, 2 * M_PI), 0.0, 2e-3);
}

TEST(Odometry, DriftStatisticsUnderSlip) {
  // A quarter turn and a straight on ground with 8 % yaw slip and random slip, 20 seeds. The
  // odometry counts the track difference, so it over-estimates every turn by 1 / (1 - slip).
  const auto v = vehicle("auriga_off_off");
  const double yaw_slip = 0.08;
  sim::World w = flatWorld(0.02, yaw_slip, 0.01);
  std::vector<double> heading_ratio, position_error;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    sim::SimParams p;
    sim::defaultCameraMounts(v, p);
    p.simulation.seed = seed;
    sim::Simulation s(v, w, p);
    const double w_cmd = 0.2;
    double turned_true = 0, turned_odom = 0;
    at::Pose2D last_true = s.plant().state().tractor;
    double last_odom = 0;
    for (int i = 0; i < 30000; ++i) {  // 30 s: ~15 s turning, 15 s straight
      const double wc = i < 15000 ? w_cmd : 0.0;
      s.setCommand({0.4, wc}, s.time());
      const auto& e = s.step();
      if (e.odom && i < 15000) {  // heading ratio over the turn only
        const double th = s.plant().state().tractor.theta;
        turned_true += std::remainder(th - last_true.theta, 2 * M_PI);
        turned_odom += std::remainder(s.odometry().pose.theta - last_odom, 2 * M_PI);
        last_true.theta = th;
        last_odom = s.odometry().pose.theta;
      }
    }
    heading_ratio.push_back(turned_odom / turned_true);
    const auto& o = s.odometry().pose;
    const auto& t = s.plant().state().tractor;  // start pose is the identity in this world
    position_error.push_back(std::hypot(o.x - t.x, o.y - t.y));
  }
  auto mean = [](const std::vector<double>& x) {
    return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  };
  auto stdev = [&](const std::vector<double>& x) {
    const double m = mean(x);
    double s = 0;
    for (double e : x) s += (e - m) * (e - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1));
  };
  // expected ratio 1 / (1 - 0.08) = 1.087; the track-width error (1 %) and random slip spread it
  // Expected spread: track scale errors (0.5 % each: 0.007 * v / B * 15 s over 2.8 rad = 0.028),
  // track width error (1 %) and random slip; the mean within 3 standard errors.
  EXPECT_NEAR(mean(heading_ratio), 1.0 / (1.0 - yaw_slip), 0.025);
  EXPECT_GT(stdev(heading_ratio), 0.005);
  EXPECT_LT(stdev(heading_ratio), 0.08);
  // about 11 m driven: the position drifts by decimetres, not millimetres and not metres
  EXPECT_GT(mean(position_error), 0.2);
  EXPECT_LT(mean(position_error), 3.0);
  std::cout << "[odometry drift] heading ratio " << mean(heading_ratio) << " +- "
            << stdev(heading_ratio) << ", position error " << mean(position_error) << " +- "
            << stdev(position_error) << " m over ~11 m\n";
}

// ------------------------------------------------------------------------------------------------
// LMS 200 and the ray caster
// ------------------------------------------------------------------------------------------------

TEST(Laser, KnownWallGivesKnownRangesAndInfWhereNothingIsHit) {
  sim::World w = flatWorld();
  w.walls.push_back({{5.0, -10.0}, {5.0, 10.0}, 2.0, 0.2});
  const sim::RayCaster caster(w, 0.35);
  for (double res : {0.5, 1.0}) {
    sim::LaserParams lp;
    lp.resolution = res * kDeg;
    lp.invalid_probability = 0.0;
    sim::Lms200 laser(lp, 0.0, 1);
    std::vector<float> r;
    laser.scan(caster, {0, 0, 0}, {}, r);
    ASSERT_EQ(r.size(), res == 0.5 ? 361u : 181u);
    int hits = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double a = -M_PI / 2 + static_cast<double>(i) * res * kDeg;
      if (std::abs(std::tan(a)) * 5.0 < 10.0 - 1e-6 && std::cos(a) > 1e-6) {
        EXPECT_NEAR(r[i], 5.0 / std::cos(a), 0.0051) << i;  // 1 cm quantisation
        ++hits;
      } else {
        EXPECT_TRUE(std::isinf(r[i]) && r[i] > 0) << i << " " << r[i];
      }
    }
    EXPECT_EQ(hits, 2 * static_cast<int>(std::floor(std::atan(2.0) / (res * kDeg))) + 1);
  }
  // too close: -inf; erroneous: NaN (REP-117)
  sim::LaserParams lp;
  lp.range_min = 6.0;
  lp.invalid_probability = 0.0;
  sim::Lms200 close(lp, 0.0, 1);
  std::vector<float> r;
  close.scan(caster, {0, 0, 0}, {}, r);
  EXPECT_TRUE(std::isinf(r[180]) && r[180] < 0);
  lp.range_min = 0.05;
  lp.invalid_probability = 1.0;
  sim::Lms200 broken(lp, 0.0, 1);
  broken.scan(caster, {0, 0, 0}, {}, r);
  EXPECT_TRUE(std::isnan(r[180]));
}

TEST(Laser, NoiseHasTheConfiguredStd) {
  sim::World w = flatWorld();
  w.walls.push_back({{5.0, -10.0}, {5.0, 10.0}, 2.0, 0.2});
  const sim::RayCaster caster(w, 0.35);
  sim::LaserParams lp;
  lp.range_resolution = 0.0;
  lp.invalid_probability = 0.0;
  sim::Lms200 laser(lp, 1.0, 7);
  std::vector<float> r;
  double s2 = 0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    laser.scan(caster, {0, 0, 0}, {}, r);
    for (int i = 150; i <= 210; ++i) {
      const double a = -M_PI / 2 + i * 0.5 * kDeg;
      const double e = r[i] - 5.0 / std::cos(a);
      s2 += e * e;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(s2 / n), lp.range_noise_std, 0.001);
}

TEST(RayCaster, MatchesBruteForceOnTheLaneWorld) {
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  const sim::RayCaster caster(w, 0.35);
  std::vector<sim::Circle> circles;
  std::vector<sim::Segment> segments;
  for (const auto& c : w.cones) circles.push_back({c.p, c.radiusAt(0.35)});
  for (const auto& t : w.trees) circles.push_back({t.p, t.radius});
  for (const auto& wl : w.walls) segments.push_back({wl.a, wl.b});
  std::vector<sim::Segment> box;
  sim::appendBox({3.0, 0.5, 0.3}, {0.75, 0.4, 0.7, 0.45}, box);
  const sim::Fan fan{-M_PI / 2, 0.5 * kDeg, 361, 80.0};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-5, 40), uy(-3, 30), ut(-M_PI, M_PI);
  std::vector<double> fast(361);
  int compared = 0;
  for (int k = 0; k < 40; ++k) {
    const at::Pose2D s{ux(rng), uy(rng), ut(rng)};
    caster.cast(s, fan, box, fast.data());
    for (std::size_t i = 0; i < 361; ++i) {
      const double a = s.theta + fan.angle_min + fan.increment * i;
      const double dx = std::cos(a), dy = std::sin(a);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& c : circles) {
        const double ox = c.c.x - s.x, oy = c.c.y - s.y;
        const double b = ox * dx + oy * dy, q = ox * ox + oy * oy - c.r * c.r;
        if (q <= 0)
          best = 0;
        else if (b > 0 && b * b - q >= 0)
          best = std::min(best, b - std::sqrt(b * b - q));
      }
      auto seg = [&](const sim::Segment& g) {
        const double ex = g.b.x - g.a.x, ey = g.b.y - g.a.y;
        const double ax = g.a.x - s.x, ay = g.a.y - s.y;
        const double den = dx * ey - dy * ex;
        if (std::abs(den) < 1e-15) return;
        const double t = (ax * ey - ay * ex) / den, u = (ax * dy - ay * dx) / den;
        if (t >= 0 && u >= 0 && u <= 1) best = std::min(best, t);
      };
      for (const auto& g : segments) seg(g);
      for (const auto& g : box) seg(g);
      if (best > 80) best = std::numeric_limits<double>::infinity();
      if (std::isinf(best)) {
        EXPECT_TRUE(std::isinf(fast[i])) << k << " beam " << i << " " << fast[i];
      } else {
        EXPECT_NEAR(fast[i], best, 1e-9) << k << " beam " << i;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 5000);
}

TEST(RayCaster, ConesAreCutAtTheBeamHeightAndTheSensorSeesTheTrailers) {
  sim::World w = flatWorld();
  w.cones.push_back({{4.0, 0.0}, 0.15, 0.5});
  const sim::Fan fan{-M_PI / 2, 0.5 * kDeg, 361, 80.0};
  std::vector<double> r(361);
  sim::RayCaster(w, 0.25).cast({0, 0, 0}, fan, {}, r.data());
  EXPECT_NEAR(r[180], 4.0 - 0.075, 1e-9);  // half the base radius at half height
  sim::RayCaster(w, 0.6).cast({0, 0, 0}, fan, {}, r.data());
  EXPECT_TRUE(std::isinf(r[180]));  // the beam passes above the tip
  // a trailer jackknifed in front of the laser is seen
  const auto v = vehicle("auriga_off_off");
  sim::World empty = flatWorld();
  auto p = idealSensors(v);
  p.simulation.initial_hitch_angles = {0.0, 0.0};
  sim::Simulation s(v, empty, p);
  std::vector<sim::Segment> segs;
  s.vehicleSegments(segs, false);
  EXPECT_EQ(segs.size(), 8u);  // both trailers are taller than the beam plane
}

// ------------------------------------------------------------------------------------------------
// Hitch sensors
// ------------------------------------------------------------------------------------------------

TEST(HitchSensors, DrawWireIsInvertibleOverTheHitchRange) {
  sim::HitchSensorParams p;
  const sim::DrawWire wire(p);
  double prev = -1;
  for (double b = -80 * kDeg; b <= 80 * kDeg; b += 0.5 * kDeg) {
    EXPECT_NEAR(wire.angle(wire.length(b)), b, 1e-9);
    const double l = wire.length(b);
    if (prev >= 0) {
      EXPECT_LT(l, prev);  // monotonic (shorter when the trailer turns left)
    }
    prev = l;
  }
  EXPECT_TRUE(std::isnan(wire.angle(10.0)));
  // noise: 0.2 mm of wire is below 0.1 deg of hitch angle
  sim::FaultParams f;
  sim::HitchSensors sensors(p, f, 2, 1);
  std::vector<double> out;
  double s2 = 0;
  for (int i = 0; i < 2000; ++i) {
    sensors.measure({0.3, -0.5}, i * 0.01, out);
    s2 += (out[0] - 0.3) * (out[0] - 0.3);
  }
  EXPECT_LT(std::sqrt(s2 / 2000), 0.1 * kDeg);
  EXPECT_GT(std::sqrt(s2 / 2000), 0.01 * kDeg);
}

TEST(HitchSensors, StuckAndNanFaults) {
  sim::HitchSensorParams p;
  sim::FaultParams f;
  f.hitch.push_back({1, sim::HitchFaultMode::kStuck, 1.0});
  f.hitch.push_back({2, sim::HitchFaultMode::kNan, 2.0});
  sim::HitchSensors s(p, f, 2, 1);
  std::vector<double> out;
  s.measure({0.1, 0.2}, 0.5, out);
  const double before = out[0];
  EXPECT_NEAR(out[0], 0.1, 0.01);
  s.measure({0.4, 0.2}, 1.5, out);
  EXPECT_EQ(out[0], before);  // stuck at its last value
  EXPECT_NEAR(out[1], 0.2, 0.01);
  s.measure({0.4, 0.3}, 2.5, out);
  EXPECT_EQ(out[0], before);
  EXPECT_TRUE(std::isnan(out[1]));
}

// ------------------------------------------------------------------------------------------------
// Simulation: rates, watchdog, determinism, dropouts
// ------------------------------------------------------------------------------------------------

TEST(Simulation, RatesWatchdogAndDeterminism) {
  const auto v = vehicle("auriga_off_on");
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  const auto p = sim::loadSimParams(kConfig + "/sim/default.yaml", v);
  sim::Simulation a(v, w, p), b(v, w, p);
  int odom = 0, hitch = 0, scan = 0, gt = 0, clock = 0, front = 0;
  for (int i = 0; i < 3000; ++i) {   // 3 s
    a.setCommand({-0.3, 0.0}, 0.0);  // stamped at 0: stale after 0.2 s
    b.setCommand({-0.3, 0.0}, 0.0);
    const auto e = a.step();
    b.step();
    odom += e.odom;
    hitch += e.hitch;
    scan += e.scan;
    gt += e.ground_truth;
    clock += e.clock;
    front += e.front_camera;
    if (e.scan) {
      ASSERT_EQ(a.scan().size(), 361u);
      for (std::size_t k = 0; k < 361; ++k)
        ASSERT_TRUE(a.scan()[k] == b.scan()[k] ||
                    (std::isnan(a.scan()[k]) && std::isnan(b.scan()[k])));
    }
  }
  EXPECT_EQ(odom, 100);
  EXPECT_EQ(hitch, 300);
  EXPECT_NEAR(scan, 112, 1);
  EXPECT_EQ(gt, 300);
  EXPECT_EQ(clock, 3000);
  EXPECT_EQ(front, 36);
  // watchdog: the command went stale at 0.2 s, the vehicle stopped
  EXPECT_NEAR(a.plant().twists()[0].v, 0.0, 1e-6);
  EXPECT_EQ(a.activeCommand().v, 0.0);
  EXPECT_EQ(a.plant().state().tractor.x, b.plant().state().tractor.x);
  EXPECT_EQ(a.odometry().pose.x, b.odometry().pose.x);
  EXPECT_FALSE(a.setCommand({std::nan(""), 0.0}, a.time()));
  // another seed: another run
  auto p2 = p;
  p2.simulation.seed = 2;
  sim::Simulation c(v, w, p2);
  for (int i = 0; i < 1000; ++i) {
    c.setCommand({-0.3, 0.0}, c.time());
    c.step();
  }
  sim::Simulation d(v, w, p);
  for (int i = 0; i < 1000; ++i) {
    d.setCommand({-0.3, 0.0}, d.time());
    d.step();
  }
  EXPECT_NE(c.odometry().pose.x, d.odometry().pose.x);
}

TEST(Simulation, DropoutsLoseMessagesAtTheConfiguredRate) {
  const auto v = vehicle("auriga_off_off");
  const sim::World w = flatWorld();
  auto p = idealSensors(v);
  p.faults.dropout_hitch = 0.3;
  sim::Simulation s(v, w, p);
  int n = 0;
  for (int i = 0; i < 20000; ++i) n += s.step().hitch;
  EXPECT_NEAR(n / 2000.0, 0.7, 0.04);
}

// ------------------------------------------------------------------------------------------------
// Loaders
// ------------------------------------------------------------------------------------------------

TEST(WorldLoader, LaneWorldIsThePapersCourse) {
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  ASSERT_EQ(w.lanes.size(), 1u);
  EXPECT_NEAR(w.lanes[0].length, 47.0 + 2 * 5.0 * M_PI / 2, 1e-9);  // ~62.7 m incl. entrance
  EXPECT_GT(w.cones.size(), 40u);
  EXPECT_EQ(w.terrainAt(20.0, 12.0).name, "irregular");
  EXPECT_EQ(w.terrainAt(5.0, 0.0).name, "paved");
  // the end of the centre line after the two turns heads east at (40, 25)
  EXPECT_NEAR(w.lanes[0].centre_line.back().x, 40.0, 1e-6);
  EXPECT_NEAR(w.lanes[0].centre_line.back().y, 25.0, 1e-6);
  // the start pose is inside the lane, between its rows of cones
  EXPECT_NEAR(w.start.theta, M_PI, 1e-12);
}

TEST(WorldLoader, BadWorldsAreRefusedWithTheKeyNamed) {
  const std::string ok = R"(
start: {x: 0, y: 0, yaw: 0}
terrains: {paved: {yaw_slip: 0.1}}
default_terrain: paved
)";
  EXPECT_NO_THROW(sim::parseWorld(ok, "w.yaml"));
  expectConfigError([&] { sim::parseWorld(ok + "colour: red\n", "w.yaml"); },
                    {"w.yaml", "colour", "not a known key"});
  expectConfigError(
      [&] {
        sim::parseWorld(ok + "zones: [{terrain: mud, polygon: [[0,0],[1,0],[1,1]]}]\n", "w.yaml");
      },
      {"zones[0].terrain", "mud", "paved"});
  expectConfigError(
      [&] {
        sim::parseWorld(ok + "zones: [{terrain: paved, polygon: [[0,0],[1,0]]}]\n", "w.yaml");
      },
      {"zones[0].polygon", "at least 3"});
  expectConfigError([&] { sim::parseWorld(ok + "cones: [{x: 1, y: two}]\n", "w.yaml"); },
                    {"cones[0].y", "two", "not a number"});
  expectConfigError([&] { sim::parseWorld(ok + "cones: [{x: 1, y: 2, radius: -1}]\n", "w.yaml"); },
                    {"cones[0].radius", "-1", "out of range"});
  expectConfigError([&] { sim::parseWorld("terrains: {a: {}}\ndefault_terrain: a\n", "w.yaml"); },
                    {"start", "required"});
  expectConfigError(
      [&] { sim::parseWorld(ok + "walls: [{from: [0, 0], to: [0, 0]}]\n", "w.yaml"); },
      {"walls[0]", "zero length"});
  expectConfigError(
      [&] {
        sim::parseWorld(ok + "lanes: [{width: 3, cone_spacing: 2, start: {x: 0, y: 0, yaw: 0}, "
                             "path: [{spiral: 3}]}]\n",
                        "w.yaml");
      },
      {"lanes[0].path[0]", "straight"});
  expectConfigError([&] { sim::parseWorld("[1, 2]", "w.yaml"); }, {"w.yaml", "mapping"});
  expectConfigError([&] { sim::parseWorld("a: [", "w.yaml"); }, {"w.yaml", "not valid YAML"});
  expectConfigError([&] { sim::loadWorld("/nonexistent/world.yaml"); }, {"cannot open"});
}

// Inputs of fuzz/corpus/world/regress_*: keys that are lists or mappings, lanes too long to sample,
// a last path element shorter than the coordinates' resolution.
TEST(WorldLoader, ListKeysOverlongLanesAndATinyLastElement) {
  const std::string start = "start: {x: 0, y: 0, yaw: 0}\n";
  // a list or a mapping as a key: ConfigError, not yaml-cpp's TypedBadConversion
  expectConfigError(
      [&] {
        sim::parseWorld(start + "terrains: {paved: {? [a]: 1}}\ndefault_terrain: paved\n",
                        "w.yaml");
      },
      {"w.yaml", "'terrains.paved'", "a list or a mapping as a key"});
  expectConfigError(
      [&] { sim::parseWorld(start + "terrains: {? {a: 1}: {}}\ndefault_terrain: a\n", "w.yaml"); },
      {"'terrains'", "a list or a mapping as a key"});
  const std::string ok = start + "terrains: {p: {}}\ndefault_terrain: p\n";
  expectConfigError([&] { sim::parseWorld(ok + "? [x]\n: 1\n", "w.yaml"); }, {"(top level)"});
  // 20 full circles of 10 km radius (600 bytes) made 500k samples and 1.2M cones: refused
  std::string circles;
  for (int i = 0; i < 20; ++i) circles += "{arc: 1e4, angle: 360}, ";
  expectConfigError(
      [&] {
        sim::parseWorld(ok +
                            "lanes: [{width: 3, cone_spacing: 2, start: {x: 0, y: 0, yaw: 0}, "
                            "path: [" +
                            circles + "{straight: 1}]}]\n",
                        "w.yaml");
      },
      {"lanes[0].path[0]", "allowed <= 10000 m"});
  // a last element shorter than the coordinates' resolution: the lane-end start is still finite
  const sim::World w =
      sim::parseWorld(ok + "lanes: [{width: 3, cone_spacing: 2, start: {x: 5, y: 0, yaw: 0}, "
                           "path: [{straight: 10}, {straight: 1e-300}]}]\n",
                      "w.yaml");
  const auto v = vehicle("auriga_off_on");
  const at::Pose2D p = sim::laneEndStart(w, v);
  double total = 0.0;
  for (std::size_t i = 1; i <= v.numTrailers(); ++i) total += v.hitchOffset(i - 1) + v.length(i);
  EXPECT_NEAR(p.x, 15.0 - total, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(p.theta), M_PI, 1e-12);  // facing back along the lane
}

TEST(SimParamsLoader, ShippedFileLoadsForBothVehicles) {
  for (const std::string name : {"auriga_off_off", "auriga_off_on"}) {
    const auto v = vehicle(name);
    const auto p = sim::loadSimParams(kConfig + "/sim/default.yaml", v);
    EXPECT_EQ(p.laser.beams(), 361u);
    EXPECT_DOUBLE_EQ(p.odometry.period, 0.03);
    EXPECT_NO_THROW(sim::validateSimParams(p, v));
  }
}

TEST(SimParamsLoader, InvalidValuesAreRefusedWithNameValueAndRange) {
  const auto v = vehicle("auriga_off_off");
  auto bad = [&](const std::string& yaml, const std::vector<std::string>& parts) {
    expectConfigError([&] { sim::parseSimParams(yaml, v, "s.yaml"); }, parts);
  };
  EXPECT_NO_THROW(sim::parseSimParams("laser: {resolution: 1.0, rate: 75}\n", v, "s.yaml"));
  bad("laser: {resolution: 0.25}\n", {"s.yaml", "laser.resolution", "0.25"});
  bad("laser: {resolution: 0.5, rate: 75}\n", {"laser.rate", "75", "37.5"});
  bad("simulation: {step: 0.003}\n", {"simulation.step", "0.003", "control_period"});
  bad("simulation: {stepp: 0.001}\n", {"simulation.stepp", "not a known key"});
  bad("simulation: {initial_hitch_angles: [10]}\n",
      {"initial_hitch_angles", "one angle per trailer"});
  bad("simulation: {initial_hitch_angles: [70, 0]}\n",
      {"initial_hitch_angles[0]", "70", "hitch limit"});
  bad("faults: {hitch_sensors: [{hitch: 3, mode: stuck}]}\n",
      {"faults.hitch_sensors[0].hitch", "3", "1..2"});
  bad("faults: {hitch_sensors: [{hitch: 1, mode: wobbly}]}\n", {"mode", "wobbly", "stuck, nan"});
  bad("faults: {dropout: {scan: 1.5}}\n", {"faults.dropout.scan", "1.5"});
  bad("faults: {hitch_sensors: [{hitch: 1.5, mode: nan}]}\n", {"hitch", "1.5", "integer"});
  bad("simulation: {seed: -3}\n", {"simulation.seed", "-3", "out of range"});
  bad("hitch_sensors: {lateral: 0.02}\n", {"hitch_sensors.lateral", "not invertible"});
  bad("front_camera: {tilt: 89}\n", {"front_camera.tilt", "89", "tilt_max"});
  bad("odometry: {period: -1}\n", {"odometry.period", "-1", "out of range"});
  // the pure validator on a struct built in code
  sim::SimParams p;
  sim::defaultCameraMounts(v, p);
  p.laser.range_max = 100;
  expectConfigError([&] { sim::validateSimParams(p, v, "code"); },
                    {"laser.range_max", "100", "80"});
}

TEST(SimFaults, OutagesSilenceTheirSensorOnlyAndOutOfRangeReadsItsValue) {
  const auto v = vehicle("auriga_off_off");
  auto p = sim::parseSimParams(
      "faults:\n"
      "  hitch_sensors: [{hitch: 2, mode: out_of_range, start: 1.0}]\n"
      "  outages: [{sensor: scan, start: 0.5, duration: 0.5}, {sensor: odom, start: 1.2, "
      "duration: 0.3}]\n",
      v, "s.yaml");
  ASSERT_EQ(p.faults.outages.size(), 2u);
  EXPECT_NEAR(p.faults.hitch[0].value, 120.0 * kDeg, 1e-12);  // the default beyond +-90 deg
  sim::Simulation s(v, flatWorld(), p);
  int scans_in = 0, scans_out = 0, odom_in = 0, odom_out = 0, hitch_in = 0;
  while (s.time() < 2.0) {
    s.setCommand({0.3, 0.1}, s.time());
    const auto& e = s.step();
    const double t = s.time();
    const bool scan_off = t >= 0.5 && t < 1.0, odom_off = t >= 1.2 && t < 1.5;
    (scan_off ? scans_in : scans_out) += e.scan;
    (odom_off ? odom_in : odom_out) += e.odom;
    if (scan_off) hitch_in += e.hitch;  // the other sensors go on
    if (e.hitch && t >= 1.0) {
      EXPECT_NEAR(s.hitchAngles()[1], 120.0 * kDeg, 1e-12) << t;
    } else if (e.hitch) {
      EXPECT_LT(std::abs(s.hitchAngles()[1]), 0.5) << t;
    }
  }
  EXPECT_EQ(scans_in, 0);
  EXPECT_EQ(odom_in, 0);
  EXPECT_GT(scans_out, 50);  // 37.5 Hz (0.5 deg resolution) over 1.5 s
  EXPECT_GT(odom_out, 40);
  EXPECT_GT(hitch_in, 10);
  auto bad = [&](const std::string& yaml, const std::vector<std::string>& parts) {
    expectConfigError([&] { sim::parseSimParams(yaml, v, "s.yaml"); }, parts);
  };
  bad("faults: {outages: [{sensor: gps, start: 1, duration: 1}]}\n",
      {"faults.outages[0].sensor", "gps", "odom, hitch_angles, scan, cameras"});
  bad("faults: {outages: [{sensor: scan, start: 1}]}\n", {"faults.outages[0]", "duration"});
  bad("faults: {outages: [{sensor: scan, start: 1, duration: 0}]}\n",
      {"faults.outages[0].duration", "> 0"});
  bad("faults: {outages: {sensor: scan}}\n", {"faults.outages", "must be a list"});
  bad("faults: {hitch_sensors: [{hitch: 1, mode: nan, value_deg: 3}]}\n",
      {"value_deg", "only for mode: out_of_range"});
}

TEST(SimFaults, ActiveFaultsAreNamedWhileTheyAct) {
  sim::FaultParams f;
  EXPECT_TRUE(sim::activeFaults(f, 0.0).empty());  // nominal noise, no dropout: none
  f.noise_scale = 2.0;
  f.dropout_scan = 0.1;
  f.hitch.push_back({2, sim::HitchFaultMode::kStuck, 10.0, 0.0});
  f.outages.push_back({sim::SensorOutage::Sensor::kOdom, 6.0, 2.0});
  EXPECT_EQ(sim::activeFaults(f, 5.0), (std::vector<std::string>{"noise x2", "dropout scan 10 %"}));
  EXPECT_EQ(sim::activeFaults(f, 7.0),
            (std::vector<std::string>{"noise x2", "dropout scan 10 %", "odom outage 6-8 s"}));
  EXPECT_EQ(sim::activeFaults(f, 10.0), (std::vector<std::string>{"noise x2", "dropout scan 10 %",
                                                                  "hitch 2 stuck since 10 s"}));
}

TEST(WorldFrames, TheLaneInMapStartsAtTheVehicle) {
  // lane.yaml: the tractor starts at the world's origin facing west (yaw 180 deg); the lane
  // starts 2 m west of it heading east, so in `map` it starts 2 m ahead and runs backwards.
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  const auto line = sim::centreLineInMap(w, 0);
  ASSERT_EQ(line.size(), w.lanes[0].centre_line.size());
  EXPECT_NEAR(line.front().x, 2.0, 1e-9);
  EXPECT_NEAR(line.front().y, 0.0, 1e-9);
  EXPECT_NEAR(line.back().x, -40.0, 1e-6);  // the world's (40, 25)
  EXPECT_NEAR(line.back().y, -25.0, 1e-6);
  const at::Pose2D p = sim::toMap(w, {40.0, 25.0, 0.0});
  EXPECT_NEAR(p.x, -40.0, 1e-9);
  EXPECT_NEAR(std::abs(p.theta), M_PI, 1e-12);
  expectConfigError([&] { sim::centreLineInMap(w, 1); }, {"no lane 1"});
}

// ------------------------------------------------------------------------------------------------
// URDF
// ------------------------------------------------------------------------------------------------

TEST(Urdf, HitchJointsLimitsAndFrames) {
  const auto v = vehicle("auriga_off_on");
  sim::SimParams p;
  sim::defaultCameraMounts(v, p);
  const std::string u = sim::makeUrdf(v, p);
  for (const char* s :
       {"<joint name=\"hitch_1\" type=\"revolute\">", "<joint name=\"hitch_2\" type=\"revolute\">",
        "<axis xyz=\"0 0 -1\"/>", "<link name=\"trailer_2\">", "<link name=\"laser\">",
        "<link name=\"front_camera_optical\"/>", "<link name=\"rear_camera_optical\"/>",
        "<parent link=\"trailer_2\"/>\n    <child link=\"rear_camera_mount\"/>",
        "<origin xyz=\"-0.979000 0.000000 0.000000\""})
    EXPECT_NE(u.find(s), std::string::npos) << s;
  const double lim = 68.0 * kDeg;
  EXPECT_NE(u.find("lower=\"" +
                   [&] {
                     std::ostringstream o;
                     o << -lim;
                     return o.str();
                   }()),
            std::string::npos);
}

// ------------------------------------------------------------------------------------------------
// Plant mismatch: the true train differs from the believed vehicle file
// ------------------------------------------------------------------------------------------------

TEST(PlantMismatch, FixedPerturbationChangesTheTrueTrainAndBiasesTheSensors) {
  const auto believed = vehicle("auriga_off_on");
  auto p = idealSensors(believed);
  auto& q = p.plant.perturbation;
  q.length_scale = {{1.05, 1.05}};
  q.length_offset = {{0.0, 0.0}, {-0.02, -0.02}};  // per hitch
  q.hitch_offset_scale = {{0.9, 0.9}};
  q.motor_time_constant_factor = {2.0, 2.0};
  q.hitch_sensor_bias = {{1.0 * kDeg, 1.0 * kDeg}, {-0.5 * kDeg, -0.5 * kDeg}};
  sim::Simulation s(believed, believed, flatWorld(), p);
  const auto& v = s.vehicle();
  EXPECT_DOUBLE_EQ(v.length(1), believed.length(1) * 1.05);
  EXPECT_DOUBLE_EQ(v.length(2), believed.length(2) * 1.05 - 0.02);
  EXPECT_DOUBLE_EQ(v.tractor.hitch_offset, believed.tractor.hitch_offset * 0.9);
  EXPECT_EQ(v.trailers[0].hitch_offset, 0.0);  // the on-axle hitch stays on-axle
  EXPECT_DOUBLE_EQ(v.tractor.motor_time_constant, 2 * believed.tractor.motor_time_constant);
  EXPECT_EQ(s.believedVehicle().length(1), believed.length(1));
  // At rest, straight: the sensors read their bias (noise-free, no quantisation).
  EXPECT_NEAR(s.hitchAngles()[0], 1.0 * kDeg, 1e-9);
  EXPECT_NEAR(s.hitchAngles()[1], -0.5 * kDeg, 1e-9);
  EXPECT_EQ(s.plant().state().beta[0], 0.0);
  EXPECT_NE(sim::describe(s.perturbation()), "none");
  EXPECT_EQ(
      sim::describe(sim::Simulation(believed, flatWorld(), idealSensors(believed)).perturbation()),
      "none");
}

TEST(PlantMismatch, ThePlantIntegratesTheTrueTrainNotTheBelievedOne) {
  // A constant forward turn: the hitch angles settle at the steady state of the true (longer)
  // train, computed by the chain's closed form, and away from the believed train's.
  const auto believed = vehicle("auriga_off_off");
  auto p = idealSensors(believed);
  p.plant.perturbation.length_scale = {{1.05, 1.05}};
  sim::Simulation s(believed, believed, flatWorld(), p);
  const double g0 = 0.3;
  for (int k = 0; k < 60000; ++k) {
    s.setCommand({0.4, 0.4 * g0}, s.time());
    s.step();
  }
  const auto truth = at::TrailerChain(s.vehicle()).steadyStateFromTractor(g0);
  const auto model = at::TrailerChain(believed).steadyStateFromTractor(g0);
  ASSERT_TRUE(truth.exists && model.exists);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.plant().state().beta[i], truth.beta[i], 0.05 * kDeg) << "hitch " << i + 1;
    EXPECT_GT(std::abs(truth.beta[i] - model.beta[i]), 0.3 * kDeg) << "hitch " << i + 1;
  }
}

TEST(PlantMismatch, RangesAreDrawnFromTheSeedInTheirRangeAndIndependently) {
  const auto v = vehicle("auriga_off_off");
  sim::PlantPerturbation q;
  q.length_scale = {{0.95, 1.05}};
  q.hitch_sensor_bias = {{-1 * kDeg, 1 * kDeg}};
  q.motor_time_constant_factor = {0.5, 2.0};
  const auto a = sim::drawPerturbation(q, 2, 7), b = sim::drawPerturbation(q, 2, 7);
  const auto c = sim::drawPerturbation(q, 2, 8);
  EXPECT_EQ(a.length_scale, b.length_scale);
  EXPECT_EQ(a.hitch_sensor_bias, b.hitch_sensor_bias);
  EXPECT_NE(a.length_scale, c.length_scale);
  EXPECT_NE(a.length_scale[0], a.length_scale[1]);  // per hitch
  // Over many seeds every draw is in its range and the range is covered.
  double lo = 2, hi = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto d = sim::drawPerturbation(q, 2, seed);
    for (double x : d.length_scale) {
      EXPECT_GE(x, 0.95);
      EXPECT_LE(x, 1.05);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    EXPECT_GE(d.motor_time_constant_factor, 0.5);
    EXPECT_LE(d.motor_time_constant_factor, 2.0);
    for (double x : d.hitch_sensor_bias) EXPECT_LE(std::abs(x), 1 * kDeg);
    for (double x : d.length_offset) EXPECT_EQ(x, 0.0);
  }
  EXPECT_LT(lo, 0.955);
  EXPECT_GT(hi, 1.045);
  // Making the offsets random as well leaves the other draws as they were.
  auto q2 = q;
  q2.length_offset = {{-0.01, 0.01}};
  const auto e = sim::drawPerturbation(q2, 2, 7);
  EXPECT_EQ(e.length_scale, a.length_scale);
  EXPECT_EQ(e.hitch_sensor_bias, a.hitch_sensor_bias);
  EXPECT_EQ(e.motor_time_constant_factor, a.motor_time_constant_factor);
  // The simulator draws them from its seed: same seed, same true train.
  auto p = idealSensors(v);
  p.plant.perturbation = q;
  p.simulation.seed = 3;
  sim::Simulation s1(v, flatWorld(), p), s2(v, flatWorld(), p);
  EXPECT_EQ(s1.vehicle().length(1), s2.vehicle().length(1));
  p.simulation.seed = 4;
  sim::Simulation s3(v, flatWorld(), p);
  EXPECT_NE(s1.vehicle().length(1), s3.vehicle().length(1));
}

TEST(PlantMismatch, APlantWithAnotherNumberOfHitchesIsRefusedNamingBoth) {
  auto plant = vehicle("auriga_off_off");
  plant.trailers.pop_back();
  plant.name = "one_trailer";
  const auto believed = vehicle("auriga_off_on");
  expectConfigError([&] { sim::Simulation(believed, plant, flatWorld(), idealSensors(believed)); },
                    {"one_trailer", "auriga_off_on", "1 trailers", "has 2"});
}

TEST(PlantMismatch, TheSectionIsParsedAndValidated) {
  const auto v = vehicle("auriga_off_on");
  const auto p = sim::parseSimParams(R"(
plant:
  perturbation:
    length_scale: {min: 0.95, max: 1.05}
    length_offset: [0.01, -0.01]
    hitch_offset_scale: 1.02
    hitch_offset_offset: {min: -0.01, max: 0.01}
    motor_time_constant_factor: {min: 0.5, max: 2.0}
    hitch_sensor_bias_deg: [{min: -1, max: 1}, 0.5]
)",
                                     v, "mismatch.yaml");
  const auto& q = p.plant.perturbation;
  ASSERT_EQ(q.length_scale.size(), 1u);
  EXPECT_EQ(q.length_scale[0].min, 0.95);
  EXPECT_EQ(q.length_offset.size(), 2u);
  EXPECT_TRUE(q.hitch_offset_scale[0].fixed());
  EXPECT_NEAR(q.hitch_sensor_bias[0].max, 1 * kDeg, 1e-12);
  EXPECT_NEAR(q.hitch_sensor_bias[1].min, 0.5 * kDeg, 1e-12);
  EXPECT_EQ(q.motor_time_constant_factor.max, 2.0);

  auto refused = [&](const std::string& body, const std::vector<std::string>& parts) {
    expectConfigError(
        [&] { sim::parseSimParams("plant:\n  perturbation:\n    " + body + "\n", v, "m.yaml"); },
        parts);
  };
  refused("length_scale: 2.5", {"m.yaml", "'plant.perturbation.length_scale'", "2.5", "[0.5, 2]"});
  refused("length_scale: {min: 1.05, max: 0.95}", {"'plant.perturbation.length_scale'", "min"});
  refused("length_scale: {min: 0.95}", {"'plant.perturbation.length_scale.max'"});
  refused("length_scale: {min: 0.95, max: 1.0, mean: 1}",
          {"'plant.perturbation.length_scale.mean'"});
  refused("length_scale: [1, 1, 1]", {"'plant.perturbation.length_scale'", "(2 values)"});
  refused("length_scale: []", {"'plant.perturbation.length_scale'", "empty"});
  // the sprayer (0.625 m) would get a negative length
  refused("length_offset: -0.7", {"'plant.perturbation.length_offset'", "trailer 2", "(0, 50]"});
  refused("hitch_offset_offset: {min: -1.0, max: 0}",
          {"'plant.perturbation.hitch_offset_offset'", "off-axle"});
  refused("motor_time_constant_factor: [1, 2]",
          {"'plant.perturbation.motor_time_constant_factor'", "not a list"});
  refused("motor_time_constant_factor: 0.05", {"'plant.perturbation.motor_time_constant_factor'"});
  refused("hitch_sensor_bias_deg: 11", {"'plant.perturbation.hitch_sensor_bias_deg'", "deg"});
  refused("hitch_sensor_bias_deg: [0.5, .nan]", {"'plant.perturbation.hitch_sensor_bias_deg[1]'"});
  refused("lenght_scale: 1.0", {"'plant.perturbation.lenght_scale'", "not a known key"});
  expectConfigError([&] { sim::parseSimParams("plant: {perturbaton: {}}\n", v, "m.yaml"); },
                    {"'plant.perturbaton'"});
  // A sensor's bias widens the angles its draw wire must invert: lateral 0.115 m covers
  // +-(68 + 2) deg (phi about 75 deg) but not with 10 deg of bias.
  const std::string wire = "hitch_sensors: {lateral: 0.115}\n";
  EXPECT_NO_THROW(sim::parseSimParams(wire, v, "m.yaml"));
  expectConfigError(
      [&] {
        sim::parseSimParams(wire + "plant: {perturbation: {hitch_sensor_bias_deg: 10}}\n", v,
                            "m.yaml");
      },
      {"'hitch_sensors.lateral'", "not invertible"});
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
