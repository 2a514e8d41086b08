// Benchmarks of the ADAS core (make bench).
#include <auriga_trailers/kinematics.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <random>
#include <vector>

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

// The safety envelope's cost per control cycle on a drive that keeps it busy: reversing at full
// pedal, the wheel swung lock to lock at 600 deg/s and to random angles, holds of 0.5-4 s, on the
// nominal plant (RK4 chain, motors' lag). Every cycle of 60 s of driving is timed in the thread's
// CPU time (what the computation costs; a loaded machine's preemption is not counted); the
// counters are the distribution over those cycles (p50, p99, max in microseconds; share of the
// 10 ms cycle at p99) and the predictions per cycle.
static double threadCpuMicroseconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}
static const char* const kEnvelopeVehicles[] = {"auriga_off_off", "auriga_off_on", "tugger_4_carts",
                                                "farm_2_wagons", "baggage_mixed_5"};
static void BM_EnvelopeCycleAggressiveReverse(benchmark::State& state) {
  const std::string name = kEnvelopeVehicles[state.range(0)];
  const auto v =
      auriga_trailers::loadVehicleConfig(std::string(CONFIG_DIR) + "/vehicles/" + name + ".yaml");
  AdasParams p;  // envelope on, limits computed from the vehicle file
  std::vector<double> us;
  double predictions = 0.0, active = 0.0;
  for (auto _ : state) {
    AdasTransform a(v, p);
    const auriga_trailers::TrailerChain chain(v);
    auriga_trailers::ChainIntegrator plant(chain);
    auriga_trailers::TractorActuator motors(v.tractor);
    auriga_trailers::ChainState s;
    s.beta.assign(v.trailers.size(), 0.0);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double wheel = 0.0, target = 0.0, hold_until = 0.0;
    const double theta_m = p.wheel_limit, rate = 600.0 * M_PI / 180.0 * p.control_period;
    us.clear();
    predictions = active = 0.0;
    const int cycles = 6000;
    for (int k = 0; k < cycles + 50; ++k) {
      const double t = k * p.control_period;
      if (t >= hold_until) {
        target = u(rng) < 0.7 ? (u(rng) < 0.5 ? -theta_m : theta_m) : theta_m * (2 * u(rng) - 1);
        hold_until = t + 0.5 + 3.5 * u(rng);
      }
      wheel += std::clamp(target - wheel, -rate, rate);
      // 0.5 s of pedal up first: the ADAS waits for a release before it moves.
      a.setControls({t, wheel, k < 50 ? 0.0 : 1.0, -1});
      a.setHitchAngles(t, s.beta);
      const double t0 = threadCpuMicroseconds();
      const AdasOutput& o = a.step(t);
      const double t1 = threadCpuMicroseconds();
      if (k >= 50) {
        us.push_back(t1 - t0);
        predictions += o.predictions;
        active += o.envelope_active ? 1.0 : 0.0;
      }
      for (int j = 0; j < 10; ++j) plant.step(s, motors.step(o.cmd, 1e-3), 1e-3);
    }
  }
  std::sort(us.begin(), us.end());
  auto q = [&](double f) { return us[static_cast<std::size_t>(f * (us.size() - 1))]; };
  state.counters["p50_us"] = q(0.5);
  state.counters["p99_us"] = q(0.99);
  state.counters["max_us"] = us.back();
  state.counters["p99_of_cycle_pct"] = q(0.99) / (p.control_period * 1e6) * 100.0;
  state.counters["predictions_per_cycle"] = predictions / us.size();
  state.counters["envelope_active_pct"] = 100.0 * active / us.size();
  state.SetLabel(name +
                 ": AdasTransform::step with the envelope, 6000 cycles of aggressive reverse");
}
BENCHMARK(BM_EnvelopeCycleAggressiveReverse)
    ->DenseRange(0, 4)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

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
