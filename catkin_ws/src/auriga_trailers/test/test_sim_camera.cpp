// The simulator's cameras without ROS: the lane world converted to a renderer scene, frames of the
// front and rear PTZ cameras with the simulated vehicle in them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "auriga_trailers/sim/camera_bridge.h"
#include "auriga_trailers/sim/simulation.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;
namespace cam = auriga_trailers::camera;

namespace {
const std::string kConfig = CONFIG_DIR;

/// Fraction of pixels of `img` (BGR) in rows [r0, r1) close to `c`.
double fraction(const cv::Mat& img, cam::Rgb c, int r0, int r1, int tol = 60) {
  int n = 0, total = 0;
  for (int r = r0; r < r1; ++r)
    for (int k = 0; k < img.cols; ++k) {
      const auto& p = img.at<cv::Vec3b>(r, k);
      ++total;
      if (std::abs(p[2] - c.r) + std::abs(p[1] - c.g) + std::abs(p[0] - c.b) < tol) ++n;
    }
  return static_cast<double>(n) / total;
}
/// Fraction of pixels in rows [r0, r1) that are clearly blue (the trailers, shaded or lit); the
/// sky is excluded by requiring a dark red channel.
double blueFraction(const cv::Mat& img, int r0, int r1) {
  int n = 0, total = 0;
  for (int r = r0; r < r1; ++r)
    for (int k = 0; k < img.cols; ++k) {
      const auto& p = img.at<cv::Vec3b>(r, k);
      ++total;
      if (p[0] > p[2] + 40 && p[0] > 100 && p[2] < 120) ++n;
    }
  return static_cast<double>(n) / total;
}
}  // namespace

TEST(SimCamera, LaneWorldBecomesAValidScene) {
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  const cam::Scene s = sim::sceneFromWorld(w);
  EXPECT_EQ(s.cones.size(), w.cones.size());
  EXPECT_EQ(s.walls.size(), w.walls.size());
  EXPECT_EQ(s.trees.size(), w.trees.size());
  ASSERT_EQ(s.zones.size(), 1u);
  EXPECT_EQ(s.zones[0].color.r, sim::terrainColor("irregular").r);
  EXPECT_EQ(s.ground.r, sim::terrainColor("paved").r);
}

TEST(SimCamera, RearCameraSeesItsTrailerAndTheConesFrontCameraSeesNoTractor) {
  const auto v = at::loadVehicleConfig(kConfig + "/vehicles/auriga_off_on.yaml");
  const sim::World w = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  const auto p = sim::loadSimParams(kConfig + "/sim/default.yaml", v);
  sim::Simulation s(v, w, p);
  const cam::Scene scene = sim::sceneFromWorld(w);
  const auto& poses = s.plant().poses();
  const cam::Rgb trailer{70, 110, 170}, tractor{200, 60, 40};
  const auto boxes = cam::vehicleBoxes(v, poses, tractor, trailer);
  cv::Mat img;

  cam::CameraRenderer rear(sim::rendererParams(p.rear_camera));
  rear.render(scene, boxes, poses.back(), {p.rear_camera.pan, p.rear_camera.tilt, 1.0}, img);
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  // overhead on the last trailer, looking back and down: its own rear in the lower part
  EXPECT_GT(blueFraction(img, 360, 480), 0.2);
  // the lane's cones ahead of the trailers' rear (the lane runs behind them at the start)
  EXPECT_GT(fraction(img, {235, 70, 20}, 0, 360, 90), 0.003);

  cam::CameraRenderer front(sim::rendererParams(p.front_camera));
  front.render(scene, boxes, poses.front(), {p.front_camera.pan, p.front_camera.tilt, 1.0}, img);
  // mounted on the front top edge and tilted 10 deg down: the tractor's own body is not in view
  EXPECT_LT(fraction(img, tractor, 0, 480, 40), 0.01);
  // panned round to the back (169 deg), the front camera sees the tractor roof and the sprayer
  front.render(scene, boxes, poses.front(), {2.95, 0.3, 1.0}, img);
  if (std::getenv("SIM_CAMERA_DUMP")) cv::imwrite("/tmp/front_back.png", img);
  EXPECT_GT(blueFraction(img, 0, 480), 0.01);            // the sprayer above the tractor roof
  EXPECT_GT(fraction(img, tractor, 240, 480, 90), 0.5);  // the roof in the lower half
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
