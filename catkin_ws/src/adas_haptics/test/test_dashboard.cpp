// Dashboard composition, ROS-free: parameters, warning levels at the documented margins, the
// predicted path and where it is drawn, NO SIGNAL panels, the stop banner. No roscore.
#include <auriga_trailers/camera_renderer.h>
#include <auriga_trailers/vehicle_config.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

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
  EXPECT_TRUE(refused("dashboard: {rate: 0}", "rate"));
  EXPECT_TRUE(refused("dashboard: {width: 50}", "width"));
  EXPECT_TRUE(refused("dashboard: {view: sideways}", "view"));
  EXPECT_TRUE(refused("dashboard: {hitch_warn_margin_deg: 2}", "hitch_warn_margin_deg"));
  EXPECT_TRUE(refused("dashboard: {wheel_danger_fraction: 1.5}", "wheel_danger_fraction"));
  EXPECT_TRUE(refused("dashboard: {camera_timeout: .nan}", "camera_timeout"));
  EXPECT_TRUE(refused("dashboard: {colour: red}", "colour"));
  EXPECT_TRUE(refused("dashboard: {height: 400.5}", "height"));
  // a mapping or a list where a scalar belongs: refused as ConfigError, not a yaml-cpp exception
  EXPECT_TRUE(refused("both", "dashboard"));
  EXPECT_TRUE(refused("dashboard: {view: [front, rear]}", "dashboard.view"));
  EXPECT_TRUE(refused("dashboard: {[rate]: 10}", "dashboard"));
  db::DashboardParams bad = p;
  bad.path_step = -1;
  EXPECT_THROW(db::DashboardComposer{bad}, auriga_trailers::ConfigError);
}

TEST(DashboardLevels, HitchColourChangesAtTheDocumentedMargins) {
  const db::DashboardParams p = shipped();  // 15 deg amber, 5 deg red
  EXPECT_EQ(db::hitchLevel(30 * kDeg, p), db::Level::kOk);
  EXPECT_EQ(db::hitchLevel(15.01 * kDeg, p), db::Level::kOk);
  EXPECT_EQ(db::hitchLevel(14.99 * kDeg, p), db::Level::kWarn);
  EXPECT_EQ(db::hitchLevel(5.01 * kDeg, p), db::Level::kWarn);
  EXPECT_EQ(db::hitchLevel(4.99 * kDeg, p), db::Level::kDanger);
  EXPECT_EQ(db::hitchLevel(-1 * kDeg, p), db::Level::kDanger);
  EXPECT_EQ(db::hitchLevel(NAN, p), db::Level::kDanger);
  // Wheel against its bound: amber from 80 %, red from 97 %.
  EXPECT_EQ(db::wheelLevel(47.9 * kDeg, 60 * kDeg, p), db::Level::kOk);
  EXPECT_EQ(db::wheelLevel(-48.1 * kDeg, 60 * kDeg, p), db::Level::kWarn);
  EXPECT_EQ(db::wheelLevel(58.3 * kDeg, 60 * kDeg, p), db::Level::kDanger);
  EXPECT_EQ(db::wheelLevel(10 * kDeg, 0.0, p), db::Level::kDanger);
}

TEST(DashboardLevels, ComposedGaugesTakeTheLevelColour) {
  db::DashboardParams p = shipped();
  db::DashboardComposer c(p);
  db::DashboardInput in;
  in.state = reverseState();
  const int cols = 4, cw = p.width / cols;
  const cv::Rect hitch2(3 * cw, c.stripTop(), cw, p.height - c.stripTop());
  const db::Level want[] = {db::Level::kOk, db::Level::kWarn, db::Level::kDanger};
  const double margin_deg[] = {20.0, 10.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    in.state.hitch_angles[1] = -(50 - margin_deg[i]) * kDeg;
    in.state.hitch_margins[1] = margin_deg[i] * kDeg;
    const cv::Mat& img = c.compose(in);
    ASSERT_EQ(c.lastStats().hitches.size(), 2u);
    EXPECT_EQ(c.lastStats().hitches[0], db::Level::kOk);
    EXPECT_EQ(c.lastStats().hitches[1], want[i]) << margin_deg[i];
    for (int j = 0; j < 3; ++j) {
      const int n = countColour(img, hitch2, db::colourOf(want[j]));
      if (j == i)
        EXPECT_GT(n, 500) << "hitch 2 gauge not in the " << db::toString(want[j]) << " colour";
      else
        EXPECT_EQ(n, 0) << "hitch 2 gauge shows " << db::toString(want[j]) << " at margin "
                        << margin_deg[i];
    }
  }
  in.state.wheel_angle = 59 * kDeg;
  c.compose(in);
  EXPECT_EQ(c.lastStats().wheel, db::Level::kDanger);
}

TEST(DashboardState, WheelHeldPastItsBoundIsShownAndIsNotAStop) {
  const db::DashboardParams p = shipped();
  db::DashboardComposer c(p);
  db::DashboardInput in;
  in.state = reverseState();
  const int cw = p.width / 4;
  const cv::Rect wheel_col(0, c.stripTop(), cw, p.height - c.stripTop());
  const cv::Scalar red = db::colourOf(db::Level::kDanger);
  // Inside the bound: no badge.
  c.compose(in);
  EXPECT_FALSE(c.lastStats().wheel_at_bound);
  const int red_inside = countColour(c.compose(in), wheel_col, red);
  EXPECT_EQ(red_inside, 0);
  // Leaning on it at 70 deg of 60: g_s held at g_m, the badge over the wheel gauge, the marker on
  // the bound pushed against, the gauge red -- and no stop banner.
  in.state.wheel_angle = 70 * kDeg;
  in.state.g_s = in.state.g_m;
  in.state.wheel_at_limit = true;
  const cv::Mat& img = c.compose(in);
  const db::ComposeStats& st = c.lastStats();
  EXPECT_TRUE(st.wheel_at_bound);
  EXPECT_FALSE(st.stop_banner);
  EXPECT_EQ(st.wheel, db::Level::kDanger);
  ASSERT_GT(st.wheel_badge.area(), 0);
  EXPECT_TRUE((wheel_col & st.wheel_badge) == st.wheel_badge) << "badge outside the wheel column";
  EXPECT_GT(countColour(img, st.wheel_badge, red), st.wheel_badge.area() / 2);
  int white = 0;  // its text
  for (int y = st.wheel_badge.y; y < st.wheel_badge.y + st.wheel_badge.height; ++y)
    for (int x = st.wheel_badge.x; x < st.wheel_badge.x + st.wheel_badge.width; ++x)
      white += sameColour(img.at<cv::Vec3b>(y, x), cv::Scalar(255, 255, 255), 30) ? 1 : 0;
  EXPECT_GT(white, 20);
  // The marker on the left end of the bar (+ = left): red pixels left of the bar's middle
  // outside the filled part are there.
  const cv::Rect left_edge(8, c.stripTop(), 8, p.height - c.stripTop());
  EXPECT_GT(countColour(img, left_edge, red), 20);
}

TEST(DashboardState, EnvelopeSteeringIsShownOverTheCurvatureGauge) {
  const db::DashboardParams p = shipped();
  db::DashboardComposer c(p);
  db::DashboardInput in;
  in.state = reverseState();
  const int cw = p.width / 4;
  const cv::Rect curvature_col(cw, c.stripTop(), cw, p.height - c.stripTop());
  const cv::Scalar warn = db::colourOf(db::Level::kWarn);
  c.compose(in);
  EXPECT_FALSE(c.lastStats().envelope_badge);
  const int warn_before = countColour(c.compose(in), curvature_col, warn);
  // The wheel asks full lock, the envelope admits [-0.2, 0.25] and applies 0.25.
  in.state.envelope_active = true;
  in.state.g_request = in.state.g_m;
  in.state.g_lower = -0.2;
  in.state.g_upper = 0.25;
  in.state.g_s = 0.25;
  const cv::Mat& img = c.compose(in);
  const db::ComposeStats& st = c.lastStats();
  EXPECT_TRUE(st.envelope_badge);
  EXPECT_FALSE(st.stop_banner);
  ASSERT_GT(st.curvature_badge.area(), 0);
  EXPECT_TRUE((curvature_col & st.curvature_badge) == st.curvature_badge)
      << "badge outside the curvature column";
  EXPECT_GT(countColour(img, st.curvature_badge, warn), st.curvature_badge.area() / 2);
  EXPECT_GT(countColour(img, curvature_col, warn), warn_before + st.curvature_badge.area() / 2);
  // Recovering (nothing admissible): the badge turns red.
  in.state.envelope_safe = false;
  const cv::Mat& img2 = c.compose(in);
  EXPECT_GT(countColour(img2, c.lastStats().curvature_badge, db::colourOf(db::Level::kDanger)),
            c.lastStats().curvature_badge.area() / 2);
}

TEST(DashboardPath, ArcsInTheLeadingUnitsFrame) {
  // Forward, straight: along +x.
  auto p = db::predictedPath(0.0, 1, 5.0, 0.1);
  ASSERT_EQ(p.size(), 51u);
  EXPECT_NEAR(p.back().x(), 5.0, 1e-12);
  EXPECT_NEAR(p.back().y(), 0.0, 1e-12);
  // Forward, left turn of radius 2 m: a quarter circle after pi m.
  p = db::predictedPath(0.5, 1, M_PI, M_PI / 100);
  EXPECT_NEAR(p.back().x(), 2.0, 1e-9);
  EXPECT_NEAR(p.back().y(), 2.0, 1e-9);
  // Reverse: the driver faces backwards; a left turn of the wheel goes to the driver's left,
  // which is the unit's right, behind it.
  p = db::predictedPath(0.5, -1, M_PI, M_PI / 100);
  EXPECT_NEAR(p.back().x(), -2.0, 1e-9);
  EXPECT_NEAR(p.back().y(), -2.0, 1e-9);
  // Every step is path_step long (arc length ~ chord for small steps).
  for (std::size_t i = 1; i < p.size(); ++i)
    EXPECT_NEAR((p[i] - p[i - 1]).norm(), M_PI / 100, 1e-4);
  EXPECT_TRUE(db::predictedPath(NAN, 1, 5, 0.1).empty());
  EXPECT_TRUE(db::predictedPath(0.1, 1, 5, 0).empty());
}

TEST(DashboardPath, DrawnWhereTheCameraModelProjectsIt) {
  db::DashboardParams p = shipped();
  p.path_width = 0.1;
  db::DashboardComposer c(p);
  const cam::CameraParams cp = rearCamera();
  db::DashboardInput in;
  in.state = reverseState();
  in.rear.name = "rear camera";
  in.rear.image = cv::Mat(cp.height, cp.width, CV_8UC3, cv::Scalar(90, 90, 90));
  in.rear.age = 0.05;
  in.rear.have_geometry = true;
  in.rear.on_leading_unit = true;
  in.rear.k = cam::intrinsicsFor(cp, 1.0);
  in.rear.optical_in_unit = cam::opticalInUnit(cp.mount, cp.ptz_initial);
  const cv::Mat& img = c.compose(in);
  if (const char* out = std::getenv("DASHBOARD_PNG")) cv::imwrite(out, img);
  ASSERT_EQ(c.lastStats().panels, 1);
  EXPECT_EQ(c.lastStats().missing, 0);
  EXPECT_GT(c.lastStats().path_pieces, 10);
  const cv::Rect r = c.lastStats().panel_rects.at(0);
  const double sx = static_cast<double>(r.width) / cp.width;
  const double sy = static_cast<double>(r.height) / cp.height;
  ASSERT_NEAR(sx, sy, 0.002);  // letterboxed: the aspect ratio is kept (to the pixel)
  // The path at 2.5, 3.5 and 4.5 m, projected by the camera model at the image's resolution and
  // scaled into the panel: the dashboard's path colour is there (within 1 px).
  const auto path = db::predictedPath(in.state.g_s, -1, 5.0, 0.1);
  int checked = 0;
  for (int i : {25, 35, 45}) {
    const auto px = cam::projectPoint(in.rear.k, in.rear.optical_in_unit,
                                      Eigen::Vector3d(path[i].x(), path[i].y(), 0.0));
    ASSERT_TRUE(px.has_value());
    const int u = r.x + static_cast<int>(std::lround((px->x() + 0.5) * sx - 0.5));
    const int v = r.y + static_cast<int>(std::lround((px->y() + 0.5) * sy - 0.5));
    if (v >= c.stripTop() - 1 || u < 0 || u >= p.width || v < 0) continue;  // under the gauges
    ++checked;
    EXPECT_GT(countColour(img, cv::Rect(u - 1, v - 1, 3, 3), db::pathColour()), 0)
        << "no path colour at (" << u << ", " << v << ") for s = " << 0.1 * i << " m";
  }
  EXPECT_GE(checked, 2) << "the path points should be in view of the rear camera";
  // Beyond its far end (5 m, at s = 4.5 m already near v = 137 px) and on the other side of the
  // image: no path colour.
  EXPECT_EQ(countColour(img, cv::Rect(r.x, r.y + 40, r.width, 60), db::pathColour()), 0);
  EXPECT_EQ(countColour(img, cv::Rect(r.x + r.width * 3 / 4, r.y, r.width / 4, r.height),
                        db::pathColour()),
            0);
  // Not drawn into a camera that is not on the leading unit.
  in.rear.on_leading_unit = false;
  c.compose(in);
  EXPECT_EQ(c.lastStats().path_pieces, 0);
}

TEST(DashboardCameras, MissingOrStaleFramesShowNoSignalAndComeBack) {
  const db::DashboardParams p = shipped();
  db::DashboardComposer c(p);
  db::DashboardInput in;
  in.state = reverseState();
  in.rear.name = "rear camera";
  const cv::Scalar green(0, 255, 0);
  auto greenShare = [&](const cv::Mat& img) {
    return countColour(img, cv::Rect(0, 0, p.width, c.stripTop()), green) /
           static_cast<double>(p.width * c.stripTop());
  };
  c.compose(in);  // never received
  EXPECT_EQ(c.lastStats().missing, 1);
  in.rear.image = cv::Mat(480, 640, CV_8UC3, green);
  in.rear.age = 0.1;
  EXPECT_GT(greenShare(c.compose(in)), 0.5);
  EXPECT_EQ(c.lastStats().missing, 0);
  in.rear.age = p.camera_timeout + 0.1;  // stale
  EXPECT_EQ(greenShare(c.compose(in)), 0.0);
  EXPECT_EQ(c.lastStats().missing, 1);
  in.rear.age = 0.0;  // back
  EXPECT_GT(greenShare(c.compose(in)), 0.5);
  in.rear.image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(3));  // wrong type: not a crash
  c.compose(in);
  EXPECT_EQ(c.lastStats().missing, 1);
  // Forward: the front camera; both: two panels.
  in.state.direction = 1;
  c.compose(in);
  EXPECT_EQ(c.camerasFor(1), 1);
  db::DashboardParams both = p;
  both.view = db::View::kBoth;
  db::DashboardComposer c2(both);
  in.front.image = cv::Mat(480, 640, CV_8UC3, green);
  in.front.age = 0.0;
  c2.compose(in);
  EXPECT_EQ(c2.lastStats().panels, 2);
  EXPECT_EQ(c2.lastStats().missing, 1);
}

TEST(DashboardState, StopBannerAndBadNumbersDoNotCrash) {
  db::DashboardComposer c(shipped());
  db::DashboardInput in;
  c.compose(in);  // no state at all
  EXPECT_FALSE(c.lastStats().stop_banner);
  in.state = reverseState();
  in.state.stopped = true;
  in.state.stop_reason = 5;
  in.state.stop_detail = "hitch_2 = -49.5 deg at its limit";
  const cv::Mat& img = c.compose(in);
  EXPECT_TRUE(c.lastStats().stop_banner);
  EXPECT_GT(
      countColour(img, cv::Rect(0, 0, img.cols, img.rows / 4), db::colourOf(db::Level::kDanger)),
      5000);
  in.state.g_s = NAN;
  in.state.wheel_angle = INFINITY;
  in.state.hitch_margins = {NAN};  // fewer margins than angles
  in.state.stop_reason = 200;      // unknown reason
  EXPECT_NO_THROW(c.compose(in));
  EXPECT_EQ(c.lastStats().wheel, db::Level::kDanger);
  EXPECT_EQ(c.lastStats().hitches.at(0), db::Level::kDanger);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(DashboardState, HitchSourceBadgeSaysWhichSourceTheAdasUses) {
  db::StateView s = reverseState();
  EXPECT_TRUE(db::hitchBadge(s).text.empty()) << "no source stated: no badge";
  s.hitch_source = "draw_wire";
  EXPECT_EQ(db::hitchBadge(s).text, "HITCH: DRAW-WIRE");
  EXPECT_EQ(db::hitchBadge(s).level, db::Level::kOk);
  s.hitch_degraded = true;  // the camera set aside
  EXPECT_EQ(db::hitchBadge(s).text, "HITCH: DRAW-WIRE (DEGRADED)");
  EXPECT_EQ(db::hitchBadge(s).level, db::Level::kWarn);
  s.hitch_source = "camera";
  EXPECT_EQ(db::hitchBadge(s).text, "HITCH: CAMERA (DEGRADED)");
  EXPECT_EQ(db::hitchBadge(s).level, db::Level::kWarn);
  s.hitch_source = "none";
  s.hitch_degraded = false;
  EXPECT_EQ(db::hitchBadge(s).text, "HITCH: NONE");
  EXPECT_EQ(db::hitchBadge(s).level, db::Level::kDanger);
  s.valid = false;
  EXPECT_TRUE(db::hitchBadge(s).text.empty());

  // Drawn top-right in the level's colour, beside the header, not over the strip.
  const db::DashboardParams p = shipped();
  db::DashboardComposer c(p);
  db::DashboardInput in;
  in.state = reverseState();
  in.state.hitch_source = "camera";
  in.state.hitch_degraded = true;
  const cv::Mat& img = c.compose(in);
  const db::ComposeStats& st = c.lastStats();
  EXPECT_EQ(st.hitch_badge, "HITCH: CAMERA (DEGRADED)");
  ASSERT_GT(st.hitch_badge_rect.area(), 0);
  EXPECT_GT(st.hitch_badge_rect.x, p.width / 2);
  EXPECT_LT(st.hitch_badge_rect.y + st.hitch_badge_rect.height, c.stripTop());
  EXPECT_TRUE((st.hitch_badge_rect & cv::Rect(0, 0, p.width, p.height)) == st.hitch_badge_rect);
  EXPECT_GT(countColour(img, st.hitch_badge_rect, db::colourOf(db::Level::kWarn)),
            st.hitch_badge_rect.area() / 2);
  EXPECT_FALSE(st.stop_banner);
  in.state.hitch_source = "none";
  in.state.hitch_degraded = false;
  in.state.stopped = true;
  in.state.stop_reason = 11;
  const cv::Mat& img2 = c.compose(in);
  EXPECT_EQ(c.lastStats().hitch_badge, "HITCH: NONE");
  EXPECT_GT(countColour(img2, c.lastStats().hitch_badge_rect, db::colourOf(db::Level::kDanger)),
            c.lastStats().hitch_badge_rect.area() / 2);
}
