// The offline runner and the evaluation script end to end (no master): the lane fixture bag and
// the CARMEN log through `offline`, then scripts/evaluate.py on its TUM output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>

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

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
