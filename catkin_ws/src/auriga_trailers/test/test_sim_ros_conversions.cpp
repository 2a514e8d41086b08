// ROS adapter of the simulator without a roscore: message conversions and world markers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "auriga_trailers/sim_ros/conversions.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;
namespace sr = auriga_trailers::sim_ros;

namespace {
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

TEST(Conversions, WorldToMapIsTheInverseOfTheStartPose) {
  const at::Pose2D start{10.0, -2.0, M_PI};
  const at::Pose2D p = sr::worldToMap(start, {8.0, -2.0, M_PI});  // 2 m ahead of the start
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.0, 1e-12);
  const at::Pose2D q = sr::worldToMap(start, {10.0, -3.0, M_PI / 2});  // 1 m to the start's left
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(q.theta + M_PI / 2, 2 * M_PI), 0.0, 1e-12);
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

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
