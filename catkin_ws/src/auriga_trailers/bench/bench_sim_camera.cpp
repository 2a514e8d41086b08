// Benchmark of the simulator's camera frames (make bench): one 640x480 frame of each PTZ camera
// in the lane world with the simulated vehicle, and a simulated second with both cameras at 12 Hz.
#include <benchmark/benchmark.h>

#include <cmath>

#include "auriga_trailers/sim/camera_bridge.h"
#include "auriga_trailers/sim/simulation.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;
namespace cam = auriga_trailers::camera;

namespace {
const std::string kConfig = CONFIG_DIR;
struct Fixture {
  at::VehicleConfig vehicle = at::loadVehicleConfig(kConfig + "/vehicles/auriga_off_on.yaml");
  sim::World world = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  sim::SimParams params = sim::loadSimParams(kConfig + "/sim/default.yaml", vehicle);
  cam::Scene scene = sim::sceneFromWorld(world);
};
Fixture& fixture() {
  static Fixture f;
  return f;
}

void frame(benchmark::State& state, bool rear) {
  auto& f = fixture();
  sim::Simulation s(f.vehicle, f.world, f.params);
  const auto& cp = rear ? f.params.rear_camera : f.params.front_camera;
  cam::CameraRenderer r(sim::rendererParams(cp));
  cv::Mat img;
  for (auto _ : state) {
    s.setCommand({-0.4, 0.1}, s.time());
    for (int i = 0; i < 80; ++i) s.step();  // move on between frames (12.5 Hz)
    const auto& poses = s.plant().poses();
    r.render(f.scene, cam::vehicleBoxes(f.vehicle, poses), rear ? poses.back() : poses.front(),
             {cp.pan, cp.tilt, cp.zoom}, img);
    benchmark::DoNotOptimize(img.data);
  }
}
}  // namespace

static void BM_RearCameraFrameWithSteps(benchmark::State& state) { frame(state, true); }
BENCHMARK(BM_RearCameraFrameWithSteps)->Unit(benchmark::kMillisecond);
static void BM_FrontCameraFrameWithSteps(benchmark::State& state) { frame(state, false); }
BENCHMARK(BM_FrontCameraFrameWithSteps)->Unit(benchmark::kMillisecond);

/// One simulated second with both cameras rendered at their rate (12 Hz each).
static void BM_SimulationSecondWithCameras(benchmark::State& state) {
  auto& f = fixture();
  sim::Simulation s(f.vehicle, f.world, f.params);
  cam::CameraRenderer front(sim::rendererParams(f.params.front_camera));
  cam::CameraRenderer rear(sim::rendererParams(f.params.rear_camera));
  cv::Mat img;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      s.setCommand({-0.4, 0.2 * std::sin(0.3 * s.time())}, s.time());
      const auto& e = s.step();
      if (e.front_camera || e.rear_camera) {
        const auto& poses = s.plant().poses();
        const auto boxes = cam::vehicleBoxes(f.vehicle, poses);
        if (e.front_camera) front.render(f.scene, boxes, poses.front(), {0, 0.17, 1}, img);
        if (e.rear_camera) rear.render(f.scene, boxes, poses.back(), {0, 0.7, 1}, img);
      }
    }
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationSecondWithCameras)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
