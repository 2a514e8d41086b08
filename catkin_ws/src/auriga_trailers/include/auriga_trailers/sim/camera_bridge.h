// Converts the simulator's world and camera parameters into the renderer's types
// (camera_renderer.h). ROS-free.
#pragma once

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"

namespace auriga_trailers {
namespace sim {

/// Ground colour of a terrain by its name: paved grey, irregular/soil brown, anything else grass.
camera::Rgb terrainColor(const std::string& terrain_name);

/// The world as a renderer scene (world frame): ground of the default terrain, zones, cones,
/// walls, trees. Validated with camera::validateScene (throws camera::CameraError).
camera::Scene sceneFromWorld(const World& world);

/// Renderer parameters of a simulated PTZ camera (mount, limits, initial state).
camera::CameraParams rendererParams(const CameraParams& cam);

}  // namespace sim
}  // namespace auriga_trailers
