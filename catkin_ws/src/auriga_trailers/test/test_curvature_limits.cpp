// Off-line curvature limits: no roscore.
#include <auriga_common/units.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "auriga_trailers/curvature_limits.h"

using namespace auriga_trailers;

namespace {

using auriga_common::kDeg;

VehicleConfig oneTrailer(double l, double lh0, double limit_deg) {
  VehicleConfig c;
  c.name = "one";
  c.tractor.hitch_offset = lh0;
  TrailerConfig t;
  t.name = "t1";
  t.length = l;
  t.hitch_limit = limit_deg * kDeg;
  c.trailers.push_back(t);
  validateVehicleConfig(c);
  return c;
}

VehicleConfig load(const std::string& name) {
  return loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name + ".yaml");
}

}  // namespace

TEST(CurvatureLimits, SteadyStateMatchesClosedForms) {
  // On-axle, one trailer: forward R_0 = L / sin(beta_max); backward g_1 = tan(beta_max) / L.
  VehicleConfig on = oneTrailer(0.8, 0.0, 50);
  EXPECT_NEAR(steadyStateLimit(on, Direction::kForward), std::sin(50 * kDeg) / 0.8, 1e-9);
  EXPECT_NEAR(steadyStateLimit(on, Direction::kBackward), std::tan(50 * kDeg) / 0.8, 1e-9);
  // Off-axle with Lh_0 = L: beta = 2 atan(L g) in both directions.
  VehicleConfig off = oneTrailer(0.7, 0.7, 60);
  EXPECT_NEAR(steadyStateLimit(off, Direction::kForward), std::tan(30 * kDeg) / 0.7, 1e-9);
  EXPECT_NEAR(steadyStateLimit(off, Direction::kBackward), std::tan(30 * kDeg) / 0.7, 1e-9);
}

TEST(CurvatureLimits, SteadyStateLimitPutsTheBindingHitchAtItsLimit) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig c = load(name);
    const TrailerChain chain(c);
    int bind = -1;
    const double gf = steadyStateLimit(c, Direction::kForward, &bind);
    ASSERT_GE(bind, 1);
    SteadyState s = chain.steadyStateFromTractor(gf);
    EXPECT_NEAR(std::abs(s.beta[bind - 1]), c.trailers[bind - 1].hitch_limit, 1e-9) << name;
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_LE(std::abs(s.beta[i]), c.trailers[i].hitch_limit + 1e-9) << name;

    const double gb = steadyStateLimit(c, Direction::kBackward, &bind);
    ASSERT_GE(bind, 1);
    s = chain.steadyStateFromLast(gb);
    EXPECT_NEAR(std::abs(s.beta[bind - 1]), c.trailers[bind - 1].hitch_limit, 1e-9) << name;

    // Against a simulation driven to steady state: forward at the limit, the tractor's circle.
    ChainIntegrator integ(chain);
    ChainState st{{0, 0, 0}, {0.0, 0.0}};
    for (int k = 0; k < 80000; ++k) integ.step(st, {0.5, 0.5 * gf}, 1e-3);
    SteadyState f = chain.steadyStateFromTractor(gf);
    for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(st.beta[i], f.beta[i], 1e-5) << name;
  }
}

TEST(CurvatureLimits, AckermannRules) {
  VehicleConfig c = oneTrailer(1.0, 0.5, 60);
  const double free_fwd = steadyStateLimit(c, Direction::kForward);
  const double free_bwd = steadyStateLimit(c, Direction::kBackward);
  c.tractor.type = SteeringType::kAckermann;
  c.tractor.wheelbase = 2.0;
  // A mechanical bound tighter than the hitch: forward takes it, and says so.
  c.tractor.max_curvature = 0.5 * free_fwd;
  int bind = -1;
  EXPECT_DOUBLE_EQ(steadyStateLimit(c, Direction::kForward, &bind), 0.5 * free_fwd);
  EXPECT_EQ(bind, 0);
  // Backward starts from the tractor's bound: the trailer's curvature then keeps the tractor in it.
  const double gb = steadyStateLimit(c, Direction::kBackward, &bind);
  EXPECT_LT(gb, free_bwd);
  EXPECT_EQ(bind, 0);
  const SteadyState s = TrailerChain(c).steadyStateFromLast(gb);
  EXPECT_NEAR(1.0 / s.radii[0], c.tractor.max_curvature, 1e-9);
  // A loose bound changes nothing.
  c.tractor.max_curvature = 10 * free_fwd;
  EXPECT_NEAR(steadyStateLimit(c, Direction::kForward), free_fwd, 1e-12);
}

TEST(CurvatureLimits, TransientRefinementNeverExceedsSteadyStateAndKeepsHitchesInside) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig c = load(name);
    const CurvatureLimits l = computeLimits(c);
    for (const DirectionLimit* d : {&l.forward, &l.backward}) {
      EXPECT_LE(d->limit, d->steady_state + 1e-12) << name;
      EXPECT_GT(d->limit, 0.0) << name;
      EXPECT_TRUE(d->transient.passes) << name;
      for (std::size_t i = 0; i < 2; ++i)
        EXPECT_LE(d->transient.peak_beta[i], c.trailers[i].hitch_limit) << name;
    }
    // Just above the refined limit the manoeuvre breaks a hitch limit (the refinement is tight).
    for (Direction dir : {Direction::kForward, Direction::kBackward}) {
      const DirectionLimit& d = dir == Direction::kForward ? l.forward : l.backward;
      if (!d.refined) continue;
      EXPECT_FALSE(simulateManoeuvre(c, dir, d.limit + 2 * c.transient.tolerance).passes)
          << name << " " << toString(dir);
    }
  }
}

TEST(CurvatureLimits, ReproducesPaperTable1) {
  // The reconstructed lengths (config/vehicles/*.yaml) against Table 1, +-0.02 1/m.
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig c = load(name);
    ASSERT_FALSE(std::isnan(c.reference.forward));
    const CurvatureLimits l = computeLimits(c);
    EXPECT_NEAR(l.forward.limit, c.reference.forward, 0.02) << name;
    EXPECT_NEAR(l.backward.limit, c.reference.backward, 0.02) << name;
  }
}

TEST(CurvatureLimits, LimitsShrinkWhenAHitchLimitShrinks) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig c = load(name);
    const CurvatureLimits base = computeLimits(c);
    for (std::size_t i = 0; i < 2; ++i) {
      VehicleConfig tight = c;
      tight.trailers[i].hitch_limit -= 10 * kDeg;
      const CurvatureLimits l = computeLimits(tight);
      EXPECT_LE(l.forward.steady_state, base.forward.steady_state + 1e-12) << name << " " << i;
      EXPECT_LE(l.backward.steady_state, base.backward.steady_state + 1e-12) << name << " " << i;
      EXPECT_LE(l.forward.limit, base.forward.limit + c.transient.tolerance) << name << " " << i;
      EXPECT_LE(l.backward.limit, base.backward.limit + c.transient.tolerance) << name << " " << i;
    }
    // And strictly for the hitch that binds.
    VehicleConfig tight = c;
    tight.trailers[base.forward.steady_binding - 1].hitch_limit -= 5 * kDeg;
    EXPECT_LT(steadyStateLimit(tight, Direction::kForward), base.forward.steady_state);
  }
}

TEST(CurvatureLimits, ScalesToTenTrailers) {
  VehicleConfig c = load("auriga_off_off");
  c.trailers.clear();
  for (int i = 0; i < 10; ++i) {
    TrailerConfig t;
    t.name = "t" + std::to_string(i);
    t.length = 0.8 + 0.02 * i;
    t.hitch_offset = i == 8 ? 0.0 : 1.0;  // the last hitch on-axle, the others off-axle
    t.hitch_limit = 60 * kDeg;
    c.trailers.push_back(t);
  }
  validateVehicleConfig(c);
  const CurvatureLimits l = computeLimits(c);
  EXPECT_GT(l.forward.limit, 0.0);
  EXPECT_GT(l.backward.limit, 0.0);
  EXPECT_TRUE(l.forward.transient.passes);
  EXPECT_TRUE(l.backward.transient.passes);
}

TEST(CurvatureLimits, JsonHasTheDocumentedKeys) {
  const VehicleConfig c = load("auriga_off_on");
  const std::string j = toJson(c, computeLimits(c));
  for (const char* key :
       {"\"forward\": {\"steady_state\": ", "\"backward\": {\"steady_state\": ", "\"limit\": ",
        "\"steady_state_binding\": ", "\"transient_peak_hitch_deg\""})
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
