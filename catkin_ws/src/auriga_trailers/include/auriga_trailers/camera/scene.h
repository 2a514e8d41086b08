// Scene of the camera renderer, in the map frame (z up, ground plane z = 0): ground zones,
// paint, traffic cones, walls, trees and boxes, their validation, and the boxes of a vehicle's
// bodies from its unit poses. ROS-free (Eigen). The simulator builds one from a world file
// (sim/camera_bridge.h: sceneFromWorld).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auriga_trailers/camera/camera_types.h"
#include "auriga_trailers/kinematics.h"  // Pose2D, VehicleConfig

namespace auriga_trailers {
namespace camera {

/// A flat region of the ground (paved road, soil, grass...). Later zones are painted over earlier
/// ones. Simple polygon (convex or not), vertices in order.
struct GroundZone {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  ///< [m] at least 3 vertices
  Rgb color{110, 110, 110};
};

/// Paint on the ground: a polyline of the given width (lane markings, a start line).
struct GroundLine {
  std::vector<Eigen::Vector2d> points;  ///< [m] at least 2 points
  double width = 0.1;                   ///< [m] > 0
  Rgb color{240, 240, 240};
};

/// Traffic cone standing on the ground, drawn as a shaded cone with an optional white band.
struct Cone {
  double x = 0.0, y = 0.0;    ///< [m] centre of the base
  double base_radius = 0.15;  ///< [m] > 0
  double height = 0.5;        ///< [m] > 0
  Rgb color{235, 70, 20};     ///< the paper's lane: red/orange cones
  bool stripe = true;         ///< white retro-reflective band between 45 % and 70 % of the height
};

/// Vertical wall on a 2D segment (fences, building fronts), drawn as a thin box.
struct Wall {
  Eigen::Vector2d a{0.0, 0.0}, b{1.0, 0.0};  ///< [m] end points, distinct
  double height = 2.0;                       ///< [m] > 0
  double thickness = 0.2;                    ///< [m] > 0
  Rgb color{170, 160, 145};
};

/// Tree: a cylindrical trunk and a crown (a faceted double cone) on top.
struct Tree {
  double x = 0.0, y = 0.0;     ///< [m]
  double trunk_radius = 0.15;  ///< [m] > 0
  double height = 5.0;         ///< [m] total, > 0
  double crown_radius = 1.5;   ///< [m] >= 0 (0: bare trunk)
  Rgb trunk_color{100, 70, 40};
  Rgb crown_color{50, 110, 45};
};

/// A flat printed pattern on a face of a box (a fiducial marker): a grid of square black and
/// white cells inside a white quiet zone, drawn right after the box's faces (so never hidden by
/// the box it is printed on) and only when its printed side faces the camera.
/// Frame: the box's frame (its reference point on the ground, x along the box's yaw, z up).
struct Decal {
  int cells_per_side = 0;            ///< n: the grid is n x n cells
  std::vector<std::uint8_t> cells;   ///< n * n, row-major, row 0 at the top; 0 black, else white
  double size = 0.2;                 ///< [m] side of the grid, > 0
  double margin = 0.0;               ///< [m] white quiet zone around the grid, >= 0
  double x = 0.0, y = 0.0, z = 0.5;  ///< [m] centre of the grid in the box's frame
  double yaw = 0.0;  ///< [rad] direction the printed side faces, about z (0: along the box's x)
  Rgb black{20, 20, 20};
  Rgb white{235, 235, 235};
};

/// Oriented box standing on (or above) the ground: vehicle bodies, crates.
/// Same convention as the vehicle YAML's `body`: extents measured from a reference point
/// (a unit's axle midpoint), `front` ahead of it and `rear` behind it along the box's x axis.
struct Box {
  double x = 0.0, y = 0.0;  ///< [m] reference point in the map
  double yaw = 0.0;         ///< [rad] heading of the box's x axis
  double front = 0.5;       ///< [m] reference point to front face (front + rear > 0)
  double rear = 0.5;        ///< [m] reference point to rear face
  double width = 1.0;       ///< [m] > 0
  double height = 1.0;      ///< [m] > 0
  double base = 0.0;        ///< [m] height of the bottom face above the ground (>= 0)
  Rgb color{60, 90, 160};
  std::shared_ptr<const Decal> decal;  ///< printed on it (optional; shared, never modified)
};

struct Scene {
  Rgb sky_zenith{95, 145, 215};    ///< colour at the top of the sky
  Rgb sky_horizon{200, 220, 240};  ///< colour at the horizon
  Rgb ground{96, 128, 70};         ///< ground outside every zone (grass)
  std::vector<GroundZone> zones;
  std::vector<GroundLine> lines;
  std::vector<Cone> cones;
  std::vector<Wall> walls;
  std::vector<Tree> trees;
  std::vector<Box> boxes;  ///< static boxes; vehicle bodies are passed to render() separately
};

/// Checks a decal: n >= 1, n * n cells, size > 0, margin >= 0, finite pose. Throws CameraError
/// naming `name`'s field.
void validateDecal(const Decal& decal, const std::string& name = "decal");

/// Checks every item (finite numbers, positive sizes, enough vertices). Throws CameraError naming
/// the item, e.g. "cones[3].height = -0.5: must be > 0".
void validateScene(const Scene& scene);

/// Boxes of a vehicle (tractor and trailers) from its unit poses and the vehicle YAML's bodies.
/// `unit_poses` has config.numTrailers() + 1 entries (unit 0 the tractor). Colours: `tractor` for
/// unit 0, `trailer` for the others.
std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              Rgb tractor = {200, 60, 40}, Rgb trailer = {70, 110, 170});

/// The same boxes with unit u's body carrying `decals[u]` (may be null; `decals` may be shorter
/// than the unit count).
std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              const std::vector<std::shared_ptr<const Decal>>& decals);
std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              const std::vector<std::shared_ptr<const Decal>>& decals, Rgb tractor,
                              Rgb trailer);

/// The decal of a trailer's fiducial (MarkerConfig, ArUco DICT_4X4_50 drawn by OpenCV): 6 x 6
/// cells (4 x 4 bits and a black border), a white quiet zone of one cell, placed as the config
/// says in the trailer's frame. Throws CameraError when the marker is absent or its id invalid.
std::shared_ptr<const Decal> markerDecal(const MarkerConfig& marker);

/// The decals of every unit of a vehicle: null for the tractor and for trailers without marker.
std::vector<std::shared_ptr<const Decal>> vehicleDecals(const VehicleConfig& config);

}  // namespace camera
}  // namespace auriga_trailers
