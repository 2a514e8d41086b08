// The offline runner and the evaluation script end to end (no master): the lane fixture bag and
// the CARMEN log through `offline`, then scripts/evaluate.py on its TUM output.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {
std::string run(const std::string& cmd, int& rc) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) {
    rc = -1;
    return out;
  }
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) out += buf;
  rc = pclose(p);
  return out;
}

int lines(const std::string& f) {
  std::ifstream in(f);
  std::string l;
  int n = 0;
  while (std::getline(in, l)) n += !l.empty();
  return n;
}

bool exists(const std::string& f) {
  struct stat st;
  return stat(f.c_str(), &st) == 0;
}

double jsonNumber(const std::string& json, const std::string& key) {
  const auto i = json.find("\"" + key + "\": ");
  return i == std::string::npos ? -1.0 : std::stod(json.substr(i + key.size() + 4));
}
}  // namespace

TEST(Offline, LaneBagToTumMeetsTheBoundAndOdometryIsTenTimesWorse) {
  const std::string bag = std::string(FIXTURE_DIR) + "/laser_odom_lane_synthetic.bag";
  ASSERT_TRUE(exists(bag)) << bag;
  const std::string tum = "/tmp/laser_odom_test_lane.txt", odom = "/tmp/laser_odom_test_odom.txt",
                    out_bag = "/tmp/laser_odom_test_out.bag";
  int rc = 0;
  const std::string log =
      run(std::string(OFFLINE) + " --bag " + bag + " --out-tum " + tum + " --odom-tum " + odom +
              " --out-bag " + out_bag + " --params " + CONFIG_DIR + "/laser_odom.yaml",
          rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("100%"), std::string::npos) << "no progress bar";
  EXPECT_GT(lines(tum), 1400);
  EXPECT_TRUE(exists(out_bag));
  const std::string eval = std::string("/usr/bin/python3 ") + SCRIPTS_DIR + "/evaluate.py --json ";
  const std::string e = run(eval + tum + " --gt-bag " + bag, rc);
  ASSERT_EQ(rc, 0) << e;
  const std::string o = run(eval + odom + " --gt-bag " + bag, rc);
  ASSERT_EQ(rc, 0) << o;
  const double t = jsonNumber(e, "trans_rmse_m"), a = jsonNumber(e, "yaw_rmse_deg");
  const double ot = jsonNumber(o, "trans_rmse_m"), oa = jsonNumber(o, "yaw_rmse_deg");
  std::cout << "offline lane: laser_odom " << t << " m " << a << " deg; odometry " << ot << " m "
            << oa << " deg\n";
  EXPECT_GT(t, 0.0);
  EXPECT_LE(t, 0.03);
  EXPECT_LE(a, 0.5);
  EXPECT_GE(ot, 10.0 * t);
  EXPECT_GE(oa, 10.0 * a);
  // the output bag holds the recorded poses, readable by the evaluation script
  const std::string rec =
      run(eval + tum + " --gt-bag " + out_bag + " --gt-topic /laser_odom/odom", rc);
  EXPECT_EQ(rc, 0) << rec;
  EXPECT_LT(jsonNumber(rec, "trans_rmse_m"), 1e-5);  // the bag's poses are the TUM poses
  std::remove(tum.c_str());
  std::remove(odom.c_str());
  std::remove(out_bag.c_str());
}

TEST(Offline, CarmenLogRunsAndBadInputIsRefused) {
  int rc = 0;
  const std::string log_file = std::string(SHARED_DATA_DIR) + "/intel_lab_room_slice.log";
  if (exists(log_file)) {
    const std::string tum = "/tmp/laser_odom_test_intel.txt";
    const std::string log =
        run(std::string(OFFLINE) + " --carmen " + log_file + " --out-tum " + tum, rc);
    EXPECT_EQ(rc, 0) << log;
    EXPECT_EQ(lines(tum), 359);
    std::remove(tum.c_str());
  }
  run(std::string(OFFLINE) + " --bag /nonexistent.bag --out-tum /tmp/x.txt", rc);
  EXPECT_NE(rc, 0);
  run(std::string(OFFLINE) + " --out-tum /tmp/x.txt", rc);
  EXPECT_NE(rc, 0);
  run(std::string(OFFLINE) + " --bogus 1", rc);
  EXPECT_NE(rc, 0);
}

namespace {
struct Tum {
  double t, x, y, yaw;
};
std::vector<Tum> readTum(const std::string& f) {
  std::vector<Tum> out;
  std::ifstream in(f);
  double t, x, y, z, qx, qy, qz, qw;
  while (in >> t >> x >> y >> z >> qx >> qy >> qz >> qw)
    out.push_back({t, x, y, 2.0 * std::atan2(qz, qw)});
  return out;
}
}  // namespace

TEST(Offline, CarmenLogAsABagGivesTheCarmenPathsTrajectory) {
  // the real slice written into a bag by carmen_to_bag, then offline --bag (the adapter that the
  // nodelet runs: synchronisation, outage detection) against offline --carmen (the core alone)
  const std::string log_file = std::string(SHARED_DATA_DIR) + "/intel_lab_room_slice.log";
  if (!exists(log_file)) GTEST_SKIP() << "real data not found at " << log_file;
  const std::string bag = "/tmp/laser_odom_test_intel.bag", a = "/tmp/laser_odom_test_intel_a.txt",
                    b = "/tmp/laser_odom_test_intel_b.txt";
  int rc = 0;
  const std::string conv = run(std::string(CARMEN_TO_BAG) + " " + log_file + " " + bag, rc);
  ASSERT_EQ(rc, 0) << conv;
  EXPECT_NE(conv.find("56 out of time order"), std::string::npos) << conv;
  EXPECT_NE(conv.find("/scan 359, /odom 359, /tf 359, /tf_static 1"), std::string::npos) << conv;
  const std::string lb = run(std::string(OFFLINE) + " --bag " + bag + " --out-tum " + a, rc);
  ASSERT_EQ(rc, 0) << lb;
  const std::string lc =
      run(std::string(OFFLINE) + " --carmen " + log_file + " --out-tum " + b, rc);
  ASSERT_EQ(rc, 0) << lc;
  EXPECT_EQ(lb.find("ICP_ONLY"), std::string::npos) << lb;
  EXPECT_EQ(lb.find("ODOM_ONLY"), std::string::npos) << lb;
  const auto pa = readTum(a), pb = readTum(b);
  ASSERT_EQ(pa.size(), 359u);
  ASSERT_EQ(pb.size(), 359u);
  double worst = 0.0, worst_yaw = 0.0, step_a = 0.0, step_b = 0.0;
  for (size_t i = 0; i < pa.size(); ++i) {
    ASSERT_NEAR(pa[i].t, pb[i].t, 2e-6) << i;
    worst = std::max(worst, std::hypot(pa[i].x - pb[i].x, pa[i].y - pb[i].y));
    worst_yaw = std::max(worst_yaw, std::abs(std::remainder(pa[i].yaw - pb[i].yaw, 2 * M_PI)));
    if (i > 0) {
      step_a = std::max(step_a, std::hypot(pa[i].x - pa[i - 1].x, pa[i].y - pa[i - 1].y));
      step_b = std::max(step_b, std::hypot(pb[i].x - pb[i - 1].x, pb[i].y - pb[i - 1].y));
    }
  }
  std::cout << "intel slice, bag path vs CARMEN path: largest difference " << worst << " m, "
            << worst_yaw * 180.0 / M_PI << " deg; largest step " << step_a << " m (bag), " << step_b
            << " m (CARMEN)\n";
  EXPECT_LT(worst, 1e-4);  // the TUM files' 1 um resolution, and float angles of the messages
  EXPECT_LT(worst_yaw, 1e-4);
  // no jump: the largest step is the log's own (its odometry steps 0.35 m between two stamps of
  // lines out of time order), not tens of metres
  EXPECT_LT(step_a, 0.4);
  EXPECT_NEAR(step_a, step_b, 1e-4);
  for (const auto& f : {bag, a, b}) std::remove(f.c_str());
  // bad command lines
  run(std::string(CARMEN_TO_BAG) + " /nonexistent.log /tmp/x.bag", rc);
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  run(std::string(CARMEN_TO_BAG) + " " + log_file, rc);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string fov =
      run(std::string(CARMEN_TO_BAG) + " " + log_file + " /tmp/x.bag --fov 0", rc);
  EXPECT_EQ(WEXITSTATUS(rc), 1) << fov;
  EXPECT_NE(fov.find("field of view"), std::string::npos) << fov;
  std::remove("/tmp/x.bag");
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
