// Writes the synthetic lane-experiment bag (test fixture): /scan (LMS 200, 75 Hz, frame laser,
// REP-117 invalid returns), /odom (drifting, every 30 ms), /tf odom->base_link, /tf_static
// base_link->laser, /ground_truth/base_link (frame map, 100 Hz).
//   make_fixture OUT.bag [duration_s] [seed]
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <iostream>

#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_fixture OUT.bag [duration_s] [seed]\n";
    return 2;
  }
  ros::Time::init();
  synth::LaneMotion motion;
  if (argc > 2) motion.duration = std::stod(argv[2]);
  std::mt19937 rng(argc > 3 ? std::stoul(argv[3]) : 7);
  const double dt = 0.001, t_start = 1000.0;
  const auto samples = synth::simulateMotion(motion, synth::DriftingOdometry(), dt, rng);
  const synth::World world = synth::laneWorld();
  const synth::LaserModel laser;

  rosbag::Bag bag;
  bag.open(argv[1], rosbag::bagmode::Write);
  bag.setCompression(rosbag::compression::BZ2);
  {
    tf2_msgs::TFMessage st;
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time(t_start);
    t.header.frame_id = "base_link";
    t.child_frame_id = "laser";
    t.transform.translation.x = laser.mount.x;
    t.transform.translation.y = laser.mount.y;
    t.transform.translation.z = 0.3;
    t.transform.rotation.w = 1.0;
    st.transforms.push_back(t);
    bag.write("/tf_static", ros::Time(t_start), st);
  }
  const int every_odom = 30, every_gt = 10;  // [ms]
  int scans = 0;
  double next_scan = 0.0;
  for (size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    const ros::Time stamp(t_start + s.t);
    const int ms = static_cast<int>(k);  // dt = 1 ms
    if (ms % every_gt == 0) {
      nav_msgs::Odometry gt;
      gt.header.stamp = stamp;
      gt.header.frame_id = "map";
      gt.child_frame_id = "base_link";
      gt.pose.pose = laser_odom::toPoseMsg(s.truth);
      bag.write("/ground_truth/base_link", stamp, gt);
    }
    if (ms % every_odom == 0) {
      nav_msgs::Odometry od;
      od.header.stamp = stamp;
      od.header.frame_id = "odom";
      od.child_frame_id = "base_link";
      od.pose.pose = laser_odom::toPoseMsg(s.odom);
      bag.write("/odom", stamp, od);
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped t;
      t.header = od.header;
      t.child_frame_id = "base_link";
      t.transform.translation.x = s.odom.x;
      t.transform.translation.y = s.odom.y;
      t.transform.rotation = od.pose.pose.orientation;
      tf.transforms.push_back(t);
      bag.write("/tf", stamp, tf);
    }
    if (s.t + 1e-9 >= next_scan) {
      next_scan += 1.0 / 75.0;
      sensor_msgs::LaserScan sc;
      sc.header.stamp = stamp;
      sc.header.frame_id = "laser";
      sc.angle_min = static_cast<float>(-0.5 * laser.fov);
      sc.angle_max = static_cast<float>(0.5 * laser.fov);
      sc.angle_increment = static_cast<float>(laser.fov / (laser.beams - 1));
      sc.scan_time = 1.0f / 75.0f;
      sc.range_min = static_cast<float>(laser.range_min);
      sc.range_max = static_cast<float>(laser.range_max);
      sc.ranges = synth::simulateRanges(world, s.truth, laser, rng);
      bag.write("/scan", stamp, sc);
      ++scans;
    }
  }
  bag.close();
  std::cerr << "make_fixture: " << scans << " scans, " << samples.size() / every_odom
            << " odometry messages over " << motion.duration << " s -> " << argv[1] << "\n";
  return 0;
}
