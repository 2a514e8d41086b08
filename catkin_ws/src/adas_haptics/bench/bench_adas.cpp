// Benchmarks of the ADAS core (make bench).
#include <benchmark/benchmark.h>

#include <cmath>

#include "adas_haptics/adas_core.h"
#include "adas_haptics/wheel_model.h"

using namespace adas_haptics;

static void BM_AdasStepReverse(benchmark::State& state) {
  const char* name = state.range(0) ? "auriga_off_on" : "auriga_off_off";
  const auto v =
      auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name + ".yaml");
  AdasParams p;
  p.forward_limit = 0.44;
  p.backward_limit = 0.40;
  AdasTransform a(v, p);
  double t = 0;
  std::vector<double> beta{0.1, -0.2};
  for (; t < 0.5; t += 0.01) {
    a.setControls({t, 0.0, 0.0, -1});
    a.setHitchAngles(t, beta);
    a.step(t);
  }
  for (auto _ : state) {
    t += 0.01;
    a.setControls({t, 0.3, 0.5, -1});
    a.setHitchAngles(t, beta);
    benchmark::DoNotOptimize(a.step(t));
  }
  state.SetLabel(std::string(name) + ": one 10 ms cycle, checks + propagation + saturation");
}
BENCHMARK(BM_AdasStepReverse)->Arg(0)->Arg(1);

static void BM_SimulatedWheel1ms(benchmark::State& state) {
  SimulatedWheel w(WheelFeel{});
  double tau = 0.01;
  for (auto _ : state) {
    w.advance(tau, 1e-3);
    benchmark::DoNotOptimize(w.angle());
  }
}
BENCHMARK(BM_SimulatedWheel1ms);

BENCHMARK_MAIN();
