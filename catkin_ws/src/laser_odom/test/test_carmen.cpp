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
      const laser_odom::Pose2D w = poses[k] * laser_odom::Pose2D(xs[i], ys[i], 0.0);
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
