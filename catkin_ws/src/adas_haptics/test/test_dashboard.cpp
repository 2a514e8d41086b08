// Dashboard composition, ROS-free: parameters, warning levels at the documented margins, the
// predicted path and where it is drawn, NO SIGNAL panels, the stop banner. No roscore.
#include <auriga_trailers/camera_renderer.h>
#include <auriga_trailers/vehicle_config.h>
#include <gtest/gtest.h>

#include <cmath>

#include "adas_haptics/dashboard.h"

namespace db = adas_haptics::dashboard;
namespace cam = auriga_trailers::camera;

namespace {
constexpr double kDeg = M_PI / 180.0;

db::DashboardParams shipped() {
  return db::loadDashboardParams(std::string(CONFIG_DIR) + "/adas/dashboard.yaml");
}

bool sameColour(const cv::Vec3b& p, const cv::Scalar& c, int tol = 2) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(p[i] - static_cast<int>(c[i])) > tol) return false;
  return true;
}

int countColour(const cv::Mat& img, const cv::Rect& r, const cv::Scalar& c) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) n += sameColour(img.at<cv::Vec3b>(y, x), c) ? 1 : 0;
  return n;
}

db::StateView reverseState() {
  db::StateView s;
  s.valid = true;
  s.direction = -1;
  s.leading_unit = "sprayer";
  s.g_m = 0.4;
  s.g_s = 0.2;
  s.v_s = 0.25;
  s.wheel_angle = 30 * kDeg;
  s.wheel_limit = 60 * kDeg;
  s.pedal = 0.5;
  s.hitch_angles = {10 * kDeg, -12 * kDeg};
  s.hitch_limits = {50 * kDeg, 50 * kDeg};
  s.hitch_margins = {40 * kDeg, 38 * kDeg};
  return s;
}

/// The simulator's rear camera (sim_params.cpp defaults for a trailer 1.5 m high, front 0.6 m).
cam::CameraParams rearCamera() {
  cam::CameraParams p;
  p.mount.x = 0.3;
  p.mount.z = 2.4;
  p.mount.yaw = M_PI;
  p.ptz_initial.tilt = 40 * kDeg;
  p.hfov = 70 * kDeg;
  return p;
}
}  // namespace

TEST(DashboardParams, ShippedFileLoadsAndBadValuesNameTheKey) {
  const db::DashboardParams p = shipped();
  EXPECT_EQ(p.width, 960);
  EXPECT_NEAR(p.hitch_warn_margin, 15 * kDeg, 1e-12);
  EXPECT_NEAR(p.hitch_danger_margin, 5 * kDeg, 1e-12);
  EXPECT_EQ(p.view, db::View::kAuto);
  auto refused = [](const std::string& yaml, const std::string& key) {
    try {
      db::parseDashboardParams(yaml);
    } catch (const auriga_trailers::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT TRUE;
}
