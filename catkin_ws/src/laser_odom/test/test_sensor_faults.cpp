// Sensor faults through the ROS adapter, without a master: the synthetic lane run in
// memory, the laser silent for 3 s (ODOM_ONLY: dead reckoning on the last matched pose) and later
// odometry silent for 3 s (ICP_ONLY: scans matched with a constant-velocity prior). Messages are
// fed in time order as the simulator publishes them: odometry every 30 ms, a scan every 27 ms.
#include <gtest/gtest.h>
#include <tf2/utils.h>

#include <algorithm>
#include <iostream>

#include "adapter_messages.h"
#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

using adapter_messages::makeOdom;
using adapter_messages::makeScan;
using laser_odom::MatchStatus;
using laser_odom::normalized;
using laser_odom::Pose2D;

namespace {
constexpr double kScanOutage = 6.0, kOdomOutage = 12.0, kOutage = 3.0;  // [s]
constexpr double kOdomPeriod = 0.030, kScanPeriod = 0.027;              // [s]

struct FaultRun {
  laser_odom::AdapterParams adapter;
  std::vector<synth::Sample> samples;  ///< every 1 ms
  std::vector<laser_odom::ScanOutputs> outs;
  std::vector<std::pair<double, std::string>> status;  ///< (time fed, status) at each change
  std::vector<std::pair<double, bool>> warn;           ///< (time fed, warn) at each change

  Pose2D truth(double t) const {
    const auto k = static_cast<size_t>(std::llround(t * 1000.0));
    return samples.at(std::min(k, samples.size() - 1)).truth;
  }
  /// Time fed of the first status change starting with `prefix` after `from`, or -1.
  double statusTime(const std::string& prefix, double from) const {
    for (const auto& [t, s] : status)
      if (t >= from && s.rfind(prefix, 0) == 0) return t;
    return -1.0;
  }
  /// Largest position error [m] of the outputs stamped in [t0, t1].
  double maxError(double t0, double t1) const {
    double worst = 0.0;
    for (const auto& o : outs) {
      const double t = o.estimate.stamp;
      if (t < t0 || t > t1) continue;
      const Pose2D g = truth(t);
      worst = std::max(worst, std::hypot(o.estimate.pose.x - g.x, o.estimate.pose.y - g.y));
    }
    return worst;
  }
  /// Largest step [s] between consecutive output stamps.
  double maxGap() const {
    double g = 0.0;
    for (size_t i = 1; i < outs.size(); ++i)
      g = std::max(g, outs[i].estimate.stamp - outs[i - 1].estimate.stamp);
    return g;
  }
};

struct Outages {
  double scan_start, scan_duration, odom_start, odom_duration;  ///< [s]
  double max_correction_sigmas{3.0};                            ///< laser_odom's parameter
  bool scanSilent(double t) const { return t >= scan_start && t < scan_start + scan_duration; }
  bool odomSilent(double t) const { return t >= odom_start && t < odom_start + odom_duration; }
};

/// The lane run (20 s, drifting odometry) with the laser and the odometry silent as `f` says.
FaultRun laneRun(const Outages& f) {
  FaultRun r;
  std::mt19937 rng(11);
  synth::LaneMotion motion;
  r.samples = synth::simulateMotion(motion, synth::DriftingOdometry(), 0.001, rng);
  laser_odom::IcpOdometryParams core;
  core.max_correction_sigmas = f.max_correction_sigmas;
  laser_odom::LaserOdomRos lo(core, r.adapter);
  const synth::World world = synth::laneWorld();
  synth::LaserModel m;
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);
  const int odom_every = static_cast<int>(std::lround(kOdomPeriod * 1000.0));
  const int scan_every = static_cast<int>(std::lround(kScanPeriod * 1000.0));
  auto collect = [&](double t) {
    for (auto& o : lo.processReady()) {
      if (o.status_changed) {
        r.status.emplace_back(t, o.status);
        r.warn.emplace_back(t, o.warn);
      }
      r.outs.push_back(std::move(o));
    }
  };
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    if (k % odom_every == 0 && !f.odomSilent(s.t)) {
      EXPECT_EQ(lo.addOdom(makeOdom(s.t, s.odom)), "");
      collect(s.t);
    }
    if (k % scan_every == 0 && !f.scanSilent(s.t)) {
      const auto ranges = synth::simulateRanges(world, s.truth, m, rng);
      EXPECT_EQ(lo.addScan(makeScan(s.t, ranges, -M_PI / 2, M_PI / 360), mount), "");
      collect(s.t);
    }
  }
  EXPECT_EQ(lo.dropped(), 0);
  return r;
}

/// The laser silent for kOutage from kScanOutage, odometry for kOutage from kOdomOutage.
const FaultRun& laneRunWithOutages() {
  static const FaultRun run = laneRun({kScanOutage, kOutage, kOdomOutage, kOutage});
  return run;
}
}  // namespace

TEST(SensorFaults, OutputsKeepTheirOrderAndTheRecordItsGrid) {
  const FaultRun& r = laneRunWithOutages();
  ASSERT_GT(r.outs.size(), 600u);
  for (size_t i = 1; i < r.outs.size(); ++i)
    ASSERT_GT(r.outs[i].estimate.stamp, r.outs[i - 1].estimate.stamp) << i;
  std::vector<double> rec;
  for (const auto& o : r.outs)
    for (const auto& p : o.recorded) rec.push_back(p.header.stamp.toSec());
  ASSERT_GE(rec.size(), 70u);  // 20 s / 0.27 s
  for (size_t i = 1; i < rec.size(); ++i) EXPECT_NEAR(rec[i] - rec[i - 1], 0.27, 1e-6) << i;
  // the state sequence: nothing but the two faults and their ends
  std::vector<std::string> states;
  for (const auto& [t, s] : r.status) states.push_back(s.substr(0, s.find(':')));
  const std::vector<std::string> expected = {"INITIALISED", "OK",       "ODOM_ONLY",
                                             "OK",          "ICP_ONLY", "OK"};
  std::string all;
  for (const auto& [t, s] : r.status) all += std::to_string(t) + " " + s + "\n";
  EXPECT_EQ(states, expected) << all;
  for (size_t i = 0; i < r.status.size(); ++i)
    EXPECT_EQ(r.warn[i].second, states[i] == "ODOM_ONLY" || states[i] == "ICP_ONLY") << i;
}

TEST(SensorFaults, ScanOutageFallsBackOnOdometryAndResumes) {
  const FaultRun& r = laneRunWithOutages();
  const double t_warn = r.statusTime("ODOM_ONLY: no scan for ", kScanOutage);
  ASSERT_GT(t_warn, 0.0) << "no ODOM_ONLY";
  const double detect = t_warn - kScanOutage;
  // the last scan came at most one scan period before the outage; the odometry that reveals the
  // silence at most one odometry period after scan_timeout
  EXPECT_GE(detect, r.adapter.scan_timeout - kScanPeriod);
  EXPECT_LE(detect, r.adapter.scan_timeout + kOdomPeriod + 1e-6);
  const double t_back = r.statusTime("OK: scans back after ", kScanOutage);
  ASSERT_GT(t_back, 0.0) << "no 'scans back'";
  EXPECT_LE(t_back - (kScanOutage + kOutage), kScanPeriod + kOdomPeriod + 1e-6);
  // through the outage: an output per odometry message, map -> odom held
  int odom_only = 0;
  const geometry_msgs::Vector3* held = nullptr;
  for (const auto& o : r.outs) {
    if (o.estimate.status != MatchStatus::kOdomOnly) continue;
    ++odom_only;
    if (!held) held = &o.map_to_odom.transform.translation;
    EXPECT_NEAR(o.map_to_odom.transform.translation.x, held->x, 1e-9);
    EXPECT_NEAR(o.map_to_odom.transform.translation.y, held->y, 1e-9);
  }
  EXPECT_NEAR(odom_only, kOutage / kOdomPeriod, 3);
  const double gap = r.maxGap();
  const double before = r.maxError(kScanOutage - 2.0, kScanOutage);
  const double during = r.maxError(kScanOutage, kScanOutage + kOutage);
  const double after = r.maxError(kScanOutage + kOutage + 0.5, kOdomOutage);
  // what odometry alone drifts over the outage (from the true pose at its start)
  const Pose2D o0 = r.samples[static_cast<size_t>(kScanOutage * 1000)].odom;
  const Pose2D o1 = r.samples[static_cast<size_t>((kScanOutage + kOutage) * 1000)].odom;
  const Pose2D dr = compose(r.truth(kScanOutage), laser_odom::between(o0, o1));
  const Pose2D g1 = r.truth(kScanOutage + kOutage);
  const double odom_drift = std::hypot(dr.x - g1.x, dr.y - g1.y);
  std::cout << "[faults] scan outage " << kOutage << " s: ODOM_ONLY after " << detect
            << " s, scans back " << t_back - kScanOutage - kOutage << " s after its end; "
            << odom_only << " odometry-only poses, largest output gap " << gap
            << " s; position error before " << before << " m, during " << during
            << " m (odometry alone drifts " << odom_drift << " m), after " << after << " m\n";
  EXPECT_LE(gap, kOdomPeriod + 1e-6);
  EXPECT_LE(before, 0.03);
  EXPECT_LE(during, 0.08);
  EXPECT_LE(after, 0.03);
}

TEST(SensorFaults, OdometryOutageMatchesScansAloneAndResumes) {
  const FaultRun& r = laneRunWithOutages();
  const double t_warn = r.statusTime("ICP_ONLY: no odometry for ", kOdomOutage);
  ASSERT_GT(t_warn, 0.0) << "no ICP_ONLY";
  const double detect = t_warn - kOdomOutage;
  EXPECT_GE(detect, r.adapter.odom_timeout - kOdomPeriod);
  EXPECT_LE(detect, r.adapter.odom_timeout + kScanPeriod + 1e-6);
  const double t_back = r.statusTime("OK: odometry back after ", kOdomOutage);
  ASSERT_GT(t_back, 0.0) << "no 'odometry back'";
  EXPECT_LE(t_back - (kOdomOutage + kOutage), kScanPeriod + kOdomPeriod + 1e-6);
  int icp_only = 0;
  double worst_speed = 0.0;
  for (const auto& o : r.outs) {
    if (o.estimate.odometry_prior) continue;
    ++icp_only;
    EXPECT_NE(o.estimate.status, MatchStatus::kFallback) << o.estimate.stamp << o.estimate.detail;
    // the twist comes from the poses, not from the frozen odometry
    double v = 0.0, w = 0.0;
    synth::LaneMotion().twist(o.estimate.stamp, v, w);
    worst_speed = std::max(worst_speed, std::abs(o.odom.twist.twist.linear.x - v));
  }
  EXPECT_NEAR(icp_only, kOutage / kScanPeriod, 3);
  const double gap = r.maxGap();
  const double during = r.maxError(kOdomOutage, kOdomOutage + kOutage);
  const double after = r.maxError(kOdomOutage + kOutage, 20.0);
  std::cout << "[faults] odometry outage " << kOutage << " s: ICP_ONLY after " << detect
            << " s, odometry back " << t_back - kOdomOutage - kOutage << " s after its end; "
            << icp_only << " scans matched alone (speed error <= " << worst_speed
            << " m/s), largest output gap " << gap << " s; position error during " << during
            << " m, after " << after << " m\n";
  EXPECT_LE(gap, kOdomPeriod + 1e-6);
  EXPECT_LE(worst_speed, 0.1);
  EXPECT_LE(during, 0.03);
  EXPECT_LE(after, 0.03);
}

TEST(SensorFaults, TimeoutsAreCheckedParameters) {
  laser_odom::AdapterParams p;
  p.scan_timeout = 0.0;
  ASSERT_FALSE(laser_odom::validate(p).empty());
  EXPECT_NE(laser_odom::validate(p).at(0).find("'scan_timeout' = 0 is out of range"),
            std::string::npos);
  p = laser_odom::AdapterParams();
  p.odom_timeout = std::nan("");
  ASSERT_FALSE(laser_odom::validate(p).empty());
  EXPECT_NE(laser_odom::validate(p).at(0).find("'odom_timeout'"), std::string::npos);
}

TEST(SensorFaults, ShortOdometryGapsStillWaitAndInterpolate) {
  // odometry 0.3 s late (under odom_timeout): the scans wait for it and are matched
  // with the interpolated odometry
  laser_odom::LaserOdomRos lo{laser_odom::IcpOdometryParams(), laser_odom::AdapterParams()};
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;
  std::mt19937 rng(3);
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);
  auto truth = [](double t) { return normalized({0.3 * t, 0.0, 0.05 * t}); };
  size_t outs = 0;
  for (int k = 0; k <= 60; ++k) {
    const double t = k * 0.02;
    if (t < 0.4 || t > 0.7) lo.addOdom(makeOdom(t, truth(t)));
    lo.addScan(makeScan(t + 0.001, synth::simulateRanges(world, truth(t + 0.001), m, rng),
                        -M_PI / 2, M_PI / 360),
               mount);
    for (const auto& o : lo.processReady()) {
      if (outs++ == 0) continue;  // INITIALISED
      EXPECT_TRUE(o.estimate.odometry_prior) << o.status;
      EXPECT_EQ(o.estimate.status, MatchStatus::kOk) << o.status;
      EXPECT_FALSE(o.warn);
    }
  }
  EXPECT_EQ(lo.mode(), laser_odom::SensorMode::kNormal);
  EXPECT_GE(outs, 58u);
}

TEST(SensorFaults, LongScanOutageResumesThroughTheWidenedGate) {
  // 6 s without scans: odometry drifts 13 cm, more than max_correction_trans (10 cm); the gate
  // widened by max_correction_sigmas lets the first scan back correct it, a fixed gate does not
  // (ODOM_FALLBACK, the drift stays in the map)
  const FaultRun widened = laneRun({5.0, 6.0, 100.0, 0.0});
  const FaultRun fixed = laneRun({5.0, 6.0, 100.0, 0.0, 0.0});
  std::string back_widened, back_fixed;
  for (const auto& [t, st] : widened.status)
    if (t > 11.0 && back_widened.empty()) back_widened = st;
  for (const auto& [t, st] : fixed.status)
    if (t > 11.0 && back_fixed.empty()) back_fixed = st;
  const double after_widened = widened.maxError(11.5, 20.0);
  const double after_fixed = fixed.maxError(11.5, 20.0);
  std::cout << "[faults] 6 s scan outage: error during " << widened.maxError(5.0, 11.0)
            << " m; after it " << after_widened << " m ('" << back_widened
            << "'), with a fixed gate " << after_fixed << " m ('" << back_fixed.substr(0, 60)
            << "...')\n";
  EXPECT_EQ(back_widened.rfind("OK: scans back after 6.0", 0), 0u) << back_widened;
  EXPECT_EQ(back_fixed.rfind("ODOM_FALLBACK: scans back after 6.0", 0), 0u) << back_fixed;
  EXPECT_LE(after_widened, 0.03);
  EXPECT_GT(after_fixed, 0.05);
}
