// Hitch angles from images rendered by the simulator's renderer at known hitch angles: accuracy
// over the hitches' ranges in both Auriga configurations, and the faults that must give no reading
// (no marker, covered lens, occluded or dirty marker, another marker). No roscore.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "camera_hitch_fixture.h"

using namespace adas_haptics;
namespace fx = camera_hitch_fixture;
namespace cam = auriga_trailers::camera;
using auriga_trailers::VehicleConfig;

namespace {
constexpr double kDeg = M_PI / 180.0;

VehicleConfig vehicle(const std::string& name) {
  return auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name +
                                            ".yaml");
}

/// Camera sensor noise: Gaussian, sigma 3 grey levels, fixed seed.
void addNoise(cv::Mat& img, int seed) {
  cv::Mat noise(img.size(), CV_16SC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat tmp;
  img.convertTo(tmp, CV_16SC3);
  tmp += noise;
  tmp.convertTo(img, CV_8UC3);
}

struct Sweep {
  double rms = 0, worst = 0, min_conf = 1;
  int n = 0, missing = 0;
};

/// Hitch `hitch` swept over +-range (step), the other hitch at a fixed angle.
Sweep sweep(const VehicleConfig& v, int hitch, double range, double step, double other) {
  const cam::CameraParams p = fx::defaultCamera(v, hitch);
  cam::CameraRenderer r(p);
  const cam::Scene scene = fx::plainScene();
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, hitch, p)});
  const CameraCalibration calib = fx::calibrationOf(p);
  Sweep s;
  double sq = 0;
  cv::Mat img;
  int seed = 1;
  for (double b = -range; b <= range + 1e-9; b += step) {
    std::vector<double> beta(v.numTrailers(), other);
    beta[hitch - 1] = b;
    fx::render(r, scene, v, beta, hitch, img);
    addNoise(img, seed++);
    const HitchReading h = est.estimate(img, calib)[0];
    if (!h.valid) {
      ++s.missing;
      ADD_FAILURE() << v.name << " hitch " << hitch << " at " << b / kDeg
                    << " deg: no reading: " << h.reason;
      continue;
    }
    const double e = h.angle - b;
    sq += e * e;
    s.worst = std::max(s.worst, std::abs(e));
    s.min_conf = std::min(s.min_conf, h.confidence);
    ++s.n;
  }
  s.rms = s.n ? std::sqrt(sq / s.n) : 0;
  std::printf(
      "%s hitch %d, +-%.0f deg step %.1f (other %.0f deg): %d readings, RMS %.3f deg, "
      "worst %.3f deg, lowest confidence %.2f\n",
      v.name.c_str(), hitch, range / kDeg, step / kDeg, other / kDeg, s.n, s.rms / kDeg,
      s.worst / kDeg, s.min_conf);
  return s;
}

}  // namespace

TEST(CameraHitch, AccurateOverTheHitchRangeBothConfigurations) {
  for (const char* name : {"auriga_off_off", "auriga_off_on"}) {
    const VehicleConfig v = vehicle(name);
    for (int hitch = 1; hitch <= 2; ++hitch) {
      // The whole range up to the collision limit, with the other hitch bent too.
      const double limit = v.trailers[hitch - 1].hitch_limit;
      for (double other : {-15.0 * kDeg}) {
        const Sweep s = sweep(v, hitch, limit, 2.7 * kDeg, other);
        EXPECT_EQ(s.missing, 0);
        EXPECT_LT(s.rms, 0.5 * kDeg) << name << " hitch " << hitch;
        EXPECT_LT(s.worst, 1.5 * kDeg) << name << " hitch " << hitch;
        EXPECT_GT(s.min_conf, 0.3) << name << " hitch " << hitch;
      }
    }
  }
}

TEST(CameraHitch, NoMarkerGivesNoReading) {
  VehicleConfig v = vehicle("auriga_off_on");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  v.trailers[0].marker.present = false;  // the image is rendered without it
  cam::CameraRenderer r(p);
  cv::Mat img;
  fx::render(r, fx::plainScene(), v, {0.1, 0.0}, 1, img);
  const HitchReading h = est.estimate(img, fx::calibrationOf(p))[0];
  EXPECT_FALSE(h.valid);
  EXPECT_EQ(h.confidence, 0.0);
  EXPECT_TRUE(std::isnan(h.angle));
  EXPECT_NE(h.reason.find("not detected"), std::string::npos) << h.reason;
}

TEST(CameraHitch, CoveredLensGivesNoReading) {
  const VehicleConfig v = vehicle("auriga_off_on");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  cam::CameraRenderer r(p);
  cv::Mat img;
  fx::render(r, fx::plainScene(), v, {0.2, 0.0}, 1, img);
  ASSERT_TRUE(est.estimate(img, fx::calibrationOf(p))[0].valid);
  // A hand or mud over the lens: nearly black, then a blurred grey smear.
  cv::Mat dark = img * 0.05;
  addNoise(dark, 7);
  EXPECT_FALSE(est.estimate(dark, fx::calibrationOf(p))[0].valid);
  cv::Mat smear;
  cv::GaussianBlur(img, smear, cv::Size(0, 0), 25.0);
  const HitchReading h = est.estimate(smear, fx::calibrationOf(p))[0];
  EXPECT_FALSE(h.valid) << h.angle / kDeg;
  EXPECT_EQ(h.confidence, 0.0);
}

TEST(CameraHitch, OccludedOrDirtyMarkerNeverGivesAWrongAngle) {
  const VehicleConfig v = vehicle("auriga_off_off");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  const CameraCalibration calib = fx::calibrationOf(p);
  cam::CameraRenderer r(p);
  cv::Mat img;
  int invalid = 0, total = 0;
  for (double b : {-30.0, -10.0, 0.0, 15.0, 35.0}) {
    // A post standing between the tractor and the trailer, swept across the view.
    for (double y = -0.3; y <= 0.3 + 1e-9; y += 0.05) {
      cam::Box post;
      post.x = -0.62 - 0.25;  // behind the tractor (its base_link), in front of the marker
      post.y = y;
      post.yaw = 0.0;
      post.front = post.rear = 0.02;
      post.width = 0.06;
      post.height = 1.0;
      post.color = {90, 90, 90};
      // The tractor stands at (0, 0, 0.3 rad): the post in the tractor's frame, to the world.
      const double c = std::cos(0.3), s = std::sin(0.3);
      cam::Box w = post;
      w.x = c * post.x - s * post.y;
      w.y = s * post.x + c * post.y;
      w.yaw = 0.3;
      fx::render(r, fx::plainScene(), v, {b * kDeg, 0.0}, 1, img, {w});
      const HitchReading h = est.estimate(img, calib)[0];
      ++total;
      if (!h.valid) {
        ++invalid;
        EXPECT_EQ(h.confidence, 0.0);
        continue;
      }
      EXPECT_NEAR(h.angle / kDeg, b, 1.0)
          << "post at y = " << y << " m, confidence " << h.confidence;
    }
    // Dirt: grey blots over the marker's cells.
    fx::render(r, fx::plainScene(), v, {b * kDeg, 0.0}, 1, img);
    const HitchReading clean = est.estimate(img, calib)[0];
    ASSERT_TRUE(clean.valid);
    cv::RNG rng(static_cast<int>(b) + 100);
    for (int k = 0; k < 25; ++k) {
      const cv::Point c(rng.uniform(220, 420), rng.uniform(200, 420));
      cv::circle(img, c, rng.uniform(4, 12), cv::Scalar(70, 80, 90), cv::FILLED);
    }
    const HitchReading h = est.estimate(img, calib)[0];
    ++total;
    if (h.valid) {
      EXPECT_NEAR(h.angle / kDeg, b, 1.0) << "dirty marker, confidence " << h.confidence;
    } else {
      ++invalid;
    }
  }
  std::printf("occluded or dirty: %d of %d images gave no reading, the others within 1 deg\n",
              invalid, total);
  EXPECT_GT(invalid, 0);  // the post does hide the marker in some of them
}

TEST(CameraHitch, AnotherTrailersMarkerIsNotTaken) {
  // Trailer 1 carries marker 2 (the sprayer's): the tractor's camera expects 1.
  VehicleConfig shown = vehicle("auriga_off_on");
  const VehicleConfig expected = shown;
  std::swap(shown.trailers[0].marker.id, shown.trailers[1].marker.id);
  const cam::CameraParams p = fx::defaultCamera(expected, 1);
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(expected, 1, p)});
  cam::CameraRenderer r(p);
  cv::Mat img;
  fx::render(r, fx::plainScene(), shown, {0.1, 0.0}, 1, img);
  EXPECT_FALSE(est.estimate(img, fx::calibrationOf(p))[0].valid);
}

TEST(CameraHitch, WrongGeometryIsRefusedByTheResidual) {
  // The camera believed 10 cm further left than it is: the corners no longer fit one angle.
  const VehicleConfig v = vehicle("auriga_off_on");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  cam::CameraParams believed = p;
  believed.mount.z += 0.15;
  believed.mount.pitch -= 10 * kDeg;
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, believed)});
  cam::CameraRenderer r(p);
  cv::Mat img;
  fx::render(r, fx::plainScene(), v, {0.0, 0.0}, 1, img);
  const HitchReading h = est.estimate(img, fx::calibrationOf(p))[0];
  EXPECT_TRUE(!h.valid || h.confidence < 0.2) << h.angle / kDeg << " deg, " << h.rms_px << " px";
}

TEST(CameraHitch, DistortedLensWithItsCalibration) {
  // The rendered pinhole image warped by a barrel distortion; the estimator gets that D.
  const VehicleConfig v = vehicle("auriga_off_off");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  CameraCalibration calib = fx::calibrationOf(p);
  calib.D = {-0.25, 0.06, 0.0, 0.0, 0.0};
  const cv::Matx33d k(calib.K.data());
  // map: for each distorted pixel, the ideal pixel it comes from.
  cv::Mat map_x(p.height, p.width, CV_32F), map_y(p.height, p.width, CV_32F);
  std::vector<cv::Point2f> dist, ideal;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) dist.emplace_back(x, y);
  cv::undistortPoints(dist, ideal, k, calib.D, cv::noArray(), k);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      map_x.at<float>(y, x) = ideal[y * p.width + x].x;
      map_y.at<float>(y, x) = ideal[y * p.width + x].y;
    }
  cam::CameraRenderer r(p);
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  CameraHitchEstimator naive(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  CameraCalibration no_d = calib;
  no_d.D.clear();
  cv::Mat img, warped;
  double worst = 0.0, worst_naive = 0.0;
  for (double b = -60; b <= 60; b += 10) {
    fx::render(r, fx::plainScene(), v, {b * kDeg, 0.0}, 1, img);
    cv::remap(img, warped, map_x, map_y, cv::INTER_LINEAR);
    const HitchReading h = est.estimate(warped, calib)[0];
    ASSERT_TRUE(h.valid) << b << " deg: " << h.reason;
    worst = std::max(worst, std::abs(h.angle / kDeg - b));
    const HitchReading n = naive.estimate(warped, no_d)[0];
    if (n.valid) worst_naive = std::max(worst_naive, std::abs(n.angle / kDeg - b));
  }
  std::printf("distorted lens: worst %.3f deg with D, %.3f deg ignoring D\n", worst, worst_naive);
  EXPECT_LT(worst, 1.0);
}

TEST(CameraHitch, InvalidInputsAreRefusedWithTheirName) {
  const VehicleConfig v = vehicle("auriga_off_on");
  const cam::CameraParams p = fx::defaultCamera(v, 1);
  CameraHitchParams bad;
  bad.max_rms_px = -1;
  try {
    CameraHitchEstimator e(bad, {fx::viewOf(v, 1, p)});
    FAIL() << "accepted max_rms_px = -1";
  } catch (const CameraHitchError& e) {
    EXPECT_NE(std::string(e.what()).find("max_rms_px = -1"), std::string::npos) << e.what();
  }
  CameraHitchEstimator est(CameraHitchParams{}, {fx::viewOf(v, 1, p)});
  CameraCalibration c = fx::calibrationOf(p);
  cv::Mat img(p.height, p.width, CV_8UC3, cv::Scalar(0, 0, 0));
  CameraCalibration k0 = c;
  k0.K[0] = 0.0;
  EXPECT_THROW(est.estimate(img, k0), CameraHitchError);
  CameraCalibration d3 = c;
  d3.D = {0.1, 0.2, 0.3};
  EXPECT_THROW(est.estimate(img, d3), CameraHitchError);
  cv::Mat small(100, 100, CV_8UC3);
  EXPECT_THROW(est.estimate(small, c), CameraHitchError);
  cv::Mat f32(p.height, p.width, CV_32FC1);
  EXPECT_THROW(est.estimate(f32, c), CameraHitchError);
  // A trailer without a marker cannot be measured.
  VehicleConfig none = v;
  none.trailers[1].marker.present = false;
  EXPECT_THROW(hitchViews(none, {Eigen::Isometry3d::Identity()}, 2), CameraHitchError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
