// Benchmarks of the simulator core (make bench): the LMS 200 ray cast against the lane world and
// whole simulation steps without cameras. The counter `sim_s_per_s` is simulated seconds per wall
// second on one core (the real-time factor the headless simulator can reach).
#include <benchmark/benchmark.h>

#include <cmath>

#include "auriga_trailers/sim/simulation.h"

namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;

namespace {
const std::string kConfig = CONFIG_DIR;

struct Fixture {
  at::VehicleConfig vehicle = at::loadVehicleConfig(kConfig + "/vehicles/auriga_off_on.yaml");
  sim::World world = sim::loadWorld(kConfig + "/worlds/lane.yaml");
  sim::SimParams params = sim::loadSimParams(kConfig + "/sim/default.yaml", vehicle);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}
}  // namespace

/// One full 361-beam scan (0.5 deg) from poses along the lane, against cones, trees, walls and
/// the trailers' bodies, with the sensor model (noise, quantisation, REP-117 values).
static void BM_Lms200Scan361LaneWorld(benchmark::State& state) {
  auto& f = fixture();
  sim::Simulation s(f.vehicle, f.world, f.params);
  const sim::RayCaster& caster = s.caster();
  sim::Lms200 laser(f.params.laser, 1.0, 1);
  std::vector<sim::Segment> bodies;
  s.vehicleSegments(bodies, false);
  std::vector<float> ranges;
  const auto& line = f.world.lanes.at(0).centre_line;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = line[k % line.size()];
    const auto& q = line[(k + 1) % line.size()];
    const at::Pose2D pose{p.x, p.y, std::atan2(q.y - p.y, q.x - p.x)};
    laser.scan(caster, pose, bodies, ranges);
    benchmark::DoNotOptimize(ranges.data());
    k += 7;
  }
  state.counters["beams"] = static_cast<double>(ranges.size());
  state.counters["primitives"] =
      static_cast<double>(caster.numCircles() + caster.numSegments() + bodies.size());
}
BENCHMARK(BM_Lms200Scan361LaneWorld)->Unit(benchmark::kMicrosecond);

/// One plant step (1 ms) with every sensor at its rate (odometry 33 Hz, hitch 100 Hz, scan
/// 37.5 Hz, ground truth 100 Hz), no cameras, driving a slalom in reverse.
static void BM_SimulationStep(benchmark::State& state) {
  auto& f = fixture();
  sim::Simulation s(f.vehicle, f.world, f.params);
  for (auto _ : state) {
    s.setCommand({-0.4, 0.2 * std::sin(0.3 * s.time())}, s.time());
    benchmark::DoNotOptimize(s.step());
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * f.params.simulation.step,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationStep)->Unit(benchmark::kMicrosecond);

/// One simulated second (1000 steps) as above.
static void BM_SimulationSecond(benchmark::State& state) {
  auto& f = fixture();
  sim::Simulation s(f.vehicle, f.world, f.params);
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      s.setCommand({-0.4, 0.2 * std::sin(0.3 * s.time())}, s.time());
      benchmark::DoNotOptimize(s.step());
    }
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationSecond)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
