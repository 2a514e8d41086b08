// compute_limits: off-line curvature limits of one vehicle configuration.
//   rosrun auriga_trailers compute_limits FILE.yaml [--json]
#include <chrono>
#include <cstring>
#include <iostream>

#include "auriga_trailers/curvature_limits.h"

int main(int argc, char** argv) {
  const char* file = nullptr;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) {
      json = true;
    } else if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
      std::cout << "usage: compute_limits VEHICLE.yaml [--json]\n"
                   "Prints the leading unit's curvature limits, forward (tractor) and backward\n"
                   "(last trailer), steady state and after the transient refinement (the paper's\n"
                   "fixed bound), and the bound with the runtime safety envelope with the time it\n"
                   "takes from lock to lock (docs/safety_envelope.md).\n";
      return 0;
    } else if (argv[i][0] == '-') {
      std::cerr << "compute_limits: unknown option '" << argv[i] << "' (try --help)\n";
      return 2;
    } else if (file) {
      std::cerr << "compute_limits: one vehicle file only\n";
      return 2;
    } else {
      file = argv[i];
    }
  }
  if (!file) {
    std::cerr << "usage: compute_limits VEHICLE.yaml [--json]\n";
    return 2;
  }
  try {
    const auto config = auriga_trailers::loadVehicleConfig(file);
    const auto t0 = std::chrono::steady_clock::now();
    const auto limits = auriga_trailers::computeLimits(config, true);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (json) {
      std::cout << auriga_trailers::toJson(config, limits) << "\n";
    } else {
      std::cout << auriga_trailers::toTable(config, limits);
      std::cout << "  computed in " << secs << " s\n";
    }
  } catch (const auriga_trailers::ConfigError& e) {
    std::cerr << "compute_limits: invalid vehicle file: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
