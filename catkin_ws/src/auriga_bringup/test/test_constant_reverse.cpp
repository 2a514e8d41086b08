// rostest: with the simulator, a constant reverse command gives the last trailer the curvature
// the driver commands (in its own, backwards-facing frame: vehicle-frame curvature -g_s).
#include <adas_haptics/AdasState.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>

TEST(ConstantReverse, LastTrailerCurvatureMatchesTheCommand) {
  ros::NodeHandle nh, pnh("~");
  double settle = 40, measure = 10, tol = 0.02;
  pnh.getParam("settle_time", settle);
  pnh.getParam("measure_time", measure);
  pnh.getParam("tolerance", tol);
  adas_haptics::AdasState state;
  bool have_state = false;
  double sum_w = 0, sum_v = 0, start = -1;
  int samples = 0, stops = 0;
  auto s1 = nh.subscribe<adas_haptics::AdasState>(
      "adas/state", 10, [&](const adas_haptics::AdasState::ConstPtr& m) {
        state = *m;
        have_state = true;
        if (m->stopped && m->stop_reason != adas_haptics::AdasState::WAITING_PEDAL_RELEASE &&
            m->stop_reason != adas_haptics::AdasState::NO_DIRECTION)
          ++stops;
      });
  auto s2 = nh.subscribe<nav_msgs::Odometry>(
      "ground_truth/trailer_2", 100, [&](const nav_msgs::Odometry::ConstPtr& m) {
        const double t = m->header.stamp.toSec();
        if (start < 0) start = t;
        if (t - start < settle || t - start > settle + measure) return;
        sum_v += m->twist.twist.linear.x;
        sum_w += m->twist.twist.angular.z;
        ++samples;
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(140);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         (start < 0 || ros::Time::now().toSec() - start < settle + measure + 0.5))
    ros::WallDuration(0.01).sleep(), ros::spinOnce();
  ASSERT_TRUE(have_state);
  ASSERT_GT(samples, 100) << "no ground truth of the last trailer in the measuring window";
  EXPECT_EQ(state.direction, -1);
  EXPECT_FALSE(state.stopped) << state.stop_detail;
  const double wanted = -state.g_s;  // vehicle frame: the driver faces backwards
  const double got = sum_w / sum_v;  // mean yaw rate over mean speed
  RecordProperty("commanded_curvature", std::to_string(wanted));
  RecordProperty("measured_curvature", std::to_string(got));
  EXPECT_NEAR(state.g_s, 0.5 * state.g_m, 0.02 * state.g_m) << "the wheel is not at 30 of 60 deg";
  EXPECT_NEAR(got, wanted, tol * std::abs(wanted))
      << "last trailer curvature " << got << " vs commanded " << wanted;
  EXPECT_LT(sum_v / samples, -0.05) << "the last trailer should be pushed backwards";
  std::printf("commanded %.4f 1/m, measured %.4f 1/m (%.2f %%), %d safety stops\n", wanted, got,
              100 * (got - wanted) / wanted, stops);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_constant_reverse");
  return RUN_ALL_TESTS();
}
