// Rostest: laser_odom (nodelet or node) on the lane bag played with --clock. Checks the accuracy
// against /ground_truth/base_link, the 270 ms record, the status, /diagnostics and TF
// map -> base_link.
#include <auriga_common/ros_geometry.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <mutex>

#include "laser_odom/pose2d.h"

namespace {
using laser_odom::Pose2D;

Pose2D toPose(const geometry_msgs::Pose& p) { return auriga_common::fromPoseMsg(p); }

struct Recorder {
  std::mutex m;
  std::map<double, Pose2D> gt;
  std::vector<std::pair<double, Pose2D>> est;
  std::vector<double> record_stamps;
  std::vector<std::string> status;
  std::vector<diagnostic_msgs::DiagnosticStatus> diagnostics;  ///< laser_odom's, while playing
};
}  // namespace

TEST(NodeletBag, MeetsTheAccuracyBoundAndRecordsEvery270ms) {
  ros::NodeHandle nh, pnh("~");
  double duration = 20.0, max_t = 0.03, max_yaw_deg = 0.5, period = 0.27;
  pnh.getParam("duration", duration);
  pnh.getParam("max_rmse_trans", max_t);
  pnh.getParam("max_rmse_yaw_deg", max_yaw_deg);
  pnh.getParam("record_period", period);
  Recorder r;
  auto s1 = nh.subscribe<nav_msgs::Odometry>("/ground_truth/base_link", 1000,
                                             [&](const nav_msgs::Odometry::ConstPtr& m) {
                                               std::lock_guard<std::mutex> l(r.m);
                                               r.gt[m->header.stamp.toSec()] = toPose(m->pose.pose);
                                             });
  auto s2 = nh.subscribe<nav_msgs::Odometry>(
      "/laser_odom/odom", 1000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> l(r.m);
        EXPECT_EQ(m->header.frame_id, "map");
        EXPECT_EQ(m->child_frame_id, "base_link");
        // the first scan defines map: zero covariance
        if (!r.est.empty()) {
          EXPECT_GT(m->pose.covariance[0], 0.0);
        }
        r.est.emplace_back(m->header.stamp.toSec(), toPose(m->pose.pose));
      });
  auto s3 = nh.subscribe<geometry_msgs::PoseStamped>(
      "/recorded_pose", 1000, [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> l(r.m);
        r.record_stamps.push_back(m->header.stamp.toSec());
      });
  auto s4 = nh.subscribe<std_msgs::String>("/laser_odom/status", 100,
                                           [&](const std_msgs::String::ConstPtr& m) {
                                             std::lock_guard<std::mutex> l(r.m);
                                             r.status.push_back(m->data);
                                           });
  auto s5 = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> l(r.m);
        for (const auto& st : m->status) {
          const std::string suffix = ": laser odometry";
          if (st.name.size() > suffix.size() &&
              st.name.compare(st.name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
              !r.est.empty())
            r.diagnostics.push_back(st);
        }
      });
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  ros::AsyncSpinner spinner(2);
  spinner.start();

  // wait (wall clock) for the bag to be played through
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(75.0);
  double first = -1.0;
  bool tf_ok = false;
  double tf_err = 1e9;
  while (ros::WallTime::now() < give_up) {
    ros::WallDuration(0.2).sleep();
    std::lock_guard<std::mutex> l(r.m);
    if (r.est.empty()) continue;
    if (first < 0.0) first = r.est.front().first;
    const auto& last = r.est.back();
    if (!tf_ok && last.first - first > 5.0) {
      try {
        // map -> base_link through map -> odom (laser_odom) and odom -> base_link (bag)
        const auto t = tf.lookupTransform("map", "base_link", ros::Time(last.first));
        tf_err = std::hypot(t.transform.translation.x - last.second.x,
                            t.transform.translation.y - last.second.y);
        tf_ok = true;
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(1.0, "test: %s", e.what());
      }
    }
    if (last.first - first > duration - 0.2) break;
  }
  spinner.stop();
  std::lock_guard<std::mutex> l(r.m);
  const size_t min_poses = static_cast<size_t>(30.0 * duration);  // scans at >= 37.5 Hz
  ASSERT_GT(r.est.size(), min_poses) << "laser_odom published too little";
  ASSERT_GT(r.gt.size(), static_cast<size_t>(50.0 * duration));
  double se_t = 0.0, se_a = 0.0;
  int n = 0;
  for (const auto& [t, p] : r.est) {
    auto hi = r.gt.lower_bound(t);
    if (hi == r.gt.end() || hi == r.gt.begin()) continue;
    auto lo = std::prev(hi);
    if (hi->first - lo->first > 0.05) continue;
    const Pose2D g =
        laser_odom::interpolate(lo->second, hi->second, (t - lo->first) / (hi->first - lo->first));
    se_t += std::pow(std::hypot(p.x - g.x, p.y - g.y), 2);
    se_a += std::pow(laser_odom::wrapAngle(p.theta - g.theta), 2);
    ++n;
  }
  ASSERT_GT(static_cast<size_t>(n), min_poses);
  const double rmse_t = std::sqrt(se_t / n), rmse_yaw = std::sqrt(se_a / n) * 180.0 / M_PI;
  std::cout << "nodelet on the lane bag: " << n << " poses, RMSE " << rmse_t << " m, " << rmse_yaw
            << " deg; " << r.record_stamps.size() << " recorded poses\n";
  EXPECT_LE(rmse_t, max_t);
  EXPECT_LE(rmse_yaw, max_yaw_deg);
  ASSERT_GE(r.record_stamps.size(), static_cast<size_t>((duration - 1.0) / period));
  for (size_t i = 1; i < r.record_stamps.size(); ++i)
    EXPECT_NEAR(r.record_stamps[i] - r.record_stamps[i - 1], period, 1e-6) << i;
  ASSERT_FALSE(r.status.empty());
  bool ok_seen = false;
  for (const auto& s : r.status) ok_seen |= s.rfind("OK", 0) == 0;
  EXPECT_TRUE(ok_seen);
  EXPECT_TRUE(tf_ok) << "no TF map -> base_link";
  // /diagnostics (1 s of wall time) while the bag played: OK, with the scans counted and matched
  ASSERT_FALSE(r.diagnostics.empty()) << "no laser odometry status on /diagnostics";
  const auto& d = r.diagnostics.back();
  EXPECT_EQ(d.hardware_id, "laser_odom");
  bool ok_status = false;  // a moment of DEGENERATE is a WARN, not a failure of the wiring
  for (const auto& st : r.diagnostics) {
    ok_status |=
        st.level == diagnostic_msgs::DiagnosticStatus::OK && st.message.rfind("OK", 0) == 0;
    EXPECT_NE(st.level, diagnostic_msgs::DiagnosticStatus::ERROR) << st.message;
  }
  EXPECT_TRUE(ok_status) << "last: " << d.message;
  std::map<std::string, std::string> values;
  for (const auto& kv : d.values) values[kv.key] = kv.value;
  EXPECT_GT(std::stoul(values["scans received"]), 30u);
  EXPECT_EQ(values["sensor mode"], "NORMAL");
  EXPECT_NE(values["last ICP match, scan stamp [s]"], "none yet");
  EXPECT_LT(tf_err, 0.02);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_nodelet_bag");
  return RUN_ALL_TESTS();
}
