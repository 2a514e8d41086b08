// libFuzzer target: the simulator's parameter loader (auriga_trailers/sim/sim_params.h).
//   parseSimParams(text, vehicle) returns parameters that pass validateSimParams, or throws
//   ConfigError (header). The vehicle is the shipped off/on combination (two trailers), so that
//   the cross-checks (initial hitch angles, faults naming hitches, hitch-sensor geometry) run.
#include <auriga_trailers/sim/sim_params.h>
#include <auriga_trailers/vehicle_config.h>

#include "fuzz_common.h"

using namespace auriga_trailers;

namespace {
const VehicleConfig& vehicle() {
  static const VehicleConfig v = loadVehicleConfig(FUZZ_CONFIG_DIR "/vehicles/auriga_off_on.yaml");
  return v;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vehicle();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::SimParams p;
  try {
    p = sim::parseSimParams(text, vehicle(), "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return 0;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "parseSimParams");
  }
  try {
    sim::validateSimParams(p, vehicle(), "<fuzz>");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("parameters returned by parseSimParams fail validation: ") + e.what());
  }
  const std::size_t beams = p.laser.beams();
  fuzz::check(beams == 181 || beams == 361, "laser beams " + std::to_string(beams));
  const std::size_t control = sim::stepsIn(vehicle().tractor.control_period, p.simulation.step);
  fuzz::check(control >= 1, "control period shorter than one step");
  for (double period : {p.simulation.clock_period, p.odometry.period, p.hitch_sensors.period})
    fuzz::check(sim::stepsIn(period, p.simulation.step) >= 1, "period shorter than one step");
  return 0;
}
