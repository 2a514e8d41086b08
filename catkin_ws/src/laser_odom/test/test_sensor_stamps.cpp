// Real sensors' time stamps through the ROS adapter, without a master: irregular and slow rates,
// odometry only at the scans' times (a CARMEN log's bag), bursts, repeated and out-of-order
// stamps, clock glitches. The synthetic lane run (drifting odometry) gives the truth; every run
// checks that no output moves further than the vehicle can (max_speed) and the error against the
// truth. Messages are fed in the order a robot would deliver them.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <map>

#include "adapter_messages.h"
#include "laser_odom/carmen_reader.h"
#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

using adapter_messages::makeOdom;
using adapter_messages::makeScan;
using laser_odom::normalized;
using laser_odom::Pose2D;

namespace {
/// A message as delivered: at `feed` [s], stamped `stamp` [s], measured at the lane sample `k`
/// (1 ms apart). `offset`: a pose error added to an odometry message (a bad duplicate).
struct Msg {
  double feed;
  bool scan;
  double stamp;
  size_t k;
  Pose2D offset{};
};

const std::vector<synth::Sample>& lane() {
  static const std::vector<synth::Sample> s = [] {
    std::mt19937 rng(11);
    return synth::simulateMotion(synth::LaneMotion(), synth::DriftingOdometry(), 0.001, rng);
  }();
  return s;
}

size_t sampleAt(double t) {
  return std::min(static_cast<size_t>(std::llround(t * 1000.0)), lane().size() - 1);
}

struct StampRun {
  std::vector<laser_odom::ScanOutputs> outs;
  std::vector<std::string> status;  ///< at each change
  int refused_scans{0}, refused_odom{0}, dropped{0}, glitches{0};
  std::string glitch_note, first_refusal;
  double scan_timeout{0.0}, odom_timeout{0.0};  ///< at the end

  bool saw(const std::string& prefix) const {
    for (const auto& s : status)
      if (s.rfind(prefix, 0) == 0) return true;
    return false;
  }
  std::string states() const {
    std::string a;
    for (const auto& s : status) a += s.substr(0, 90) + "\n";
    return a;
  }
  /// Largest position error [m] against the truth at the outputs' stamps in [t0, t1].
  double maxError(double t0 = 0.0, double t1 = 1e9) const {
    double worst = 0.0;
    for (const auto& o : outs) {
      const double t = o.estimate.stamp;
      if (t < t0 || t > t1) continue;
      const Pose2D g = lane()[sampleAt(t)].truth;
      worst = std::max(worst, std::hypot(o.estimate.pose.x - g.x, o.estimate.pose.y - g.y));
    }
    return worst;
  }
  /// Largest amount [m] by which a step between consecutive outputs exceeds what the vehicle can
  /// drive in the time between their stamps (max_speed x dt).
  double maxStepExcess(double max_speed = 1.0) const {
    double worst = -1e9;
    for (size_t i = 1; i < outs.size(); ++i) {
      const auto& a = outs[i - 1].estimate;
      const auto& b = outs[i].estimate;
      const double step = std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y);
      worst = std::max(worst, step - max_speed * (b.stamp - a.stamp));
    }
    return worst;
  }
  double maxGap() const {
    double g = 0.0;
    for (size_t i = 1; i < outs.size(); ++i)
      g = std::max(g, outs[i].estimate.stamp - outs[i - 1].estimate.stamp);
    return g;
  }
};

StampRun feed(std::vector<Msg> msgs, const laser_odom::IcpOdometryParams& core = {},
              const laser_odom::AdapterParams& adapter = {}) {
  std::stable_sort(msgs.begin(), msgs.end(),
                   [](const Msg& a, const Msg& b) { return a.feed < b.feed; });
  laser_odom::LaserOdomRos lo(core, adapter);
  const synth::World world = synth::laneWorld();
  synth::LaserModel m;
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);
  StampRun r;
  for (const auto& msg : msgs) {
    const auto& s = lane()[msg.k];
    if (msg.scan) {
      std::mt19937 rng(static_cast<unsigned>(msg.k));  // the same scan for the same sample
      const auto ranges = synth::simulateRanges(world, s.truth, m, rng);
      const std::string why = lo.addScan(makeScan(msg.stamp, ranges, -M_PI / 2, M_PI / 360), mount);
      if (!why.empty() && r.first_refusal.empty()) r.first_refusal = why;
      r.refused_scans += !why.empty();
    } else {
      r.refused_odom += !lo.addOdom(makeOdom(msg.stamp, compose(s.odom, msg.offset))).empty();
    }
    for (auto& o : lo.processReady()) {
      if (o.status_changed) r.status.push_back(o.status);
      r.outs.push_back(std::move(o));
    }
  }
  for (auto& o : lo.flush()) r.outs.push_back(std::move(o));
  r.dropped = lo.dropped();
  r.glitches = lo.stamp_glitches();
  r.glitch_note = lo.glitch_note();
  r.scan_timeout = lo.scanTimeout();
  r.odom_timeout = lo.odomTimeout();
  return r;
}

/// Odometry every `period` [s] over [t0, t1), stamped at its time, delivered 2 ms later.
void odometry(std::vector<Msg>& msgs, double period, double t0 = 0.0, double t1 = 20.0) {
  for (double t = t0; t < t1 - 1e-9; t += period)
    msgs.push_back({t + 0.002, false, t, sampleAt(t)});
}

void printRun(const char* name, const StampRun& r) {
  std::cout << "[stamps] " << name << ": " << r.outs.size() << " outputs, largest error "
            << r.maxError() << " m, largest step beyond max_speed x dt " << r.maxStepExcess()
            << " m, refused " << r.refused_scans << " scans / " << r.refused_odom
            << " odometry, dropped " << r.dropped << ", glitches " << r.glitches
            << ", timeouts scan " << r.scan_timeout << " s / odometry " << r.odom_timeout << " s"
            << (r.glitch_note.empty() ? "" : "; last glitch: " + r.glitch_note)
            << (r.first_refusal.empty() ? "" : "; first scan refused: " + r.first_refusal) << "\n";
}
}  // namespace

TEST(SensorStamps, RegularReferenceRun) {
  // the reference: a 40 Hz laser, odometry at 33 Hz
  std::vector<Msg> msgs;
  odometry(msgs, 0.030);
  for (double t = 0.0; t < 20.0; t += 0.025) msgs.push_back({t + 0.004, true, t, sampleAt(t)});
  const StampRun r = feed(msgs);
  printRun("regular", r);
  EXPECT_FALSE(r.saw("ODOM_ONLY") || r.saw("ICP_ONLY")) << r.states();
  EXPECT_LE(r.maxError(), 0.03);
  EXPECT_LE(r.maxStepExcess(), 0.02);
}

TEST(SensorStamps, SlowIrregularLaserIsJudgedOnItsOwnRate) {
  // a laser whose scans come 0.1 to 0.9 s apart (the Intel slice's gaps), odometry at 33 Hz:
  // its silences are its normal rate, not outages (the fixed 0.5 s scan_timeout alone would call
  // every gap over 0.5 s one); an outage of 4 s from t = 9 s is still one. Its first gap, before
  // it has shown its rate, is judged against scan_timeout alone.
  std::uniform_real_distribution<double> gap(0.1, 0.9);
  auto make = [&](bool outage) {
    std::vector<Msg> msgs;
    odometry(msgs, 0.030);
    std::mt19937 g(21);
    for (double t = 0.0; t < 20.0; t += gap(g))
      if (!outage || t < 9.0 || t >= 13.0) msgs.push_back({t + 0.004, true, t, sampleAt(t)});
    return msgs;
  };
  const StampRun normal = feed(make(false));
  printRun("laser 0.1-0.9 s apart", normal);
  int outages = 0;
  for (const auto& o : normal.outs)
    outages += o.status_changed && o.estimate.stamp > 1.5 &&
               (o.status.rfind("ODOM_ONLY", 0) == 0 || o.status.rfind("ICP_ONLY", 0) == 0);
  EXPECT_EQ(outages, 0) << normal.states();
  EXPECT_GT(normal.scan_timeout, 0.9);  // above its longest normal gap
  EXPECT_LE(normal.maxError(), 0.05);
  EXPECT_LE(normal.maxStepExcess(), 0.02);
  // at outage_periods 1 the timeout is the 90th percentile itself: the longest gaps trip it
  laser_odom::AdapterParams tight;
  tight.outage_periods = 1.0;
  const StampRun strict = feed(make(false), {}, tight);
  EXPECT_TRUE(strict.saw("ODOM_ONLY: no scan for ")) << strict.states();
  // a real outage on this laser: said, dead reckoning through it, scans back
  const StampRun out = feed(make(true));
  printRun("laser 0.1-0.9 s apart, silent 9-13 s", out);
  EXPECT_TRUE(out.saw("ODOM_ONLY: no scan for ")) << out.states();
  EXPECT_TRUE(out.saw("OK: scans back after ")) << out.states();
  EXPECT_LE(out.maxGap(), 0.9 + 1e-6);  // odometry-only outputs fill the outage
  // through the outage the pose is odometry's (its drift over 4.5 s of the lane: about 13 cm);
  // the first scan back takes that drift out in one step, every other step is physical
  EXPECT_LE(out.maxError(8.0, 14.0), 0.15);
  EXPECT_LE(out.maxError(15.0, 20.0), 0.05);
  double drift_back = 0.0, excess_elsewhere = -1e9;
  for (size_t i = 1; i < out.outs.size(); ++i) {
    const auto& a = out.outs[i - 1].estimate;
    const auto& b = out.outs[i].estimate;
    const double excess =
        std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y) - (b.stamp - a.stamp);
    if (a.status == laser_odom::MatchStatus::kOdomOnly && b.status != a.status)
      drift_back = std::max(drift_back, excess);
    else
      excess_elsewhere = std::max(excess_elsewhere, excess);
  }
  EXPECT_LE(drift_back, out.maxError(8.0, 14.0) + 0.02);
  EXPECT_LE(excess_elsewhere, 0.02);
}

TEST(SensorStamps, OdometryOnlyAtTheScansTimesGivesTheCoreDirectPath) {
  // the bag of a CARMEN log: odometry only at the scans' stamps; the stamps in bursts (a third
  // 1 ms apart) and gaps up to 0.9 s; each odometry message before or after its scan. The
  // adapter must give exactly what the core gives when fed the scans directly (offline --carmen)
  std::mt19937 g(5);
  std::uniform_real_distribution<double> gap(0.1, 0.9), u(0.0, 1.0);
  std::vector<Msg> msgs;
  std::vector<double> stamps;
  for (double t = 0.0; t < 20.0; t += (u(g) < 0.33 ? 0.001 : gap(g)))
    stamps.push_back(ros::Time(t).toSec());  // as a message carries it
  for (const double t : stamps) {
    const bool odom_first = u(g) < 0.5;
    msgs.push_back({t + (odom_first ? 0.0 : 1e-4), false, t, sampleAt(t)});
    msgs.push_back({t + (odom_first ? 1e-4 : 0.0), true, t, sampleAt(t)});
  }
  const StampRun r = feed(msgs);
  printRun("odometry at the scans' stamps, bursts", r);
  EXPECT_FALSE(r.saw("ODOM_ONLY") || r.saw("ICP_ONLY")) << r.states();
  ASSERT_EQ(r.outs.size(), stamps.size());
  // the core alone, with the same conversion of the scans
  laser_odom::IcpOdometry core{laser_odom::IcpOdometryParams()};
  const synth::World world = synth::laneWorld();
  synth::LaserModel m;
  const mrpt::poses::CPose3D mount(m.mount.x, m.mount.y, 0, 0, 0, 0);
  double worst = 0.0;
  for (size_t i = 0; i < stamps.size(); ++i) {
    const size_t k = sampleAt(stamps[i]);
    std::mt19937 rng(static_cast<unsigned>(k));
    const auto ranges = synth::simulateRanges(world, lane()[k].truth, m, rng);
    mrpt::obs::CObservation2DRangeScan obs;
    ASSERT_EQ(
        laser_odom::convertScan(makeScan(stamps[i], ranges, -M_PI / 2, M_PI / 360), mount, obs),
        "");
    const auto e = core.process(stamps[i], obs, lane()[k].odom);
    const auto& a = r.outs[i].estimate;
    ASSERT_DOUBLE_EQ(a.stamp, e.stamp);
    worst = std::max(worst, std::hypot(a.pose.x - e.pose.x, a.pose.y - e.pose.y));
    worst = std::max(worst, std::abs(laser_odom::wrapAngle(a.pose.theta - e.pose.theta)));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LE(r.maxError(), 0.05);
}

TEST(SensorStamps, BurstsDuringAnOdometryOutageNeverGiveAPriorFasterThanTheVehicle) {
  // the laser delivers pairs of scans 1 ms apart every 0.4 s (the Intel slice's pattern: longer
  // than the velocity window, 0.25 s, which then holds only the last pair); odometry is silent
  // 8-11 s: the constant-velocity prior of ICP_ONLY may not come from a pair 1 ms apart (whose
  // noise is a speed of metres per second), nor exceed max_speed
  std::vector<Msg> msgs;
  odometry(msgs, 0.030, 0.0, 8.0);
  odometry(msgs, 0.030, 11.0, 20.0);
  for (double t = 0.0; t < 20.0; t += 0.4)
    for (const double s : {t, t + 0.001}) msgs.push_back({s + 0.004, true, s, sampleAt(s)});
  const StampRun r = feed(msgs);
  printRun("bursts of 2 scans 1 ms apart, odometry silent 8-11 s", r);
  EXPECT_TRUE(r.saw("ICP_ONLY: no odometry for ")) << r.states();
  EXPECT_TRUE(r.saw("OK: odometry back after ")) << r.states();
  double fastest = 0.0;
  int icp_only = 0;
  for (const auto& o : r.outs) {
    if (o.estimate.odometry_prior) continue;
    ++icp_only;
    fastest =
        std::max(fastest, std::hypot(o.odom.twist.twist.linear.x, o.odom.twist.twist.linear.y));
    EXPECT_NE(o.estimate.status, laser_odom::MatchStatus::kFallback) << o.estimate.detail;
  }
  EXPECT_GT(icp_only, 12);
  EXPECT_LE(fastest, 0.7);  // the lane's 0.6 m/s, not the bursts' noise
  EXPECT_LE(r.maxError(), 0.05);
  EXPECT_LE(r.maxStepExcess(), 0.02);
  // the same with a velocity from any two poses and no bound (min_prior_dt 1 ms, the vehicle's
  // bounds loose): the prior is the noise of a 1 ms pair
  laser_odom::IcpOdometryParams loose;
  loose.min_prior_dt = 0.001;
  loose.max_speed = 50.0;
  loose.max_acceleration = 100.0;
  loose.max_yaw_rate = 60.0;
  const StampRun bad = feed(msgs, loose);
  printRun("the same, velocity from any pair, unbounded", bad);
  EXPECT_GT(bad.maxError(8.0, 11.5), 3.0 * r.maxError(8.0, 11.5));
}

TEST(SensorStamps, RepeatedStampsAreRefusedAndChangeNothing) {
  // every scan delivered twice (the second a new measurement with the same stamp) and every
  // odometry message twice (the second 5 cm and 1 deg off): refused, the outputs are the clean
  // run's
  std::vector<Msg> clean, doubled;
  odometry(clean, 0.030);
  for (double t = 0.0; t < 20.0; t += 0.027) clean.push_back({t + 0.004, true, t, sampleAt(t)});
  doubled = clean;
  for (const auto& m : clean)
    doubled.push_back({m.feed + 0.0005, m.scan, m.stamp, m.scan ? m.k + 1 : m.k,
                       m.scan ? Pose2D() : Pose2D{0.05, 0.0, M_PI / 180}});
  const StampRun a = feed(clean), b = feed(doubled);
  printRun("every message twice", b);
  ASSERT_EQ(a.outs.size(), b.outs.size());
  for (size_t i = 0; i < a.outs.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.outs[i].estimate.pose.x, b.outs[i].estimate.pose.x) << i;
    EXPECT_DOUBLE_EQ(a.outs[i].estimate.pose.y, b.outs[i].estimate.pose.y) << i;
  }
  EXPECT_EQ(b.refused_scans, static_cast<int>(std::count_if(clean.begin(), clean.end(),
                                                            [](const Msg& m) { return m.scan; })));
  EXPECT_EQ(b.refused_odom, static_cast<int>(clean.size()) - b.refused_scans);
}

TEST(SensorStamps, OutOfOrderStampsKeepTheOutputsInOrderAndThePosePhysical) {
  // scans delivered in swapped pairs (each even one 26 ms late, after the next one), one odometry
  // message in ten 45 ms late (after newer ones)
  std::vector<Msg> msgs;
  int n = 0;
  for (double t = 0.0; t < 20.0; t += 0.030, ++n)
    msgs.push_back({t + (n % 10 == 3 ? 0.045 : 0.002), false, t, sampleAt(t)});
  n = 0;
  for (double t = 0.0; t < 20.0; t += 0.025, ++n)
    msgs.push_back({t + (n % 2 == 0 ? 0.026 : 0.0005), true, t, sampleAt(t)});
  const StampRun r = feed(msgs);
  printRun("swapped scans, late odometry", r);
  for (size_t i = 1; i < r.outs.size(); ++i)
    ASSERT_GT(r.outs[i].estimate.stamp, r.outs[i - 1].estimate.stamp) << i;
  EXPECT_GT(r.refused_odom, 50);  // the late ones
  EXPECT_EQ(r.refused_scans, 0);  // a late scan takes its place in the queue
  EXPECT_GE(r.outs.size(), 790u);
  EXPECT_FALSE(r.saw("ODOM_ONLY") || r.saw("ICP_ONLY")) << r.states();
  EXPECT_LE(r.maxError(), 0.03);
  EXPECT_LE(r.maxStepExcess(), 0.02);
}

TEST(SensorStamps, ClockGlitchesAreDroppedAndNothingStalls) {
  // one scan stamped 10 s ahead at t = 5 s and one odometry message stamped 10 s ahead at
  // t = 12 s: each is dropped once kGlitchVotes later messages contradict it; the outputs go on
  std::vector<Msg> msgs;
  for (double t = 0.0; t < 20.0; t += 0.030)
    msgs.push_back({t + 0.002, false, std::abs(t - 12.0) < 0.015 ? t + 10.0 : t, sampleAt(t)});
  for (double t = 0.0; t < 20.0; t += 0.025)
    msgs.push_back({t + 0.004, true, std::abs(t - 5.0) < 0.0125 ? t + 10.0 : t, sampleAt(t)});
  const StampRun r = feed(msgs);
  printRun("clock glitches", r);
  EXPECT_EQ(r.glitches, 2);
  for (const auto& o : r.outs) EXPECT_LE(o.estimate.stamp, 20.0);
  EXPECT_LE(r.maxGap(), 0.2);
  EXPECT_LE(r.maxError(), 0.05);
  EXPECT_LE(r.maxStepExcess(), 0.02);
}

TEST(VelocityEstimator, NeverFromStampsCloserThanMinPriorDtAndBoundedByTheVehicle) {
  laser_odom::IcpOdometryParams p;  // max 1 m/s, 208 deg/s, 10 m/s^2; min_prior_dt 0.1 s
  laser_odom::VelocityEstimator v(p, 0.25);
  v.add(0.0, Pose2D());
  v.add(0.001, Pose2D{0.05, 0.0, 0.0});  // a burst: 50 m/s if believed
  EXPECT_FALSE(v.velocity().valid);
  EXPECT_EQ(translationNorm(v.increment(0.2)), 0.0);
  v.add(0.2, Pose2D{0.1, 0.0, 0.0});  // 0.5 m/s over 0.2 s
  ASSERT_TRUE(v.velocity().valid);
  EXPECT_NEAR(v.velocity().vx, 0.5, 1e-9);
  EXPECT_FALSE(v.velocity().bounded);
  // 0.1 m in 0.01 s after it (the window's oldest pose, 0.21 s back, gives 0.95 m/s): the change
  // of 0.45 m/s in 0.01 s is bounded by 10 m/s^2 to 0.1 m/s
  v.add(0.21, Pose2D{0.2, 0.0, 0.0});
  EXPECT_NEAR(v.velocity().vx, 0.6, 1e-9);
  EXPECT_TRUE(v.velocity().bounded);
  // 5 m/s and 20 rad/s for a second: bounded by max_speed and max_yaw_rate
  laser_odom::VelocityEstimator w(p, 0.25);
  for (int k = 0; k <= 20; ++k) w.add(0.1 * k, Pose2D{0.5 * k, 0.0, 0.0});
  EXPECT_NEAR(w.velocity().vx, 1.0, 1e-9);
  EXPECT_TRUE(w.velocity().bounded);
  laser_odom::VelocityEstimator spin(p, 0.25);
  for (int k = 0; k <= 20; ++k) spin.add(0.1 * k, normalized({0.0, 0.0, 0.1 * k * 20.0}));
  EXPECT_LE(std::abs(spin.velocity().w), p.max_yaw_rate + 1e-9);
  EXPECT_NEAR(spin.increment(0.5).theta, 0.5 * spin.velocity().w, 1e-12);
}

TEST(BoundMotion, ScalesAPriorDownToTheVehicle) {
  laser_odom::IcpOdometryParams p;
  Pose2D d{0.3, 0.4, 0.5};  // 0.5 m and 0.5 rad in 0.1 s
  EXPECT_TRUE(laser_odom::boundMotion(p, 0.1, d));
  EXPECT_NEAR(translationNorm(d), 0.1, 1e-12);
  EXPECT_NEAR(d.x / d.y, 0.75, 1e-12);  // direction kept
  EXPECT_NEAR(d.theta, 0.1 * p.max_yaw_rate, 1e-12);
  Pose2D ok{0.05, 0.0, 0.1};
  EXPECT_FALSE(laser_odom::boundMotion(p, 0.1, ok));
  EXPECT_DOUBLE_EQ(ok.x, 0.05);
}

namespace {
/// The Intel slice through the adapter as carmen_to_bag writes it, the scans delivered
/// `scan_late` [s] and odometry `odom_late` [s] after their stamps (a loaded machine, a slow
/// link); `receipts`: the adapter is told when each message was received (as the nodelet and the
/// offline runner tell it), else it has only the stamps.
StampRun intelThroughTheAdapter(double scan_late, double odom_late, bool receipts) {
  const auto log =
      laser_odom::readCarmenLog(std::string(SHARED_DATA_DIR) + "/intel_lab_room_slice.log");
  struct Item {
    double feed;
    bool scan;
    size_t i;
  };
  std::vector<Item> items;
  for (size_t i = 0; i < log.scans.size(); ++i) {
    items.push_back({log.scans[i].stamp + odom_late, false, i});
    items.push_back({log.scans[i].stamp + scan_late, true, i});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.feed < b.feed; });
  laser_odom::LaserOdomRos lo{laser_odom::IcpOdometryParams(), laser_odom::AdapterParams()};
  const mrpt::poses::CPose3D mount;
  StampRun r;
  for (const auto& it : items) {
    const auto& s = log.scans[it.i];
    const auto receipt = receipts ? std::optional<double>(it.feed) : std::nullopt;
    if (it.scan) {
      std::vector<float> ranges(s.ranges);
      for (auto& v : ranges)
        if (v >= 81.0f) v = std::numeric_limits<float>::infinity();
      auto msg = makeScan(s.stamp, ranges, log.geometry.start_angle, log.geometry.increment);
      msg.range_min = 0.0f;
      msg.range_max = 81.0f;
      r.refused_scans += !lo.addScan(msg, mount, receipt).empty();
    } else {
      r.refused_odom += !lo.addOdom(makeOdom(s.stamp, s.odom), receipt).empty();
    }
    for (auto& o : lo.processReady(receipt)) {
      if (o.status_changed) r.status.push_back(o.status);
      r.outs.push_back(std::move(o));
    }
  }
  for (auto& o : lo.flush()) r.outs.push_back(std::move(o));
  r.dropped = lo.dropped();
  return r;
}

double largestStep(const StampRun& r) {
  double step = 0.0;
  for (size_t i = 1; i < r.outs.size(); ++i)
    step = std::max(step, std::hypot(r.outs[i].estimate.pose.x - r.outs[i - 1].estimate.pose.x,
                                     r.outs[i].estimate.pose.y - r.outs[i - 1].estimate.pose.y));
  return step;
}
}  // namespace

TEST(SensorStamps, IntelSliceDeliveredLateIsWaitedForNotTakenForAnOutage) {
  // the bag of the real slice played on a loaded machine: one topic delivered up to 2 s behind
  // the other. Told when each message was received, the adapter waits for the late sensor and
  // gives exactly the trajectory of the messages delivered on time; from the stamps alone, a
  // late sensor looks like one that is out
  struct stat st;
  if (stat((std::string(SHARED_DATA_DIR) + "/intel_lab_room_slice.log").c_str(), &st) != 0)
    GTEST_SKIP() << "real data not found at " << SHARED_DATA_DIR;
  const StampRun on_time = intelThroughTheAdapter(0.0, 0.0, true);
  ASSERT_EQ(on_time.outs.size(), 359u);
  const double own_step = largestStep(on_time);
  for (const auto& [scan_late, odom_late] : std::vector<std::pair<double, double>>{
           {0.3, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {0.0, 0.3}, {0.0, 1.0}, {0.0, 2.0}}) {
    const StampRun r = intelThroughTheAdapter(scan_late, odom_late, true);
    std::cout << "[stamps] Intel slice, scans " << scan_late << " s late, odometry " << odom_late
              << " s late: " << r.outs.size() << " outputs, largest step " << largestStep(r)
              << " m (on time " << own_step << " m), dropped " << r.dropped << "\n";
    EXPECT_FALSE(r.saw("ODOM_ONLY") || r.saw("ICP_ONLY")) << r.states();
    ASSERT_EQ(r.outs.size(), on_time.outs.size());
    EXPECT_EQ(r.dropped, 0);
    double worst = 0.0;
    for (size_t i = 0; i < r.outs.size(); ++i)
      worst =
          std::max(worst, std::hypot(r.outs[i].estimate.pose.x - on_time.outs[i].estimate.pose.x,
                                     r.outs[i].estimate.pose.y - on_time.outs[i].estimate.pose.y));
    EXPECT_LT(worst, 1e-9);
  }
  const StampRun blind = intelThroughTheAdapter(0.0, 1.0, false);
  std::cout << "[stamps] Intel slice, odometry 1 s late, stamps only: " << blind.outs.size()
            << " outputs, largest step " << largestStep(blind) << " m\n";
  EXPECT_TRUE(blind.saw("ICP_ONLY")) << blind.states();
}
