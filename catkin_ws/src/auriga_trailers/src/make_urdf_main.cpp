// make_urdf VEHICLE.yaml [SIM.yaml [SEED]]: prints the URDF of the vehicle (laser and camera mounts
// from the simulator parameters, defaults when absent). With SIM.yaml the train is the one the
// simulator integrates: its plant.perturbation drawn from SEED (default: the file's
// simulation.seed), as sim::Simulation draws it. Used by the launch files through
// <param name="robot_description" command="rosrun auriga_trailers make_urdf ..."/>.
#include <iostream>
#include <string>

#include "auriga_trailers/sim/simulation.h"
#include "auriga_trailers/sim/urdf.h"
#include "auriga_trailers/vehicle_config.h"

int main(int argc, char** argv) {
  namespace sim = auriga_trailers::sim;
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: make_urdf VEHICLE.yaml [SIM.yaml [SEED]]\n";
    return 2;
  }
  try {
    auto vehicle = auriga_trailers::loadVehicleConfig(argv[1]);
    sim::SimParams params;
    if (argc >= 3) {
      params = sim::loadSimParams(argv[2], vehicle);
      if (argc == 4) {
        const std::string seed = argv[3];
        if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos ||
            seed.size() > 10 || std::stoull(seed) > 4294967295ULL)
          throw auriga_trailers::ConfigError("SEED = '" + seed +
                                             "' is invalid: allowed 0..4294967295");
        params.simulation.seed = std::stoull(seed);
      }
      // The train the simulator integrates (the world only places it; the flat default serves).
      sim::World world;
      world.terrains.emplace_back();
      vehicle = sim::Simulation(vehicle, world, params).vehicle();
    } else {
      sim::defaultCameraMounts(vehicle, params);
    }
    std::cout << sim::makeUrdf(vehicle, params);
  } catch (const std::exception& e) {
    std::cerr << "make_urdf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
