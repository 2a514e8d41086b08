// ROS adapter of the simulator without a roscore: message conversions, world markers, images and
// camera_info, the simulator's world -> map poses, the subscriber bookkeeping of the start wait,
// and the /diagnostics status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auriga_trailers/sim_ros/conversions.h"
#include "auriga_trailers/sim_ros/ros_graph.h"
#include "auriga_trailers/sim_ros/simulator_diagnostics.h"
#include "auriga_trailers/sim_ros/simulator_params.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;
namespace sr = auriga_trailers::sim_ros;

namespace {
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

TEST(Conversions, GroundTruthIsTheWorldPoseSeenFromTheStart) {
  sim::World w;
  w.start = {10.0, -2.0, M_PI};
  const at::Pose2D p = sim::toMap(w, {8.0, -2.0, M_PI});  // 2 m ahead of the start
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.0, 1e-12);
  const at::Pose2D q = sim::toMap(w, {10.0, -3.0, M_PI / 2});  // 1 m to the start's left
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(q.theta + M_PI / 2, 2 * M_PI), 0.0, 1e-12);
  const auto g = sr::toGroundTruth(q, {0.5, 0.0}, 0, ros::Time(1.0));
  EXPECT_NEAR(g.pose.pose.position.y, 1.0, 1e-12);
  EXPECT_NEAR(yawOf(g.pose.pose.orientation), -M_PI / 2, 1e-12);
}

TEST(Conversions, OdometryHitchScanGroundTruth) {
  sim::OdometrySensor::Reading r;
  r.pose = {1.0, 2.0, 0.5};
  r.twist = {0.3, -0.1};
  r.distance = 10.0;
  r.rotation = 1.0;
  const auto o = sr::toOdometry(r, sim::OdometryParams{}, ros::Time(3.0));
  EXPECT_EQ(o.header.frame_id, "odom");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_NEAR(yawOf(o.pose.pose.orientation), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(o.twist.twist.angular.z, -0.1);
  EXPECT_GT(o.twist.covariance[0], 0.0);
  EXPECT_NEAR(o.pose.covariance[0], 0.0001 + 0.25, 1e-12);  // (5 % of 10 m)^2 + (1 cm)^2
  EXPECT_NEAR(o.pose.covariance[35], 0.0001 + 0.01, 1e-12);
  const auto tf = sr::odomTransform(r, ros::Time(3.0));
  EXPECT_EQ(tf.header.frame_id, "odom");
  EXPECT_EQ(tf.child_frame_id, "base_link");

  const auto j = sr::toHitchAngles({0.1, std::nan("")}, ros::Time(1.0));
  ASSERT_EQ(j.name.size(), 2u);
  EXPECT_EQ(j.name[0], "hitch_1");
  EXPECT_EQ(j.name[1], "hitch_2");
  EXPECT_TRUE(std::isnan(j.position[1]));  // a failed sensor stays visible as NaN

  sim::LaserParams lp;
  const sim::Fan fan{-M_PI / 2, M_PI / 360, 361, 80.0};
  std::vector<float> ranges(361, 5.0f);
  ranges[0] = std::numeric_limits<float>::infinity();
  const auto s = sr::toScan(ranges, fan, lp, ros::Time(2.0));
  EXPECT_EQ(s.header.frame_id, "laser");
  EXPECT_NEAR(s.angle_max, M_PI / 2, 1e-6);
  EXPECT_NEAR(s.angle_min + s.angle_increment * 360, s.angle_max, 1e-5);
  EXPECT_TRUE(std::isinf(s.ranges[0]));
  EXPECT_NEAR(s.scan_time, 1.0 / 37.5, 1e-6);

  const auto g = sr::toGroundTruth({1, 2, 0.3}, {0.2, 0.1}, 2, ros::Time(1.0));
  EXPECT_EQ(g.header.frame_id, "map");
  EXPECT_EQ(g.child_frame_id, "trailer_2");

  const auto pan = sr::jointTransform(0.4, true, "a", "b", ros::Time(1.0));
  EXPECT_NEAR(yawOf(pan.transform.rotation), 0.4, 1e-12);
}

TEST(Conversions, WorldMarkersCoverEveryObject) {
  sim::World w;
  w.terrains.push_back({});
  w.terrains[0].name = "soil";
  w.cones.push_back({{1, 2}, 0.15, 0.5});
  w.trees.push_back({{3, 4}, 0.2, 5.0, 1.5});
  w.walls.push_back({{0, 0}, {4, 0}, 2.0, 0.2});
  w.zones.push_back({"z", 0, {{0, 0}, {1, 0}, {1, 1}}});
  const auto a = sr::worldMarkers(w);
  // cone, trunk, crown, wall, zone outline, zone label
  ASSERT_EQ(a.markers.size(), 6u);
  for (const auto& m : a.markers) EXPECT_EQ(m.header.frame_id, "world");
  EXPECT_NEAR(a.markers[3].scale.x, 4.0, 1e-12);  // wall length
  EXPECT_EQ(a.markers[4].points.size(), 4u);      // closed outline
  EXPECT_EQ(a.markers[5].text, "soil");
}

TEST(Conversions, ImageAndCameraInfo) {
  cv::Mat bgr(3, 4, CV_8UC3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(r, c, 200);
  const cv::Mat view = bgr(cv::Rect(1, 0, 2, 3));  // rows not contiguous: copied row by row
  const auto img = sr::toImage(view, ros::Time(2.5), "rear_camera_optical");
  EXPECT_EQ(img->encoding, "bgr8");
  EXPECT_EQ(img->width, 2u);
  EXPECT_EQ(img->height, 3u);
  EXPECT_EQ(img->step, 6u);
  ASSERT_EQ(img->data.size(), 18u);
  EXPECT_EQ(img->data[6 * 2 + 3 + 0], 2);  // row 2, column 1 of the view = column 2: (b, g, r)
  EXPECT_EQ(img->data[6 * 2 + 3 + 1], 2);
  EXPECT_EQ(img->data[6 * 2 + 3 + 2], 200);
  EXPECT_EQ(img->header.frame_id, "rear_camera_optical");
  at::camera::CameraParams cp;
  const auto k = at::camera::intrinsicsFor(cp, 2.0);
  const auto info = sr::toCameraInfo(k, img->header);
  EXPECT_EQ(info->header.stamp, ros::Time(2.5));
  EXPECT_EQ(info->width, 640u);
  EXPECT_DOUBLE_EQ(info->K[0], k.fx);
  EXPECT_DOUBLE_EQ(info->K[2], 319.5);
  EXPECT_DOUBLE_EQ(info->P[5], k.fy);
  EXPECT_DOUBLE_EQ(info->P[10], 1.0);
  EXPECT_EQ(info->D.size(), 5u);
  EXPECT_EQ(info->R[4], 1.0);
}

TEST(Conversions, PathTrailKeepsAPoseEveryTenthOfASecondAndPublishesEverySecond) {
  sr::PathTrail trail;
  int published = 0;
  for (int i = 0; i <= 20000; ++i) {  // 20 s at 1 kHz
    const double t = i * 0.001;
    if (trail.add({t, 0.0, 0.0}, ros::Time(t))) ++published;
  }
  EXPECT_EQ(trail.path().header.frame_id, "map");
  EXPECT_EQ(trail.path().poses.size(), 201u);  // 0, 0.1, ..., 20.0 s
  EXPECT_EQ(published, 21);                    // at 0, 1, ..., 20 s
  EXPECT_NEAR(trail.path().poses[10].pose.position.x, 1.0, 1e-9);
  for (int i = 0; i < 7000; ++i) trail.add({0, 0, 0}, ros::Time(100.0 + 0.1 * i));
  EXPECT_EQ(trail.path().poses.size(), 6000u);  // the last 10 min
}

TEST(RosGraph, OneNodeMustSubscribeToEveryTopicWaitedFor) {
  const std::map<std::string, std::set<std::string>> nodes = {
      {"/scan", {"/record", "/laser_odom"}},
      {"/odom", {"/record", "/laser_odom"}},
      {"/hitch_angles", {"/record", "/robot_state_publisher"}},
      {"/front_camera/image_raw", {"/dashboard"}}};
  EXPECT_EQ(sr::commonSubscribers({"/scan", "/odom", "/hitch_angles"}, nodes),
            (std::set<std::string>{"/record"}));
  EXPECT_TRUE(sr::commonSubscribers({"/scan", "/front_camera/image_raw"}, nodes).empty());
  EXPECT_TRUE(sr::commonSubscribers({"/scan", "/clock"}, nodes).empty());  // nobody on /clock
  EXPECT_TRUE(sr::commonSubscribers({}, nodes).empty());
  EXPECT_EQ(sr::subscriberCounts({"/clock", "/scan"}, nodes),
            "/clock (0 subscribers), /scan (2 subscribers)");
}

/// The value of `key` in a status ("" when absent).
std::string valueOf(const diagnostic_updater::DiagnosticStatusWrapper& s, const std::string& key) {
  for (const auto& kv : s.values)
    if (kv.key == key) return kv.value;
  return "";
}

TEST(Diagnostics, RunningOnScheduleIsOk) {
  sr::SimulatorHealth h;
  h.phase = "running";
  h.sim_time = 12.5;
  h.target_rtf = 1.0;
  h.achieved_rtf = 0.98;
  h.steps = 12500;
  h.published = {{"/scan", 468}, {"/odom", 416}};
  h.subscribers = {{"/scan", 2}};
  diagnostic_updater::DiagnosticStatusWrapper s;
  sr::fillStatus(h, s);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::OK);
  EXPECT_EQ(s.message, "running at x0.98 of real time (target x1.00)");
  EXPECT_EQ(valueOf(s, "simulated time [s]"), "12.500");
  EXPECT_EQ(valueOf(s, "steps"), "12500");
  EXPECT_EQ(valueOf(s, "published /scan"), "468 messages, 2 subscribers");
  EXPECT_EQ(valueOf(s, "published /odom"), "416 messages");
  EXPECT_EQ(valueOf(s, "lockstep"), "off");
  EXPECT_EQ(valueOf(s, "fault injection"), "none");
  EXPECT_NE(valueOf(s, "publisher queues").find("not reported"), std::string::npos);
}

TEST(Diagnostics, BehindScheduleAndLostLockstepTopicsWarn) {
  sr::SimulatorHealth h;
  h.phase = "running";
  h.target_rtf = 2.0;
  h.achieved_rtf = 1.5;
  diagnostic_updater::DiagnosticStatusWrapper s;
  sr::fillStatus(h, s);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(s.message.find("behind schedule"), std::string::npos) << s.message;

  h.target_rtf = 0.0;  // as fast as possible: no schedule to be behind
  h.lockstep_on = true;
  h.lockstep = sim::Lockstep(0.5, 60.0);
  h.lockstep.addChannel("/cmd_vel", 0.03);
  h.lockstep.addChannel("/wheel/controls", 0.03);
  h.lockstep.arrived(0, 1.0);
  h.lockstep.arrived(1, 1.0);
  h.lockstep.gate(1.05, 10.0);
  const auto g = h.lockstep.gate(1.05, 10.6);  // both let go after 0.6 s of wall time
  ASSERT_EQ(g.released.size(), 2u);
  h.lockstep.arrived(0, 1.05);  // /cmd_vel back
  h.faults = {"hitch 2 stuck since 10 s"};
  diagnostic_updater::DiagnosticStatusWrapper t;
  sr::fillStatus(h, t);
  EXPECT_EQ(t.level, diagnostic_msgs::DiagnosticStatus::WARN);
  EXPECT_NE(t.message.find("not waiting for /wheel/controls"), std::string::npos) << t.message;
  EXPECT_EQ(t.message.find("/cmd_vel"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("faults injected"), std::string::npos) << t.message;
  EXPECT_EQ(valueOf(t, "fault injection"), "hitch 2 stuck since 10 s");
  EXPECT_NE(valueOf(t, "lockstep /wheel/controls").find("let go (silent)"), std::string::npos);
  EXPECT_NE(valueOf(t, "lockstep /cmd_vel").find("1 timeouts"), std::string::npos);
  EXPECT_EQ(valueOf(t, "lockstep held [s of wall time]"), "0.600");
}

TEST(SimulatorSetup, RosOverridesAreValidatedWithTheFile) {
  sr::SimulatorRosParams p;
  const std::string cfg = CONFIG_DIR;
  p.vehicle_file = cfg + "/vehicles/auriga_off_on.yaml";
  p.world_file = cfg + "/worlds/lane.yaml";
  p.sim_file = cfg + "/sim/default.yaml";
  p.seed = 7;
  p.duration = 30.0;
  p.start = "lane_end";
  const sr::SimulatorSetup s = sr::loadSimulatorSetup(p);
  EXPECT_EQ(s.params.simulation.seed, 7u);
  EXPECT_DOUBLE_EQ(s.params.simulation.duration, 30.0);
  const at::Pose2D end = sim::laneEndStart(sim::loadWorld(p.world_file), s.vehicle);
  EXPECT_DOUBLE_EQ(s.world.start.x, end.x);
  p.real_time_factor = -1.0;
  try {
    sr::loadSimulatorSetup(p);
    ADD_FAILURE() << "accepted";
  } catch (const at::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'simulation.real_time_factor' = -1"), std::string::npos) << m;
    EXPECT_NE(m.find(p.sim_file + " + ROS"), std::string::npos) << m;
  }
  p.real_time_factor.reset();
  p.start = "nowhere";
  EXPECT_THROW(sr::loadSimulatorSetup(p), at::ConfigError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
