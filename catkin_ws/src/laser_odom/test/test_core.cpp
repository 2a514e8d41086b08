// Core of the laser odometry on synthetic scans (no ROS): known transforms, invalid ranges,
// standing still, a corridor, failures, and the lane experiment in memory.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "laser_odom/icp_odometry.h"
#include "synthetic_world.h"

using laser_odom::Estimate;
using laser_odom::IcpOdometry;
using laser_odom::IcpOdometryParams;
using laser_odom::MatchStatus;
using laser_odom::Pose2D;

namespace {
constexpr double kDeg = M_PI / 180.0;

mrpt::obs::CObservation2DRangeScan scanAt(const synth::World& w, const Pose2D& robot,
                                          const synth::LaserModel& m, std::mt19937& rng) {
  mrpt::obs::CObservation2DRangeScan obs;
  synth::toObservation(synth::simulateRanges(w, robot, m, rng), m, obs);
  return obs;
}

double transErr(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double yawErr(const Pose2D& a, const Pose2D& b) {
  return std::abs(laser_odom::wrapAngle(a.theta - b.theta));
}
}  // namespace

class KnownTransform : public ::testing::TestWithParam<std::string> {};

TEST_P(KnownTransform, RecoveredWithinMillimetres) {
  IcpOdometryParams p;
  p.icp_algorithm = GetParam();
  p.keyframe_trans = 5.0;  // keep the first scan as the reference
  p.keyframe_rot = 1.0;
  p.max_correction_trans = 0.2;
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;
  m.sigma = 0.002;
  m.dropout = 0.0;
  std::mt19937 rng(1);
  const Pose2D start{0.5, 0.2, 10 * kDeg};
  const std::vector<Pose2D> motions = {{0.10, 0.0, 0.0},        {0.15, -0.05, 3 * kDeg},
                                       {0.05, 0.08, -5 * kDeg}, {-0.12, 0.03, 8 * kDeg},
                                       {0.20, 0.10, 0.0},       {0.0, 0.0, 12 * kDeg}};
  for (const auto& d : motions) {
    IcpOdometry lo(p);
    lo.process(0.0, scanAt(world, start, m, rng), Pose2D());
    // odometry off by 3 cm and 1.5 deg: the matcher must recover the true motion
    const Pose2D odom_guess = compose(d, Pose2D{0.03, -0.02, 1.5 * kDeg});
    const Estimate e = lo.process(0.1, scanAt(world, compose(start, d), m, rng), odom_guess);
    EXPECT_EQ(e.status, MatchStatus::kOk) << e.detail;
    EXPECT_LT(transErr(e.pose, d), 0.003) << "motion " << d.x << " " << d.y << " " << d.theta;
    EXPECT_LT(yawErr(e.pose, d), 0.1 * kDeg);
    EXPECT_GT(e.correspondences, 200);
    // a real covariance: positive definite, millimetre-sized
    EXPECT_GT(e.covariance.determinant(), 0.0);
    EXPECT_LT(std::sqrt(e.covariance(0, 0)), 0.005);
  }
}
INSTANTIATE_TEST_SUITE_P(Algorithms, KnownTransform, ::testing::Values("classic", "lm"));

TEST(ScanToPoints, InvalidRangesAreSkipped) {
  synth::LaserModel m;
  m.beams = 9;
  std::vector<float> r = {1.0f,
                          std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          2.0f,
                          static_cast<float>(m.range_max),  // at range_max: no return
                          0.01f,                            // below range_min
                          3.0f,
                          4.0f};
  mrpt::obs::CObservation2DRangeScan obs;
  synth::toObservation(r, m, obs);
  laser_odom::ScanPoints pts;
  laser_odom::scanToPoints(obs, 1, 0.0, pts);
  ASSERT_EQ(pts.map.size(), 4u);
  // beam 0 at -90 deg, 1 m: (mount.x, -1)
  EXPECT_NEAR(pts.map.getPointsBufferRef_x()[0], m.mount.x, 1e-5);
  EXPECT_NEAR(pts.map.getPointsBufferRef_y()[0], -1.0, 1e-5);
  // beam 4 at 0 deg, 2 m
  EXPECT_NEAR(pts.map.getPointsBufferRef_x()[1], m.mount.x + 2.0, 1e-5);
  EXPECT_NEAR(pts.map.getPointsBufferRef_y()[1], 0.0, 1e-5);
  // a NaN flagged valid by a careless converter is still refused
  obs.setScanRangeValidity(1, true);
  laser_odom::scanToPoints(obs, 1, 0.0, pts);
  EXPECT_EQ(pts.map.size(), 4u);
  // decimation keeps every 2nd valid point
  laser_odom::scanToPoints(obs, 2, 0.0, pts);
  EXPECT_EQ(pts.map.size(), 2u);
}

TEST(IcpOdometry, StandingStillGivesNoDrift) {
  IcpOdometryParams p;
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;  // 1 cm noise, 1 % dropouts
  std::mt19937 rng(2);
  const Pose2D at{1.0, -0.5, 30 * kDeg};
  IcpOdometry lo(p);
  Estimate e;
  Pose2D odom;
  double worst = 0.0, worst_yaw = 0.0, late_sum = 0.0;
  for (int k = 0; k < 400; ++k) {
    // the odometry creeps while standing (gyro-like drift of 0.01 deg and 0.1 mm per scan)
    odom = compose(odom, Pose2D{0.0001, 0.0, 0.01 * kDeg});
    e = lo.process(k / 75.0, scanAt(world, at, m, rng), k == 0 ? Pose2D() : odom);
    ASSERT_NE(e.status, MatchStatus::kFallback) << e.detail;
    worst = std::max(worst, translationNorm(e.pose));
    worst_yaw = std::max(worst_yaw, std::abs(e.pose.theta));
    if (k >= 300) late_sum += translationNorm(e.pose);
  }
  // bounded scatter of a few tenths of a millimetre (1 cm range noise), no growth with time
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(worst_yaw, 0.05 * kDeg);
  EXPECT_LT(late_sum / 100.0, 0.002);
  // noise-free scans with odometry that really stands still: exactly no motion
  synth::LaserModel clean = m;
  clean.sigma = 0.0;
  clean.dropout = 0.0;
  IcpOdometry still(p);
  Estimate s;
  for (int k = 0; k < 100; ++k)
    s = still.process(k / 75.0, scanAt(world, at, clean, rng), Pose2D());
  EXPECT_LT(translationNorm(s.pose), 1e-5);
  EXPECT_EQ(lo.keyframes(), 1);  // matched against the same keyframe throughout
  // while odometry alone drifted by 4 deg
  EXPECT_GT(std::abs(odom.theta), 3.9 * kDeg);
}

TEST(IcpOdometry, CorridorGivesLargeCovarianceAlongItAndNoJump) {
  IcpOdometryParams p;
  const synth::World world = synth::corridorWorld();
  synth::LaserModel m;
  m.range_max = 30.0;
  std::mt19937 rng(3);
  IcpOdometry lo(p);
  Pose2D truth, odom, prev_est;
  Estimate e = lo.process(0.0, scanAt(world, truth, m, rng), odom);
  int degenerate = 0;
  for (int k = 1; k <= 150; ++k) {
    const Pose2D step{0.01, 0.0, 0.0};
    truth = compose(truth, step);
    odom = compose(odom, Pose2D{0.0105, 0.0, 0.0});  // odometry over-reads by 5 %
    const Pose2D odom_prev_est = e.pose;
    e = lo.process(k / 75.0, scanAt(world, truth, m, rng), odom);
    ASSERT_NE(e.status, MatchStatus::kFallback) << e.detail;
    degenerate += e.status == MatchStatus::kDegenerate;
    // no jump: each step follows the odometry increment along the corridor within 2 mm
    EXPECT_NEAR(e.pose.x - odom_prev_est.x, 0.0105, 0.002) << "scan " << k;
  }
  EXPECT_GE(degenerate, 148);
  EXPECT_NE(lo.last().detail.find("degenerate_min_constraints"), std::string::npos);
  // across the corridor (y) and in heading the laser holds the pose; along it, odometry does
  EXPECT_LT(std::abs(e.pose.y), 0.005);
  EXPECT_LT(std::abs(e.pose.theta), 0.2 * kDeg);
  EXPECT_NEAR(e.pose.x, odom.x, 0.002);  // odometry's 5 % over-reading is kept, not hidden
  EXPECT_GT(e.covariance(0, 0), 10.0 * e.covariance(1, 1));
  // the same motion in the room: far smaller uncertainty along x
  IcpOdometry room(p);
  const synth::World rw = synth::roomWorld();
  Pose2D t2, o2;
  Estimate r = room.process(0.0, scanAt(rw, t2, m, rng), o2);
  for (int k = 1; k <= 150; ++k) {
    t2 = compose(t2, Pose2D{0.01, 0.0, 0.0});
    o2 = compose(o2, Pose2D{0.0105, 0.0, 0.0});
    r = room.process(k / 75.0, scanAt(rw, t2, m, rng), o2);
  }
  EXPECT_EQ(r.status, MatchStatus::kOk);
  EXPECT_GT(e.covariance(0, 0), 10.0 * r.covariance(0, 0));
}

TEST(IcpOdometry, FallsBackOnOdometryWithInflatedCovarianceAndNoJump) {
  IcpOdometryParams p;
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;
  std::mt19937 rng(4);
  IcpOdometry lo(p);
  Pose2D truth, odom;
  double t = 0.0;
  Estimate e = lo.process(t, scanAt(world, truth, m, rng), odom);
  for (int k = 0; k < 10; ++k) {
    truth = compose(truth, Pose2D{0.01, 0, 0.002});
    odom = compose(odom, Pose2D{0.01, 0, 0.002});
    e = lo.process(t += 0.02, scanAt(world, truth, m, rng), odom);
    ASSERT_EQ(e.status, MatchStatus::kOk) << e.detail;
  }
  const Estimate good = e;
  // a blinded scan: only a handful of valid beams
  synth::LaserModel blind = m;
  blind.range_max = 0.06;
  truth = compose(truth, Pose2D{0.01, 0, 0.002});
  odom = compose(odom, Pose2D{0.01, 0, 0.002});
  e = lo.process(t += 0.02, scanAt(world, truth, blind, rng), odom);
  EXPECT_EQ(e.status, MatchStatus::kFallback);
  EXPECT_NE(e.detail.find("valid points"), std::string::npos) << e.detail;
  const Pose2D expected = compose(good.pose, laser_odom::between(good.odom, odom));
  EXPECT_LT(transErr(e.pose, expected), 1e-9);  // exactly odometry: no jump
  EXPECT_GT(e.covariance.trace(), good.covariance.trace());
  // then a scan whose odometry guess is 0.5 m off: ICP would have to jump, it is refused
  truth = compose(truth, Pose2D{0.01, 0, 0.0});
  odom = compose(odom, Pose2D{0.51, 0, 0.0});
  const Estimate before = e;
  e = lo.process(t += 0.02, scanAt(world, truth, m, rng), odom);
  EXPECT_EQ(e.status, MatchStatus::kFallback);
  EXPECT_LT(transErr(e.pose, compose(before.pose, Pose2D{0.51, 0, 0})), 1e-9);
  // and it recovers on the next good scan
  truth = compose(truth, Pose2D{0.01, 0, 0.0});
  odom = compose(odom, Pose2D{0.01, 0, 0.0});
  e = lo.process(t += 0.02, scanAt(world, truth, m, rng), odom);
  EXPECT_NE(e.status, MatchStatus::kFallback) << e.detail;
}

TEST(IcpOdometry, RefusesScansOutOfTimeOrderAndNonFiniteInput) {
  IcpOdometry lo{IcpOdometryParams()};
  const synth::World world = synth::roomWorld();
  synth::LaserModel m;
  std::mt19937 rng(5);
  lo.process(1.0, scanAt(world, Pose2D(), m, rng), Pose2D());
  EXPECT_THROW(lo.process(1.0, scanAt(world, Pose2D(), m, rng), Pose2D()), std::invalid_argument);
  EXPECT_THROW(lo.process(2.0, scanAt(world, Pose2D(), m, rng), Pose2D{NAN, 0, 0}),
               std::invalid_argument);
}

TEST(IcpOdometry, LaneExperimentMeetsTheAccuracyBound) {
  const synth::World world = synth::laneWorld();
  synth::LaserModel m;
  std::mt19937 rng(11);
  synth::LaneMotion motion;
  const auto samples = synth::simulateMotion(motion, synth::DriftingOdometry(), 0.001, rng);
  IcpOdometry lo{IcpOdometryParams()};
  double se_t = 0, se_a = 0, so_t = 0, so_a = 0;
  int n = 0, fallbacks = 0, degenerate = 0;
  double next = 0.0;
  for (const auto& s : samples) {
    if (s.t + 1e-9 < next) continue;
    next += 1.0 / 75.0;
    const Estimate e = lo.process(s.t, scanAt(world, s.truth, m, rng), s.odom);
    fallbacks += e.status == MatchStatus::kFallback;
    degenerate += e.status == MatchStatus::kDegenerate;
    se_t += std::pow(transErr(e.pose, s.truth), 2);
    se_a += std::pow(yawErr(e.pose, s.truth), 2);
    so_t += std::pow(transErr(s.odom, s.truth), 2);
    so_a += std::pow(yawErr(s.odom, s.truth), 2);
    ++n;
  }
  const double rmse_t = std::sqrt(se_t / n), rmse_a = std::sqrt(se_a / n) / kDeg;
  const double odom_t = std::sqrt(so_t / n), odom_a = std::sqrt(so_a / n) / kDeg;
  RecordProperty("rmse_trans_m", std::to_string(rmse_t));
  RecordProperty("rmse_yaw_deg", std::to_string(rmse_a));
  std::cout << "lane: laser_odom RMSE " << rmse_t << " m " << rmse_a << " deg; odometry " << odom_t
            << " m " << odom_a << " deg; " << n << " scans, " << fallbacks << " fallbacks, "
            << degenerate << " degenerate\n";
  EXPECT_LE(rmse_t, 0.03);
  EXPECT_LE(rmse_a, 0.5);
  EXPECT_GE(odom_t, 10.0 * rmse_t);
  EXPECT_GE(odom_a, 10.0 * rmse_a);
  EXPECT_EQ(fallbacks, 0);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
