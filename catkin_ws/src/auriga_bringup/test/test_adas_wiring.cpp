// rostest: the ADAS nodelets wired together under simulated time.
#include <adas_haptics/AdasState.h>
#include <auriga_trailers/kinematics.h>
#include <auriga_trailers/vehicle_config.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>

#include <array>
#include <cstdio>
#include <limits>
#include <memory>
#include <set>
#include <thread>

namespace {

struct Rig {
  ros::NodeHandle nh;
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher hitch = nh.advertise<sensor_msgs::JointState>("hitch_angles", 10);
  ros::Subscriber cmd_sub, state_sub;
  geometry_msgs::Twist cmd;
  adas_haptics::AdasState state;
  std::set<int> reasons_seen;  // stop reasons since the last clear()
  int cmds = 0;
  double t = 1.0;  // [s] simulated
  // The hitches move with the commanded twist (a kinematic plant: a frozen reading under a
  // turning vehicle would be a stuck sensor); `nan_hitch_2` makes its sensor read NaN.
  auriga_trailers::TrailerChain chain{vehicle()};
  std::array<double, 2> beta{0.0, 0.0}, rates{0.0, 0.0};
  bool nan_hitch_2 = false;

  static auriga_trailers::VehicleConfig vehicle() {
    std::string file;
    ros::NodeHandle("~").getParam("vehicle_file", file);
    return auriga_trailers::loadVehicleConfig(file);
  }

  Rig() {
    cmd_sub = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 100,
                                                 [this](const geometry_msgs::Twist::ConstPtr& m) {
                                                   cmd = *m;
                                                   ++cmds;
                                                 });
    state_sub = nh.subscribe<adas_haptics::AdasState>(
        "adas/state", 100, [this](const adas_haptics::AdasState::ConstPtr& m) {
          state = *m;
          reasons_seen.insert(m->stop_reason);
        });
  }
  /// Advances simulated time by `seconds` in 1 ms clock ticks, publishing the hitch sensors
  /// every 10 ms; wall time is given to the nodelets so that they keep up.
  void run(double seconds) {
    const int ticks = static_cast<int>(seconds * 1000 + 0.5);
    for (int k = 0; k < ticks; ++k) {
      t += 1e-3;
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(t);
      clock.publish(c);
      if (k % 10 == 0) {
        chain.hitchRates({cmd.linear.x, cmd.angular.z}, beta.data(), rates.data());
        for (std::size_t i = 0; i < beta.size(); ++i) beta[i] += rates[i] * 0.01;
        sensor_msgs::JointState j;
        j.header.stamp = ros::Time(t);
        j.name = {"hitch_1", "hitch_2"};
        j.position = {beta[0], nan_hitch_2 ? std::numeric_limits<double>::quiet_NaN() : beta[1]};
        hitch.publish(j);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));  // about 2x real time
      ros::spinOnce();
    }
  }
};

}  // namespace

TEST(AdasWiring, ConstantReverseCommandReachesCmdVelAndFaultsStopIt) {
  Rig rig;
  // Wait for the nodelets to connect (they start on wall time, then follow /clock).
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::WallTime::now() < deadline && (rig.cmd_sub.getNumPublishers() == 0 ||
                                             rig.hitch.getNumSubscribers() == 0 || rig.cmds == 0))
    rig.run(0.01);
  ASSERT_GT(rig.cmd_sub.getNumPublishers(), 0u);
  rig.run(4.0);
  ASSERT_GT(rig.cmds, 100);
  EXPECT_FALSE(rig.state.stopped) << rig.state.stop_detail << " (plant: " << rig.beta[0] << ", "
                                  << rig.beta[1] << " rad; command " << rig.cmd.linear.x << " m/s, "
                                  << rig.cmd.angular.z << " rad/s)";
  EXPECT_EQ(rig.state.direction, -1);
  EXPECT_EQ(rig.state.leading_unit, "sprayer");
  // The driver holds the simulated wheel at 30 deg: g_s = g_m / 2.
  EXPECT_NEAR(rig.state.wheel_angle * 180 / M_PI, 30.0, 1.5);
  EXPECT_NEAR(rig.state.g_s, 0.5 * rig.state.g_m, 0.03 * rig.state.g_m);
  EXPECT_LT(rig.cmd.linear.x, -0.05);  // the tractor is pushed backwards

  // A NaN hitch angle: zero command within one cycle (10 ms) and the reason in the state.
  rig.nan_hitch_2 = true;
  rig.run(0.03);
  EXPECT_EQ(rig.cmd.linear.x, 0.0);
  EXPECT_EQ(rig.cmd.angular.z, 0.0);
  EXPECT_TRUE(rig.state.stopped);
  EXPECT_EQ(rig.state.stop_reason, adas_haptics::AdasState::NON_FINITE_INPUT);
  EXPECT_NE(rig.state.stop_detail.find("hitch_2"), std::string::npos) << rig.state.stop_detail;

  // Sensor back: the ADAS waits for the pedal to be released, the driver sees it on the
  // dashboard and releases it, and the vehicle moves again.
  rig.nan_hitch_2 = false;
  rig.reasons_seen.clear();
  rig.run(1.0);
  EXPECT_TRUE(rig.reasons_seen.count(adas_haptics::AdasState::WAITING_PEDAL_RELEASE))
      << "the ADAS resumed without waiting for the pedal to be released";
  EXPECT_FALSE(rig.state.stopped) << rig.state.stop_detail;
  EXPECT_LT(rig.cmd.linear.x, -0.05);

  // A second publisher on /cmd_vel is detected and named.
  ros::Publisher rogue = rig.nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  const ros::WallTime connect = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < connect && rogue.getNumSubscribers() < 2)
    rig.run(0.01);  // ADAS + rig
  for (int i = 0; i < 20; ++i) {
    rogue.publish(geometry_msgs::Twist());
    rig.run(0.02);
  }
  EXPECT_EQ(rig.state.stop_reason, adas_haptics::AdasState::SECOND_PUBLISHER);
}

TEST(AdasWiring, BadParameterFileKeepsTheNodeletFromStarting) {
  ros::NodeHandle pnh("~");
  std::string vehicle, bad;
  ASSERT_TRUE(pnh.getParam("vehicle_file", vehicle));
  ASSERT_TRUE(pnh.getParam("bad_adas_file", bad));
  const std::string cmd =
      "timeout 30 rosrun nodelet nodelet standalone adas_haptics/AdasTransform __name:=bad_adas "
      "_vehicle_file:=" +
      vehicle + " _adas_file:=" + bad + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  EXPECT_NE(WEXITSTATUS(status), 124) << "the nodelet kept running with a bad file:\n" << out;
  EXPECT_NE(out.find("max_speed"), std::string::npos) << out;
  EXPECT_NE(out.find("-0.5"), std::string::npos) << out;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_adas_wiring");
  return RUN_ALL_TESTS();
}
