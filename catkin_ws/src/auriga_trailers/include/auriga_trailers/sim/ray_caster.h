// 2D ray casting against circles and segments, for the SICK LMS 200 model. ROS-free.
// A fan of beams is cast from a sensor pose; each primitive is visited once and only the beams
// inside its angular extent are intersected, so a 361-beam scan costs O(primitives + hits).
#pragma once

#include <vector>

#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/sim/world.h"

namespace auriga_trailers {
namespace sim {

struct Circle {
  Vec2 c;
  double r = 0.0;  ///< [m]
};

struct Segment {
  Vec2 a, b;
};

/// Geometry of a fan of beams in the sensor frame (x forward, y left, angles counter-clockwise).
struct Fan {
  double angle_min = 0.0;  ///< [rad] first beam
  double increment = 0.0;  ///< [rad] > 0
  std::size_t beams = 0;
  double max_range = 0.0;  ///< [m] beyond it nothing is returned
};

/// Adds the four sides of an oriented box (a vehicle body in its unit frame) to `out`.
void appendBox(const Pose2D& unit, const BodyBox& box, std::vector<Segment>& out);

class RayCaster {
 public:
  RayCaster() = default;
  /// Static obstacles of `world` that a beam at height `z` [m] above ground hits: cones cut at z
  /// (invisible above their tip), tree trunks, walls taller than z.
  RayCaster(const World& world, double z);
  RayCaster(std::vector<Circle> circles, std::vector<Segment> segments);

  /// Casts `fan` from `sensor` (world frame) against the static obstacles and `dynamic`
  /// segments (e.g. the trailer bodies). ranges[i] = distance to the first hit of beam i, +inf
  /// when nothing is hit within max_range. `ranges` must hold fan.beams values. Allocation-free
  /// after the first call with a given fan size.
  void cast(const Pose2D& sensor, const Fan& fan, const std::vector<Segment>& dynamic,
            double* ranges) const;

  std::size_t numCircles() const { return circles_.size(); }
  std::size_t numSegments() const { return segments_.size(); }

 private:
  void castCircle(const Circle& c, const Fan& fan, double* ranges) const;
  void castSegment(const Segment& s, const Fan& fan, double* ranges) const;
  void prepareFan(const Fan& fan) const;

  std::vector<Circle> circles_;
  std::vector<Segment> segments_;
  // Per-cast scratch: beam directions of the current fan and the sensor pose.
  mutable std::vector<double> cos_, sin_;
  mutable Fan cached_{};
  mutable Pose2D sensor_{};
};

}  // namespace sim
}  // namespace auriga_trailers
