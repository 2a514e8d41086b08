// Rostest: the real Intel slice, written into a bag by carmen_to_bag and played with --clock
// through the live nodelet (carmen_bag.test, carmen_bag_4x.test). Checks that every scan gives a
// pose, that the trajectory is the offline tool's on the log itself (offline --carmen, the core
// alone) and that no step is larger than that path's own largest one (no jump), that no sensor is
// taken for out, and TF map -> base_link.
#include <auriga_common/ros_geometry.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <sys/stat.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "laser_odom/pose2d.h"

namespace {
using laser_odom::Pose2D;

std::map<long, Pose2D> readTum(const std::string& f) {
  std::map<long, Pose2D> out;  // by stamp in microseconds
  std::ifstream in(f);
  double t, x, y, z, qx, qy, qz, qw;
  while (in >> t >> x >> y >> z >> qx >> qy >> qz >> qw)
    out[std::lround(t * 1e6)] = laser_odom::normalized({x, y, 2.0 * std::atan2(qz, qw)});
  return out;
}

double largestStep(const std::map<long, Pose2D>& poses) {
  double worst = 0.0;
  for (auto it = std::next(poses.begin()); it != poses.end(); ++it) {
    const Pose2D& a = std::prev(it)->second;
    worst = std::max(worst, std::hypot(it->second.x - a.x, it->second.y - a.y));
  }
  return worst;
}
}  // namespace

TEST(CarmenBag, TheLiveNodeletGivesTheOfflineTrajectoryWithoutAJump) {
  ros::NodeHandle nh, pnh("~");
  std::string log, ready_topic = "/carmen_bag/ready";
  double rate = 1.0;
  pnh.getParam("log", log);
  pnh.getParam("rate", rate);
  pnh.getParam("ready_topic", ready_topic);
  struct stat st;
  if (stat(log.c_str(), &st) != 0) GTEST_SKIP() << "real data not found at " << log;

  // the reference: the offline tool on the log itself
  const std::string ref_file = "/tmp/laser_odom_carmen_ref_" + std::to_string(getpid()) + ".txt";
  const std::string cmd =
      std::string(OFFLINE) + " --carmen " + log + " --out-tum " + ref_file + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto ref = readTum(ref_file);
  std::remove(ref_file.c_str());
  ASSERT_EQ(ref.size(), 359u);
  const double last_stamp = static_cast<double>(ref.rbegin()->first) * 1e-6;

  std::mutex m;
  std::map<long, Pose2D> est;
  std::vector<std::string> status;
  auto s1 = nh.subscribe<nav_msgs::Odometry>("/laser_odom/odom", 1000,
                                             [&](const nav_msgs::Odometry::ConstPtr& msg) {
                                               std::lock_guard<std::mutex> l(m);
                                               est[std::lround(msg->header.stamp.toSec() * 1e6)] =
                                                   auriga_common::fromPoseMsg(msg->pose.pose);
                                             });
  auto s2 = nh.subscribe<std_msgs::String>("/laser_odom/status", 100,
                                           [&](const std_msgs::String::ConstPtr& msg) {
                                             std::lock_guard<std::mutex> l(m);
                                             status.push_back(msg->data);
                                           });
  tf2_ros::Buffer tf(ros::Duration(200.0));
  tf2_ros::TransformListener listener(tf);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // tell the player that the test listens (latched)
  auto ready = nh.advertise<std_msgs::String>(ready_topic, 1, true);
  while (ros::ok() && s1.getNumPublishers() == 0) ros::WallDuration(0.1).sleep();
  std_msgs::String r;
  r.data = "listening";
  ready.publish(r);

  // wait (wall clock) for the last scan's pose: 70 s of log at `rate`, with a margin for load
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(70.0 / rate + 60.0);
  bool done = false;
  while (!done && ros::WallTime::now() < give_up) {
    ros::WallDuration(0.2).sleep();
    std::lock_guard<std::mutex> l(m);
    done = !est.empty() && static_cast<double>(est.rbegin()->first) * 1e-6 >= last_stamp - 1e-6;
  }
  ros::WallDuration(0.5).sleep();  // the last TF
  double tf_err = -1.0;
  {
    std::lock_guard<std::mutex> l(m);
    if (!est.empty()) {
      try {
        const auto& [us, p] = *est.rbegin();
        const auto t =
            tf.lookupTransform("map", "base_link", ros::Time(static_cast<double>(us) * 1e-6));
        tf_err = std::hypot(t.transform.translation.x - p.x, t.transform.translation.y - p.y);
      } catch (const tf2::TransformException& e) {
        ADD_FAILURE() << "no TF map -> base_link at the last pose: " << e.what();
      }
    }
  }
  spinner.stop();
  std::lock_guard<std::mutex> l(m);
  ASSERT_TRUE(done) << "the nodelet published " << est.size() << " poses, the last not at "
                    << last_stamp << " s";
  EXPECT_EQ(est.size(), ref.size());
  double worst = 0.0, worst_yaw = 0.0;
  size_t matched = 0;
  for (const auto& [us, p] : est) {
    const auto it = ref.find(us);
    if (it == ref.end()) {
      ADD_FAILURE() << "a pose at t=" << static_cast<double>(us) * 1e-6
                    << " s that the offline tool has not";
      continue;
    }
    ++matched;
    worst = std::max(worst, std::hypot(p.x - it->second.x, p.y - it->second.y));
    worst_yaw = std::max(worst_yaw, std::abs(laser_odom::wrapAngle(p.theta - it->second.theta)));
  }
  const double step = largestStep(est), ref_step = largestStep(ref);
  std::string states;
  for (const auto& s : status) states += s.substr(0, 80) + "\n";
  std::cout << "[carmen_bag] x" << rate << ": " << est.size() << " poses, " << matched
            << " at the offline tool's stamps; largest difference " << worst << " m, "
            << worst_yaw * 180.0 / M_PI << " deg; largest step " << step << " m (offline "
            << ref_step << " m); TF map -> base_link " << tf_err << " m from the pose\n"
            << states;
  auto prop = [](const char* key, double v) {
    std::ostringstream os;
    os << v;
    ::testing::Test::RecordProperty(key, os.str());
  };
  prop("rate", rate);
  prop("poses", static_cast<double>(est.size()));
  prop("max_difference_m", worst);
  prop("max_difference_deg", worst_yaw * 180.0 / M_PI);
  prop("largest_step_m", step);
  prop("offline_largest_step_m", ref_step);
  prop("tf_error_m", tf_err);
  EXPECT_EQ(matched, ref.size());
  EXPECT_LT(worst, 1e-4);  // the TUM file's micrometres and the messages' float angles
  EXPECT_LT(worst_yaw, 1e-4);
  EXPECT_LE(step, ref_step + 1e-4);  // no jump: the log's own largest step (0.35 m), not metres
  for (const auto& s : status) {
    EXPECT_EQ(s.find("ICP_ONLY"), std::string::npos) << s;
    EXPECT_EQ(s.find("ODOM_ONLY"), std::string::npos) << s;
    EXPECT_EQ(s.find("ODOM_FALLBACK"), std::string::npos) << s;
  }
  EXPECT_GE(tf_err, 0.0);
  EXPECT_LT(tf_err, 0.01);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_carmen_bag");
  return RUN_ALL_TESTS();
}
