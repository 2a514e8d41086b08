// CARMEN reader and the real SICK data of ../shared/data (Intel Research Lab slice).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <set>

#include "laser_odom/carmen_reader.h"
#include "laser_odom/icp_odometry.h"

namespace {
const std::string kLog = std::string(SHARED_DATA_DIR) + "/intel_lab_room_slice.log";

bool exists(const std::string& f) {
  struct stat st;
  return stat(f.c_str(), &st) == 0;
}

/// Occupied cells of `cell` [m] hit by the scans drawn from `poses`: a consistent map is crisp.
size_t occupiedCells(const laser_odom::CarmenLog& log, const std::vector<laser_odom::Pose2D>& poses,
                     double cell) {
  std::set<std::pair<long, long>> cells;
  mrpt::obs::CObservation2DRangeScan obs;
  for (size_t k = 0; k < log.scans.size(); ++k) {
    laser_odom::toObservation(log.scans[k], log.geometry, log.laser_pose, 81.0, obs);
    laser_odom::ScanPoints pts;
    laser_odom::scanToPoints(obs, 1, 0.0, pts);
    const auto& xs = pts.map.getPointsBufferRef_x();
    const auto& ys = pts.map.getPointsBufferRef_y();
    for (size_t i = 0; i < xs.size(); ++i) {
      const laser_odom::Pose2D w = compose(poses[k], laser_odom::Pose2D{xs[i], ys[i], 0.0});
      cells.insert(
          {static_cast<long>(std::floor(w.x / cell)), static_cast<long>(std::floor(w.y / cell))});
    }
  }
  return cells.size();
}
}  // namespace

TEST(Carmen, MalformedLinesAreReportedWithTheirLineNumber) {
  const std::string f = "/tmp/laser_odom_bad_carmen.log";
  std::ofstream(f) << "# comment\nPARAM robot x\nFLASER 3 1.0 2.0\n";
  try {
    laser_odom::readCarmenLog(f);
    ADD_FAILURE() << "accepted a truncated FLASER line";
  } catch (const laser_odom::CarmenError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "FLASER 3 1.0 2.0 81.83 0 0 0 1 2 0.5 5.0 host 7.0\n"
                      "FLASER 3 1.0 2.0 3.0 0 0 0 1 2 0.4 4.0 host 6.0\n";
  laser_odom::CarmenOptions three_beams;  // 3 readings: CARMEN has no convention, say it
  three_beams.fov = M_PI / 2;
  const auto log = laser_odom::readCarmenLog(f, three_beams);
  ASSERT_EQ(log.scans.size(), 2u);
  EXPECT_EQ(log.out_of_order, 1);
  EXPECT_DOUBLE_EQ(log.scans[0].stamp, 6.0);  // sorted by the logger's time
  EXPECT_DOUBLE_EQ(log.scans[1].odom.x, 1.0);
  mrpt::obs::CObservation2DRangeScan obs;
  laser_odom::toObservation(log.scans[1], log.geometry, log.laser_pose, 81.0, obs);
  EXPECT_FALSE(obs.getScanRangeValidity(2));  // at the maximum: no return
  EXPECT_TRUE(obs.getScanRangeValidity(0));
  EXPECT_THROW(laser_odom::readCarmenLog("/nonexistent.log"), laser_odom::CarmenError);
  std::remove(f.c_str());
}

TEST(Carmen, RealIntelLabSliceGivesAConsistentMap) {
  if (!exists(kLog)) GTEST_SKIP() << "real data not found at " << kLog << " (../shared/data)";
  const auto log = laser_odom::readCarmenLog(kLog);
  ASSERT_EQ(log.scans.size(), 359u);
  EXPECT_GT(log.out_of_order, 0);  // the README warns that lines are not in time order
  laser_odom::IcpOdometry lo{laser_odom::IcpOdometryParams()};
  mrpt::obs::CObservation2DRangeScan obs;
  std::vector<laser_odom::Pose2D> corrected, odom;
  int ok = 0;
  const laser_odom::Pose2D odom0 = log.scans.front().odom;
  for (const auto& s : log.scans) {
    laser_odom::toObservation(s, log.geometry, log.laser_pose, 81.0, obs);
    const auto e = lo.process(s.stamp, obs, s.odom);
    ok += e.status == laser_odom::MatchStatus::kOk ||
          e.status == laser_odom::MatchStatus::kDegenerate;
    corrected.push_back(laser_odom::between(odom0, e.pose));  // map = odom at the first scan
    odom.push_back(laser_odom::between(odom0, s.odom));
  }
  EXPECT_GE(ok, 340);
  const size_t cells_corrected = occupiedCells(log, corrected, 0.05);
  const size_t cells_odom = occupiedCells(log, odom, 0.05);
  std::cout << "intel slice: " << ok << "/" << log.scans.size() << " matched; occupied 5 cm cells "
            << cells_corrected << " corrected vs " << cells_odom << " odometry\n";
  // the corrected map draws each wall once: less than half the cells of the odometry map
  EXPECT_LT(cells_corrected, cells_odom / 2);
}

namespace {
/// A log of two FLASER lines of `n` readings, every reading 5 m but beam `lit` at 2 m, after
/// `header` (PARAM lines).
std::string writeLog(const std::string& header, int n, int lit) {
  const std::string f = "/tmp/laser_odom_carmen_geometry.log";
  std::ofstream out(f);
  out << header;
  for (int line = 0; line < 2; ++line) {
    out << "FLASER " << n;
    for (int i = 0; i < n; ++i) out << (i == lit ? " 2.0" : " 5.0");
    out << " 0 0 0 0 0 0 " << 100 + line << " host " << 1.0 + line << "\n";
  }
  return f;
}

/// Direction [deg] of beam `lit` in base_link as the core sees it.
double beamDirection(const laser_odom::CarmenLog& log, int lit) {
  mrpt::obs::CObservation2DRangeScan obs;
  laser_odom::toObservation(log.scans[0], log.geometry, log.laser_pose, 81.0, obs);
  laser_odom::ScanPoints pts;
  laser_odom::scanToPoints(obs, 1, 0.0, pts);
  const auto& xs = pts.map.getPointsBufferRef_x();
  const auto& ys = pts.map.getPointsBufferRef_y();
  EXPECT_EQ(static_cast<int>(xs.size()), static_cast<int>(log.scans[0].ranges.size()));
  return std::atan2(ys[lit], xs[lit]) * 180.0 / M_PI;
}

std::string carmenError(const std::string& f, const laser_odom::CarmenOptions& o = {}) {
  try {
    laser_odom::readCarmenLog(f, o);
  } catch (const laser_odom::CarmenError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Carmen, ApertureFromCarmensConventionForAnLms) {
  // 181 and 361 readings: 180 deg in 1 and 0.5 deg steps from the right (-90 deg) to the left;
  // 180 and 360: the same without the last beam
  struct Case {
    int n;
    double step_deg, aperture_deg;
  };
  for (const Case c : {Case{181, 1.0, 180.0}, Case{361, 0.5, 180.0}, Case{180, 1.0, 179.0},
                       Case{360, 0.5, 179.5}}) {
    const auto log = laser_odom::readCarmenLog(writeLog("", c.n, 0));
    EXPECT_NEAR(log.geometry.increment * 180.0 / M_PI, c.step_deg, 1e-9) << c.n;
    EXPECT_NEAR(log.geometry.aperture() * 180.0 / M_PI, c.aperture_deg, 1e-9) << c.n;
    EXPECT_NEAR(log.geometry.start_angle * 180.0 / M_PI, -90.0, 1e-9) << c.n;
    EXPECT_NE(log.geometry.source.find("CARMEN's convention"), std::string::npos);
    const int ahead = static_cast<int>(std::lround(90.0 / c.step_deg));
    EXPECT_NEAR(beamDirection(laser_odom::readCarmenLog(writeLog("", c.n, 0)), 0), -90.0, 1e-4);
    EXPECT_NEAR(beamDirection(laser_odom::readCarmenLog(writeLog("", c.n, ahead)), ahead), 0.0,
                1e-4)
        << c.n;
    EXPECT_NEAR(beamDirection(laser_odom::readCarmenLog(writeLog("", c.n, c.n - 1)), c.n - 1),
                -90.0 + c.aperture_deg, 1e-4)
        << c.n;
  }
}

TEST(Carmen, ApertureFromTheLogsParamLinesOrTheOption) {
  // a 100 deg laser at 0.25 deg (401 readings), from PARAM lines
  const std::string params =
      "PARAM laser_front_laser_fov 100 nohost 0\nPARAM laser_front_laser_resolution 0.25 nohost "
      "0\nPARAM robot_frontlaser_offset 0.2 nohost 0\n";
  const auto log = laser_odom::readCarmenLog(writeLog(params, 401, 200));
  EXPECT_NEAR(log.geometry.aperture() * 180.0 / M_PI, 100.0, 1e-9);
  EXPECT_NE(log.geometry.source.find("PARAM laser_front_laser_fov"), std::string::npos);
  EXPECT_DOUBLE_EQ(log.laser_pose.x, 0.2);
  {  // beam 200 straight ahead, 2 m in front of the laser, 2.2 m in front of base_link
    mrpt::obs::CObservation2DRangeScan obs;
    laser_odom::toObservation(log.scans[0], log.geometry, log.laser_pose, 81.0, obs);
    laser_odom::ScanPoints pts;
    laser_odom::scanToPoints(obs, 1, 0.0, pts);
    EXPECT_NEAR(pts.map.getPointsBufferRef_x()[200], 2.2, 1e-5);
    EXPECT_NEAR(pts.map.getPointsBufferRef_y()[200], 0.0, 1e-5);
  }
  // the same readings without PARAM lines: no convention for 401 readings, the option is needed
  const std::string bare = writeLog("", 401, 200);
  EXPECT_NE(carmenError(bare).find("--carmen-fov"), std::string::npos) << carmenError(bare);
  laser_odom::CarmenOptions fov100;
  fov100.fov = 100.0 * M_PI / 180.0;
  const auto given = laser_odom::readCarmenLog(bare, fov100);
  EXPECT_NEAR(given.geometry.increment * 180.0 / M_PI, 0.25, 1e-9);
  EXPECT_NEAR(beamDirection(given, 200), 0.0, 1e-4);
  // inconsistent files: clear errors naming the file
  const std::string wrong_count = writeLog(params, 361, 0);
  EXPECT_NE(carmenError(wrong_count).find("means 401 readings"), std::string::npos)
      << carmenError(wrong_count);
  EXPECT_NE(carmenError(wrong_count).find(wrong_count), std::string::npos);
  laser_odom::CarmenOptions fov180;
  fov180.fov = M_PI;
  const std::string p100 = writeLog(params, 401, 0);
  EXPECT_NE(carmenError(p100, fov180).find("contradicts"), std::string::npos)
      << carmenError(p100, fov180);
  const std::string half = writeLog("PARAM laser_front_laser_fov 180 nohost 0\n", 181, 0);
  EXPECT_NE(carmenError(half).find("without PARAM"), std::string::npos) << carmenError(half);
  const std::string nan_param = writeLog(
      "PARAM laser_front_laser_fov wide nohost 0\nPARAM laser_front_laser_resolution 1 nohost 0\n",
      181, 0);
  EXPECT_NE(carmenError(nan_param).find("not a number"), std::string::npos);
  {  // two beam counts in one log
    const std::string f = "/tmp/laser_odom_carmen_mixed.log";
    std::ofstream out(f);
    out << "FLASER 3 1 1 1 0 0 0 0 0 0 1 h 1\nFLASER 4 1 1 1 1 0 0 0 0 0 0 1 h 2\n";
    out.close();
    EXPECT_NE(carmenError(f, fov180).find(":2: FLASER line has 4 readings, line 1 has 3"),
              std::string::npos)
        << carmenError(f, fov180);
    std::remove(f.c_str());
  }
  std::ofstream("/tmp/laser_odom_carmen_empty.log") << "# nothing\n";
  EXPECT_NE(carmenError("/tmp/laser_odom_carmen_empty.log").find("no FLASER line"),
            std::string::npos);
  std::remove("/tmp/laser_odom_carmen_empty.log");
  std::remove("/tmp/laser_odom_carmen_geometry.log");
}
