// make_urdf VEHICLE.yaml [SIM.yaml]: prints the URDF of the vehicle (laser and camera mounts from
// the simulator parameters, defaults when absent). Used by the launch files through
// <param name="robot_description" command="$(find auriga_trailers)/.../make_urdf ..."/>.
#include <iostream>

#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/urdf.h"
#include "auriga_trailers/vehicle_config.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: make_urdf VEHICLE.yaml [SIM.yaml]\n";
    return 2;
  }
  try {
    const auto vehicle = auriga_trailers::loadVehicleConfig(argv[1]);
    auriga_trailers::sim::SimParams params;
    if (argc == 3) {
      params = auriga_trailers::sim::loadSimParams(argv[2], vehicle);
    } else {
      auriga_trailers::sim::defaultCameraMounts(vehicle, params);
    }
    std::cout << auriga_trailers::sim::makeUrdf(vehicle, params);
  } catch (const std::exception& e) {
    std::cerr << "make_urdf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
