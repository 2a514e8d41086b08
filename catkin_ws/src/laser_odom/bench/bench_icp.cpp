// bench_icp: time per scan (361 beams, ROS->MRPT conversion included) of the ICP variants on the
// synthetic lane experiment (75 Hz, drifting odometry), with each variant's accuracy against the
// ground truth as counters: rmse_cm, rmse_deg, fallbacks, median_ms (the median of the per-scan
// times of one full pass; Google Benchmark's own figure is the mean per scan).
#include <benchmark/benchmark.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/stat.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "laser_odom/ros_adapter.h"
#include "synthetic_world.h"

namespace {
struct Sequence {
  std::vector<sensor_msgs::LaserScan> scans;
  std::vector<laser_odom::Pose2D> odom, truth;
  mrpt::poses::CPose3D mount;
};

const Sequence& sequence() {
  static Sequence seq = [] {
    Sequence s;
    const synth::World world = synth::laneWorld();
    synth::LaserModel m;
    std::mt19937 rng(21);
    const auto samples =
        synth::simulateMotion(synth::LaneMotion(), synth::DriftingOdometry(), 0.001, rng);
    s.mount = mrpt::poses::CPose3D(m.mount.x, m.mount.y, 0, m.mount.theta, 0, 0);
    double next = 0.0;
    for (const auto& smp : samples) {
      if (smp.t + 1e-9 < next) continue;
      next += 1.0 / 75.0;
      sensor_msgs::LaserScan msg;
      msg.header.stamp = ros::Time(100.0 + smp.t);
      msg.header.frame_id = "laser";
      msg.angle_min = static_cast<float>(-0.5 * m.fov);
      msg.angle_max = static_cast<float>(0.5 * m.fov);
      msg.angle_increment = static_cast<float>(m.fov / (m.beams - 1));
      msg.range_min = static_cast<float>(m.range_min);
      msg.range_max = static_cast<float>(m.range_max);
      msg.ranges = synth::simulateRanges(world, smp.truth, m, rng);
      s.scans.push_back(std::move(msg));
      s.odom.push_back(smp.odom);
      s.truth.push_back(smp.truth);
    }
    return s;
  }();
  return seq;
}

laser_odom::IcpOdometryParams variant(int v) {
  laser_odom::IcpOdometryParams p;  // defaults = config/laser_odom.yaml
  switch (v) {
    case 1:
      p.icp_algorithm = "lm";
      break;
    case 2:
      p.keyframe_trans = 0.0;  // scan-to-scan chain
      break;
    case 3:
      p.scan_decimation = 2;
      break;
    case 4:
      p.refine_iterations = 0;  // CICP alone (covariance still from the information)
      break;
    case 5:
      p.icp_corresponding_points_decimation = 1;
      break;
    case 6:
      p.keyframe_trans = 0.3;
      p.keyframe_rot = 10.0 * M_PI / 180.0;
      break;
    case 8:
      p.keyframe_trans = 1.0;
      p.keyframe_rot = 20.0 * M_PI / 180.0;
      break;
    case 7:
      p.icp_algorithm = "lm";
      p.keyframe_trans = 0.0;
      break;
    default:
      break;
  }
  return p;
}

const char* kNames[] = {
    "classic_keyframe2m (default)", "lm_keyframe2m",         "classic_scan_to_scan",
    "classic_decimation2",          "classic_no_refinement", "classic_cicp_decimation1",
    "classic_keyframe0.3m",         "lm_scan_to_scan",       "classic_keyframe1m"};

void BM_Icp(benchmark::State& state) {
  const Sequence& seq = sequence();
  const auto params = variant(static_cast<int>(state.range(0)));
  state.SetLabel(kNames[state.range(0)]);
  // accuracy pass (also gives the per-scan median)
  {
    laser_odom::IcpOdometry lo(params);
    mrpt::obs::CObservation2DRangeScan obs;
    std::vector<double> ms;
    double se_t = 0, se_a = 0;
    int fallbacks = 0;
    for (size_t k = 0; k < seq.scans.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      laser_odom::convertScan(seq.scans[k], seq.mount, obs);
      const auto e = lo.process(seq.scans[k].header.stamp.toSec(), obs, seq.odom[k]);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      se_t += std::pow(std::hypot(e.pose.x - seq.truth[k].x, e.pose.y - seq.truth[k].y), 2);
      se_a += std::pow(laser_odom::wrapAngle(e.pose.theta - seq.truth[k].theta), 2);
      fallbacks += e.status == laser_odom::MatchStatus::kFallback;
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    const double n = static_cast<double>(seq.scans.size());
    state.counters["rmse_cm"] = 100.0 * std::sqrt(se_t / n);
    state.counters["rmse_deg"] = std::sqrt(se_a / n) * 180.0 / M_PI;
    state.counters["fallbacks"] = fallbacks;
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["keyframes"] = lo.keyframes();
  }
  auto lo = std::make_unique<laser_odom::IcpOdometry>(params);
  mrpt::obs::CObservation2DRangeScan obs;
  size_t k = 0;
  for (auto _ : state) {
    if (k == seq.scans.size()) {
      state.PauseTiming();
      lo = std::make_unique<laser_odom::IcpOdometry>(params);
      k = 0;
      state.ResumeTiming();
    }
    laser_odom::convertScan(seq.scans[k], seq.mount, obs);
    benchmark::DoNotOptimize(lo->process(seq.scans[k].header.stamp.toSec(), obs, seq.odom[k]));
    ++k;
  }
}
BENCHMARK(BM_Icp)->DenseRange(0, 8)->Unit(benchmark::kMillisecond);

/// The simulator's lane fixture (bags/fixtures/laser_odom_lane_simulator.bag): the whole adapter
/// (scan conversion, odometry interpolation, core, messages) over its 2251 scans per iteration.
struct SimBag {
  std::vector<std::pair<bool, size_t>> order;  ///< (is_scan, index) in bag order
  std::vector<sensor_msgs::LaserScan> scans;
  std::vector<nav_msgs::Odometry> odom;
  std::map<double, laser_odom::Pose2D> truth;
  mrpt::poses::CPose3D mount;
  bool ok{false};
};

const SimBag& simBag() {
  static SimBag b = [] {
    SimBag s;
    const std::string f = std::string(FIXTURE_DIR) + "/laser_odom_lane_simulator.bag";
    struct stat st;
    if (stat(f.c_str(), &st) != 0) return s;
    rosbag::Bag bag(f);
    for (const auto& m : rosbag::View(bag)) {
      if (m.getTopic() == "/scan") {
        s.order.emplace_back(true, s.scans.size());
        s.scans.push_back(*m.instantiate<sensor_msgs::LaserScan>());
      } else if (m.getTopic() == "/odom") {
        s.order.emplace_back(false, s.odom.size());
        s.odom.push_back(*m.instantiate<nav_msgs::Odometry>());
      } else if (m.getTopic() == "/ground_truth/base_link") {
        const auto g = m.instantiate<nav_msgs::Odometry>();
        s.truth[g->header.stamp.toSec()] = laser_odom::fromPoseMsg(g->pose.pose);
      } else if (m.getTopic() == "/tf_static") {
        for (const auto& t : m.instantiate<tf2_msgs::TFMessage>()->transforms)
          if (t.child_frame_id == "laser") s.mount = laser_odom::toCPose3D(t.transform);
      }
    }
    s.ok = !s.scans.empty();
    return s;
  }();
  return b;
}

void BM_SimulatorBag(benchmark::State& state) {
  const SimBag& b = simBag();
  if (!b.ok) {
    state.SkipWithError("bags/fixtures/laser_odom_lane_simulator.bag not found");
    return;
  }
  auto pass = [&](std::vector<laser_odom::ScanOutputs>& outs) {
    laser_odom::LaserOdomRos lo{laser_odom::IcpOdometryParams(), laser_odom::AdapterParams()};
    for (const auto& [is_scan, i] : b.order) {
      if (is_scan)
        lo.addScan(b.scans[i], b.mount);
      else
        lo.addOdom(b.odom[i]);
      for (auto& o : lo.processReady()) outs.push_back(std::move(o));
    }
    for (auto& o : lo.flush()) outs.push_back(std::move(o));
  };
  std::vector<laser_odom::ScanOutputs> outs;
  pass(outs);
  double se = 0.0;
  int n = 0;
  for (const auto& o : outs) {
    const auto it = b.truth.lower_bound(o.estimate.stamp);
    if (it == b.truth.end()) continue;
    se +=
        std::pow(std::hypot(o.estimate.pose.x - it->second.x, o.estimate.pose.y - it->second.y), 2);
    ++n;
  }
  state.counters["rmse_cm"] = n ? 100.0 * std::sqrt(se / n) : -1.0;  // nearest later truth (10 ms)
  state.counters["scans"] = static_cast<double>(outs.size());
  for (auto _ : state) {
    outs.clear();
    pass(outs);
  }
  // seconds per scan (printed with a unit, e.g. 200us), the whole adapter included
  state.counters["time_per_scan"] = benchmark::Counter(
      static_cast<double>(outs.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SimulatorBag)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
