// libFuzzer target: the vehicle YAML loader (auriga_trailers/vehicle_config.h).
//   parseVehicleConfig(text) returns a valid config or throws ConfigError (header), and a config
//   it returns passes validateVehicleConfig and builds a TrailerChain and a SetpointPropagator
//   (kinematics.h: both throw std::invalid_argument only for invalid geometry or gain).
#include <auriga_trailers/kinematics.h>
#include <auriga_trailers/vehicle_config.h>

#include "fuzz_common.h"

using namespace auriga_trailers;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  VehicleConfig c;
  try {
    c = parseVehicleConfig(text, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return 0;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "parseVehicleConfig");
  }
  try {
    validateVehicleConfig(c, "<fuzz>");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("a config returned by parseVehicleConfig fails validation: ") +
               e.what());
  }
  fuzz::check(!c.trailers.empty(), "parsed config without trailers");
  for (std::size_t i = 1; i <= c.numTrailers(); ++i) {
    fuzz::check(std::isfinite(c.length(i)) && c.length(i) > 0, "trailer length not > 0");
    fuzz::check(std::isfinite(c.hitchOffset(i - 1)) && c.hitchOffset(i - 1) >= 0,
                "hitch offset not finite and >= 0");
    const double lim = c.trailers[i - 1].hitch_limit;
    fuzz::check(lim > 0 && lim < M_PI / 2, "hitch limit outside (0, 90) deg: " + fuzz::num(lim));
  }
  try {
    const TrailerChain chain(c);
    const SetpointPropagator propagator(chain, c.reverse.on_axle_gain);
    fuzz::check(chain.numTrailers() == c.numTrailers(), "chain size differs from the config");
  } catch (const std::exception& e) {
    fuzz::fail(std::string("a valid config does not build its chain: ") + e.what());
  }
  return 0;
}
