// sim_ros::PublishStats: the simulator's per-topic publish counts (~stats_file).
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "auriga_trailers/sim_ros/publish_stats.h"

using auriga_trailers::sim_ros::PublishStats;

TEST(PublishStats, CountsPerTopic) {
  PublishStats s;
  EXPECT_EQ(s.count("/scan"), 0u);
  EXPECT_EQ(s.toYaml(), "{}\n");
  for (int i = 0; i < 3; ++i) s.add("/scan");
  s.add("/tf", 5);
  EXPECT_EQ(s.count("/scan"), 3u);
  EXPECT_EQ(s.count("/tf"), 5u);
  EXPECT_EQ(s.counts().size(), 2u);
  EXPECT_EQ(s.summary(), "/scan 3, /tf 5");
}

TEST(PublishStats, WritesYamlMapping) {
  PublishStats s;
  s.add("/front_camera/image_raw", 300);
  s.add("/ground_truth/trailer_2", 2500);
  char dir[] = "/tmp/publish_stats_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/stats.yaml";
  s.writeYaml(path);
  const YAML::Node y = YAML::LoadFile(path);
  ASSERT_TRUE(y.IsMap());
  EXPECT_EQ(y.size(), 2u);
  EXPECT_EQ(y["/front_camera/image_raw"].as<std::uint64_t>(), 300u);
  EXPECT_EQ(y["/ground_truth/trailer_2"].as<std::uint64_t>(), 2500u);
  std::ifstream tmp(path + ".tmp");
  EXPECT_FALSE(tmp.good());  // renamed, not left behind
  std::remove(path.c_str());
  rmdir(dir);
}

TEST(PublishStats, UnwritablePathThrows) {
  PublishStats s;
  s.add("/odom");
  try {
    s.writeYaml("/nonexistent/dir/stats.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/stats.yaml"), std::string::npos);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
