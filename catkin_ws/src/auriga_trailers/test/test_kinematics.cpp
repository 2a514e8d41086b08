// Pure kinematics: no roscore.
#include <auriga_common/units.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "auriga_trailers/kinematics.h"

using namespace auriga_trailers;

namespace {

using auriga_common::kDeg;

/// Closed-loop reverse drive: the last trailer's set-point is propagated from the hitch angles
/// every `period`, applied to the tractor instantly (no actuator lag), integrated with RK4.
struct ReverseLoop {
  TrailerChain chain;
  SetpointPropagator propagator;
  ChainIntegrator integrator;
  ChainState state;

  ReverseLoop(const TrailerChain& c, double gain) : chain(c), propagator(c, gain), integrator(c) {
    state.beta.assign(c.numTrailers(), 0.0);
  }
  void run(const Twist2D& last, double seconds, double period = 0.01) {
    const int cycles = static_cast<int>(seconds / period);
    for (int k = 0; k < cycles; ++k) {
      const Twist2D cmd = propagator.propagate(last, state.beta.data());
      for (int j = 0; j < 10; ++j) integrator.step(state, cmd, period / 10);
    }
  }
  Twist2D lastTwist(const Twist2D& tractor) const {
    std::vector<Twist2D> u(chain.numUnits());
    chain.propagate(tractor, state.beta.data(), u.data());
    return u.back();
  }
};

TrailerChain offOff() { return TrailerChain({1.2, 0.55}, {1.1, 0.4}); }
TrailerChain offOn() { return TrailerChain({1.6, 0.55}, {1.1, 0.0}); }

}  // namespace

TEST(Kinematics, NextUnitMatchesHandComputedCases) {
  // Straight: the trailer moves with the tractor.
  Twist2D t = TrailerChain::nextUnit({1.0, 0.0}, 0.0, 1.0, 0.5);
  EXPECT_NEAR(t.v, 1.0, 1e-12);
  EXPECT_NEAR(t.w, 0.0, 1e-12);
  // On-axle, tractor spinning in place: the hitch does not move, the trailer does not either.
  t = TrailerChain::nextUnit({0.0, 1.0}, 0.3, 1.0, 0.0);
  EXPECT_NEAR(t.v, 0.0, 1e-12);
  EXPECT_NEAR(t.w, 0.0, 1e-12);
  // Hitch at 90 deg on-axle: the trailer only rotates, w = v / L.
  t = TrailerChain::nextUnit({2.0, 0.0}, M_PI / 2, 0.5, 0.0);
  EXPECT_NEAR(t.v, 0.0, 1e-12);
  EXPECT_NEAR(t.w, 4.0, 1e-12);
}

TEST(Kinematics, InverseOfForwardIsIdentityOffAxle) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> len(0.3, 3.0), ang(-80 * kDeg, 80 * kDeg), sp(-2, 2);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 1 + trial % 10;
    std::vector<double> l(n), lh(n), beta(n);
    for (std::size_t i = 0; i < n; ++i) {
      l[i] = len(rng);
      lh[i] = len(rng);  // off-axle everywhere
      beta[i] = ang(rng);
    }
    const TrailerChain chain(l, lh);
    const SetpointPropagator prop(chain, 2.0);
    const Twist2D tractor{sp(rng), sp(rng)};
    std::vector<Twist2D> fwd(n + 1), inv(n + 1);
    chain.propagate(tractor, beta.data(), fwd.data());
    const Twist2D back = prop.propagate(fwd[n], beta.data(), inv.data());
    ASSERT_NEAR(back.v, tractor.v, 1e-9 * (1 + std::abs(tractor.v))) << "trial " << trial;
    ASSERT_NEAR(back.w, tractor.w, 1e-9 * (1 + std::abs(tractor.w))) << "trial " << trial;
    for (std::size_t i = 0; i <= n; ++i) {
      ASSERT_NEAR(inv[i].v, fwd[i].v, 1e-9 * (1 + std::abs(fwd[i].v)));
      ASSERT_NEAR(inv[i].w, fwd[i].w, 1e-9 * (1 + std::abs(fwd[i].w)));
    }
  }
}

TEST(Kinematics, OnAxleSpeedLineIsExactAtSteadyState) {
  // At the steady hitch angle the proportional term vanishes and the inverse is consistent.
  const double l = 0.8, g = 0.5, beta = std::atan(l * g);
  const Twist2D unit{-0.4, -0.4 * g};
  const Twist2D prev = SetpointPropagator::previousUnit(unit, beta, l, 0.0, 2.0);
  const Twist2D again = TrailerChain::nextUnit(prev, beta, l, 0.0);
  EXPECT_NEAR(again.v, unit.v, 1e-12);
  EXPECT_NEAR(again.w, unit.w, 1e-12);
  EXPECT_NEAR(prev.v, unit.v / std::cos(beta), 1e-12);
}

TEST(Kinematics, PosesChainThroughHitchPoints) {
  const TrailerChain chain({1.0, 0.7, 1.3}, {0.6, 0.0, 0.4});
  const std::vector<double> beta{0.3, -0.5, 0.2};
  std::vector<Pose2D> p(4);
  chain.poses({1.0, 2.0, 0.7}, beta.data(), p.data());
  for (std::size_t i = 1; i <= 3; ++i) {
    const Pose2D h = chain.hitchPoint(p[i - 1], i - 1);
    // Trailer i's front hitch, L_i ahead of its axle, is unit i-1's rear hitch.
    EXPECT_NEAR(p[i].x + chain.length(i) * std::cos(p[i].theta), h.x, 1e-12);
    EXPECT_NEAR(p[i].y + chain.length(i) * std::sin(p[i].theta), h.y, 1e-12);
    EXPECT_NEAR(p[i - 1].theta - p[i].theta, beta[i - 1], 1e-12);
  }
}

TEST(Kinematics, HitchRatesAreConsistentWithPoses) {
  // Differentiating the poses numerically along an integrated path gives the propagated twists.
  const TrailerChain chain = offOff();
  ChainIntegrator integ(chain);
  ChainState s{{0, 0, 0}, {0.4, -0.3}};
  const Twist2D tractor{0.7, 0.35};
  std::vector<Pose2D> p0(3), p1(3);
  std::vector<Twist2D> u(3);
  chain.propagate(tractor, s.beta.data(), u.data());
  chain.poses(s.tractor, s.beta.data(), p0.data());
  const double dt = 1e-5;
  integ.step(s, tractor, dt);
  chain.poses(s.tractor, s.beta.data(), p1.data());
  for (int i = 0; i < 3; ++i) {
    const double dx = (p1[i].x - p0[i].x) / dt, dy = (p1[i].y - p0[i].y) / dt;
    const double v = dx * std::cos(p0[i].theta) + dy * std::sin(p0[i].theta);
    const double lateral = -dx * std::sin(p0[i].theta) + dy * std::cos(p0[i].theta);
    EXPECT_NEAR(v, u[i].v, 1e-4) << "unit " << i;
    EXPECT_NEAR(lateral, 0.0, 1e-4) << "unit " << i << " skids sideways";
    EXPECT_NEAR((p1[i].theta - p0[i].theta) / dt, u[i].w, 1e-4) << "unit " << i;
  }
}

TEST(Kinematics, SteadyStateFromTractorMatchesIntegration) {
  for (const TrailerChain& chain : {offOff(), offOn()}) {
    for (double g0 : {0.2, -0.35, 0.5}) {
      ChainIntegrator integ(chain);
      ChainState s{{0, 0, 0}, {0.0, 0.0}};
      for (int k = 0; k < 60000; ++k) integ.step(s, {0.5, 0.5 * g0}, 1e-3);  // 30 m
      const SteadyState ss = chain.steadyStateFromTractor(g0);
      ASSERT_TRUE(ss.exists);
      for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(s.beta[i], ss.beta[i], 1e-5) << "g0 " << g0;
    }
  }
}

TEST(Kinematics, SteadyStateFromLastMatchesClosedLoopReverse) {
  for (const TrailerChain& chain : {offOff(), offOn()}) {
    for (double gN : {0.2, -0.3}) {
      ReverseLoop loop(chain, 2.0);
      const Twist2D last{-0.4, -0.4 * gN};
      loop.run(last, 80.0);  // 32 m pushed
      const SteadyState ss = chain.steadyStateFromLast(gN);
      ASSERT_TRUE(ss.exists);
      for (std::size_t i = 0; i < 2; ++i)
        EXPECT_NEAR(loop.state.beta[i], ss.beta[i], 1e-4) << "gN " << gN;
    }
  }
}

TEST(Kinematics, LastCurvatureFollowsFromTheLastHitchAngleAtSteadyState) {
  // Against the closed loop settled by integration (not the steady-state formula).
  for (const TrailerChain& chain : {offOff(), offOn()}) {
    for (double gN : {0.2, -0.3, 0.05}) {
      ReverseLoop loop(chain, 2.0);
      loop.run({-0.4, -0.4 * gN}, 80.0);
      EXPECT_NEAR(chain.lastCurvatureAtSteadyState(loop.state.beta.back()), gN, 1e-3 * std::abs(gN))
          << "gN " << gN;
    }
  }
  // On-axle: tan(beta_N) = L_N gN.
  const TrailerChain on({0.8}, {0.0});
  EXPECT_NEAR(on.lastCurvatureAtSteadyState(0.5), std::tan(0.5) / 0.8, 1e-12);
  // An offset longer than the trailer: steady states only down to R_N = sqrt(Lh^2 - L^2).
  const TrailerChain longer({0.5}, {1.3});
  for (double gN : {0.3, -0.8, 0.83}) {
    const SteadyState ss = longer.steadyStateFromLast(gN);
    ASSERT_TRUE(ss.exists) << gN;
    EXPECT_NEAR(longer.lastCurvatureAtSteadyState(ss.beta[0]), gN, 1e-9) << gN;
  }
  EXPECT_TRUE(std::isnan(longer.lastCurvatureAtSteadyState(2.0)));  // past 112.6 deg
  EXPECT_TRUE(std::isnan(offOff().lastCurvatureAtSteadyState(std::nan(""))));
  EXPECT_EQ(offOff().lastCurvatureAtSteadyState(0.0), 0.0);
}

TEST(Kinematics, SteadyStateClosedForms) {
  // One on-axle trailer: tan(beta) = L / R_1, R_1^2 = R_0^2 - L^2.
  const TrailerChain on({0.8}, {0.0});
  SteadyState s = on.steadyStateFromTractor(1.0 / 2.0);
  EXPECT_NEAR(s.beta[0], std::asin(0.8 / 2.0), 1e-12);
  // Off-axle with Lh = L: R_1 = R_0 and beta = 2 atan(L / R).
  const TrailerChain off({0.7}, {0.7});
  s = off.steadyStateFromTractor(-1.0 / 1.5);
  EXPECT_NEAR(s.beta[0], -2 * std::atan(0.7 / 1.5), 1e-12);
  s = off.steadyStateFromLast(1.0 / 1.5);
  EXPECT_NEAR(s.beta[0], 2 * std::atan(0.7 / 1.5), 1e-12);
  // No steady state when the trailer is longer than the tractor's radius (on-axle).
  EXPECT_FALSE(on.steadyStateFromTractor(1.0 / 0.5).exists);
}

TEST(Kinematics, OnAxleLawConvergesInReverse) {
  // Off/on vehicle pushed in reverse with a constant virtual-tractor command.
  const TrailerChain chain = offOn();
  for (double g : {0.3, -0.35}) {
    ReverseLoop loop(chain, 2.0);
    const Twist2D last{-0.5, -0.5 * g};
    loop.run(last, 60.0);
    const double beta_ref = std::atan(chain.length(2) * g);
    EXPECT_NEAR(loop.state.beta[1], beta_ref, 0.01 * std::abs(beta_ref));
    const Twist2D tractor = loop.propagator.propagate(last, loop.state.beta.data());
    const Twist2D actual = loop.lastTwist(tractor);
    EXPECT_NEAR(actual.w / actual.v, g, 0.01 * std::abs(g)) << "trailer curvature";
  }
}

TEST(Kinematics, OnAxleGainBelowOneDivergesInReverse) {
  // The reason for the bound in SetpointPropagator: k <= 1 leaves the pushed hitch unstable.
  const TrailerChain chain({0.6}, {0.0});
  // Bypass the constructor's check through the static step.
  ChainIntegrator integ(chain);
  ChainState s{{0, 0, 0}, {0.02}};
  const Twist2D last{-0.5, 0.0};
  for (int k = 0; k < 3000 && std::abs(s.beta[0]) < 1.0; ++k) {
    const Twist2D cmd = SetpointPropagator::previousUnit(last, s.beta[0], 0.6, 0.0, 0.5);
    for (int j = 0; j < 10; ++j) integ.step(s, cmd, 1e-3);
  }
  EXPECT_GT(std::abs(s.beta[0]), 0.5);
  EXPECT_THROW(SetpointPropagator(chain, 1.0), std::invalid_argument);
}

TEST(Kinematics, OpenLoopReverseJackknifesWhileVirtualTractorStaysBounded) {
  for (const TrailerChain& chain : {offOff(), offOn()}) {
    // Unaided: the tractor reverses straight from a slightly disturbed state.
    ChainIntegrator integ(chain);
    ChainState s{{0, 0, 0}, {2 * kDeg, -1 * kDeg}};
    double peak = 0;
    for (int k = 0; k < 40000; ++k) {  // 20 m
      integ.step(s, {-0.5, 0.0}, 1e-3);
      peak = std::max({peak, std::abs(s.beta[0]), std::abs(s.beta[1])});
    }
    EXPECT_GT(peak, 60 * kDeg) << "open-loop reverse should jackknife";

    // Virtual tractor: the same disturbance, straight command for the last trailer.
    ReverseLoop loop(chain, 2.0);
    loop.state.beta = {2 * kDeg, -1 * kDeg};
    double vpeak = 0;
    for (int k = 0; k < 40; ++k) {
      loop.run({-0.5, 0.0}, 1.0);
      vpeak = std::max({vpeak, std::abs(loop.state.beta[0]), std::abs(loop.state.beta[1])});
    }
    EXPECT_LT(vpeak, 5 * kDeg);
    EXPECT_LT(std::abs(loop.state.beta[0]) + std::abs(loop.state.beta[1]), 0.1 * kDeg);
  }
}

namespace {
/// Reverse at 0.5 m/s with the virtual tractor's curvature `g` held, from straight: the loop of
/// the vehicle (10 ms control, TractorActuator lag 0.1 s, RK4 at 1 ms). `feed_forward`: the law
/// with the reference rate fed forward (the tractor's delivered twist gives the hitch rates), or
/// the proportional law alone. Returns the distance [m] after which every hitch stays within
/// 0.2 deg of the steady state (-1: never), and the peak |beta| [rad].
std::pair<double, double> reverseToSteadyState(const TrailerChain& chain, double gain, double g,
                                               bool feed_forward, double metres = 40.0) {
  TractorConfig tc;
  tc.track_width = 0.6;
  tc.max_track_speed = 10.0;  // no saturation: the law alone
  tc.motor_time_constant = 0.1;
  TractorActuator act(tc);
  SetpointPropagator prop(chain, gain);
  ChainIntegrator integ(chain);
  ChainState s;
  s.beta.assign(chain.numTrailers(), 0.0);
  const SteadyState ss = chain.steadyStateFromLast(g);
  const Twist2D last{-0.5, -0.5 * g};  // REP-103 curvature g of the last trailer
  double peak = 0.0, settled_at = -1.0;
  const int cycles = static_cast<int>(metres / 0.5 / 0.01);
  for (int k = 0; k < cycles; ++k) {
    const Twist2D cmd = feed_forward ? prop.propagate(last, s.beta.data(), act.output())
                                     : prop.propagate(last, s.beta.data());
    for (int j = 0; j < 10; ++j) integ.step(s, act.step(cmd, 1e-3), 1e-3);
    double err = 0.0;
    for (std::size_t i = 0; i < s.beta.size(); ++i) {
      if (!(std::abs(s.beta[i]) < M_PI / 2)) return {-1.0, M_PI / 2};  // jackknife
      peak = std::max(peak, std::abs(s.beta[i]));
      err = std::max(err, std::abs(s.beta[i] - ss.beta[i]));
    }
    if (err > 0.2 * kDeg)
      settled_at = -1.0;
    else if (settled_at < 0)
      settled_at = (k + 1) * 0.005;
  }
  return {settled_at, peak};
}
}  // namespace

TEST(Kinematics, OnAxleFeedForwardConvergesOnCascadedOnAxleTrains) {
  // Three carts 1.2, 1.5, 1.3 m with on-axle (0) and off-axle (0.4 m) hitch offsets Lh_0..Lh_2.
  // The proportional law alone fails where an on-axle hitch has hitches behind it whose angles
  // move its reference (an on-axle hitch at the tractor, two in a row): it jackknifes or settles
  // elsewhere. With the reference's rate fed forward these patterns settle at their steady state
  // within 15 m, the hitches staying below 40 deg.
  const std::vector<std::vector<double>> patterns = {
      {0.4, 0.0, 0.0}, {0.0, 0.4, 0.0}, {0.0, 0.0, 0.0}};
  int old_law_failures = 0;
  for (const auto& lh : patterns) {
    const TrailerChain chain({1.2, 1.5, 1.3}, lh);
    for (double g : {0.2, -0.35}) {
      const auto ff = reverseToSteadyState(chain, 2.5, g, true);
      EXPECT_GT(ff.first, 0.0) << "Lh " << lh[0] << "," << lh[1] << "," << lh[2] << " g " << g;
      EXPECT_LT(ff.first, 15.0) << "Lh " << lh[0] << "," << lh[1] << "," << lh[2] << " g " << g;
      EXPECT_LT(ff.second, 40 * kDeg) << "Lh " << lh[0] << "," << lh[1] << "," << lh[2];
      const auto p = reverseToSteadyState(chain, 2.5, g, false);
      if (p.first < 0 || p.first > 15.0) ++old_law_failures;
    }
  }
  EXPECT_GE(old_law_failures, 2) << "the patterns should include those the P-law alone fails";
}

TEST(Kinematics, OnAxleFeedForwardLeavesTheseTrainsToTheEnvelope) {
  // The same carts where the feed-forward does not suffice (docs/limitations.md): an off-axle
  // last hitch behind on-axle ones, or off-axle hitches behind an on-axle one at the tractor.
  // From straight to a held curvature of 0.35 1/m they overshoot past 40 deg or jackknife; the
  // runtime envelope, which predicts this same loop, does not admit such set-points.
  int failures = 0;
  for (const auto& lh :
       std::vector<std::vector<double>>{{0.0, 0.0, 0.4}, {0.4, 0.0, 0.4}, {0.0, 0.4, 0.4}}) {
    const TrailerChain chain({1.2, 1.5, 1.3}, lh);
    for (double g : {0.2, -0.35}) {
      const auto ff = reverseToSteadyState(chain, 2.5, g, true);
      if (ff.first < 0 || ff.first > 15.0 || ff.second >= 40 * kDeg) ++failures;
    }
  }
  EXPECT_GE(failures, 3) << "if these converge now, move them to the test above";
}

TEST(Kinematics, TwoOnAxleHitchesNeedTheFeedForwardBelowTheCascadeBound) {
  // Linearised, two on-axle hitches pushed with the proportional law alone (gains k_1 = k_2 = k)
  // are stable only for k > 1 + L_1 / L_2 (trace of the 2x2 error dynamics): with L_1 = 1.5,
  // L_2 = 0.6 that is 3.5. At k = 2.5 the P-law alone diverges or wanders; with the feed-forward
  // k > 1 is enough.
  const TrailerChain chain({1.5, 0.6}, {0.0, 0.0});
  const auto p = reverseToSteadyState(chain, 2.5, 0.3, false);
  EXPECT_TRUE(p.first < 0 || p.first > 20.0) << "settled at " << p.first << " m";
  const auto ff = reverseToSteadyState(chain, 2.5, 0.3, true);
  EXPECT_GT(ff.first, 0.0);
  EXPECT_LT(ff.first, 12.0);
  // (Above the linear bound the P-law alone does not converge here either: the analysis leaves
  // out the motors' lag, which the loop above has.)
}

TEST(Kinematics, FeedForwardChangesNothingWithoutOnAxleHitchesBehindOthers) {
  // Off-axle hitches are inverted exactly, and an on-axle last hitch has a constant reference:
  // the Auriga off/off and off/on propagations are the former law's, whatever the tractor does.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const TrailerChain& chain : {offOff(), offOn()}) {
    const SetpointPropagator prop(chain, 2.5);
    for (int k = 0; k < 100; ++k) {
      const double beta[2] = {0.8 * u(rng), 0.6 * u(rng)};
      const Twist2D last{-0.5, 0.4 * u(rng)}, tractor{0.7 * u(rng), 2.0 * u(rng)};
      const Twist2D a = prop.propagate(last, beta), b = prop.propagate(last, beta, tractor);
      EXPECT_NEAR(a.v, b.v, 1e-12);
      EXPECT_NEAR(a.w, b.w, 1e-12);
    }
  }
}

TEST(Kinematics, FeedForwardIsTheRateOfTheReference) {
  // On-axle hitch 1 at the tractor, off-axle hitch 2 behind: the feed-forward term equals the
  // time derivative of beta_ref_1 along the motion, by finite differences of the propagation
  // over the hitch angles moved by their rates.
  const TrailerChain chain({1.2, 0.8}, {0.0, 0.5});
  const SetpointPropagator prop(chain, 2.5);
  const double beta[2] = {0.3, -0.4};
  const Twist2D last{-0.5, 0.1}, tractor{-0.6, 0.9};
  double rates[2];
  chain.hitchRates(tractor, beta, rates);
  auto ref1 = [&](const double* b) {
    std::vector<Twist2D> units(3);
    prop.propagate(last, b, units.data());  // the P-law's set-points: the same unit-1 set-point
    return std::atan(chain.length(1) * units[1].w / units[1].v);
  };
  const double h = 1e-6;
  const double moved[2] = {beta[0] + h * rates[0], beta[1] + h * rates[1]};
  const double ref_rate = (ref1(moved) - ref1(beta)) / h;
  const Twist2D with = prop.propagate(last, beta, tractor), without = prop.propagate(last, beta);
  EXPECT_NEAR(with.w - without.w, ref_rate, 1e-5);
  EXPECT_GT(std::abs(ref_rate), 1e-3) << "the case should exercise the term";
}

TEST(Kinematics, ActuatorSaturationKeepsCurvature) {
  TractorConfig t;
  t.track_width = 0.6;
  t.max_track_speed = 1.0;
  TractorActuator a(t);
  const Twist2D cmd{1.0, 1.0};  // right track would need 1.3 m/s
  const Twist2D s = a.saturate(cmd);
  EXPECT_NEAR(s.w / s.v, 1.0, 1e-12);
  EXPECT_NEAR(s.v + 0.3 * s.w, 1.0, 1e-12);
  // First-order approach: after one time constant, 63 % of the way.
  t.motor_time_constant = 0.1;
  TractorActuator lag(t);
  Twist2D out;
  for (int k = 0; k < 100; ++k) out = lag.step({0.5, 0.0}, 1e-3);
  EXPECT_NEAR(out.v, 0.5 * (1 - std::exp(-1.0)), 1e-9);
  // Ackermann: the mechanism bounds the curvature.
  TractorConfig ack;
  ack.type = SteeringType::kAckermann;
  ack.max_curvature = 0.4;
  ack.wheelbase = 2.5;
  EXPECT_NEAR(TractorActuator(ack).saturate({0.5, 0.5}).w, 0.2, 1e-12);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
