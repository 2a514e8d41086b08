// rostest: a force-feedback wheel held past its bound. The node publishes wheel/controls as the
// evdev HapticWheel does for a driver leaning on the stop (70 deg on a 60 deg bound, at_limit,
// wheel_range = the device's travel), in reverse with the pedal half down, against the simulator
// and the ADAS. The vehicle must keep moving with g_s held at g_m (no stop), the last trailer at
// the curvature g_m; a reading beyond the travel must stop it with OUT_OF_RANGE_INPUT.
#include <adas_haptics/AdasState.h>
#include <adas_haptics/DriverControls.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>

namespace {
constexpr double kDeg = M_PI / 180.0;
}

TEST(WheelPastBound, VehicleKeepsMovingAtGmAndStopsOnlyBeyondTheWheelsTravel) {
  ros::NodeHandle nh, pnh("~");
  double wheel_deg = 70, bound_deg = 60, range_deg = 450, beyond_deg = 460, pedal = 0.5;
  double settle = 30, measure = 10, tol = 0.03;
  pnh.getParam("wheel_deg", wheel_deg);
  pnh.getParam("bound_deg", bound_deg);
  pnh.getParam("range_deg", range_deg);
  pnh.getParam("beyond_deg", beyond_deg);
  pnh.getParam("pedal", pedal);
  pnh.getParam("settle_time", settle);
  pnh.getParam("measure_time", measure);
  pnh.getParam("tolerance", tol);

  // Phases on the simulated clock from the first /clock: 0-1 s pedal up (the ADAS's start latch),
  // then leaning on the bound, then a reading beyond the travel.
  const double lean_from = 1.0, beyond_from = lean_from + settle + measure;
  ros::Publisher pub = nh.advertise<adas_haptics::DriverControls>("wheel/controls", 10);
  double t0 = -1;
  adas_haptics::AdasState state;
  bool have_state = false, saturated_seen = false;
  int faults_leaning = 0, not_at_limit_leaning = 0, states_leaning = 0;
  double g_s_err = 0, stop_at = -1, speed_after_stop = 1e9;
  std::string fault_detail;
  auto phase = [&](double t) { return t < lean_from ? 0 : t < beyond_from ? 1 : 2; };
  auto s1 = nh.subscribe<adas_haptics::AdasState>(
      "adas/state", 100, [&](const adas_haptics::AdasState::ConstPtr& m) {
        state = *m;
        have_state = true;
        if (t0 < 0) return;
        const double t = m->header.stamp.toSec() - t0;
        // The first 0.1 s of the lean: the controls of the previous phase may still be in use.
        if (phase(t) == 1 && t > lean_from + 0.1) {
          ++states_leaning;
          if (m->stopped && m->stop_reason != adas_haptics::AdasState::WAITING_PEDAL_RELEASE &&
              m->stop_reason != adas_haptics::AdasState::NO_DIRECTION) {
            ++faults_leaning;
            fault_detail = m->stop_detail;
          }
          if (!m->wheel_at_limit) ++not_at_limit_leaning;
          saturated_seen |= m->wheel_at_limit;
          g_s_err = std::max(g_s_err, std::abs(m->g_s - m->g_m));
        }
        if (phase(t) == 2 && stop_at < 0 && m->stopped &&
            m->stop_reason == adas_haptics::AdasState::OUT_OF_RANGE_INPUT) {
          stop_at = t;
          fault_detail = m->stop_detail;
        }
      });
  double sum_w = 0, sum_v = 0;
  int samples = 0;
  auto s2 = nh.subscribe<nav_msgs::Odometry>(
      "ground_truth/trailer_2", 100, [&](const nav_msgs::Odometry::ConstPtr& m) {
        if (t0 < 0) return;
        const double t = m->header.stamp.toSec() - t0;
        if (t >= lean_from + settle && t <= beyond_from) {
          sum_v += m->twist.twist.linear.x;
          sum_w += m->twist.twist.angular.z;
          ++samples;
        }
        if (stop_at > 0 && t > stop_at + 1.0)
          speed_after_stop = std::min(speed_after_stop, std::abs(m->twist.twist.linear.x));
      });
  // The wheel: 100 Hz on the simulated clock, as the HapticWheel publishes wheel/controls.
  double last_pub = -1;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(160);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    const ros::Time now = ros::Time::now();
    if (now.isZero()) {
      ros::WallDuration(0.001).sleep();
      continue;
    }
    if (t0 < 0) t0 = now.toSec();
    const double t = now.toSec() - t0;
    if (t > beyond_from + 3.0) break;
    if (last_pub < 0 || t - last_pub >= 0.01 - 1e-9) {
      last_pub = t;
      adas_haptics::DriverControls c;
      c.header.stamp = now;
      c.wheel_limit = bound_deg * kDeg;
      c.wheel_range = range_deg * kDeg;
      c.lever = adas_haptics::DriverControls::LEVER_REVERSE;
      const int ph = phase(t);
      c.pedal = ph == 0 ? 0.0 : pedal;
      c.wheel_angle = ph == 0 ? 0.0 : (ph == 1 ? wheel_deg : beyond_deg) * kDeg;
      c.at_limit = ph != 0;
      pub.publish(c);
    }
    ros::WallDuration(0.0005).sleep();
  }
  ASSERT_TRUE(have_state);
  ASSERT_GT(states_leaning, 1000) << "too little of the lean was seen";
  ASSERT_GT(samples, 100) << "no ground truth of the last trailer in the measuring window";
  EXPECT_EQ(faults_leaning, 0) << "a stop while leaning on the bound: " << fault_detail;
  EXPECT_TRUE(saturated_seen);
  EXPECT_EQ(not_at_limit_leaning, 0) << "AdasState.wheel_at_limit not raised at 70 deg";
  EXPECT_LT(g_s_err, 1e-9) << "g_s is not held at g_m";
  const double g_m = state.g_m;
  const double got = sum_w / sum_v;  // mean yaw rate over mean speed of the last trailer
  RecordProperty("g_m", std::to_string(g_m));
  RecordProperty("measured_curvature", std::to_string(got));
  // Reverse: the driver faces backwards, vehicle-frame curvature of the last trailer is -g_s.
  EXPECT_NEAR(got, -g_m, tol * g_m) << "last trailer curvature " << got << ", g_m " << g_m;
  EXPECT_LT(sum_v / samples, -0.05) << "the last trailer should be pushed backwards";
  // Beyond the travel: stopped with the reason within a few control cycles, and standing.
  EXPECT_GT(stop_at, beyond_from);
  EXPECT_LT(stop_at, beyond_from + 0.1) << "no OUT_OF_RANGE_INPUT stop";
  EXPECT_NE(fault_detail.find("range"), std::string::npos) << fault_detail;
  EXPECT_LT(speed_after_stop, 0.01) << "still moving 1 s after the stop";
  std::printf(
      "leaning at %.0f deg on a %.0f deg bound: g_m %.4f 1/m, last trailer %.4f 1/m (%.2f %%), "
      "%d stops; beyond the travel (%.0f deg): stop after %.3f s (%s)\n",
      wheel_deg, bound_deg, g_m, got, 100 * (-got - g_m) / g_m, faults_leaning, beyond_deg,
      stop_at - beyond_from, fault_detail.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_wheel_past_bound");
  return RUN_ALL_TESTS();
}
