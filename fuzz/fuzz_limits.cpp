// libFuzzer target: the off-line curvature limits (auriga_trailers/curvature_limits.h).
//
// Input: a small vehicle decoded from the bytes within the vehicle YAML's ranges (1..3 trailers,
// differential or Ackermann tractor, lengths, offsets, hitch limits, gain) with coarse transient
// settings so that one run stays well under 50 ms (control period 20-50 ms, one RK4 step per
// period, settle distance 0.5-3 m, tolerance 0.02-0.1 1/m). Decoded vehicles that
// validateVehicleConfig refuses are skipped (ConfigError is the documented answer).
//
// Properties: computeLimits() returns, for both directions, a steady-state limit that is > 0 and
// not NaN, a limit that is finite, >= 0 and <= the steady-state limit, finite steady-state hitch
// angles within their limits, and toJson()/toTable() format the result.
#include <auriga_trailers/curvature_limits.h>
#include <auriga_trailers/vehicle_config.h>

#include "fuzz_common.h"

using namespace auriga_trailers;

namespace {
constexpr double kDeg = M_PI / 180.0;

void checkDirection(const VehicleConfig& c, const DirectionLimit& d, const char* dir) {
  const std::string where = std::string(dir) + ": ";
  fuzz::check(!std::isnan(d.steady_state) && d.steady_state > 0,
              where + "steady-state limit " + fuzz::num(d.steady_state));
  fuzz::check(std::isfinite(d.limit) && d.limit >= 0,
              where + "limit not finite and >= 0: " + fuzz::num(d.limit));
  fuzz::check(d.limit <= d.steady_state, where + "limit " + fuzz::num(d.limit) +
                                             " above the steady state " +
                                             fuzz::num(d.steady_state));
  fuzz::check(d.steady_binding >= 0 && d.steady_binding <= static_cast<int>(c.numTrailers()),
              where + "steady_binding " + std::to_string(d.steady_binding));
  if (std::isfinite(d.steady_state)) {
    fuzz::check(d.steady_beta.size() == c.numTrailers(), where + "steady_beta size");
    for (std::size_t i = 0; i < d.steady_beta.size(); ++i)
      fuzz::check(std::isfinite(d.steady_beta[i]) &&
                      std::abs(d.steady_beta[i]) <= c.trailers[i].hitch_limit * (1 + 1e-9) + 1e-9,
                  where + "steady-state hitch " + std::to_string(i + 1) + " at " +
                      fuzz::num(d.steady_beta[i]) + " rad, limit " +
                      fuzz::num(c.trailers[i].hitch_limit));
  }
  for (double b : d.transient.peak_beta)
    fuzz::check(!std::isnan(b) && b >= 0, where + "transient peak hitch angle " + fuzz::num(b));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Bytes in(data, size);
  VehicleConfig c;
  c.name = "fuzz";
  const std::uint8_t shape = in.u8();
  const std::size_t n = 1 + shape % 3;
  auto& t = c.tractor;
  if (shape & 4) {
    t.type = SteeringType::kAckermann;
    t.max_curvature = in.range(0.05, 5.0);
    t.wheelbase = in.range(0.2, 5.0);
  } else {
    t.type = SteeringType::kDifferential;
    t.max_curvature = (shape & 8) ? in.range(0.05, 5.0) : std::numeric_limits<double>::infinity();
  }
  t.hitch_offset = (shape & 16) ? 0.0 : in.range(0.0, 3.0);
  t.track_width = in.range(0.2, 2.0);
  t.max_track_speed = in.range(0.2, 3.0);
  t.motor_time_constant = in.range(0.0, 0.5);
  t.control_period = in.range(0.02, 0.05);
  for (std::size_t i = 0; i < n; ++i) {
    TrailerConfig tr;
    tr.name = "t" + std::to_string(i + 1);
    tr.length = in.range(0.1, 5.0);
    tr.hitch_offset = in.flag() ? 0.0 : in.range(0.0, 3.0);
    tr.hitch_limit = in.range(1.0, 89.9) * kDeg;
    c.trailers.push_back(tr);
  }
  auto& tc = c.transient;
  tc.speed = in.range(0.1, 1.5);
  tc.wheel_rate = in.range(60, 1000) * kDeg;
  tc.wheel_limit = in.range(10, 180) * kDeg;
  tc.settle_distance = in.range(0.5, 3.0);
  tc.margin = in.range(0.0, 5.0) * kDeg;
  tc.tolerance = in.range(0.02, 0.1);
  tc.integration_step = t.control_period;
  c.reverse.on_axle_gain = in.range(1.0, 10.0);
  try {
    validateVehicleConfig(c, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return 0;
  }
  CurvatureLimits l;
  try {
    l = computeLimits(c);
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "computeLimits");
  }
  checkDirection(c, l.forward, "forward");
  checkDirection(c, l.backward, "backward");
  (void)toJson(c, l);
  (void)toTable(c, l);
  return 0;
}
