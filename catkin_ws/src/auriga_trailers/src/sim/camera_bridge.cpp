#include "auriga_trailers/sim/camera_bridge.h"

namespace auriga_trailers {
namespace sim {

camera::Rgb terrainColor(const std::string& n) {
  if (n.find("paved") != std::string::npos || n.find("asphalt") != std::string::npos)
    return {115, 115, 112};
  if (n.find("irregular") != std::string::npos || n.find("soil") != std::string::npos)
    return {125, 100, 70};
  return {96, 128, 70};
}

camera::Scene sceneFromWorld(const World& w) {
  camera::Scene s;
  s.ground = terrainColor(w.terrains.at(w.default_terrain).name);
  for (const auto& z : w.zones) {
    camera::GroundZone g;
    g.name = z.name;
    for (const auto& p : z.polygon) g.polygon.emplace_back(p.x, p.y);
    g.color = terrainColor(w.terrains.at(z.terrain).name);
    s.zones.push_back(g);
  }
  for (const auto& c : w.cones) {
    camera::Cone k;
    k.x = c.p.x;
    k.y = c.p.y;
    k.base_radius = c.radius;
    k.height = c.height;
    s.cones.push_back(k);
  }
  for (const auto& t : w.trees) {
    camera::Tree k;
    k.x = t.p.x;
    k.y = t.p.y;
    k.trunk_radius = t.radius;
    k.height = t.height;
    k.crown_radius = t.crown_radius;
    s.trees.push_back(k);
  }
  for (const auto& wl : w.walls) {
    camera::Wall k;
    k.a = {wl.a.x, wl.a.y};
    k.b = {wl.b.x, wl.b.y};
    k.height = wl.height;
    k.thickness = wl.thickness;
    s.walls.push_back(k);
  }
  camera::validateScene(s);
  return s;
}

camera::CameraParams rendererParams(const CameraParams& c) {
  camera::CameraParams p;
  p.width = c.width;
  p.height = c.height;
  p.hfov = c.hfov;
  p.mount.x = c.x;
  p.mount.y = c.y;
  p.mount.z = c.z;
  p.mount.yaw = c.yaw;
  p.mount.pitch = 0.0;  // the head's tilt does the pitching
  p.ptz_limits.pan_min = -c.pan_limit;
  p.ptz_limits.pan_max = c.pan_limit;
  p.ptz_limits.tilt_min = c.tilt_min;
  p.ptz_limits.tilt_max = c.tilt_max;
  p.ptz_limits.zoom_min = 1.0;
  p.ptz_limits.zoom_max = c.zoom_max;
  p.ptz_initial = {c.pan, c.tilt, c.zoom};
  camera::validateCameraParams(p);
  return p;
}

}  // namespace sim
}  // namespace auriga_trailers
