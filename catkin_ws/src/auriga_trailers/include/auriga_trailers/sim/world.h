// The simulated world: cones, trees, walls, terrain zones and the vehicle's start pose, loaded from
// a YAML file (config/worlds/*.yaml). ROS-free. SI units inside; the file gives angles in degrees.
// Frame: everything is in the `world` frame; `start` is the tractor's start pose, which becomes
// the `map` frame (world -> map is static).
#pragma once

#include <string>
#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/vehicle_config.h"

namespace auriga_trailers {
namespace sim {

using Vec2 = auriga_common::Vec2;  ///< [m]

/// Traffic cone: a right circular cone standing on the ground.
struct Cone {
  Vec2 p;                ///< [m] centre of the base
  double radius = 0.15;  ///< [m] base radius
  double height = 0.5;   ///< [m]
  /// [m] radius of the horizontal section at height z (<= 0 above the tip).
  double radiusAt(double z) const { return radius * (1.0 - z / height); }
};

/// Tree (or post): a vertical cylinder trunk of `radius`, and a crown used only for drawing.
struct Tree {
  Vec2 p;
  double radius = 0.2;        ///< [m] trunk radius
  double height = 5.0;        ///< [m]
  double crown_radius = 1.5;  ///< [m] for drawing only (the crown is above any 2D laser)
};

/// Vertical wall from `a` to `b` (a thin box for drawing).
struct Wall {
  Vec2 a, b;
  double height = 2.0;     ///< [m]
  double thickness = 0.2;  ///< [m] for drawing only; the ray caster sees the centre line
};

/// Ground properties that perturb the vehicle (see plant.h for how each one enters the model).
struct TerrainType {
  std::string name;
  /// Mean longitudinal slip of the tracks: true speed = track speed * (1 - slip). Dimensionless.
  double longitudinal_slip = 0.0;
  /// Mean yaw slip of the skid-steer: true yaw rate = (track difference / width) * (1 - slip).
  double yaw_slip = 0.0;
  /// Std of the random part of both slips (Gauss-Markov). Dimensionless.
  double slip_noise = 0.0;
  double slip_correlation_time = 0.5;  ///< [s]
  /// Std of the random hitch-angle rate per unit of trailer speed [rad/s per m/s] (bumps).
  double hitch_disturbance = 0.0;
  double hitch_correlation_time = 0.3;  ///< [s]
};

/// Area of one terrain type: a simple polygon (counter-clockwise or not).
struct Zone {
  std::string name;
  std::size_t terrain = 0;  ///< index into World::terrains
  std::vector<Vec2> polygon;
};

/// A lane of cones generated from a centre line made of straights and arcs. The lanes of a world
/// total at most 10 km (the loader refuses longer ones: their samples and cones would not fit).
struct Lane {
  std::string name;
  double width = 3.0;             ///< [m] between the two rows of cones
  double cone_spacing = 2.0;      ///< [m] along the centre line
  std::vector<Vec2> centre_line;  ///< [m] sampled every 0.25 m, for drawing and evaluation
  double length = 0.0;            ///< [m] length of the centre line
};

struct World {
  std::string name;
  std::string description;
  Pose2D start;  ///< tractor start pose in `world` (= the `map` origin)
  std::vector<Cone> cones;
  std::vector<Tree> trees;
  std::vector<Wall> walls;
  std::vector<TerrainType> terrains;  ///< at least one
  std::size_t default_terrain = 0;    ///< terrain outside every zone
  std::vector<Zone> zones;            ///< the first zone containing a point wins
  std::vector<Lane> lanes;

  /// Terrain under a point of the world.
  const TerrainType& terrainAt(double x, double y) const;
};

/// True when (x, y) is inside the polygon (even-odd rule).
bool insidePolygon(const std::vector<Vec2>& polygon, double x, double y);

/// Parses and validates a world given as YAML text; `source` names it in errors. Throws
/// ConfigError naming the key, its value and the allowed range; unknown keys are refused.
World parseWorld(const std::string& yaml_text, const std::string& source = "<world>");
/// Reads `path` and parses it (name defaults to the file's stem).
World loadWorld(const std::string& path);

/// Start pose for driving a lane back forwards, as the paper's second run of each setup: the
/// vehicle straight on the lane's last stretch, its last trailer's axle at the lane's end and the
/// tractor facing back along the lane. Throws ConfigError if the world has no such lane.
Pose2D laneEndStart(const World& world, const VehicleConfig& vehicle, std::size_t lane = 0);

/// A world pose seen from `map`, whose origin is the world's start pose (world -> map is the
/// static transform world.start).
Pose2D toMap(const World& world, const Pose2D& pose_in_world);
/// A world point seen from `map`.
Vec2 toMap(const World& world, const Vec2& point_in_world);
/// The centre line of lane `lane` in `map`. Throws ConfigError naming the world when there is no
/// such lane.
std::vector<Vec2> centreLineInMap(const World& world, std::size_t lane);

/// The start pose named by `which`: "world" (the file's `start`) or "lane_end" (laneEndStart).
/// Throws ConfigError naming `which` otherwise.
Pose2D namedStart(const World& world, const VehicleConfig& vehicle, const std::string& which);

}  // namespace sim
}  // namespace auriga_trailers
