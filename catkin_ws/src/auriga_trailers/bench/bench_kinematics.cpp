// Benchmarks of the kinematics core and the off-line limits (make bench).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "auriga_trailers/curvature_limits.h"
#include "auriga_trailers/kinematics.h"

using namespace auriga_trailers;

namespace {

TrailerChain chainOf(int n, bool mixed) {
  std::vector<double> l, lh;
  for (int i = 0; i < n; ++i) {
    l.push_back(0.8 + 0.05 * i);
    lh.push_back(mixed && i % 2 == 1 ? 0.0 : 0.4);
  }
  return TrailerChain(l, lh);
}

std::string configDir() {
  const char* d = std::getenv("AURIGA_CONFIG_DIR");
  return d ? d : CONFIG_DIR;
}

}  // namespace

/// The 10 ms vehicle-side job: last trailer's set-point -> tractor twist through every hitch.
static void BM_SetpointPropagation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const TrailerChain chain = chainOf(n, state.range(1) != 0);
  const SetpointPropagator prop(chain, 2.5);
  std::vector<double> beta(n);
  for (int i = 0; i < n; ++i) beta[i] = 0.1 * ((i % 3) - 1);
  Twist2D last{-0.5, -0.2};
  for (auto _ : state) {
    benchmark::DoNotOptimize(beta.data());
    Twist2D t = prop.propagate(last, beta.data());
    benchmark::DoNotOptimize(t);
  }
  state.SetLabel(std::to_string(n) + (state.range(1) ? " hitches, mixed on/off" : " hitches, off"));
}
BENCHMARK(BM_SetpointPropagation)->Args({2, 0})->Args({2, 1})->Args({10, 0})->Args({10, 1});

static void BM_ForwardPropagation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const TrailerChain chain = chainOf(n, true);
  std::vector<double> beta(n, 0.1);
  std::vector<Twist2D> units(n + 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(beta.data());
    chain.propagate({0.5, 0.2}, beta.data(), units.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ForwardPropagation)->Arg(2)->Arg(10);

static void BM_Rk4Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ChainIntegrator integ(chainOf(n, true));
  ChainState s{{0, 0, 0}, std::vector<double>(n, 0.0)};
  for (auto _ : state) {
    integ.step(s, {0.5, 0.1}, 1e-3);
    benchmark::DoNotOptimize(s.beta.data());
  }
}
BENCHMARK(BM_Rk4Step)->Arg(2)->Arg(10);

static void BM_ComputeLimits(benchmark::State& state) {
  const std::string name = state.range(0) ? "auriga_off_on" : "auriga_off_off";
  const VehicleConfig c = loadVehicleConfig(configDir() + "/vehicles/" + name + ".yaml");
  for (auto _ : state) benchmark::DoNotOptimize(computeLimits(c));
  state.SetLabel(name + ", both directions, both stages");
}
BENCHMARK(BM_ComputeLimits)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

static void BM_ComputeLimitsTenTrailers(benchmark::State& state) {
  VehicleConfig c = loadVehicleConfig(configDir() + "/vehicles/auriga_off_off.yaml");
  c.trailers.clear();
  for (int i = 0; i < 10; ++i) {
    TrailerConfig t;
    t.name = "t" + std::to_string(i);
    t.length = 0.8 + 0.02 * i;
    t.hitch_offset = i == 8 ? 0.0 : 1.0;
    t.hitch_limit = 60 * M_PI / 180;
    c.trailers.push_back(t);
  }
  for (auto _ : state) benchmark::DoNotOptimize(computeLimits(c));
  state.SetLabel("10 trailers, mixed hitches");
}
BENCHMARK(BM_ComputeLimitsTenTrailers)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
