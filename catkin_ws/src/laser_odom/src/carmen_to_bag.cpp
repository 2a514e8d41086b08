// carmen_to_bag: a CARMEN log (FLASER lines) written into a bag as a logging robot records it, so
// that it can be replayed with rosbag play, RViz and the live nodelet.
//   carmen_to_bag IN.log OUT.bag [--no-return-range 81.0] [--fov DEG] [--compress none|bz2|lz4]
//                 [--laser-frame laser] [--base-frame base_link] [--odom-frame odom]
// Per FLASER line, stamped with the log's own (logger) time stamp and recorded at that time:
//   /scan  sensor_msgs/LaserScan  frame laser; readings at or above --no-return-range are +inf
//          (REP-117 "no return"), non-positive or non-finite ones NaN; range_max = that range
//   /odom  nav_msgs/Odometry      odom -> base_link, the line's raw odometry (no twist, no
//          covariance: FLASER lines have neither)
//   /tf    odom -> base_link      the same pose (what a robot's base driver broadcasts)
// and once, latched, 0.5 s before the first scan, /tf_static base_link -> laser (PARAM
// robot_frontlaser_*offset, else zero).
// Lines out of time order are written in time order (a bag is played in its time order), lines
// that repeat a stamp are dropped; both are counted, as are the bursts and the longest gaps of
// the stamps. The beam geometry is the CARMEN reader's (carmen_reader.h): from the log's PARAM
// lines, CARMEN's convention for 180/181/360/361 readings, or --fov.
#include <ros/time.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "laser_odom/carmen_reader.h"
#include "laser_odom/ros_adapter.h"

namespace {
void usage() {
  std::cerr << "usage: carmen_to_bag IN.log OUT.bag [--no-return-range 81.0] [--fov DEG]\n"
               "                     [--compress none|bz2|lz4] [--laser-frame laser]\n"
               "                     [--base-frame base_link] [--odom-frame odom]\n"
               "  --fov DEG: the field of view of the FLASER readings, for logs whose PARAM lines\n"
               "             do not give it and whose beam count is not CARMEN's 180/181/360/361\n";
}

geometry_msgs::TransformStamped transform(const ros::Time& t, const std::string& parent,
                                          const std::string& child, const laser_odom::Pose2D& p) {
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = t;
  tf.header.frame_id = parent;
  tf.child_frame_id = child;
  const auto m = laser_odom::toPoseMsg(p);
  tf.transform.translation.x = m.position.x;
  tf.transform.translation.y = m.position.y;
  tf.transform.rotation = m.orientation;
  return tf;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> pos;
  std::map<std::string, std::string> a{{"--no-return-range", "81.0"},
                                       {"--compress", "bz2"},
                                       {"--laser-frame", "laser"},
                                       {"--base-frame", "base_link"},
                                       {"--odom-frame", "odom"}};
  static const std::set<std::string> keys{"--no-return-range", "--fov",        "--compress",
                                          "--laser-frame",     "--base-frame", "--odom-frame"};
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      usage();
      return 0;
    }
    if (k.rfind("--", 0) == 0) {
      if (!keys.count(k) || i + 1 >= argc) {
        std::cerr << "carmen_to_bag: unknown option or missing value: " << k << "\n";
        usage();
        return 2;
      }
      a[k] = argv[++i];
    } else {
      pos.push_back(k);
    }
  }
  if (pos.size() != 2) {
    usage();
    return 2;
  }
  try {
    ros::Time::init();
    laser_odom::CarmenOptions options;
    if (a.count("--fov")) options.fov = std::stod(a["--fov"]) * M_PI / 180.0;
    const double no_return = std::stod(a["--no-return-range"]);
    if (!(no_return > 0.0) || !std::isfinite(no_return))
      throw std::runtime_error("--no-return-range must be a range > 0 m");
    const auto log = laser_odom::readCarmenLog(pos[0], options);
    const auto& g = log.geometry;

    // the stamps as a recorder would see them
    std::vector<double> dt;
    for (size_t i = 1; i < log.scans.size(); ++i)
      dt.push_back(log.scans[i].stamp - log.scans[i - 1].stamp);
    std::vector<double> sorted = dt;
    std::sort(sorted.begin(), sorted.end());
    const size_t bursts =
        static_cast<size_t>(std::count_if(dt.begin(), dt.end(), [](double d) { return d < 0.01; }));

    rosbag::Bag bag;
    bag.open(pos[1], rosbag::bagmode::Write);
    const std::string c = a["--compress"];
    if (c == "bz2")
      bag.setCompression(rosbag::compression::BZ2);
    else if (c == "lz4")
      bag.setCompression(rosbag::compression::LZ4);
    else if (c != "none")
      throw std::runtime_error("--compress must be none, bz2 or lz4, not '" + c + "'");

    const ros::Time t0(log.scans.front().stamp);
    tf2_msgs::TFMessage statics;
    statics.transforms.push_back(
        transform(t0, a["--base-frame"], a["--laser-frame"], log.laser_pose));
    auto latched = boost::make_shared<std::map<std::string, std::string>>();
    (*latched)["latching"] = "1";
    (*latched)["callerid"] = "/carmen_to_bag";
    (*latched)["topic"] = "/tf_static";
    (*latched)["type"] = ros::message_traits::datatype<tf2_msgs::TFMessage>();
    (*latched)["md5sum"] = ros::message_traits::md5sum<tf2_msgs::TFMessage>();
    (*latched)["message_definition"] = ros::message_traits::definition<tf2_msgs::TFMessage>();
    // recorded half a second before the first scan: a player's listeners have it by then
    const ros::Time tf_time = t0.toSec() > 0.5 ? t0 - ros::Duration(0.5) : ros::Time(0, 1);
    bag.write("/tf_static", tf_time, statics, latched);

    size_t written = 0;
    for (const auto& s : log.scans) {
      const ros::Time t(s.stamp);
      nav_msgs::Odometry odom;
      odom.header.stamp = t;
      odom.header.frame_id = a["--odom-frame"];
      odom.child_frame_id = a["--base-frame"];
      odom.pose.pose = laser_odom::toPoseMsg(s.odom);
      bag.write("/odom", t, odom);
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(transform(t, a["--odom-frame"], a["--base-frame"], s.odom));
      bag.write("/tf", t, tf);

      sensor_msgs::LaserScan scan;
      scan.header.stamp = t;
      scan.header.frame_id = a["--laser-frame"];
      scan.angle_min = static_cast<float>(g.start_angle);
      scan.angle_increment = static_cast<float>(g.increment);
      scan.angle_max = static_cast<float>(g.start_angle + g.aperture());
      scan.range_min = 0.0f;
      scan.range_max = static_cast<float>(no_return);
      scan.ranges.resize(s.ranges.size());
      for (size_t i = 0; i < s.ranges.size(); ++i) {
        const float r = s.ranges[i];
        if (!std::isfinite(r) || r <= 0.0f)
          scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
        else if (r >= no_return)
          scan.ranges[i] = std::numeric_limits<float>::infinity();
        else
          scan.ranges[i] = r;
      }
      bag.write("/scan", t, scan);
      ++written;
    }
    bag.close();

    std::cout << std::fixed << std::setprecision(3) << "carmen_to_bag: " << pos[0] << ": "
              << log.scans.size() + static_cast<size_t>(log.duplicates) << " FLASER lines, "
              << log.out_of_order << " out of time order (stamped up to " << log.max_backstep
              << " s before an earlier line): written in time order; " << log.duplicates
              << " repeating a stamp: dropped\n"
              << "carmen_to_bag: " << g.beams << " readings over " << g.aperture() * 180.0 / M_PI
              << " deg from " << g.start_angle * 180.0 / M_PI << " deg (" << g.source
              << "); laser at x=" << log.laser_pose.x << " y=" << log.laser_pose.y
              << " yaw=" << log.laser_pose.theta * 180.0 / M_PI << " deg in " << a["--base-frame"]
              << "\n";
    if (!sorted.empty())
      std::cout << "carmen_to_bag: stamps " << log.scans.front().stamp << " to "
                << log.scans.back().stamp << " s; intervals median " << sorted[sorted.size() / 2]
                << " s, longest " << sorted.back() << " s, " << bursts << " under 10 ms (bursts)\n";
    std::cout << "carmen_to_bag: wrote " << pos[1] << ": /scan " << written << ", /odom " << written
              << ", /tf " << written << ", /tf_static 1 (latched)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "carmen_to_bag: " << e.what() << "\n";
    return 1;
  }
}
