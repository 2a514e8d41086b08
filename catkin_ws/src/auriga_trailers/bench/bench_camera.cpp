// Benchmarks of the offscreen camera renderer (make bench): one 640x480 frame of the lane world
// (config/worlds/lane.yaml: about 50 cones, walls, trees, a soil zone) with the Auriga off/on
// vehicle 5 m into the lane, reversing, from the rear camera (overhead, last trailer), the front
// camera and an overview camera that sees the whole course. Target: well under 10 ms per frame,
// median.
#include <auriga_common/units.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/sim/camera_bridge.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

namespace cam = auriga_trailers::camera;
using auriga_trailers::Pose2D;

namespace {

using auriga_common::kDeg;
using auriga_common::kPi;

std::string configDir() {
  const char* d = std::getenv("AURIGA_CONFIG_DIR");
  return d ? d : CONFIG_DIR;
}

struct Setup {
  cam::Scene scene = auriga_trailers::sim::sceneFromWorld(
      auriga_trailers::sim::loadWorld(configDir() + "/worlds/lane.yaml"));
  auriga_trailers::VehicleConfig vehicle =
      auriga_trailers::loadVehicleConfig(configDir() + "/vehicles/auriga_off_on.yaml");
  std::vector<Pose2D> units;
  std::vector<cam::Box> bodies;
  Setup() {
    const auriga_trailers::TrailerChain chain(vehicle);
    units.resize(vehicle.numTrailers() + 1);
    std::vector<double> beta{0.1, -0.17};
    chain.poses({5.0, 0.0, kPi}, beta.data(), units.data());
    bodies = cam::vehicleBoxes(vehicle, units);
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void run(benchmark::State& state, const cam::CameraParams& params, const Pose2D& pose,
         const cam::PtzState& ptz) {
  const Setup& s = setup();
  cam::CameraRenderer renderer(params);
  cv::Mat image;
  for (auto _ : state) {
    renderer.render(s.scene, s.bodies, pose, ptz, image);
    benchmark::DoNotOptimize(image.data);
    benchmark::ClobberMemory();
  }
  const auto& st = renderer.lastStats();
  state.SetLabel(std::to_string(params.width) + "x" + std::to_string(params.height) + ", " +
                 std::to_string(st.polygons_drawn) + " polygons");
}

}  // namespace

static void BM_RearCamera(benchmark::State& state) {
  const Setup& s = setup();
  cam::CameraParams p;  // overhead on a 1.5 m mast, looking back and down
  p.hfov = 75.0 * kDeg;
  p.mount = {s.vehicle.trailers.back().body.front - 0.05, 0.0, 1.5, kPi, 28.0 * kDeg};
  cam::PtzState ptz;  // zoomed in: tilted up to look down the lane
  ptz.zoom = static_cast<double>(state.range(0));
  ptz.tilt = ptz.zoom > 1.0 ? -0.4 : 0.0;
  run(state, p, s.units.back(), ptz);
}
BENCHMARK(BM_RearCamera)
    ->Arg(1)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

static void BM_FrontCamera(benchmark::State& state) {
  cam::CameraParams p;
  p.mount = {0.52, 0.0, 0.94, 0.0, 8.0 * kDeg};
  // Facing along the lane from its start (the forward runs).
  run(state, p, Pose2D{-2.0, 0.0, 0.0}, {});
}
BENCHMARK(BM_FrontCamera)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

static void BM_OverviewCamera(benchmark::State& state) {
  cam::CameraParams p;
  p.hfov = 75.0 * kDeg;
  p.far_clip = 300.0;
  p.mount = {0.0, 0.0, 22.0, 0.0, 38.0 * kDeg};
  run(state, p, Pose2D{-14.0, -16.0, std::atan2(28.0, 36.0)}, {});
}
BENCHMARK(BM_OverviewCamera)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
