// rostest: the Dashboard nodelet survives missing camera frames (shows NO SIGNAL) and a camera that
// comes back. This node owns simulated time: it publishes /clock, adas/state and the rear camera.
#include <adas_haptics/AdasState.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cmath>

namespace {
struct Probe {
  bool have = false;
  double stamp = -1;
  int b = 0, g = 0, r = 0;
};
}  // namespace

TEST(DashboardCameras, NoSignalWhileMissingAndBackWhenTheCameraReturns) {
  ros::NodeHandle nh;
  auto clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  auto state_pub = nh.advertise<adas_haptics::AdasState>("adas/state", 10);
  auto image_pub = nh.advertise<sensor_msgs::Image>("rear_camera/image_raw", 2);
  auto info_pub = nh.advertise<sensor_msgs::CameraInfo>("rear_camera/camera_info", 2);
  Probe probe;
  int width = 0, height = 0;
  auto sub = nh.subscribe<sensor_msgs::Image>(
      "dashboard/image", 5, [&](const sensor_msgs::Image::ConstPtr& m) {
        if (m->encoding != "bgr8") return;
        width = static_cast<int>(m->width);
        height = static_cast<int>(m->height);
        const int x = width / 2, y = height / 4;  // in the camera panel, above any NO SIGNAL text
        const std::uint8_t* p = &m->data[y * m->step + 3 * x];
        probe = Probe{true, m->header.stamp.toSec(), p[0], p[1], p[2]};
      });
  sensor_msgs::Image img;
  img.header.frame_id = "rear_camera_optical";
  img.width = 320;
  img.height = 240;
  img.encoding = "bgr8";
  img.step = 3 * img.width;
  img.data.assign(img.step * img.height, 0);
  for (std::size_t i = 1; i < img.data.size(); i += 3) img.data[i] = 255;  // green
  sensor_msgs::CameraInfo info;
  info.header.frame_id = img.header.frame_id;
  info.width = img.width;
  info.height = img.height;
  info.K = {200, 0, 159.5, 0, 200, 119.5, 0, 0, 1};

  double t = 1.0;  // [s] simulated
  auto run = [&](double until, bool camera) {
    int step = 0;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(15);
    while (ros::ok() && t < until && ros::WallTime::now() < deadline) {
      t += 0.01;
      rosgraph_msgs::Clock c;
      c.clock.fromSec(t);
      clock_pub.publish(c);
      adas_haptics::AdasState s;
      s.header.stamp = c.clock;
      s.direction = -1;
      s.leading_unit = "sprayer";
      s.wheel_limit = 1.0;
      s.g_m = 0.4;
      s.hitch_angles = {0.1, -0.1};
      s.hitch_limits = {0.8, 0.8};
      s.hitch_margins = {0.7, 0.7};
      state_pub.publish(s);
      if (camera && ++step % 10 == 0) {  // 10 Hz
        img.header.stamp = info.header.stamp = c.clock;
        image_pub.publish(img);
        info_pub.publish(info);
      }
      ros::WallDuration(0.003).sleep();
      ros::spinOnce();
    }
  };
  // Wait for the dashboard to connect.
  const ros::WallTime connect = ros::WallTime::now() + ros::WallDuration(20);
  while (ros::ok() && (sub.getNumPublishers() == 0 || image_pub.getNumSubscribers() == 0) &&
         ros::WallTime::now() < connect) {
    run(t + 0.05, false);
  }
  ASSERT_GT(image_pub.getNumSubscribers(), 0u) << "the dashboard did not subscribe to the camera";
  auto isGreen = [&] { return probe.g > 200 && probe.b < 40 && probe.r < 40; };
  auto isNoSignal = [&] {  // the documented NO SIGNAL panel colour (BGR 60, 45, 45)
    return std::abs(probe.b - 60) <= 2 && std::abs(probe.g - 45) <= 2 &&
           std::abs(probe.r - 45) <= 2;
  };
  // 1. Camera running: its image is in the panel.
  run(t + 2.0, true);
  ASSERT_TRUE(probe.have) << "no dashboard image";
  EXPECT_GT(probe.stamp, t - 0.5);
  EXPECT_TRUE(isGreen()) << "panel pixel " << probe.b << "," << probe.g << "," << probe.r;
  // 2. Camera gone for longer than camera_timeout: NO SIGNAL, and the nodelet still publishes.
  run(t + 2.0, false);
  EXPECT_GT(probe.stamp, t - 0.5) << "the dashboard stopped publishing without its camera";
  EXPECT_TRUE(isNoSignal()) << "panel pixel " << probe.b << "," << probe.g << "," << probe.r;
  // 3. Camera back.
  run(t + 2.0, true);
  EXPECT_GT(probe.stamp, t - 0.5);
  EXPECT_TRUE(isGreen()) << "panel pixel " << probe.b << "," << probe.g << "," << probe.r;
  EXPECT_EQ(width, 960);
  EXPECT_EQ(height, 540);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_dashboard_cameras");
  return RUN_ALL_TESTS();
}
