// Camera model and offscreen renderer (auriga_trailers_camera): geometry against the pinhole
// formula written out by hand, frame conventions, clipping, PTZ effects, determinism, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/sim/camera_bridge.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

namespace cam = auriga_trailers::camera;
using auriga_trailers::Pose2D;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The shipped lane world (config/worlds/lane.yaml) as a scene: a lane of cones from (-2, 0)
/// heading +x, walls, trees, a soil zone.
cam::Scene laneScene() {
  return auriga_trailers::sim::sceneFromWorld(
      auriga_trailers::sim::loadWorld(std::string(CONFIG_DIR) + "/worlds/lane.yaml"));
}

/// A level camera 1 m above the origin of a unit at the map origin, looking along +x.
cam::CameraParams levelCamera() {
  cam::CameraParams p;
  p.mount = {0.0, 0.0, 1.0, 0.0, 0.0};
  return p;
}

/// fx of the default 640 px, 60 deg camera at zoom 1.
double fx0() { return 320.0 / std::tan(kPi / 6.0); }

/// Pixels whose colour is "traffic-cone red" whatever the shading.
cv::Mat redMask(const cv::Mat& bgr) {
  cv::Mat mask(bgr.rows, bgr.cols, CV_8U, cv::Scalar(0));
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      if (c[2] > 90 && c[2] > c[1] + 50 && c[2] > c[0] + 50) mask.at<uchar>(v, u) = 255;
    }
  }
  return mask;
}

/// Pixels of the saturated magenta used for test boxes.
cv::Mat magentaMask(const cv::Mat& bgr) {
  cv::Mat mask(bgr.rows, bgr.cols, CV_8U, cv::Scalar(0));
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      if (c[2] > 80 && c[0] > 80 && c[1] < 40) mask.at<uchar>(v, u) = 255;
    }
  }
  return mask;
}

struct Blob {
  int count = 0;
  double u = 0.0, v = 0.0;  // centroid [px]
  int u_min = 1 << 30, u_max = -1, v_min = 1 << 30, v_max = -1;
  int width() const { return count ? u_max - u_min + 1 : 0; }
  int height() const { return count ? v_max - v_min + 1 : 0; }
};

Blob blobOf(const cv::Mat& mask) {
  Blob b;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      if (!mask.at<uchar>(v, u)) continue;
      ++b.count;
      b.u += u;
      b.v += v;
      b.u_min = std::min(b.u_min, u);
      b.u_max = std::max(b.u_max, u);
      b.v_min = std::min(b.v_min, v);
      b.v_max = std::max(b.v_max, v);
    }
  }
  if (b.count) {
    b.u /= b.count;
    b.v /= b.count;
  }
  return b;
}

cam::Box magentaBox(double x, double y, double half, double height) {
  cam::Box b;
  b.x = x;
  b.y = y;
  b.front = b.rear = half;
  b.width = 2.0 * half;
  b.height = height;
  b.color = {230, 20, 230};
  return b;
}

cam::Cone coneAt(double x, double y) {
  cam::Cone c;
  c.x = x;
  c.y = y;
  c.base_radius = 0.2;
  c.height = 0.7;
  return c;
}

}  // namespace

// ---- camera model ------------------------------------------------------------------------------

TEST(CameraModel, IntrinsicsOfTheDefaultCamera) {
  const cam::CameraParams p;
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, fx0(), 1e-9);
  EXPECT_NEAR(k.fy, k.fx, 1e-12);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_NEAR(k.hfov(), kPi / 3.0, 1e-12);
  const auto K = k.K();
  const auto P = k.P();
  EXPECT_DOUBLE_EQ(K[0], k.fx);
  EXPECT_DOUBLE_EQ(K[2], k.cx);
  EXPECT_DOUBLE_EQ(K[4], k.fy);
  EXPECT_DOUBLE_EQ(K[5], k.cy);
  EXPECT_DOUBLE_EQ(K[8], 1.0);
  EXPECT_DOUBLE_EQ(P[0], k.fx);
  EXPECT_DOUBLE_EQ(P[2], k.cx);
  EXPECT_DOUBLE_EQ(P[5], k.fy);
  EXPECT_DOUBLE_EQ(P[6], k.cy);
  EXPECT_DOUBLE_EQ(P[10], 1.0);
  EXPECT_DOUBLE_EQ(P[3], 0.0);
  EXPECT_DOUBLE_EQ(P[7], 0.0);
}

TEST(CameraModel, ZoomMultipliesTheFocalLength) {
  const cam::CameraParams p;
  const cam::Intrinsics k1 = cam::intrinsicsFor(p, 1.0), k2 = cam::intrinsicsFor(p, 2.0);
  EXPECT_NEAR(k2.fx, 2.0 * k1.fx, 1e-9);
  EXPECT_NEAR(std::tan(0.5 * k2.hfov()), 0.5 * std::tan(0.5 * k1.hfov()), 1e-12);
}

TEST(CameraModel, OpticalFrameFollowsRep103) {
  // Level camera looking along +x: optical z = world x, optical x = -world y, optical y = -z.
  const Eigen::Isometry3d t =
      cam::opticalInWorld({0.0, 0.0, 0.0}, {0.5, 0.0, 1.2, 0.0, 0.0}, cam::PtzState{});
  EXPECT_TRUE(t.linear().col(2).isApprox(Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(t.linear().col(0).isApprox(-Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(t.linear().col(1).isApprox(-Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(t.translation().isApprox(Vector3d(0.5, 0.0, 1.2), 1e-12));
  // A rear camera (yaw pi) on a unit heading +y looks along -y.
  const Eigen::Isometry3d r =
      cam::opticalInWorld({2.0, 3.0, kPi / 2}, {1.0, 0.0, 1.5, kPi, 0.0}, cam::PtzState{});
  EXPECT_TRUE(r.linear().col(2).isApprox(-Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.translation().isApprox(Vector3d(2.0, 4.0, 1.5), 1e-12));
  // Positive pitch looks down.
  const Eigen::Isometry3d d =
      cam::opticalInWorld({0.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0, 0.3}, cam::PtzState{});
  EXPECT_NEAR(d.linear().col(2).z(), -std::sin(0.3), 1e-12);
  // The URDF's optical joint, rpy = (-pi/2, 0, -pi/2), i.e. Rz(-pi/2) Ry(0) Rx(-pi/2).
  const Eigen::Matrix3d urdf = (Eigen::AngleAxisd(-kPi / 2, Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-kPi / 2, Vector3d::UnitX()))
                                   .toRotationMatrix();
  EXPECT_TRUE(cam::opticalInLinkRotation().isApprox(urdf, 1e-12));
  EXPECT_TRUE(cam::opticalInLinkRotation().isUnitary(1e-12));
  EXPECT_NEAR(cam::opticalInLinkRotation().determinant(), 1.0, 1e-12);
}

TEST(CameraModel, PointLandsWherePinholeFormulaSays) {
  // Level camera at (0, 0, 1) looking along +x; the world point (10, 2, 1.5) is 10 m ahead, 2 m
  // to the left and 0.5 m up: optical (X, Y, Z) = (-2, -0.5, 10).
  const cam::CameraParams p = levelCamera();
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  const auto t = cam::opticalInWorld({0, 0, 0}, p.mount, cam::PtzState{});
  const auto uv = cam::projectPoint(k, t, Vector3d(10.0, 2.0, 1.5));
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 319.5 + fx0() * (-2.0 / 10.0), 1e-9);
  EXPECT_NEAR(uv->y(), 239.5 + fx0() * (-0.5 / 10.0), 1e-9);
  // Same point from a unit moved and turned: unit at (4, -3) heading 90 deg, camera yawed -90 deg
  // on it, so it still looks along +x from (4, -3, 1); the point (14, -1, 1.5) is the same offset.
  cam::CameraMount m{0.0, 0.0, 1.0, -kPi / 2, 0.0};
  const auto t2 = cam::opticalInWorld({4.0, -3.0, kPi / 2}, m, cam::PtzState{});
  const auto uv2 = cam::projectPoint(k, t2, Vector3d(14.0, -1.0, 1.5));
  ASSERT_TRUE(uv2.has_value());
  EXPECT_NEAR(uv2->x(), uv->x(), 1e-9);
  EXPECT_NEAR(uv2->y(), uv->y(), 1e-9);
  // Behind the camera: no projection.
  EXPECT_FALSE(cam::projectPoint(k, t, Vector3d(-1.0, 0.0, 1.0)).has_value());
}

TEST(CameraModel, ZoomTwoDoublesTheOffsetFromTheCentre) {
  const cam::CameraParams p = levelCamera();
  const auto t = cam::opticalInWorld({0, 0, 0}, p.mount, cam::PtzState{});
  const Vector3d pw(8.0, 1.0, 0.4);
  const auto a = cam::projectPoint(cam::intrinsicsFor(p, 1.0), t, pw);
  const auto b = cam::projectPoint(cam::intrinsicsFor(p, 2.0), t, pw);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(b->x() - 319.5, 2.0 * (a->x() - 319.5), 1e-9);
  EXPECT_NEAR(b->y() - 239.5, 2.0 * (a->y() - 239.5), 1e-9);
}

TEST(CameraModel, PanLeftMovesAPointAheadToTheRight) {
  const cam::CameraParams p = levelCamera();
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  const Vector3d ahead(10.0, 0.0, 1.0);
  cam::PtzState left;
  left.pan = 0.2;
  const auto uv = cam::projectPoint(k, cam::opticalInWorld({0, 0, 0}, p.mount, left), ahead);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 319.5 + fx0() * std::tan(0.2), 1e-9);
  EXPECT_NEAR(uv->y(), 239.5, 1e-9);
  cam::PtzState right;
  right.pan = -0.2;
  const auto uv2 = cam::projectPoint(k, cam::opticalInWorld({0, 0, 0}, p.mount, right), ahead);
  ASSERT_TRUE(uv2.has_value());
  EXPECT_NEAR(uv2->x(), 319.5 - fx0() * std::tan(0.2), 1e-9);
  // Tilting down moves a point at the camera's height up in the image.
  cam::PtzState down;
  down.tilt = 0.1;
  const auto uv3 = cam::projectPoint(k, cam::opticalInWorld({0, 0, 0}, p.mount, down), ahead);
  ASSERT_TRUE(uv3.has_value());
  EXPECT_NEAR(uv3->y(), 239.5 - fx0() * std::tan(0.1), 1e-9);
  EXPECT_NEAR(uv3->x(), 319.5, 1e-9);
}

TEST(CameraModel, PanThenTiltOrder) {
  // Pan turns about the mount's vertical, tilt about the panned head's y: panning by 90 deg and
  // tilting down keeps the view in the vertical plane of the mount's y axis.
  cam::PtzState s;
  s.pan = kPi / 2;
  s.tilt = 0.4;
  const Eigen::Isometry3d t = cam::opticalInUnit({0, 0, 1, 0, 0}, s);
  const Vector3d view = t.linear().col(2);
  EXPECT_NEAR(view.x(), 0.0, 1e-12);
  EXPECT_NEAR(view.y(), std::cos(0.4), 1e-12);
  EXPECT_NEAR(view.z(), -std::sin(0.4), 1e-12);
}

TEST(CameraModel, GroundProjectionRoundTrip) {
  cam::CameraParams p;
  p.mount = {0.3, 0.0, 1.5, kPi, 0.45};
  cam::PtzState ptz;
  ptz.pan = 0.3;
  ptz.zoom = 1.7;
  const Pose2D unit{3.0, -2.0, 0.7};
  const auto t = cam::opticalInWorld(unit, p.mount, ptz);
  const cam::Intrinsics k = cam::intrinsicsFor(p, ptz.zoom);
  for (const Vector2d& px : {Vector2d(319.5, 400.0), Vector2d(10.0, 470.0), Vector2d(600, 300)}) {
    const auto g = cam::pixelToGround(k, t, px);
    ASSERT_TRUE(g.has_value());
    EXPECT_NEAR(g->z(), 0.0, 1e-9);
    const auto back = cam::projectPoint(k, t, *g);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x(), px.x(), 1e-6);
    EXPECT_NEAR(back->y(), px.y(), 1e-6);
  }
  // A level camera: rows above the centre look at the sky.
  const cam::CameraParams level = levelCamera();
  const auto tl = cam::opticalInWorld({0, 0, 0}, level.mount, cam::PtzState{});
  EXPECT_FALSE(cam::pixelToGround(cam::intrinsicsFor(level, 1.0), tl, {319.5, 100.0}));
  const auto g = cam::pixelToGround(cam::intrinsicsFor(level, 1.0), tl, {319.5, 239.5 + fx0()});
  ASSERT_TRUE(g.has_value());  // 45 deg down from 1 m: 1 m ahead
  EXPECT_NEAR(g->x(), 1.0, 1e-9);
  EXPECT_NEAR(g->y(), 0.0, 1e-9);
}

// ---- rendering
// -----------------------------------------------------------------------------------

TEST(CameraRenderer, HorizonOfALevelCameraIsTheCentreRow) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  const cv::Vec3b ground(scene.ground.b, scene.ground.g, scene.ground.r);
  for (int u : {0, 320, 639}) {
    EXPECT_EQ(img.at<cv::Vec3b>(245, u), ground) << "column " << u;
    EXPECT_EQ(img.at<cv::Vec3b>(479, u), ground) << "column " << u;
    EXPECT_NE(img.at<cv::Vec3b>(234, u), ground) << "column " << u;
    EXPECT_GT(img.at<cv::Vec3b>(234, u)[0], 150) << "sky is blue-white";
  }
  // The sky darkens towards the zenith.
  EXPECT_LT(img.at<cv::Vec3b>(0, 320)[2], img.at<cv::Vec3b>(230, 320)[2]);
}

TEST(CameraRenderer, ConeStraightAheadAppearsCentred) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  scene.cones.push_back(coneAt(6.0, 0.0));
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  const Blob b = blobOf(redMask(img));
  ASSERT_GT(b.count, 200);
  EXPECT_NEAR(b.u, 319.5, 1.0);
  // The lowest red pixels are the near top edge of the dark red base plate (its front face is
  // too dark for the mask), 1.2 r in front of the centre, 0.97 m below the camera:
  // v = cy + 0.97 fx / 5.76. The apex (0.7 m high, 0.3 m
  // below the camera) is at v = cy + 0.3 fx / 6. The widest part is the plate, 2.4 r wide.
  EXPECT_NEAR(b.v_max, 239.5 + 0.97 * fx0() / 5.76, 1.5);
  EXPECT_NEAR(b.v_min, 239.5 + 0.3 * fx0() / 6.0, 2.0);
  EXPECT_NEAR(b.width(), 2.4 * 0.2 * fx0() / 5.76, 2.5);
}

TEST(CameraRenderer, ZoomTwoDoublesProjectedSize) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  scene.boxes.push_back(magentaBox(20.0, 0.0, 1.0, 1.5));
  cv::Mat img1, img2;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{0, 0, 1.0}, img1);
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{0, 0, 2.0}, img2);
  const Blob b1 = blobOf(magentaMask(img1)), b2 = blobOf(magentaMask(img2));
  ASSERT_GT(b1.count, 100);
  // The front face is 2 m wide at 19 m: 2 fx / 19 px.
  EXPECT_NEAR(b1.width(), 2.0 * fx0() / 19.0, 2.0);
  EXPECT_NEAR(static_cast<double>(b2.width()) / b1.width(), 2.0, 0.05);
  EXPECT_NEAR(static_cast<double>(b2.height()) / b1.height(), 2.0, 0.05);
  EXPECT_NEAR(b2.u, b1.u, 1.0);
}

TEST(CameraRenderer, PanMovesTheImageOfAConeTheRightWay) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  scene.cones.push_back(coneAt(8.0, 0.0));
  cv::Mat centre, left, right;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{0.0, 0.0, 1.0}, centre);
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{0.15, 0.0, 1.0}, left);
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{-0.15, 0.0, 1.0}, right);
  const Blob c = blobOf(redMask(centre)), l = blobOf(redMask(left)), rt = blobOf(redMask(right));
  ASSERT_GT(c.count, 50);
  ASSERT_GT(l.count, 50);
  ASSERT_GT(rt.count, 50);
  EXPECT_NEAR(l.u - c.u, fx0() * std::tan(0.15), 3.0);  // panning left: the cone moves right
  EXPECT_NEAR(rt.u - c.u, -fx0() * std::tan(0.15), 3.0);
}

TEST(CameraRenderer, BoxBehindTheCameraIsNotDrawn) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene empty;
  cv::Mat reference, img;
  r.render(empty, {}, Pose2D{0, 0, 0}, cam::PtzState{}, reference);
  cam::Scene behind;
  behind.boxes.push_back(magentaBox(-4.0, 0.0, 1.0, 3.0));
  behind.cones.push_back(coneAt(-2.0, 0.5));
  r.render(behind, {magentaBox(-10.0, 3.0, 2.0, 5.0)}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  EXPECT_EQ(cv::norm(img, reference, cv::NORM_INF), 0.0);
  EXPECT_EQ(r.lastStats().objects_outside, 3);
}

TEST(CameraRenderer, ObjectsCrossingTheNearPlaneAreClipped) {
  cam::CameraRenderer r(levelCamera());
  // A long box to the left reaching from behind the camera to 10 m ahead: only its part ahead is
  // drawn, in the left half of the image, without overflow or crash.
  cam::Scene scene;
  cam::Box side = magentaBox(0.0, 2.0, 10.0, 2.0);
  side.width = 0.4;
  scene.boxes.push_back(side);
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  const Blob b = blobOf(magentaMask(img));
  ASSERT_GT(b.count, 1000);
  EXPECT_LT(b.u_max, 320);
  EXPECT_EQ(b.u_min, 0);  // it reaches the image's left edge (the part beside the camera)
  // The camera inside a box: every face is a back face seen from inside, nothing is drawn.
  cam::Scene inside;
  inside.boxes.push_back(magentaBox(0.0, 0.0, 1.0, 2.0));
  r.render(inside, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  EXPECT_EQ(blobOf(magentaMask(img)).count, 0);
  EXPECT_EQ(r.lastStats().faces_culled, 6);
}

TEST(CameraRenderer, NearerObjectsHideFartherOnes) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  scene.cones.push_back(coneAt(15.0, 0.0));  // behind the box
  scene.boxes.push_back(magentaBox(6.0, 0.0, 1.0, 2.0));
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  EXPECT_EQ(blobOf(redMask(img)).count, 0);
  EXPECT_GT(blobOf(magentaMask(img)).count, 1000);
  // In front of the box the cone is drawn over it.
  cam::Scene scene2;
  scene2.boxes.push_back(magentaBox(10.0, 0.0, 1.0, 2.0));
  scene2.cones.push_back(coneAt(5.0, 0.0));
  r.render(scene2, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  const Blob cone = blobOf(redMask(img));
  ASSERT_GT(cone.count, 100);
  EXPECT_EQ(magentaMask(img).at<uchar>(static_cast<int>(cone.v), static_cast<int>(cone.u)), 0);
}

TEST(CameraRenderer, ConeInFrontOfALongWallStaysVisible) {
  // A 70 m wall running past the camera on its left is closer to the camera (3 m) than the cone
  // standing in front of its far part (20 m): the wall is ordered piece by piece, not as a whole.
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  scene.cones.push_back(coneAt(20.0, 2.3));
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  const Blob alone = blobOf(redMask(img));
  ASSERT_GT(alone.count, 40);
  EXPECT_NEAR(alone.u, 319.5 - fx0() * 2.3 / 20.0, 3.0);
  scene.walls.push_back({{-10.0, 3.0}, {60.0, 3.0}, 3.0, 0.2, {90, 90, 200}});
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  const Blob with_wall = blobOf(redMask(img));
  EXPECT_EQ(with_wall.count, alone.count);  // not a pixel of the cone hidden by the wall
}

TEST(CameraRenderer, FarObjectsAreSkipped) {
  cam::CameraParams p = levelCamera();
  p.far_clip = 50.0;
  cam::CameraRenderer r(p);
  cam::Scene scene;
  scene.boxes.push_back(magentaBox(80.0, 0.0, 2.0, 6.0));
  cv::Mat img;
  r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{}, img);
  EXPECT_EQ(r.lastStats().objects_far, 1);
  EXPECT_EQ(blobOf(magentaMask(img)).count, 0);
}

TEST(CameraRenderer, SameSceneTwiceGivesIdenticalImages) {
  const cam::Scene scene = laneScene();
  cam::CameraParams p;
  p.mount = {0.3, 0.0, 1.5, kPi, 0.6};
  const Pose2D unit{-0.5, 0.2, kPi - 0.05};
  const std::vector<cam::Box> vehicle{magentaBox(-0.5, 0.2, 0.4, 0.7)};
  cam::CameraRenderer r1(p), r2(p);
  cv::Mat a, b, c;
  r1.render(scene, vehicle, unit, cam::PtzState{0.1, -0.05, 1.3}, a);
  r1.render(scene, vehicle, unit, cam::PtzState{0.1, -0.05, 1.3}, b);
  r2.render(scene, vehicle, unit, cam::PtzState{0.1, -0.05, 1.3}, c);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a, c, cv::NORM_INF), 0.0);
  // And the scene is really in it: cones and the vehicle box.
  EXPECT_GT(blobOf(redMask(a)).count, 500);
  EXPECT_GT(blobOf(magentaMask(a)).count, 1000);
}

TEST(CameraRenderer, NonFiniteInputsAreRefusedOrSkipped) {
  cam::CameraRenderer r(levelCamera());
  cam::Scene scene;
  cv::Mat img;
  cam::Box bad = magentaBox(5.0, 0.0, 1.0, 1.0);
  bad.yaw = std::nan("");
  EXPECT_NO_THROW(r.render(scene, {bad}, Pose2D{0, 0, 0}, cam::PtzState{}, img));
  bad = magentaBox(std::numeric_limits<double>::infinity(), 0.0, 1.0, 1.0);
  EXPECT_NO_THROW(r.render(scene, {bad}, Pose2D{0, 0, 0}, cam::PtzState{}, img));
  EXPECT_THROW(r.render(scene, {}, Pose2D{std::nan(""), 0, 0}, cam::PtzState{}, img),
               cam::CameraError);
  try {
    r.render(scene, {}, Pose2D{0, 0, 0}, cam::PtzState{0.0, 0.0, 20.0}, img);
    FAIL() << "zoom 20 accepted";
  } catch (const cam::CameraError& e) {
    EXPECT_NE(std::string(e.what()).find("zoom = 20"), std::string::npos) << e.what();
  }
}

TEST(CameraOverlay, GroundPathAheadIsDrawnWhereTheModelSays) {
  const cam::CameraParams p = levelCamera();
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  const auto t = cam::opticalInWorld({0, 0, 0}, p.mount, cam::PtzState{});
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  // From 4 m to 20 m straight ahead, 0.2 m wide, in red.
  const int n = cam::drawGroundPolyline(img, k, t, {{4.0, 0.0}, {20.0, 0.0}}, 0.2, {255, 0, 0});
  EXPECT_EQ(n, 1);
  const Blob b = blobOf(redMask(img));
  ASSERT_GT(b.count, 100);
  EXPECT_NEAR(b.u, 319.5, 0.5);
  EXPECT_NEAR(b.v_min, 239.5 + fx0() / 20.0, 1.0);  // far end, 1 m below the camera
  EXPECT_NEAR(b.v_max, 239.5 + fx0() / 4.0, 1.0);   // near end
  EXPECT_NEAR(b.width(), 0.2 * fx0() / 4.0, 1.5);
}

TEST(CameraOverlay, GroundPathBehindTheCameraIsClipped) {
  const cam::CameraParams p = levelCamera();
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  const auto t = cam::opticalInWorld({0, 0, 0}, p.mount, cam::PtzState{});
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  // Entirely behind: nothing drawn.
  EXPECT_EQ(cam::drawGroundPolyline(img, k, t, {{-1.0, 0.0}, {-30.0, 2.0}}, 0.3, {255, 0, 0}), 0);
  EXPECT_EQ(cv::countNonZero(redMask(img)), 0);
  // From 10 m behind to 10 m ahead: only the part ahead, reaching the bottom of the image.
  EXPECT_EQ(cam::drawGroundPolyline(img, k, t, {{-10.0, 0.0}, {10.0, 0.0}}, 0.3, {255, 0, 0}), 1);
  const Blob b = blobOf(redMask(img));
  EXPECT_EQ(b.v_max, 479);
  EXPECT_NEAR(b.v_min, 239.5 + fx0() / 10.0, 1.0);
  // A wrong image size is refused.
  cv::Mat small(10, 10, CV_8UC3);
  EXPECT_THROW(cam::drawGroundPolyline(small, k, t, {{1, 0}, {2, 0}}, 0.3, {}), cam::CameraError);
  EXPECT_THROW(cam::drawGroundPolyline(img, k, t, {{1, 0}, {2, 0}}, 0.0, {}), cam::CameraError);
}

TEST(CameraRenderer, AnyPoseInTheLaneRendersWithoutTrouble) {
  // Deterministic sweep of poses, including cameras inside cones, walls and trees, below the
  // ground, looking straight up or down, at every zoom: a valid image every time.
  const cam::Scene scene = laneScene();
  cam::CameraParams p;
  p.ptz_limits.zoom_max = 10.0;
  cam::CameraRenderer r(p);
  std::uint64_t state = 12345;
  auto uni = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  cv::Mat img;
  for (int i = 0; i < 300; ++i) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const auto& c = scene.cones[static_cast<std::size_t>(i) % scene.cones.size()];
    const Vector3d pos = i % 3 == 0 ? Vector3d(c.x, c.y, uni(0.0, 0.6))
                                    : Vector3d(uni(-20, 65), uni(-15, 40), uni(-1.0, 30.0));
    t.translate(pos);
    t.rotate(Eigen::AngleAxisd(uni(-kPi, kPi), Vector3d::UnitZ()));
    t.rotate(Eigen::AngleAxisd(uni(-kPi / 2, kPi / 2), Vector3d::UnitY()));
    t.rotate(Eigen::AngleAxisd(uni(-0.3, 0.3), Vector3d::UnitX()));
    t.rotate(cam::opticalInLinkRotation());
    ASSERT_NO_THROW(r.render(scene, {}, t, uni(1.0, 10.0), img)) << "pose " << i;
    ASSERT_EQ(img.rows, 480);
    ASSERT_EQ(img.cols, 640);
    ASSERT_EQ(img.type(), CV_8UC3);
  }
}

// ---- validation --------------------------------------------------------------------------------

TEST(CameraValidation, ParametersNameTheOffendingValue) {
  EXPECT_NO_THROW(cam::validateCameraParams(cam::CameraParams{}));
  auto expectError = [](cam::CameraParams p, const std::string& what) {
    try {
      cam::validateCameraParams(p);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const cam::CameraError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  cam::CameraParams p;
  p.width = 0;
  expectError(p, "width = 0");
  p = {};
  p.height = 100000;
  expectError(p, "height = 100000");
  p = {};
  p.hfov = std::nan("");
  expectError(p, "hfov = nan");
  p = {};
  p.hfov = 3.1;
  expectError(p, "hfov = 3.1");
  p = {};
  p.near_clip = 0.0;
  expectError(p, "near_clip = 0");
  p = {};
  p.far_clip = 0.01;
  expectError(p, "far_clip = 0.01");
  p = {};
  p.mount.pitch = 2.0;
  expectError(p, "mount.pitch = 2");
  p = {};
  p.ptz_limits.zoom_min = 0.5;
  expectError(p, "ptz_limits.zoom_min = 0.5");
  p = {};
  p.ptz_limits.tilt_max = -2.0;
  expectError(p, "ptz_limits.tilt_max = -2");
  p = {};
  p.ptz_initial.pan = 4.0;
  expectError(p, "ptz_initial: pan = 4");
  EXPECT_THROW(cam::CameraRenderer{p}, cam::CameraError);
}

TEST(CameraValidation, PtzCommandsOutsideTheLimitsAreRefused) {
  cam::PtzLimits l;
  l.pan_min = -1.0;
  l.pan_max = 1.0;
  EXPECT_NO_THROW(cam::validatePtz({0.5, 0.2, 3.0}, l));
  EXPECT_THROW(cam::validatePtz({1.5, 0.0, 1.0}, l), cam::CameraError);
  EXPECT_THROW(cam::validatePtz({0.0, 2.0, 1.0}, l), cam::CameraError);
  EXPECT_THROW(cam::validatePtz({0.0, 0.0, 0.5}, l), cam::CameraError);
  EXPECT_THROW(cam::validatePtz({std::nan(""), 0.0, 1.0}, l), cam::CameraError);
}

TEST(CameraValidation, SceneErrorsNameTheItem) {
  EXPECT_NO_THROW(cam::validateScene(laneScene()));
  auto expectError = [](const cam::Scene& s, const std::string& what) {
    try {
      cam::validateScene(s);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const cam::CameraError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  cam::Scene s;
  s.cones = {coneAt(1, 1), coneAt(2, 2)};
  s.cones[1].height = -0.5;
  expectError(s, "cones[1].height = -0.5");
  s = {};
  s.zones.push_back({"tiny", {{0, 0}, {1, 0}}, {}});
  expectError(s, "zones[0].polygon size = 2");
  s = {};
  s.walls.push_back({{1, 1}, {1, 1}, 2.0, 0.2, {}});
  expectError(s, "walls[0] length = 0");
  s = {};
  s.boxes.push_back(magentaBox(0, 0, 1, 1));
  s.boxes[0].width = std::nan("");
  expectError(s, "boxes[0].width = nan");
  s = {};
  s.lines.push_back({{{0, 0}, {1, 1}}, 0.0, {}});
  expectError(s, "lines[0].width = 0");
  s = {};
  s.trees.push_back(cam::Tree{});
  s.trees[0].crown_radius = -1.0;
  expectError(s, "trees[0].crown_radius = -1");
}

// ---- scene helpers -----------------------------------------------------------------------------

TEST(CameraScene, VehicleBoxesFollowTheUnitPoses) {
  const auto v =
      auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/auriga_off_on.yaml");
  std::vector<Pose2D> poses{{0, 0, 0}, {-2, 0, 0.1}, {-3, 0.2, 0.2}};
  const auto boxes = cam::vehicleBoxes(v, poses);
  ASSERT_EQ(boxes.size(), 1u + 3u * v.numTrailers());  // tractor, each trailer + 2 wheels
  EXPECT_DOUBLE_EQ(boxes[0].front, v.tractor.body.front);
  EXPECT_DOUBLE_EQ(boxes[0].height, v.tractor.body.height);
  EXPECT_DOUBLE_EQ(boxes[1].yaw, 0.1);
  EXPECT_NEAR(boxes[1].base + boxes[1].height, v.trailers[0].body.height, 1e-12);
  EXPECT_THROW(cam::vehicleBoxes(v, {{0, 0, 0}}), cam::CameraError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
