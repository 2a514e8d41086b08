// Rostest (sensor_outages.test): laser_odom with auriga_trailers' simulator on the lane world,
// simulated time, the tractor driving a right-hand arc (v, w constant, from here on /cmd_vel),
// the laser silent for 3 s and later odometry silent for 3 s (faults.outages of ~sim_file).
// Measures and asserts, per outage: the time until laser_odom says so (ODOM_ONLY / ICP_ONLY,
// receipt time of /laser_odom/status minus the outage's start), the time until it says the
// sensor is back, the largest gap of /laser_odom/odom (stamps, and receipt times during the
// outage), of its map -> odom TF, and the position error against /ground_truth/base_link
// before, during and after the outage; /recorded_pose stays on its 270 ms grid.
//
// Private parameters: sim_file (the simulator's YAML, for the outages), v [m/s], w [rad/s],
// drive_start [s], end_time [s] (simulated), max_detect_margin [s] (over the timeout),
// max_back [s], max_gap [s], max_error_before, max_error_during_scan, max_error_during_odom,
// max_error_after [m]; laser_odom's scan_timeout and odom_timeout from /laser_odom/.
#include <auriga_common/ros_geometry.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "laser_odom/pose2d.h"

namespace {
using laser_odom::Pose2D;

Pose2D toPose(const geometry_msgs::Pose& p) { return auriga_common::fromPoseMsg(p); }

struct Outage {
  double start{-1.0}, duration{0.0};  ///< [s] simulated time
  double end() const { return start + duration; }
};

struct Data {
  std::mutex m;
  std::map<double, Pose2D> truth;                      ///< /ground_truth/base_link by stamp
  std::map<double, Pose2D> odom;                       ///< /odom by stamp
  std::vector<std::pair<double, Pose2D>> est;          ///< /laser_odom/odom (stamp, pose)
  std::vector<double> est_received;                    ///< its receipt times (ROS time)
  std::vector<double> map_odom;                        ///< stamps of TF map -> odom
  std::vector<double> recorded;                        ///< stamps of /recorded_pose
  std::vector<std::pair<double, std::string>> status;  ///< (receipt time, status)
};

struct Config {
  Outage scan, odom;
  double v{0.5}, w{-0.08}, drive_start{1.0}, end_time{21.0};
  double scan_timeout{0.5}, odom_timeout{0.5};
  double max_detect_margin{0.15}, max_back{0.2}, max_gap{0.2};
  double max_error_before{0.03}, max_error_during_scan{0.1}, max_error_during_odom{0.05};
  double max_error_after{0.05};
};

Data data;
Config cfg;
std::string setup_error;

bool truthAt(double t, Pose2D& out) {
  auto hi = data.truth.lower_bound(t);
  if (hi == data.truth.end() || hi == data.truth.begin()) return false;
  auto lo = std::prev(hi);
  if (hi->first - lo->first > 0.05) return false;
  out = laser_odom::interpolate(lo->second, hi->second, (t - lo->first) / (hi->first - lo->first));
  return true;
}

/// Largest position error [m] of laser_odom's poses stamped in [t0, t1] (-1: none there).
double maxError(double t0, double t1, int* n = nullptr) {
  double worst = -1.0;
  int count = 0;
  for (const auto& [t, p] : data.est) {
    Pose2D g;
    if (t < t0 || t > t1 || !truthAt(t, g)) continue;
    worst = std::max(worst, std::hypot(p.x - g.x, p.y - g.y));
    ++count;
  }
  if (n) *n = count;
  return worst;
}

/// Largest step between consecutive values of `v` that starts in [t0, t1].
double maxStep(const std::vector<double>& v, double t0, double t1) {
  double g = 0.0;
  for (size_t i = 1; i < v.size(); ++i)
    if (v[i - 1] >= t0 && v[i - 1] <= t1) g = std::max(g, v[i] - v[i - 1]);
  return g;
}

/// Stamps of laser_odom's poses.
std::vector<double> estStamps() {
  std::vector<double> s;
  for (const auto& e : data.est) s.push_back(e.first);
  return s;
}

/// Receipt time of the first status starting with `prefix` received at or after `from` (-1).
double statusTime(const std::string& prefix, double from, std::string* text = nullptr) {
  for (const auto& [t, s] : data.status)
    if (t >= from && s.rfind(prefix, 0) == 0) {
      if (text) *text = s;
      return t;
    }
  return -1.0;
}

/// Position error of odometry alone over [t0, t1], started from the true pose at t0.
double odometryDrift(double t0, double t1) {
  auto a = data.odom.lower_bound(t0), b = data.odom.lower_bound(t1);
  Pose2D g0, g1;
  if (a == data.odom.end() || b == data.odom.end() || !truthAt(a->first, g0) ||
      !truthAt(b->first, g1))
    return -1.0;
  const Pose2D p = compose(g0, laser_odom::between(a->second, b->second));
  return std::hypot(p.x - g1.x, p.y - g1.y);
}

std::string statusLog() {
  std::ostringstream os;
  for (const auto& [t, s] : data.status)
    os << "  " << std::fixed << std::setprecision(3) << t << " " << s << "\n";
  return os.str();
}

/// Reads the outages from the simulator's file: the first scan and the first odom outage.
void readOutages(const std::string& path) {
  const YAML::Node outages = YAML::LoadFile(path)["faults"]["outages"];
  for (const auto& o : outages) {
    Outage x{o["start"].as<double>(), o["duration"].as<double>()};
    const std::string sensor = o["sensor"].as<std::string>();
    if (sensor == "scan" && cfg.scan.start < 0) cfg.scan = x;
    if (sensor == "odom" && cfg.odom.start < 0) cfg.odom = x;
  }
}

/// Drives the simulator and records everything until `end_time` (simulated).
void collect() {
  ros::NodeHandle nh, pnh("~");
  std::string sim_file;
  if (!pnh.getParam("sim_file", sim_file)) {
    setup_error = "~sim_file not set";
    return;
  }
  try {
    readOutages(sim_file);
  } catch (const std::exception& e) {
    setup_error = "cannot read the outages of " + sim_file + ": " + e.what();
    return;
  }
  for (const auto& [k, v] : std::vector<std::pair<const char*, double*>>{
           {"v", &cfg.v},
           {"w", &cfg.w},
           {"drive_start", &cfg.drive_start},
           {"end_time", &cfg.end_time},
           {"max_detect_margin", &cfg.max_detect_margin},
           {"max_back", &cfg.max_back},
           {"max_gap", &cfg.max_gap},
           {"max_error_before", &cfg.max_error_before},
           {"max_error_during_scan", &cfg.max_error_during_scan},
           {"max_error_during_odom", &cfg.max_error_during_odom},
           {"max_error_after", &cfg.max_error_after}})
    pnh.getParam(k, *v);
  // laser_odom's own (config/laser_odom.yaml, loaded by laser_odom.launch)
  nh.getParam("/laser_odom/scan_timeout", cfg.scan_timeout);
  nh.getParam("/laser_odom/odom_timeout", cfg.odom_timeout);
  auto now = [] { return ros::Time::now().toSec(); };
  auto s1 = nh.subscribe<nav_msgs::Odometry>(
      "/ground_truth/base_link", 1000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> l(data.m);
        data.truth[m->header.stamp.toSec()] = toPose(m->pose.pose);
      });
  auto s2 =
      nh.subscribe<nav_msgs::Odometry>("/odom", 1000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> l(data.m);
        data.odom[m->header.stamp.toSec()] = toPose(m->pose.pose);
      });
  auto s3 = nh.subscribe<nav_msgs::Odometry>(
      "/laser_odom/odom", 1000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> l(data.m);
        data.est.emplace_back(m->header.stamp.toSec(), toPose(m->pose.pose));
        data.est_received.push_back(now());
      });
  auto s4 = nh.subscribe<std_msgs::String>("/laser_odom/status", 100,
                                           [&](const std_msgs::String::ConstPtr& m) {
                                             std::lock_guard<std::mutex> l(data.m);
                                             data.status.emplace_back(now(), m->data);
                                           });
  auto s5 = nh.subscribe<geometry_msgs::PoseStamped>(
      "/recorded_pose", 1000, [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> l(data.m);
        data.recorded.push_back(m->header.stamp.toSec());
      });
  auto s6 =
      nh.subscribe<tf2_msgs::TFMessage>("/tf", 1000, [&](const tf2_msgs::TFMessage::ConstPtr& m) {
        std::lock_guard<std::mutex> l(data.m);
        for (const auto& t : m->transforms)
          if (t.header.frame_id == "map" && t.child_frame_id == "odom")
            data.map_odom.push_back(t.header.stamp.toSec());
      });
  auto cmd = nh.advertise<geometry_msgs::Twist>("/cmd_vel", 10);
  // the command, every 50 ms of simulated time (the simulator's lockstep waits for it)
  auto timer = nh.createTimer(ros::Duration(0.05), [&](const ros::TimerEvent&) {
    geometry_msgs::Twist c;
    if (now() >= cfg.drive_start) {
      c.linear.x = cfg.v;
      c.angular.z = cfg.w;
    }
    cmd.publish(c);
  });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(70.0);
  while (ros::ok() && ros::WallTime::now() < give_up && now() < cfg.end_time)
    ros::WallDuration(0.05).sleep();
  spinner.stop();
  timer.stop();
  if (now() < cfg.end_time) {
    std::ostringstream os;
    os << "the simulation reached only t = " << now() << " s of " << cfg.end_time
       << " s in 70 s of wall time";
    setup_error = os.str();
  }
}
}  // namespace

TEST(SensorOutages, Setup) {
  ASSERT_EQ(setup_error, "");
  ASSERT_GT(cfg.scan.start, cfg.drive_start + 2.0) << "no scan outage in the sim file";
  ASSERT_GT(cfg.odom.start, cfg.scan.end() + 3.0) << "no odom outage after the scan outage";
  ASSERT_GT(data.est.size(), 500u) << "laser_odom published too little";
  ASSERT_GT(data.truth.size(), 1000u);
  // the vehicle was moving when the laser went silent
  Pose2D a, b;
  ASSERT_TRUE(truthAt(cfg.scan.start - 1.0, a) && truthAt(cfg.scan.start, b));
  EXPECT_GT(std::hypot(b.x - a.x, b.y - a.y), 0.3);
}

namespace {
/// What one outage did to laser_odom's output (receipt times for the statuses).
struct OutageFigures {
  std::string warn, back;  ///< the statuses that said so
  double detect{0}, resumed{0};
  double gap_stamps{0};    ///< largest gap of /laser_odom/odom's stamps around the outage
  double silent{0};        ///< largest gap of its receipt times until the warning
  double gap_received{0};  ///< ... from the warning to the end of the outage
  double gap_tf{0};        ///< largest gap of map -> odom from the warning to the end
  double before{0}, during{0}, after{0};  ///< largest position errors [m]
  int n_during{0};
};

/// Measures `o`: the warning starting with `warn_prefix`, the end with `back_prefix`, errors
/// after it up to `after_until`; fails (returns false) when a status is missing.
bool measure(const Outage& o, const std::string& warn_prefix, const std::string& back_prefix,
             double after_until, OutageFigures& f) {
  const double t_warn = statusTime(warn_prefix, o.start, &f.warn);
  const double t_back = statusTime(back_prefix, o.start, &f.back);
  EXPECT_GT(t_warn, 0.0) << "no " << warn_prefix << " status after the outage began:\n"
                         << statusLog();
  EXPECT_GT(t_back, 0.0) << "no '" << back_prefix << "' status:\n" << statusLog();
  if (t_warn < 0 || t_back < 0) return false;
  f.detect = t_warn - o.start;
  f.resumed = t_back - o.end();
  f.gap_stamps = maxStep(estStamps(), o.start - 1.0, o.end() + 1.0);
  f.silent = maxStep(data.est_received, o.start - 1.0, t_warn);
  f.gap_received = maxStep(data.est_received, t_warn + 1e-3, o.end());
  f.gap_tf = maxStep(data.map_odom, t_warn + 1e-3, o.end());
  f.before = maxError(o.start - 2.0, o.start);
  f.during = maxError(o.start, o.end(), &f.n_during);
  f.after = maxError(o.end() + 0.5, after_until);
  return true;
}

/// The assertions both outages share; `timeout` is the one that finds it, `min_poses` the
/// poses expected during it (from the sensor still running), `max_during` its error bound.
void expectCommon(const OutageFigures& f, double timeout, int min_poses, double max_during) {
  for (const auto& [k, v] : {std::pair<const char*, double>{"detect_s", f.detect},
                             {"back_s", f.resumed},
                             {"gap_stamps_s", f.gap_stamps},
                             {"gap_received_s", f.gap_received},
                             {"error_during_m", f.during},
                             {"error_after_m", f.after}})
    ::testing::Test::RecordProperty(k, std::to_string(v));  // into the JUnit file
  EXPECT_GE(f.detect, timeout - 0.05);
  EXPECT_LE(f.detect, timeout + cfg.max_detect_margin);
  EXPECT_LE(f.resumed, cfg.max_back);
  EXPECT_GT(f.n_during, min_poses);
  EXPECT_LE(f.gap_stamps, cfg.max_gap);
  EXPECT_LE(f.gap_received, cfg.max_gap);
  EXPECT_LE(f.gap_tf, cfg.max_gap);
  EXPECT_LE(f.before, cfg.max_error_before);
  EXPECT_LE(f.during, max_during);
  EXPECT_LE(f.silent, timeout + cfg.max_detect_margin);
  EXPECT_LE(f.after, cfg.max_error_after);
}

std::ostream& operator<<(std::ostream& os, const OutageFigures& f) {
  return os << "'" << f.warn << "' after " << f.detect << " s; '" << f.back << "' " << f.resumed
            << " s after its end; " << f.n_during
            << " poses during it; largest gap of /laser_odom/odom " << f.gap_stamps
            << " s (stamps), received: " << f.silent << " s until the warning, then "
            << f.gap_received << " s; of map->odom " << f.gap_tf << " s; position error before "
            << f.before << " m, during " << f.during << " m, after " << f.after << " m";
}
}  // namespace

TEST(SensorOutages, ScanOutage) {
  // receipt times: silent until the warning (scan_timeout), then published all through it
  OutageFigures f;
  ASSERT_TRUE(measure(cfg.scan, "ODOM_ONLY", "OK: scans back after", cfg.odom.start, f));
  const double at_end = maxError(cfg.scan.end() - 0.1, cfg.scan.end());
  const double drift = odometryDrift(cfg.scan.start, cfg.scan.end());
  std::cout << std::fixed << std::setprecision(3) << "[outages] scan outage " << cfg.scan.duration
            << " s at t=" << cfg.scan.start << ": " << f << " (at its end " << at_end
            << " m; odometry alone from the true pose: " << drift << " m)" << std::endl;
  RecordProperty("odometry_drift_m", std::to_string(drift));
  expectCommon(f, cfg.scan_timeout, static_cast<int>(20.0 * cfg.scan.duration),
               cfg.max_error_during_scan);  // /odom at 33 Hz
  EXPECT_LE(f.during, drift + 0.02) << "dead reckoning worse than odometry alone";
}

TEST(SensorOutages, OdomOutage) {
  // receipt times: the scans wait for odometry until the warning, then are matched as they come
  OutageFigures f;
  ASSERT_TRUE(measure(cfg.odom, "ICP_ONLY", "OK: odometry back after", cfg.end_time, f));
  std::cout << std::fixed << std::setprecision(3) << "[outages] odom outage " << cfg.odom.duration
            << " s at t=" << cfg.odom.start << ": " << f << std::endl;
  expectCommon(f, cfg.odom_timeout, static_cast<int>(25.0 * cfg.odom.duration),
               cfg.max_error_during_odom);  // /scan at 37.5 Hz
}

TEST(SensorOutages, RecordKeepsItsGridAndNothingElseWentWrong) {
  ASSERT_GT(data.recorded.size(), static_cast<size_t>((cfg.end_time - 2.0) / 0.27));
  for (size_t i = 1; i < data.recorded.size(); ++i)
    EXPECT_NEAR(data.recorded[i] - data.recorded[i - 1], 0.27, 1e-6) << i;
  // no state but the faults' and the normal ones
  for (const auto& [t, s] : data.status) {
    const std::string state = s.substr(0, s.find(':'));
    EXPECT_TRUE(state == "WAITING" || state == "INITIALISED" || state == "OK" ||
                state == "DEGENERATE" || state == "ODOM_ONLY" || state == "ICP_ONLY")
        << t << " " << s;
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensor_outages");
  collect();
  std::lock_guard<std::mutex> l(data.m);
  return RUN_ALL_TESTS();
}
