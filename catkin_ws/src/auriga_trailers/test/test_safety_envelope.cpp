// The safety envelope's core (no roscore): the prediction against a loop it does not share code
// with (the vehicle's own 10 ms sampling, the actuator in 1 ms steps, RK4 of ChainIntegrator),
// the governor's invariance in the nominal model, and the lock-to-lock test of every shipped
// vehicle with the envelope in the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "auriga_trailers/curvature_limits.h"
#include "auriga_trailers/safety_envelope.h"

using namespace auriga_trailers;

namespace {

constexpr double kDeg = M_PI / 180.0;

VehicleConfig load(const std::string& name) {
  return loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name + ".yaml");
}

const char* const kVehicles[] = {"auriga_off_off", "auriga_off_on", "tugger_4_carts",
                                 "farm_2_wagons", "baggage_mixed_5"};

/// The vehicle's loop as the ADAS and the DSP run it: the set-point propagated from the hitch
/// angles every control period and held, the actuator and RK4 in 1 ms steps. Returns the
/// smallest (limit - margin) - |beta| over `metres` of the leading unit with set-point g held.
double sampledLoopMargin(const VehicleConfig& c, Direction d, const std::vector<double>& beta0,
                         const Twist2D& tractor0, double g, double speed, double metres) {
  const TrailerChain chain(c);
  const std::size_t n = chain.numTrailers();
  const SetpointPropagator prop(chain, c.reverse.on_axle_gain);
  TractorActuator act(c.tractor);
  act.reset(tractor0);
  ChainIntegrator integ(chain);
  ChainState s{{0, 0, 0}, beta0};
  std::vector<Twist2D> units(n + 1);
  const bool fwd = d == Direction::kForward;
  const Twist2D lead = fwd ? Twist2D{speed, g * speed} : Twist2D{-speed, g * speed};
  double m = 1e9, travelled = 0.0;
  const double dt = c.tractor.control_period;
  while (travelled < metres) {
    const Twist2D cmd = fwd ? lead : prop.propagate(lead, s.beta.data(), act.output());
    for (int k = 0; k < 10; ++k) {
      const Twist2D out = act.step(cmd, dt / 10);
      integ.step(s, out, dt / 10);
      chain.propagate(out, s.beta.data(), units.data());
      travelled += std::abs((fwd ? units[0] : units[n]).v) * dt / 10;
      for (std::size_t i = 0; i < n; ++i)
        m = std::min(m, c.trailers[i].hitch_limit - c.envelope.margin - c.envelope.allowance -
                            std::abs(s.beta[i]));
    }
  }
  return m;
}

}  // namespace

TEST(SafetyEnvelope, SteadyStatesAreTheChainsOwn) {
  for (const char* name : kVehicles) {
    const VehicleConfig c = load(name);
    const ClosedLoopPredictor p(c);
    const TrailerChain chain(c);
    std::vector<double> b(c.trailers.size());
    for (double g : {0.05, 0.15, -0.1}) {
      ASSERT_TRUE(p.steadyState(Direction::kForward, g, b.data())) << name;
      const SteadyState f = chain.steadyStateFromTractor(g);
      for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], f.beta[i], 1e-12) << name;
      // Reverse: the driver's g is the last trailer's REP-103 curvature -g.
      ASSERT_TRUE(p.steadyState(Direction::kBackward, g, b.data())) << name;
      const SteadyState r = chain.steadyStateFromLast(-g);
      for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], r.beta[i], 1e-12) << name;
    }
  }
}

TEST(SafetyEnvelope, PredictionMatchesTheSampledLoop) {
  // From steady states and from straight, set-points across the range, both directions: the
  // prediction's smallest margin (static part: the sampled loop has no stop reserve, so both are
  // compared with the reserve off) within 0.15 deg of the 10 ms loop's near the bound.
  int unsettled = 0;
  for (const char* name : kVehicles) {
    VehicleConfig c = load(name);
    c.envelope.stop_time = 1e-9;  // compare the angles alone
    c.envelope.loop_delay = 0.0;  // the sampled loop below has none
    const ClosedLoopPredictor p(c);
    for (Direction d : {Direction::kForward, Direction::kBackward}) {
      const double gm = envelopeSteadyLimit(c, d);
      for (double from : {0.0, 0.5, -1.0}) {
        for (double to : {0.3, 1.0, -0.6}) {
          std::vector<double> beta(c.trailers.size(), 0.0);
          ASSERT_TRUE(p.steadyState(d, from * gm, beta.data()));
          // The tractor's twist at that steady state (its steady curvature, at the test speed).
          const TrailerChain chain(c);
          std::vector<Twist2D> units(chain.numUnits());
          Twist2D tractor{0.5, 0.0};
          if (d == Direction::kBackward) {
            const SetpointPropagator prop(chain, c.reverse.on_axle_gain);
            const Twist2D lead{-0.5, from * gm * 0.5};
            tractor = prop.propagate(lead, beta.data(), lead);
          } else {
            tractor = {0.5, from * gm * 0.5};
          }
          tractor = TractorActuator(c.tractor).saturate(tractor);
          const Prediction pr = p.predict(d, to * gm, beta.data(), tractor, 0.5, -10.0, false);
          if (!pr.settled) {
            // Not settled within the horizon (the farm tractor's steering bound binds on the way
            // from straight to full lock): refused by the envelope, nothing to compare.
            ++unsettled;
            continue;
          }
          const double fine =
              sampledLoopMargin(c, d, beta, tractor, to * gm, 0.5, pr.distance + 5.0);
          const double reference = std::min(fine, pr.steady_margin);
          // Near the bound (what the governor decides on) within 0.15 deg; a trajectory that goes
          // deep past it (a jackknife) needs only to be predicted as one.
          if (reference > -5 * kDeg)
            EXPECT_NEAR(pr.min_margin, reference, 0.15 * kDeg)
                << name << " " << toString(d) << " " << from << " -> " << to;
          else
            EXPECT_LT(pr.min_margin, -4 * kDeg)
                << name << " " << toString(d) << " " << from << " -> " << to;
        }
      }
    }
  }
  EXPECT_LE(unsettled, 8) << "of 90 predictions";
}
TEST(SafetyEnvelope, HoldingTheAcceptedSetPointStaysAdmissibleInTheNominalModel) {
  // The governor in the loop of the nominal model, a driver swinging the request at random
  // between the locks with random holds: the held set-point is never found unsafe (no recovery,
  // no stop), and no hitch comes within the margin.
  for (const char* name : {"auriga_off_off", "auriga_off_on", "baggage_mixed_5"}) {
    const VehicleConfig c = load(name);
    for (Direction d : {Direction::kForward, Direction::kBackward}) {
      const TrailerChain chain(c);
      const std::size_t n = chain.numTrailers();
      const SetpointPropagator prop(chain, c.reverse.on_axle_gain);
      TractorActuator act(c.tractor);
      ChainIntegrator integ(chain);
      ChainState s{{0, 0, 0}, std::vector<double>(n, 0.0)};
      SafetyEnvelope env(c);
      const double gm = envelopeSteadyLimit(c, d);
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      double request = 0.0, next = 0.0, worst = 1e9;
      int recoveries = 0;
      const bool fwd = d == Direction::kForward;
      for (int k = 0; k < 3000; ++k) {  // 30 s
        const double t = k * 0.01;
        if (t >= next) {
          request = (u(rng) < 0.7 ? (u(rng) < 0.5 ? -1.0 : 1.0) : 2 * u(rng) - 1) * gm;
          next = t + 0.3 + 4.0 * u(rng);
        }
        const EnvelopeDecision& e = env.step(d, request, gm, s.beta.data(), act.output(), 0.5);
        if (!e.safe) ++recoveries;
        const Twist2D lead = fwd ? Twist2D{0.5, e.applied * 0.5} : Twist2D{-0.5, e.applied * 0.5};
        const Twist2D cmd = fwd ? lead : prop.propagate(lead, s.beta.data(), act.output());
        for (int j = 0; j < 10; ++j) integ.step(s, act.step(cmd, 1e-3), 1e-3);
        for (std::size_t i = 0; i < n; ++i)
          worst = std::min(worst, c.trailers[i].hitch_limit - std::abs(s.beta[i]));
      }
      EXPECT_EQ(recoveries, 0) << name << " " << toString(d);
      EXPECT_GE(worst, c.envelope.margin + c.envelope.allowance - 0.02 * kDeg)
          << name << " " << toString(d);
    }
  }
}

TEST(SafetyEnvelope, LockToLockOfEveryShippedVehicle) {
  // compute_limits' test with the envelope: the wheel swung at envelope.wheel_rate (600 deg/s)
  // from lock to lock. Every vehicle gets there without a stop and without entering the margin;
  // the bound is the steady state that keeps margin + lock slack, most of the steady state.
  // (farm_2_wagons is left to compute_limits: its 80 m predictions make the test take minutes.)
  for (const char* name :
       {"auriga_off_off", "auriga_off_on", "tugger_4_carts", "baggage_mixed_5"}) {
    const VehicleConfig c = load(name);
    for (Direction d : {Direction::kForward, Direction::kBackward}) {
      const double ss = steadyStateLimit(c, d);
      const double gm = envelopeSteadyLimit(c, d);
      const EnvelopeResult r = simulateEnvelopeLockToLock(c, d, gm);
      EXPECT_TRUE(r.completed) << name << " " << toString(d);
      EXPECT_EQ(r.stops, 0) << name << " " << toString(d);
      EXPECT_GE(r.min_margin, c.envelope.margin) << name << " " << toString(d);
      EXPECT_LT(r.lock_to_lock_time, 30.0) << name << " " << toString(d);
      EXPECT_GE(gm / ss, 0.6) << name << " " << toString(d);
      std::printf(
          "%-16s %-8s steady %.3f envelope %.3f (%.0f %%) lock to lock %.1f s %.1f m, "
          "min margin %.2f deg\n",
          name, toString(d), ss, gm, 100 * gm / ss, r.lock_to_lock_time, r.lock_to_lock_distance,
          r.min_margin / kDeg);
    }
  }
}

TEST(SafetyEnvelope, NothingAdmissibleStopsBeforeTheViolation) {
  // Reverse, from a state the model says cannot be held (hitch 1 two degrees inside the margin
  // and moving outwards): no admissible set-point; the speed limit stops the vehicle.
  const VehicleConfig c = load("auriga_off_off");
  SafetyEnvelope env(c);
  const double gm = envelopeSteadyLimit(c, Direction::kBackward);
  std::vector<double> beta(2);
  ClosedLoopPredictor p(c);
  ASSERT_TRUE(p.steadyState(Direction::kBackward, gm, beta.data()));
  beta[0] += (beta[0] > 0 ? 1 : -1) * 4.0 * kDeg;  // deep into the margin
  const EnvelopeDecision& e = env.step(Direction::kBackward, gm, gm, beta.data(), {-0.5, 0.0}, 0.5);
  EXPECT_FALSE(e.safe);
  EXPECT_TRUE(e.active);
  EXPECT_TRUE(e.stop);
  EXPECT_LT(e.speed_limit, 0.01);
  // Standing there, the interval collapses to the applied set-point; driving straight from a
  // safe state again is admissible at once.
  std::vector<double> straight(2, 0.0);
  const EnvelopeDecision& ok = env.step(Direction::kBackward, 0.0, gm, straight.data(), {}, 0.5);
  EXPECT_TRUE(ok.safe);
  EXPECT_FALSE(ok.stop);
  EXPECT_DOUBLE_EQ(ok.applied, 0.0);
}

TEST(SafetyEnvelope, AdmissibleIntervalContainsTheAppliedSetPointAndShrinksNearTheBound) {
  const VehicleConfig c = load("auriga_off_on");
  SafetyEnvelope env(c);
  const double gm = envelopeSteadyLimit(c, Direction::kBackward);
  std::vector<double> beta(2, 0.0);
  for (int k = 0; k < 20; ++k) env.step(Direction::kBackward, 0.0, gm, beta.data(), {}, 0.5);
  const EnvelopeDecision straight = env.decision();
  EXPECT_LE(straight.lower, 0.0);
  EXPECT_GE(straight.upper, 0.0);
  EXPECT_GT(straight.upper - straight.lower, 0.2 * gm) << "standing straight, a wide interval";
  // At the steady state of the lock, only a narrow interval next to it is admissible.
  ClosedLoopPredictor p(c);
  ASSERT_TRUE(p.steadyState(Direction::kBackward, gm, beta.data()));
  SafetyEnvelope at_lock(c);
  const TrailerChain chain(c);
  const SetpointPropagator prop(chain, c.reverse.on_axle_gain);
  const Twist2D lead{-0.5, gm * 0.5};
  const Twist2D tractor = prop.propagate(lead, beta.data(), lead);
  for (int k = 0; k < 40; ++k)
    at_lock.step(Direction::kBackward, gm, gm, beta.data(), tractor, 0.5);
  const EnvelopeDecision& e = at_lock.decision();
  EXPECT_TRUE(e.safe);
  EXPECT_NEAR(e.applied, gm, 1e-9);
  EXPECT_LE(e.lower, e.applied);
  EXPECT_GE(e.upper, e.applied);
  EXPECT_GT(e.lower, 0.0) << "from the lock, straightening at once is not admissible";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
