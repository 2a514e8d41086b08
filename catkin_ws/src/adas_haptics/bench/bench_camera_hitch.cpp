// Benchmarks of the camera hitch-angle estimator (make bench): one 640x480 frame of the tractor's
// hitch camera (Auriga off/on, hitch 1 at 25 deg), rendered once by the simulator's renderer,
// then per frame: grey conversion, ArUco detection (around the last detection, or the whole
// image), corner refinement and the one-angle fit. Target: at most 5 ms per frame on one core,
// median. BM_FitOnly is the fit alone from four corners.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "../test/camera_hitch_fixture.h"

namespace fx = camera_hitch_fixture;
namespace cam = auriga_trailers::camera;
using adas_haptics::CameraHitchEstimator;
using adas_haptics::CameraHitchParams;

namespace {

std::string configDir() {
  const char* d = std::getenv("AURIGA_CONFIG_DIR");
  return d ? d : CONFIG_DIR;
}

struct Frame {
  auriga_trailers::VehicleConfig v =
      auriga_trailers::loadVehicleConfig(configDir() + "/vehicles/auriga_off_on.yaml");
  cam::CameraParams p = fx::defaultCamera(v, 1);
  cv::Mat image;
  Frame() {
    cam::CameraRenderer r(p);
    fx::render(r, fx::plainScene(), v, {25.0 * M_PI / 180.0, -10.0 * M_PI / 180.0}, 1, image);
  }
};

void run(benchmark::State& state, double roi_margin) {
  const Frame f;
  CameraHitchParams params;
  params.roi_margin_px = roi_margin;
  CameraHitchEstimator est(params, {fx::viewOf(f.v, 1, f.p)});
  const auto calib = fx::calibrationOf(f.p);
  if (!est.estimate(f.image, calib)[0].valid) state.SkipWithError("no reading on the test frame");
  for (auto _ : state) benchmark::DoNotOptimize(est.estimate(f.image, calib));
}

}  // namespace

static void BM_FrameTracked(benchmark::State& state) { run(state, 60.0); }
BENCHMARK(BM_FrameTracked)->Unit(benchmark::kMillisecond);

static void BM_FrameWholeImage(benchmark::State& state) { run(state, 0.0); }
BENCHMARK(BM_FrameWholeImage)->Unit(benchmark::kMillisecond);

static void BM_FitOnly(benchmark::State& state) {
  const Frame f;
  const auto view = fx::viewOf(f.v, 1, f.p);
  const auto calib = fx::calibrationOf(f.p);
  // The corners of the marker at 25 deg, from the estimator on the rendered frame.
  CameraHitchEstimator est(CameraHitchParams{}, {view});
  const auto r = est.estimate(f.image, calib)[0];
  std::array<Eigen::Vector2d, 4> corners;
  // Re-project the fitted angle's corners: a consistent input for the fit alone.
  {
    const double h = 0.5 * view.marker.size;
    const std::array<Eigen::Vector3d, 4> local{Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0),
                                               Eigen::Vector3d(h, -h, 0),
                                               Eigen::Vector3d(-h, -h, 0)};
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.linear().col(0) = Eigen::Vector3d(0, 1, 0);
    m.linear().col(1) = Eigen::Vector3d(0, 0, 1);
    m.linear().col(2) = Eigen::Vector3d(1, 0, 0);
    m.translation() = Eigen::Vector3d(view.marker.x, view.marker.y, view.marker.z);
    Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
    c.translate(Eigen::Vector3d(-view.parent_hitch_offset, 0, 0));
    c.rotate(Eigen::AngleAxisd(-r.angle, Eigen::Vector3d::UnitZ()));
    c.translate(Eigen::Vector3d(-view.length, 0, 0));
    const Eigen::Isometry3d t = view.optical_in_parent.inverse() * c * m;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d q = t * local[i];
      corners[i] = Eigen::Vector2d(calib.K[0] * q.x() / q.z() + calib.K[2],
                                   calib.K[4] * q.y() / q.z() + calib.K[5]);
    }
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(
        adas_haptics::fitHitchAngle(view, calib.K, corners, CameraHitchParams{}));
}
BENCHMARK(BM_FitOnly)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
