// offline: runs the laser odometry core over a bag or a CARMEN log as fast as it can.
//   offline --bag IN.bag [--scan /scan --odom /odom] --out-tum OUT.txt [--out-bag OUT.bag]
//           [--params config/laser_odom.yaml]
//   offline --carmen FILE.log [--no-return-range 81.0] [--carmen-fov DEG] --out-tum OUT.txt
//           [--out-bag OUT.bag] [--odom-tum ODOM.txt]
//   both: [--vehicle config/vehicles/X.yaml] (max_speed, max_yaw_rate, max_acceleration from it)
// TUM lines: "t x y z qx qy qz qw" of base_link in map. Progress bar on stderr.
#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "laser_odom/carmen_reader.h"
#include "laser_odom/ros_adapter.h"

namespace {
using laser_odom::Pose2D;

void usage() {
  std::cerr
      << "usage: offline --bag IN.bag [--scan /scan] [--odom /odom] --out-tum OUT.txt\n"
         "               [--out-bag OUT.bag] [--params FILE.yaml] [--odom-tum ODOM.txt]\n"
         "       offline --carmen FILE.log [--no-return-range 81.0] [--carmen-fov DEG]\n"
         "               --out-tum OUT.txt [--out-bag OUT.bag] [--params FILE.yaml]\n"
         "               [--odom-tum ODOM.txt]\n"
         "  --carmen-fov DEG: the field of view of the FLASER readings when the log's PARAM\n"
         "               lines do not give it and the beam count is not CARMEN's 180/181/360/361\n"
         "  --vehicle FILE: the vehicle file (config/vehicles/*.yaml) that gives max_speed,\n"
         "               max_yaw_rate and max_acceleration (instead of the parameters)\n"
         "  --diag FILE:  one line of match diagnostics per scan\n";
}

class Progress {
 public:
  explicit Progress(size_t total) : total_(std::max<size_t>(total, 1)) {}
  void update(size_t done) {
    const int pct = static_cast<int>(100.0 * done / total_);
    if (pct == last_) return;
    last_ = pct;
    const int bars = pct / 2;
    std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(bars, '#').c_str(), pct);
    std::fflush(stderr);
  }
  void finish() { std::fprintf(stderr, "\n"); }

 private:
  size_t total_;
  int last_{-1};
};

void writeTum(std::ostream& os, double t, const Pose2D& p) {
  os << std::fixed << std::setprecision(6) << t << " " << p.x << " " << p.y << " 0 0 0 "
     << std::sin(0.5 * p.theta) << " " << std::cos(0.5 * p.theta) << "\n";
}

struct Outputs {
  /// when the input was open (after rosbag's index and plugins): the time per scan is measured
  /// from here, so that the two paths compare their reading and processing of the data
  std::chrono::steady_clock::time_point opened;
  std::ofstream tum, odom_tum;
  std::unique_ptr<rosbag::Bag> bag;
  std::map<std::string, int> status_counts;
  size_t scans{0};
  std::ofstream diag;  ///< --diag FILE: one line of match diagnostics per scan

  void write(const laser_odom::ScanOutputs& o) {
    ++scans;
    ++status_counts[laser_odom::toString(o.estimate.status)];
    writeTum(tum, o.estimate.stamp, o.estimate.pose);
    if (diag.is_open()) {
      const auto& e = o.estimate;
      diag << std::fixed << std::setprecision(4) << e.stamp << " " << laser_odom::toString(e.status)
           << " points " << e.points << " corr " << e.correspondences << " goodness " << e.goodness
           << " rms " << e.residual_rms << " weakest " << e.weakest_constraints << " keyframe "
           << e.new_keyframe << " sd_xy " << std::sqrt(e.covariance(0, 0) + e.covariance(1, 1))
           << "\n";
    }
    if (odom_tum.is_open()) writeTum(odom_tum, o.estimate.stamp, o.estimate.odom);
    if (o.status_changed)
      std::fprintf(stderr, "\n[laser_odom] t=%.3f %s\n", o.estimate.stamp, o.status.c_str());
    if (!bag) return;
    const ros::Time t = o.odom.header.stamp;
    bag->write("/laser_odom/odom", t, o.odom);
    bag->write("/laser_odom/pose", t, o.pose);
    for (const auto& r : o.recorded) bag->write("/recorded_pose", r.header.stamp, r);
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(o.map_to_odom);
    bag->write("/tf", t, tf);
    if (o.status_changed) {
      std_msgs::String s;
      s.data = o.status;
      bag->write("/laser_odom/status", t, s);
    }
  }
};

int runBag(const std::string& in, const std::string& scan_topic, const std::string& odom_topic,
           const laser_odom::IcpOdometryParams& params, Outputs& out) {
  laser_odom::AdapterParams ap;
  laser_odom::LaserOdomRos lo(params, ap);
  rosbag::Bag bag;
  bag.open(in, rosbag::bagmode::Read);
  out.opened = std::chrono::steady_clock::now();
  // The laser's mounting: static TF base_link -> laser, read up front; /tf too when a scan's
  // frame is not in /tf_static.
  tf2::BufferCore tf(ros::Duration(3600.0));
  auto read_tf = [&](const std::string& topic) {
    rosbag::View tfv(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
    for (const auto& m : tfv) {
      auto msg = m.instantiate<tf2_msgs::TFMessage>();
      if (!msg) continue;
      for (const auto& t : msg->transforms)
        if (t.child_frame_id != ap.base_frame && t.child_frame_id != ap.odom_frame)
          tf.setTransform(t, "bag", true);  // mounting transforms treated as static
    }
  };
  read_tf("/tf_static");
  bool read_dynamic_tf = false;
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{scan_topic, odom_topic}));
  if (view.size() == 0) {
    std::cerr << "offline: no messages on " << scan_topic << " or " << odom_topic << " in " << in
              << "\n";
    return 1;
  }
  Progress progress(view.size());
  size_t done = 0, refused = 0;
  std::map<std::string, mrpt::poses::CPose3D> mounts;
  for (const auto& m : view) {
    progress.update(++done);
    const double receipt = m.getTime().toSec();  // the recorder's receipt
    if (auto odom = m.instantiate<nav_msgs::Odometry>()) {
      if (!lo.addOdom(*odom, receipt).empty()) ++refused;
    } else if (auto scan = m.instantiate<sensor_msgs::LaserScan>()) {
      auto it = mounts.find(scan->header.frame_id);
      if (it == mounts.end()) {
        if (!read_dynamic_tf &&
            !tf.canTransform(ap.base_frame, scan->header.frame_id, ros::Time(0))) {
          read_tf("/tf");
          read_dynamic_tf = true;
        }
        try {
          const auto t = tf.lookupTransform(ap.base_frame, scan->header.frame_id, ros::Time(0));
          it = mounts.emplace(scan->header.frame_id, laser_odom::toCPose3D(t.transform)).first;
        } catch (const tf2::TransformException& e) {
          progress.finish();
          std::cerr << "offline: no transform " << ap.base_frame << " -> " << scan->header.frame_id
                    << " in the bag's /tf_static or /tf: " << e.what() << "\n";
          return 1;
        }
      }
      if (!lo.addScan(*scan, it->second, receipt).empty()) ++refused;
    }
    for (const auto& o : lo.processReady(receipt)) out.write(o);
  }
  for (const auto& o : lo.flush()) out.write(o);
  progress.finish();
  std::cerr << "offline: " << out.scans << " scans processed, " << lo.dropped()
            << " dropped (no odometry), " << refused << " messages refused, " << lo.stamp_glitches()
            << " dropped as clock glitches, " << lo.core().keyframes() << " keyframes\n";
  return 0;
}

int runCarmen(const std::string& in, double no_return, const laser_odom::CarmenOptions& options,
              const laser_odom::IcpOdometryParams& params, Outputs& out) {
  out.opened = std::chrono::steady_clock::now();
  const auto log = laser_odom::readCarmenLog(in, options);
  std::cerr << "offline: " << log.scans.size() << " FLASER scans (" << log.out_of_order
            << " out of time order, by up to " << log.max_backstep << " s: sorted; "
            << log.duplicates << " duplicate stamps dropped); " << log.geometry.beams
            << " readings over " << log.geometry.aperture() * 180.0 / M_PI << " deg from "
            << log.geometry.start_angle * 180.0 / M_PI << " deg (" << log.geometry.source << ")\n";
  laser_odom::AdapterParams ap;
  laser_odom::LaserOdomRos lo(params, ap);  // for the messages and the 270 ms record
  laser_odom::IcpOdometry core(params);
  mrpt::obs::CObservation2DRangeScan obs;
  Progress progress(log.scans.size());
  size_t done = 0;
  for (const auto& s : log.scans) {
    progress.update(++done);
    laser_odom::toObservation(s, log.geometry, log.laser_pose, no_return, obs);
    out.write(lo.makeOutputs(core.process(s.stamp, obs, s.odom)));
  }
  progress.finish();
  std::cerr << "offline: " << out.scans << " scans processed, " << core.keyframes()
            << " keyframes\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> a{
      {"--scan", "/scan"}, {"--odom", "/odom"}, {"--no-return-range", "81.0"}};
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      usage();
      return 0;
    }
    static const std::set<std::string> keys{"--bag",    "--carmen",     "--scan",
                                            "--odom",   "--out-tum",    "--out-bag",
                                            "--params", "--odom-tum",   "--no-return-range",
                                            "--diag",   "--carmen-fov", "--vehicle"};
    if (!keys.count(k) || i + 1 >= argc) {
      std::cerr << "offline: unknown option or missing value: " << k << "\n";
      usage();
      return 2;
    }
    a[k] = argv[++i];
  }
  if ((a.count("--bag") == a.count("--carmen")) || !a.count("--out-tum")) {
    std::cerr << "offline: give exactly one of --bag/--carmen, and --out-tum\n";
    usage();
    return 2;
  }
  try {
    ros::Time::init();
    laser_odom::IcpOdometryParams params;
    if (a.count("--params")) {
      // The file's adapter keys are checked as the node checks them, but not used here (the
      // offline runs keep the adapter's defaults).
      laser_odom::AdapterParams file_adapter;
      laser_odom::loadParamsYaml(a["--params"], params, file_adapter);
    }
    if (a.count("--vehicle")) {
      params.vehicle_file = a["--vehicle"];
      params.vehicle_bounds = laser_odom::applyVehicleFile(params.vehicle_file, params);
      laser_odom::validateOrThrow(params);
    }
    if (!params.vehicle_bounds.empty())
      std::cerr << "offline: from " << params.vehicle_file << ": " << params.vehicle_bounds << "\n";
    laser_odom::CarmenOptions carmen;
    if (a.count("--carmen-fov")) {
      if (!a.count("--carmen")) throw std::runtime_error("--carmen-fov needs --carmen");
      carmen.fov = std::stod(a["--carmen-fov"]) * M_PI / 180.0;
    }
    Outputs out;
    out.tum.open(a["--out-tum"]);
    if (!out.tum) throw std::runtime_error("cannot write " + a["--out-tum"]);
    if (a.count("--odom-tum")) out.odom_tum.open(a["--odom-tum"]);
    if (a.count("--diag")) out.diag.open(a["--diag"]);
    if (a.count("--out-bag")) {
      out.bag = std::make_unique<rosbag::Bag>();
      out.bag->open(a["--out-bag"], rosbag::bagmode::Write);
    }
    const auto t0 = std::chrono::steady_clock::now();
    out.opened = t0;
    int rc = a.count("--bag")
                 ? runBag(a["--bag"], a["--scan"], a["--odom"], params, out)
                 : runCarmen(a["--carmen"], std::stod(a["--no-return-range"]), carmen, params, out);
    const auto t1 = std::chrono::steady_clock::now();
    const double secs = std::chrono::duration<double>(t1 - out.opened).count();
    const double opening = std::chrono::duration<double>(out.opened - t0).count();
    std::cerr << "offline: " << secs << " s wall after " << opening << " s opening the input ("
              << (out.scans ? 1e3 * secs / out.scans : 0.0) << " ms per scan); status counts:";
    for (const auto& kv : out.status_counts) std::cerr << " " << kv.first << "=" << kv.second;
    std::cerr << "\n";
    if (out.bag) out.bag->close();
    return rc;
  } catch (const std::exception& e) {
    std::cerr << "\noffline: " << e.what() << "\n";
    return 1;
  }
}
