// URDF of a tractor with N trailers, generated from the vehicle YAML (Debian has no xacro).
// ROS-free: returns the XML text. Frames (docs/architecture.md):
//   base_link (tractor axle midpoint, on the ground)
//   -> hitch_1 (revolute, axis 0 0 -1, position = beta_1) -> hitch_1_link (the hitch point)
//   -> trailer_1 (fixed, the trailer's axle midpoint) -> hitch_2 -> hitch_2_link -> trailer_2 ...
//   base_link -> laser (fixed, the LMS 200 at the tractor's front)
//   base_link -> front_camera_mount (fixed) -> front_camera_pan (revolute z) ->
//   front_camera_pan_link
//     -> front_camera_tilt (revolute y, down positive) -> front_camera_link
//     -> front_camera_optical (fixed, z forward, x right, y down)
//   trailer_N -> rear_camera_mount -> ... -> rear_camera_optical (same structure)
//   base_link (k = 1) or trailer_{k-1} -> hitch_camera_k_link (fixed: looking back, pitched down)
//     -> hitch_camera_k_optical (fixed, z forward, x right, y down)
// The PTZ joints are published as TF by the simulator (they are not hitch angles).
#pragma once

#include <string>

#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim {

std::string makeUrdf(const VehicleConfig& vehicle, const SimParams& params);

}  // namespace sim
}  // namespace auriga_trailers
