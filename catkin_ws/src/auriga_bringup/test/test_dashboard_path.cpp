// rostest: the predicted path the dashboard draws matches the path the simulator then drives.
// At t0 (settled, constant command) the test takes the dashboard's predicted path of the last
// trailer (dashboard/predicted_path, in trailer_2 at t0), the rear camera's intrinsics
// (camera_info) and pose on the trailer (TF trailer_2 -> rear_camera_optical), then records the
// trailer's ground truth until it has driven 3.2 m. Both paths, at 1, 2 and 3 m of travel, are
// projected with the camera model (the one the dashboard draws with); their pixel distance must
// be below ~tolerance_px; and the dashboard image composed at t0 has the path's colour where the
// driven path projects (scaled into the camera panel, whose place the same composer computes).
#include <adas_haptics/AdasState.h>
#include <auriga_trailers/camera_renderer.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <vector>

#include "adas_haptics/dashboard.h"

namespace cam = auriga_trailers::camera;
namespace db = adas_haptics::dashboard;

namespace {
struct GtSample {
  double t, x, y, yaw;
};
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}
}  // namespace

TEST(DashboardPath, PredictedPathMatchesTheDrivenPathInTheImage) {
  ros::NodeHandle nh, pnh("~");
  double settle = 6.0, tol = 5.0;
  pnh.getParam("settle_time", settle);
  pnh.getParam("tolerance_px", tol);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf, nh);
  std::vector<GtSample> gt;
  nav_msgs::Path path;
  sensor_msgs::CameraInfo info;
  adas_haptics::AdasState state;
  bool have_info = false, have_state = false;
  sensor_msgs::Image dash;
  auto s1 = nh.subscribe<nav_msgs::Odometry>(
      "ground_truth/trailer_2", 200, [&](const nav_msgs::Odometry::ConstPtr& m) {
        gt.push_back({m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y,
                      yawOf(m->pose.pose.orientation)});
      });
  auto s2 = nh.subscribe<nav_msgs::Path>("dashboard/predicted_path", 2,
                                         [&](const nav_msgs::Path::ConstPtr& m) { path = *m; });
  auto s3 = nh.subscribe<sensor_msgs::CameraInfo>("rear_camera/camera_info", 2,
                                                  [&](const sensor_msgs::CameraInfo::ConstPtr& m) {
                                                    info = *m;
                                                    have_info = true;
                                                  });
  auto s4 = nh.subscribe<adas_haptics::AdasState>("adas/state", 2,
                                                  [&](const adas_haptics::AdasState::ConstPtr& m) {
                                                    state = *m;
                                                    have_state = true;
                                                  });
  auto s5 = nh.subscribe<sensor_msgs::Image>(
      "dashboard/image", 2, [&](const sensor_msgs::Image::ConstPtr& m) { dash = *m; });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(100);
  auto spinUntil = [&](auto done) {
    while (ros::ok() && ros::WallTime::now() < deadline && !done())
      ros::WallDuration(0.005).sleep(), ros::spinOnce();
  };
  // 1. Settle, then freeze the prediction at t0.
  spinUntil([&] {
    return !gt.empty() && gt.back().t - gt.front().t > settle && have_info && have_state &&
           !path.poses.empty() && !state.stopped && !dash.data.empty() &&
           (dash.header.stamp - path.header.stamp).toSec() > -0.15;
  });
  ASSERT_FALSE(gt.empty()) << "no ground truth";
  ASSERT_TRUE(have_info) << "no rear camera_info";
  ASSERT_FALSE(path.poses.empty()) << "no dashboard/predicted_path";
  ASSERT_FALSE(state.stopped) << state.stop_detail;
  const nav_msgs::Path predicted = path;
  const sensor_msgs::Image image = dash;
  ASSERT_EQ(image.encoding, "bgr8");
  EXPECT_NEAR((image.header.stamp - predicted.header.stamp).toSec(), 0.0, 0.15);
  EXPECT_EQ(predicted.header.frame_id, "trailer_2");
  const double t0 = predicted.header.stamp.toSec();
  geometry_msgs::TransformStamped cam_tf;
  try {
    cam_tf =
        tf.lookupTransform("trailer_2", info.header.frame_id, ros::Time(0), ros::Duration(2.0));
  } catch (const tf2::TransformException& e) {
    FAIL() << e.what();
  }
  const auto& q = cam_tf.transform.rotation;
  const auto& p = cam_tf.transform.translation;
  const Eigen::Isometry3d optical =
      Eigen::Translation3d(p.x, p.y, p.z) * Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
  cam::Intrinsics k;
  k.width = static_cast<int>(info.width);
  k.height = static_cast<int>(info.height);
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  // 2. Drive on for 3.2 m of ground truth after t0.
  std::size_t i0 = 0;
  double travelled = 0;
  spinUntil([&] {
    while (i0 + 1 < gt.size() && gt[i0 + 1].t <= t0) ++i0;
    if (gt.back().t <= t0) return false;
    double d = 0;
    for (std::size_t i = i0 + 1; i < gt.size(); ++i)
      d += std::hypot(gt[i].x - gt[i - 1].x, gt[i].y - gt[i - 1].y);
    travelled = d;
    return d > 3.2;
  });
  ASSERT_GT(travelled, 3.2) << "the trailer did not drive 3.2 m";
  ASSERT_FALSE(state.stopped) << state.stop_detail;
  // Ground truth in the trailer's frame at t0, by travelled distance.
  const GtSample o = gt[i0];
  auto inT0 = [&](const GtSample& s) {
    const double dx = s.x - o.x, dy = s.y - o.y, c = std::cos(o.yaw), sn = std::sin(o.yaw);
    return Eigen::Vector2d(c * dx + sn * dy, -sn * dx + c * dy);
  };
  auto gtAt = [&](double dist) {
    double d = 0;
    for (std::size_t i = i0 + 1; i < gt.size(); ++i) {
      const double seg = std::hypot(gt[i].x - gt[i - 1].x, gt[i].y - gt[i - 1].y);
      if (d + seg >= dist) {
        const double f = seg > 0 ? (dist - d) / seg : 0;
        return Eigen::Vector2d((1 - f) * inT0(gt[i - 1]) + f * inT0(gt[i]));
      }
      d += seg;
    }
    return inT0(gt.back());
  };
  auto predAt = [&](double dist) {
    double d = 0;
    for (std::size_t i = 1; i < predicted.poses.size(); ++i) {
      const auto& a = predicted.poses[i - 1].pose.position;
      const auto& b = predicted.poses[i].pose.position;
      const double seg = std::hypot(b.x - a.x, b.y - a.y);
      if (d + seg >= dist) {
        const double f = seg > 0 ? (dist - d) / seg : 0;
        return Eigen::Vector2d(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
      }
      d += seg;
    }
    const auto& e = predicted.poses.back().pose.position;
    return Eigen::Vector2d(e.x, e.y);
  };
  // Where the composer puts the rear camera's image (same parameters as the nodelet).
  db::DashboardParams dp =
      db::loadDashboardParams(std::string(CONFIG_DIR) + "/adas/dashboard.yaml");
  dp.view = db::View::kRear;
  db::DashboardComposer composer(dp);
  db::DashboardInput layout;
  layout.rear.image = cv::Mat(k.height, k.width, CV_8UC3, cv::Scalar::all(0));
  layout.rear.age = 0;
  composer.compose(layout);
  const cv::Rect panel = composer.lastStats().panel_rects.at(0);
  const double sx = static_cast<double>(panel.width) / k.width;
  const double sy = static_cast<double>(panel.height) / k.height;
  const int strip_top = composer.stripTop();
  const cv::Scalar colour = db::pathColour();
  ASSERT_EQ(static_cast<int>(image.width), dp.width);
  int checked = 0;
  for (double d : {1.0, 2.0, 3.0}) {
    const Eigen::Vector2d a = predAt(d), b = gtAt(d);
    const auto pa = cam::projectPoint(k, optical, Eigen::Vector3d(a.x(), a.y(), 0));
    const auto pb = cam::projectPoint(k, optical, Eigen::Vector3d(b.x(), b.y(), 0));
    ASSERT_TRUE(pa && pb) << "behind the camera at " << d << " m";
    EXPECT_TRUE(pb->x() >= 0 && pb->x() < k.width && pb->y() >= 0 && pb->y() < k.height)
        << "the driven path at " << d << " m is out of the rear camera's view: (" << pb->x() << ", "
        << pb->y() << ")";
    const double err = (*pa - *pb).norm();
    std::printf(
        "at %.0f m: predicted (%.3f, %.3f) m -> (%.1f, %.1f) px, driven (%.3f, %.3f) m "
        "-> (%.1f, %.1f) px, %.2f px apart (%.3f m)\n",
        d, a.x(), a.y(), pa->x(), pa->y(), b.x(), b.y(), pb->x(), pb->y(), err, (a - b).norm());
    RecordProperty("error_px_at_" + std::to_string(static_cast<int>(d)) + "m", std::to_string(err));
    EXPECT_LT(err, tol) << "at " << d << " m of travel";
    // In the dashboard image: the path colour within 3 px of the driven point.
    const int u = panel.x + static_cast<int>(std::lround((pb->x() + 0.5) * sx - 0.5));
    const int v = panel.y + static_cast<int>(std::lround((pb->y() + 0.5) * sy - 0.5));
    if (v >= strip_top) continue;  // under the gauges
    int hits = 0;
    for (int y = std::max(0, v - 3); y <= std::min<int>(image.height - 1, v + 3); ++y)
      for (int x = std::max(0, u - 3); x <= std::min<int>(image.width - 1, u + 3); ++x) {
        const std::uint8_t* q = &image.data[y * image.step + 3 * x];
        bool same = true;
        for (int ch = 0; ch < 3; ++ch) same = same && std::abs(q[ch] - int(colour[ch])) <= 3;
        hits += same ? 1 : 0;
      }
    ++checked;
    EXPECT_GT(hits, 0) << "no predicted path drawn within 3 px of (" << u << ", " << v
                       << ") in the dashboard image, " << d << " m of travel";
  }
  EXPECT_GE(checked, 2) << "the path should be visible above the gauges at 2 and 3 m";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_dashboard_path");
  return RUN_ALL_TESTS();
}
