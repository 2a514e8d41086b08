#include "auriga_trailers/camera/scene.h"

#include <algorithm>
#include <cmath>

#include "checks.h"

namespace auriga_trailers {
namespace camera {

using detail::fail;
using detail::requireFinite;
using detail::requireNonNegative;
using detail::requirePositive;

void validateDecal(const Decal& d, const std::string& n) {
  if (d.cells_per_side < 1) fail(n + ".cells_per_side", d.cells_per_side, ">= 1");
  const double want = static_cast<double>(d.cells_per_side) * d.cells_per_side;
  if (static_cast<double>(d.cells.size()) != want)
    fail(n + ".cells size", static_cast<double>(d.cells.size()), "cells_per_side^2");
  requirePositive(n + ".size", d.size);
  requireNonNegative(n + ".margin", d.margin);
  requireFinite(n + ".x", d.x);
  requireFinite(n + ".y", d.y);
  requireFinite(n + ".z", d.z);
  requireFinite(n + ".yaw", d.yaw);
}

void validateScene(const Scene& scene) {
  for (std::size_t i = 0; i < scene.zones.size(); ++i) {
    const auto& z = scene.zones[i];
    const std::string n = "zones[" + std::to_string(i) + "]";
    if (z.polygon.size() < 3)
      fail(n + ".polygon size", static_cast<double>(z.polygon.size()), ">= 3 vertices");
    for (std::size_t k = 0; k < z.polygon.size(); ++k) {
      requireFinite(n + ".polygon[" + std::to_string(k) + "].x", z.polygon[k].x());
      requireFinite(n + ".polygon[" + std::to_string(k) + "].y", z.polygon[k].y());
    }
  }
  for (std::size_t i = 0; i < scene.lines.size(); ++i) {
    const auto& l = scene.lines[i];
    const std::string n = "lines[" + std::to_string(i) + "]";
    if (l.points.size() < 2)
      fail(n + ".points size", static_cast<double>(l.points.size()), ">= 2 points");
    for (std::size_t k = 0; k < l.points.size(); ++k) {
      requireFinite(n + ".points[" + std::to_string(k) + "].x", l.points[k].x());
      requireFinite(n + ".points[" + std::to_string(k) + "].y", l.points[k].y());
    }
    requirePositive(n + ".width", l.width);
  }
  for (std::size_t i = 0; i < scene.cones.size(); ++i) {
    const auto& c = scene.cones[i];
    const std::string n = "cones[" + std::to_string(i) + "]";
    requireFinite(n + ".x", c.x);
    requireFinite(n + ".y", c.y);
    requirePositive(n + ".base_radius", c.base_radius);
    requirePositive(n + ".height", c.height);
  }
  for (std::size_t i = 0; i < scene.walls.size(); ++i) {
    const auto& w = scene.walls[i];
    const std::string n = "walls[" + std::to_string(i) + "]";
    requireFinite(n + ".a.x", w.a.x());
    requireFinite(n + ".a.y", w.a.y());
    requireFinite(n + ".b.x", w.b.x());
    requireFinite(n + ".b.y", w.b.y());
    if (!((w.b - w.a).norm() > 1e-6)) fail(n + " length", (w.b - w.a).norm(), "> 1e-6 m");
    requirePositive(n + ".height", w.height);
    requirePositive(n + ".thickness", w.thickness);
  }
  for (std::size_t i = 0; i < scene.trees.size(); ++i) {
    const auto& t = scene.trees[i];
    const std::string n = "trees[" + std::to_string(i) + "]";
    requireFinite(n + ".x", t.x);
    requireFinite(n + ".y", t.y);
    requirePositive(n + ".trunk_radius", t.trunk_radius);
    requirePositive(n + ".height", t.height);
    requireNonNegative(n + ".crown_radius", t.crown_radius);
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const auto& b = scene.boxes[i];
    const std::string n = "boxes[" + std::to_string(i) + "]";
    requireFinite(n + ".x", b.x);
    requireFinite(n + ".y", b.y);
    requireFinite(n + ".yaw", b.yaw);
    requireFinite(n + ".front", b.front);
    requireFinite(n + ".rear", b.rear);
    if (!(b.front + b.rear > 0.0)) fail(n + ".front + rear", b.front + b.rear, "> 0");
    requirePositive(n + ".width", b.width);
    requirePositive(n + ".height", b.height);
    requireNonNegative(n + ".base", b.base);
    if (b.decal) validateDecal(*b.decal, n + ".decal");
  }
}

std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              Rgb tractor, Rgb trailer) {
  return vehicleBoxes(config, unit_poses, {}, tractor, trailer);
}

std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              const std::vector<std::shared_ptr<const Decal>>& decals) {
  return vehicleBoxes(config, unit_poses, decals, {200, 60, 40}, {70, 110, 170});
}

std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              const std::vector<std::shared_ptr<const Decal>>& decals, Rgb tractor,
                              Rgb trailer) {
  if (unit_poses.size() != config.numTrailers() + 1)
    fail("unit_poses size", static_cast<double>(unit_poses.size()),
         std::to_string(config.numTrailers() + 1) + " (tractor + trailers)");
  std::vector<Box> boxes;
  const Rgb wheel{35, 35, 35};
  for (std::size_t u = 0; u < unit_poses.size(); ++u) {
    const Pose2D& p = unit_poses[u];
    const BodyBox& body = u == 0 ? config.tractor.body : config.trailers[u - 1].body;
    Box b;
    b.x = p.x;
    b.y = p.y;
    b.yaw = p.theta;
    b.front = body.front;
    b.rear = body.rear;
    b.width = body.width;
    // The tractor's tracks reach the ground; a trailer's box stands on its wheels.
    b.base = u == 0 ? 0.0 : std::min(0.2, 0.3 * body.height);
    b.height = body.height - b.base;
    b.color = u == 0 ? tractor : trailer;
    if (u < decals.size()) b.decal = decals[u];
    if (b.height <= 0.0 || b.front + b.rear <= 0.0 || b.width <= 0.0) continue;
    boxes.push_back(b);
    if (u == 0) continue;
    // Two wheels on the trailer's axle, outside the body.
    const double r = std::max(0.1, b.base + 0.05);
    for (int side = -1; side <= 1; side += 2) {
      const double off = side * (0.5 * body.width + 0.06);
      Box w;
      w.x = p.x - off * std::sin(p.theta);
      w.y = p.y + off * std::cos(p.theta);
      w.yaw = p.theta;
      w.front = w.rear = r;
      w.width = 0.1;
      w.height = 2.0 * r;
      w.color = wheel;
      boxes.push_back(w);
    }
  }
  return boxes;
}

}  // namespace camera
}  // namespace auriga_trailers
