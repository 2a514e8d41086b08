// The simulator's lockstep and pacing (sim/lockstep.h, sim/pacing.h) without ROS: the state
// machine driven with chosen wall times (hold, release after the timeout, resumption, a wider
// outputs window, the start wait), then the threaded wrapper, which only asserts what does not
// depend on the machine's speed (an arrival releases a hold; a timeout is never shorter than set).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "auriga_trailers/sim/lockstep.h"
#include "auriga_trailers/sim/pacing.h"

namespace sim = auriga_trailers::sim;

namespace {

/// /cmd_vel (window 30 ms) and wheel/controls (30 ms), timeout 0.5 s, start wait 60 s.
sim::Lockstep loop() {
  sim::Lockstep ls(0.5, 60.0);
  ls.addChannel("/cmd_vel", 0.03);
  ls.addChannel("/wheel/controls", 0.03);
  return ls;
}

TEST(Lockstep, NothingIsWaitedForBeforeItsFirstMessage) {
  sim::Lockstep ls = loop();
  EXPECT_FALSE(ls.gate(100.0, 0.0).hold);
  ls.arrived(0, 100.0);
  EXPECT_FALSE(ls.gate(100.029, 0.0).hold);  // within its window
  EXPECT_TRUE(ls.gate(100.031, 0.0).hold);   // past it: held, although channel 1 never came
  EXPECT_FALSE(ls.behind(ls.channels()[1], 1e6));
}

TEST(Lockstep, HoldsWithinTheWindowUntilTheLaggingTopicArrives) {
  sim::Lockstep ls = loop();
  ls.arrived(0, 1.0);
  ls.arrived(1, 1.0);
  EXPECT_FALSE(ls.gate(1.02, 5.0).hold);
  const auto g = ls.gate(1.031, 5.0);
  EXPECT_TRUE(g.hold);
  EXPECT_DOUBLE_EQ(g.until, 5.5);  // at most the timeout from the first hold
  EXPECT_TRUE(g.released.empty());
  ls.arrived(0, 1.031);  // /cmd_vel keeps coming; wheel/controls does not
  EXPECT_TRUE(ls.gate(1.031, 5.2).hold);
  EXPECT_DOUBLE_EQ(ls.gate(1.031, 5.3).until, 5.5);  // the same hold, the same deadline
  EXPECT_EQ(ls.channels()[1].holds, 1u);
  ls.arrived(1, 1.031);
  EXPECT_FALSE(ls.gate(1.031, 5.4).hold);
  EXPECT_NEAR(ls.heldWallTime(), 0.4, 1e-12);
  EXPECT_FALSE(ls.holding());
}

TEST(Lockstep, LetsATopicGoAfterTheTimeoutAndWaitsAgainWhenItIsBack) {
  sim::Lockstep ls = loop();
  ls.arrived(0, 2.0);
  ls.arrived(1, 2.0);
  EXPECT_TRUE(ls.gate(2.031, 10.0).hold);
  ls.arrived(0, 2.031);
  EXPECT_TRUE(ls.gate(2.031, 10.499).hold);
  const auto g = ls.gate(2.031, 10.5);  // the timeout: let go, the step goes on
  EXPECT_FALSE(g.hold);
  ASSERT_EQ(g.released.size(), 1u);
  EXPECT_EQ(g.released[0], 1u);
  EXPECT_TRUE(ls.channels()[1].lost);
  EXPECT_FALSE(ls.channels()[0].lost);
  EXPECT_EQ(ls.channels()[1].timeouts, 1u);
  // Lost: simulated time runs on as far as /cmd_vel allows.
  ls.arrived(0, 4.0);
  EXPECT_FALSE(ls.gate(4.0, 11.0).hold);
  // Back: said (arrived returns true once), and waited for again.
  EXPECT_TRUE(ls.arrived(1, 4.0));
  EXPECT_FALSE(ls.arrived(1, 4.0));
  EXPECT_FALSE(ls.channels()[1].lost);
  ls.arrived(0, 4.05);
  EXPECT_TRUE(ls.gate(4.05, 12.0).hold);
  // A timeout of 0 lets go at once.
  sim::Lockstep now(0.0, 0.0);
  now.addChannel("/cmd_vel", 0.03);
  now.arrived(0, 0.0);
  EXPECT_EQ(now.gate(1.0, 0.0).released.size(), 1u);
}

TEST(Lockstep, OutputsHaveTheirOwnWiderWindow) {
  sim::Lockstep ls(1.0, 60.0);
  ls.addChannel("/cmd_vel", 0.03);
  ls.addChannel("/laser_odom/odom", 0.3);
  ls.arrived(1, 1.0);
  for (int i = 0; i <= 29; ++i) {  // /cmd_vel keeps up, the output stops
    const double t = 1.0 + 0.01 * i;
    ls.arrived(0, t);
    EXPECT_FALSE(ls.gate(t, 0.0).hold) << t;
  }
  ls.arrived(0, 1.31);
  EXPECT_TRUE(ls.gate(1.31, 0.0).hold);  // 0.31 s past the output's last message
  EXPECT_EQ(ls.channels()[0].holds, 0u);
  EXPECT_EQ(ls.channels()[1].holds, 1u);
}

TEST(Lockstep, StartWaitsForAPublisherOfEveryChannel) {
  sim::Lockstep ls = loop();
  auto s = ls.start({true, false}, 100.0);
  EXPECT_FALSE(s.go);
  ASSERT_EQ(s.missing.size(), 1u);
  EXPECT_EQ(s.missing[0], 1u);
  s = ls.start({true, false}, 159.9);
  EXPECT_FALSE(s.go);
  s = ls.start({true, true}, 160.0 - 1e-6);
  EXPECT_TRUE(s.go);
  EXPECT_FALSE(s.timed_out);
  // Nobody publishes: goes after start_timeout all the same, saying which are missing.
  sim::Lockstep alone = loop();
  EXPECT_FALSE(alone.start({false, false}, 0.0).go);
  s = alone.start({false, true}, 60.0);
  EXPECT_TRUE(s.go);
  EXPECT_TRUE(s.timed_out);
  ASSERT_EQ(s.missing.size(), 1u);
  EXPECT_EQ(s.missing[0], 0u);
  EXPECT_THROW(sim::Lockstep(-1.0, 0.0), std::invalid_argument);
}

TEST(SharedLockstep, AnArrivalFromAnotherThreadReleasesTheHold) {
  sim::Lockstep ls(600.0, 0.0);  // a timeout no run of this test reaches
  ls.addChannel("/cmd_vel", 0.03);
  ls.arrived(0, 1.0);
  sim::SharedLockstep shared(std::move(ls));
  std::thread controller([&] {
    while (!shared.snapshot().holding()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    shared.arrived(0, 1.05);
  });
  const auto released = shared.waitAt(1.05);
  controller.join();
  EXPECT_TRUE(released.empty());
  EXPECT_EQ(shared.snapshot().channels()[0].arrivals, 2u);
  EXPECT_EQ(shared.snapshot().channels()[0].holds, 1u);
}

TEST(SharedLockstep, TimeoutIsNeverShorterThanSetAndStopEndsAWait) {
  sim::Lockstep ls(0.05, 0.0);
  ls.addChannel("/cmd_vel", 0.03);
  ls.arrived(0, 1.0);
  sim::SharedLockstep shared(std::move(ls));
  const double t0 = sim::SharedLockstep::wallNow();
  const auto released = shared.waitAt(2.0);
  EXPECT_GE(sim::SharedLockstep::wallNow() - t0, 0.05);
  ASSERT_EQ(released.size(), 1u);
  EXPECT_TRUE(shared.snapshot().channels()[0].lost);

  sim::Lockstep held(600.0, 0.0);
  held.addChannel("/cmd_vel", 0.03);
  held.arrived(0, 1.0);
  sim::SharedLockstep stopping(std::move(held));
  std::thread unload([&] {
    while (!stopping.snapshot().holding())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    stopping.stop();
  });
  EXPECT_TRUE(stopping.waitAt(2.0).empty());
  unload.join();
  EXPECT_TRUE(stopping.waitAt(3.0).empty());  // stopped for good
}

TEST(Pacer, KeepsTheRealTimeFactorAndGoesOnWhenFarBehind) {
  sim::Pacer p(2.0);  // twice real time
  p.start(0.0, 100.0);
  EXPECT_DOUBLE_EQ(*p.sleepUntil(1.0, 100.2), 100.5);
  EXPECT_DOUBLE_EQ(*p.sleepUntil(2.0, 101.05), 101.0);  // 50 ms late: still on the schedule
  EXPECT_FALSE(p.sleepUntil(3.0, 101.7));               // 0.2 s late: the schedule moves
  EXPECT_EQ(p.lagResets(), 1u);
  EXPECT_DOUBLE_EQ(*p.sleepUntil(4.0, 101.8), 102.2);  // from (3 s, 101.7 s) on
  sim::Pacer fastest(0.0);
  fastest.start(0.0, 0.0);
  EXPECT_FALSE(fastest.sleepUntil(1000.0, 0.0));
  EXPECT_DOUBLE_EQ(sim::achievedRealTimeFactor(1.0, 10.0, 4.0, 12.0), 1.5);
  EXPECT_TRUE(std::isnan(sim::achievedRealTimeFactor(1.0, 10.0, 4.0, 10.0)));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
