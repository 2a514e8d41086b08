// rostest under simulated time: the simulator (launched by simulation.launch) publishes every
// topic at its rate, the TF tree is complete, and the trailer poses that robot_state_publisher
// deduces from /hitch_angles agree with the simulator's ground truth (1 cm, 0.5 deg).
// Private parameters: ~num_trailers (int), ~observe (simulated s, default 8).
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>

namespace {

struct Stamps {
  int count = 0;
  double first = 0, last = 0;
  void add(const ros::Time& t) {
    if (count == 0) first = t.toSec();
    last = t.toSec();
    ++count;
  }
  double rate() const { return count > 1 ? (count - 1) / (last - first) : 0.0; }
};

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

class SimulatorRos : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    pnh.param("num_trailers", num_trailers_, 2);
    pnh.param("observe", observe_, 8.0);
  }
  int num_trailers_ = 2;
  double observe_ = 8.0;
};

TEST_F(SimulatorRos, TopicsRatesTfTreeAndTrailerPosesFromHitchAngles) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::Time::isSimTime()) << "/use_sim_time must be true";
  std::mutex m;
  std::map<std::string, Stamps> st;
  std::map<double, nav_msgs::Odometry> gt_base;
  std::vector<std::map<double, nav_msgs::Odometry>> gt_trailer(num_trailers_);
  bool hitch_names_ok = true, scan_ok = true;
  int markers = 0;
  auto rec = [&](const std::string& k, const ros::Time& t) {
    std::lock_guard<std::mutex> l(m);
    st[k].add(t);
  };
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe<nav_msgs::Odometry>(
      "odom", 1000, [&](const nav_msgs::Odometry::ConstPtr& o) { rec("odom", o->header.stamp); }));
  subs.push_back(nh.subscribe<sensor_msgs::JointState>(
      "hitch_angles", 1000, [&](const sensor_msgs::JointState::ConstPtr& j) {
        rec("hitch", j->header.stamp);
        std::lock_guard<std::mutex> l(m);
        if (j->name.size() != static_cast<std::size_t>(num_trailers_)) hitch_names_ok = false;
        for (int i = 0; i < static_cast<int>(j->name.size()); ++i)
          if (j->name[i] != "hitch_" + std::to_string(i + 1)) hitch_names_ok = false;
      }));
  subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(
      "scan", 1000, [&](const sensor_msgs::LaserScan::ConstPtr& s) {
        rec("scan", s->header.stamp);
        std::lock_guard<std::mutex> l(m);
        if (s->header.frame_id != "laser" || s->ranges.size() != 361) scan_ok = false;
      }));
  subs.push_back(nh.subscribe<rosgraph_msgs::Clock>(
      "clock", 10000, [&](const rosgraph_msgs::Clock::ConstPtr& c) { rec("clock", c->clock); }));
  subs.push_back(nh.subscribe<visualization_msgs::MarkerArray>(
      "world_markers", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& a) {
        std::lock_guard<std::mutex> l(m);
        markers = static_cast<int>(a->markers.size());
      }));
  subs.push_back(nh.subscribe<nav_msgs::Odometry>("ground_truth/base_link", 1000,
                                                  [&](const nav_msgs::Odometry::ConstPtr& o) {
                                                    rec("gt", o->header.stamp);
                                                    std::lock_guard<std::mutex> l(m);
                                                    gt_base[o->header.stamp.toSec()] = *o;
                                                  }));
  for (int i = 0; i < num_trailers_; ++i)
    subs.push_back(nh.subscribe<nav_msgs::Odometry>("ground_truth/trailer_" + std::to_string(i + 1),
                                                    1000,
                                                    [&, i](const nav_msgs::Odometry::ConstPtr& o) {
                                                      std::lock_guard<std::mutex> l(m);
                                                      gt_trailer[i][o->header.stamp.toSec()] = *o;
                                                    }));
  for (const char* cam : {"front_camera/image_raw", "rear_camera/image_raw"}) {
    const std::string k = cam;
    subs.push_back(
        nh.subscribe<sensor_msgs::Image>(k, 100, [&, k](const sensor_msgs::Image::ConstPtr& im) {
          rec(k, im->header.stamp);
          std::lock_guard<std::mutex> l(m);
          if (im->width != 640 || im->height != 480 || im->encoding != "bgr8") scan_ok = false;
        }));
  }
  // Stamps at which robot_state_publisher really published the hitch transforms: it subscribes to
  // /hitch_angles with a queue of 1 and may skip messages on a loaded machine, and TF would then
  // interpolate between samples. The comparison is made at the published stamps only.
  std::set<double> rsp_stamps;
  subs.push_back(
      nh.subscribe<tf2_msgs::TFMessage>("tf", 1000, [&](const tf2_msgs::TFMessage::ConstPtr& msg) {
        std::lock_guard<std::mutex> l(m);
        for (const auto& t : msg->transforms)
          if (t.child_frame_id == "hitch_1_link") rsp_stamps.insert(t.header.stamp.toSec());
      }));
  tf2_ros::Buffer buffer(ros::Duration(30.0));
  tf2_ros::TransformListener listener(buffer);
  ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);

  ros::AsyncSpinner spinner(2);
  spinner.start();
  // wait for the clock
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::Time::now().isZero() && ros::WallTime::now() < deadline)
    ros::WallDuration(0.01).sleep();
  ASSERT_FALSE(ros::Time::now().isZero()) << "no /clock";
  // drive forwards in a gentle S (the ADAS would send /cmd_vel at 100 Hz)
  const ros::Time t0 = ros::Time::now();
  ros::Timer timer = nh.createTimer(ros::Duration(0.01), [&](const ros::TimerEvent&) {
    geometry_msgs::Twist t;
    const double s = (ros::Time::now() - t0).toSec();
    t.linear.x = -0.3;  // reverse: pushing the trailers into the lane
    t.angular.z = 0.15 * std::sin(0.5 * s);
    cmd.publish(t);
  });
  while ((ros::Time::now() - t0).toSec() < observe_ &&
         ros::WallTime::now() < deadline + ros::WallDuration(60))
    ros::WallDuration(0.01).sleep();
  timer.stop();
  ASSERT_GE((ros::Time::now() - t0).toSec(), observe_) << "simulated time did not advance enough";

  // Snapshot under the lock, then release it: the spinner threads (which also serve TF and /clock)
  // must keep running during the TF checks below.
  std::unique_lock<std::mutex> l(m);
  const auto stc = st;
  const auto gt_base_c = gt_base;
  const auto gt_trailer_c = gt_trailer;
  const bool hitch_names_ok_c = hitch_names_ok, scan_ok_c = scan_ok;
  const int markers_c = markers;
  const auto rsp_stamps_c = rsp_stamps;
  l.unlock();
  auto rate = [&](const std::string& k) { return stc.count(k) ? stc.at(k).rate() : 0.0; };
  auto count = [&](const std::string& k) { return stc.count(k) ? stc.at(k).count : 0; };
  // rates from the stamps (simulated time; independent of the machine's load)
  EXPECT_NEAR(rate("odom"), 1.0 / 0.03, 1.0);
  EXPECT_NEAR(rate("hitch"), 100.0, 2.0);
  EXPECT_NEAR(rate("scan"), 37.5, 1.5);
  EXPECT_NEAR(rate("gt"), 100.0, 2.0);
  // 1 kHz /clock: a subscriber on a loaded machine drops some from its queue, never receives
  // more; 300 Hz still rules out a 100 Hz clock.
  EXPECT_GT(rate("clock"), 300.0);
  EXPECT_LT(rate("clock"), 1001.0);
  EXPECT_GT(count("odom"), 0.9 * observe_ / 0.03);
  EXPECT_TRUE(hitch_names_ok_c);
  EXPECT_TRUE(scan_ok_c);
  EXPECT_GT(markers_c, 40);
  for (const char* cam : {"front_camera/image_raw", "rear_camera/image_raw"}) {
    EXPECT_GT(count(cam), 5) << cam;
    if (count(cam) > 5) {
      EXPECT_NEAR(rate(cam), 12.0, 1.5) << cam;
    }
  }

  // TF tree complete: every frame of docs/architecture.md reaches `world`
  std::vector<std::string> frames = {"map",
                                     "odom",
                                     "base_link",
                                     "laser",
                                     "front_camera_link",
                                     "front_camera_optical",
                                     "rear_camera_link",
                                     "rear_camera_optical"};
  for (int i = 1; i <= num_trailers_; ++i) {
    frames.push_back("hitch_" + std::to_string(i) + "_link");
    frames.push_back("trailer_" + std::to_string(i));
  }
  for (const auto& f : frames)
    EXPECT_TRUE(buffer.canTransform("world", f, ros::Time(0), ros::Duration(2.0))) << f;

  // trailer poses from TF (robot_state_publisher + /hitch_angles) vs ground truth, relative to
  // the tractor: base_link -> trailer_i
  int compared = 0;
  double worst_pos = 0, worst_yaw = 0;
  for (const auto& kv : gt_base_c) {
    const double t = kv.first;
    if (t < t0.toSec() + 1.0 || !rsp_stamps_c.count(t)) continue;
    const auto& b = kv.second.pose.pose;
    const double bth = yawOf(b.orientation);
    for (int i = 0; i < num_trailers_; ++i) {
      auto it = gt_trailer_c[i].find(t);
      if (it == gt_trailer_c[i].end()) continue;
      geometry_msgs::TransformStamped tf;
      try {
        tf = buffer.lookupTransform("base_link", "trailer_" + std::to_string(i + 1), ros::Time(t));
      } catch (const tf2::TransformException&) {
        continue;
      }
      const auto& q = it->second.pose.pose;
      const double dx = q.position.x - b.position.x, dy = q.position.y - b.position.y;
      const double rx = std::cos(bth) * dx + std::sin(bth) * dy;
      const double ry = -std::sin(bth) * dx + std::cos(bth) * dy;
      const double rth = std::remainder(yawOf(q.orientation) - bth, 2 * M_PI);
      const double ep =
          std::hypot(tf.transform.translation.x - rx, tf.transform.translation.y - ry);
      const double ey = std::abs(std::remainder(yawOf(tf.transform.rotation) - rth, 2 * M_PI));
      worst_pos = std::max(worst_pos, ep);
      worst_yaw = std::max(worst_yaw, ey);
      ++compared;
    }
  }
  EXPECT_GT(compared, 30);  // robot_state_publisher drops joint states under load (62-78 seen)
  EXPECT_LT(worst_pos, 0.01);
  EXPECT_LT(worst_yaw, 0.5 * M_PI / 180.0);
  std::cout << "[tf vs ground truth] " << compared << " poses (robot_state_publisher published "
            << rsp_stamps_c.size() << " of " << count("hitch") << " hitch messages), worst "
            << worst_pos * 1000 << " mm, " << worst_yaw * 180 / M_PI << " deg\n";

  // PTZ: a valid command moves the head (TF of the pan and tilt joints) and zooms (CameraInfo);
  // a command outside the limits is refused, not clamped.
  double fx = 0.0;
  std::mutex im;
  ros::Subscriber info_sub = nh.subscribe<sensor_msgs::CameraInfo>(
      "front_camera/camera_info", 10, [&](const sensor_msgs::CameraInfo::ConstPtr& c) {
        std::lock_guard<std::mutex> l(im);
        fx = c->K[0];
      });
  ros::Publisher ptz = nh.advertise<geometry_msgs::Vector3>("front_camera/ptz_cmd", 1, true);
  auto wait_sim = [&](double s) {
    const ros::Time t1 = ros::Time::now();
    const ros::WallTime dl = ros::WallTime::now() + ros::WallDuration(20.0);
    while ((ros::Time::now() - t1).toSec() < s && ros::WallTime::now() < dl)
      ros::WallDuration(0.01).sleep();
  };
  wait_sim(1.0);
  double fx1;
  {
    std::lock_guard<std::mutex> l(im);
    fx1 = fx;
  }
  ASSERT_GT(fx1, 0.0);
  geometry_msgs::Vector3 c;
  c.x = 0.5;  // pan [rad]
  c.y = 0.2;  // tilt [rad]
  c.z = 2.0;  // zoom
  ptz.publish(c);
  wait_sim(1.0);
  {
    std::lock_guard<std::mutex> l(im);
    EXPECT_NEAR(fx, 2.0 * fx1, 1e-6 * fx1);
  }
  auto pan = buffer.lookupTransform("front_camera_mount", "front_camera_pan_link", ros::Time(0));
  auto tilt = buffer.lookupTransform("front_camera_pan_link", "front_camera_link", ros::Time(0));
  EXPECT_NEAR(tf2::getYaw(pan.transform.rotation), 0.5, 1e-6);
  double roll, pitch, yaw;
  tf2::Matrix3x3(tf2::Quaternion(tilt.transform.rotation.x, tilt.transform.rotation.y,
                                 tilt.transform.rotation.z, tilt.transform.rotation.w))
      .getRPY(roll, pitch, yaw);
  EXPECT_NEAR(pitch, 0.2, 1e-6);
  c.z = 1000.0;  // beyond the zoom range: refused
  ptz.publish(c);
  wait_sim(1.0);
  {
    std::lock_guard<std::mutex> l(im);
    EXPECT_NEAR(fx, 2.0 * fx1, 1e-6 * fx1);
  }
  spinner.stop();
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_simulator_ros");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
