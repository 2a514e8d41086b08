#include "auriga_trailers/sim/world.h"

#include <cmath>

#include "yaml_reader.h"

namespace auriga_trailers {
namespace sim {
namespace {

using sim_detail::fmt;
using sim_detail::YamlReader;
constexpr double kDeg = M_PI / 180.0;
constexpr double kBig = 1e4;       // [m] world coordinates allowed in [-kBig, kBig]
constexpr double kMaxLanes = 1e4;  // [m] total length of a world's lanes (bounds their samples)

Vec2 readPoint(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) r.fail(key, "must be a point [x, y] in m");
  return {r.checked(n[0], key + "[0]", -kBig, kBig, "m"),
          r.checked(n[1], key + "[1]", -kBig, kBig, "m")};
}

Pose2D readPose(YamlReader& parent, const std::string& k, bool required) {
  parent.markSeen(k);
  if (!parent.has(k)) {
    if (required) parent.fail(parent.key(k), "is required ({x [m], y [m], yaw [deg]})");
    return {};
  }
  YamlReader s(parent.child(k), parent.key(k), parent.source());
  Pose2D p;
  p.x = s.number("x", 0, -kBig, kBig, "m", true);
  p.y = s.number("y", 0, -kBig, kBig, "m", true);
  p.theta = s.number("yaw", 0, -360, 360, "deg", true, false, kDeg);
  s.rejectUnknown();
  return p;
}

YAML::Node listOf(YamlReader& top, const std::string& k) {
  top.markSeen(k);
  if (!top.has(k)) return YAML::Node();
  const YAML::Node n = top.child(k);
  if (!n.IsSequence()) top.fail(top.key(k), "must be a list");
  return n;
}

/// Generates the centre line of a lane and its two rows of cones.
void buildLane(YamlReader& s, const std::string& key, World& w) {
  Lane lane;
  lane.name = s.text("name", "lane");
  lane.width = s.number("width", 3.0, 0.5, 50, "m", true, true);
  lane.cone_spacing = s.number("cone_spacing", 2.0, 0.2, 100, "m", true, true);
  Cone proto;
  s.markSeen("cone");
  if (s.has("cone")) {
    YamlReader c(s.child("cone"), s.key("cone"), s.source());
    proto.radius = c.number("radius", proto.radius, 0, 5, "m", false, true);
    proto.height = c.number("height", proto.height, 0, 5, "m", false, true);
    c.rejectUnknown();
  }
  Pose2D p = readPose(s, "start", true);
  s.markSeen("path");
  const YAML::Node path = s.child("path");
  if (!path || !path.IsSequence() || path.size() == 0)
    s.fail(s.key("path"), "is required: a list of {straight: m} and {arc: radius m, angle: deg}");

  const double ds = 0.25;  // [m] sampling of the centre line
  lane.centre_line.push_back({p.x, p.y});
  double since_cone = lane.cone_spacing;  // a pair of cones at the very start
  auto emit = [&](const Pose2D& q) {
    if (since_cone + 1e-9 >= lane.cone_spacing) {
      since_cone = 0.0;
      const double h = 0.5 * lane.width;
      for (double side : {1.0, -1.0}) {
        Cone c = proto;
        c.p = {q.x - side * h * std::sin(q.theta), q.y + side * h * std::cos(q.theta)};
        w.cones.push_back(c);
      }
    }
  };
  emit(p);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string k = key + ".path[" + std::to_string(i) + "]";
    YamlReader e(path[i], k, s.source());
    double length = 0.0, curvature = 0.0;
    if (e.has("straight")) {
      length = e.number("straight", 0, 0, kBig, "m", true, true);
    } else if (e.has("arc")) {
      const double r = e.number("arc", 0, 0, kBig, "m (radius)", true, true);
      const double a = e.number("angle", 0, -360, 360, "deg (positive = left)", true, false, kDeg);
      if (a == 0.0) e.fail(k + ".angle", "= 0 deg: an arc must turn");
      length = r * std::abs(a);
      curvature = (a > 0 ? 1.0 : -1.0) / r;
    } else {
      e.fail(e.key("straight") + "' or '" + e.key("arc"),
             "is required: the element is {straight: m} or {arc: radius m, angle: deg}");
    }
    e.rejectUnknown();
    double total = lane.length + length;
    for (const auto& other : w.lanes) total += other.length;
    if (total > kMaxLanes)
      e.fail(k, "makes the lanes " + fmt(total) + " m long in all: allowed <= " + fmt(kMaxLanes) +
                    " m");
    const int n = std::max(1, static_cast<int>(std::ceil(length / ds)));
    const double h = length / n;
    for (int j = 0; j < n; ++j) {
      // exact arc (or straight) of length h
      const double dth = curvature * h;
      const double mid = p.theta + 0.5 * dth;
      const double chord = std::abs(dth) > 1e-12 ? 2.0 * std::sin(0.5 * dth) / curvature : h;
      p.x += chord * std::cos(mid);
      p.y += chord * std::sin(mid);
      p.theta += dth;
      lane.centre_line.push_back({p.x, p.y});
      since_cone += h;
      emit(p);
    }
    lane.length += length;
  }
  s.rejectUnknown();
  w.lanes.push_back(lane);
}

TerrainType readTerrain(const YAML::Node& n, const std::string& name, const std::string& key,
                        const std::string& source) {
  YamlReader s(n, key, source);
  TerrainType t;
  t.name = name;
  t.longitudinal_slip = s.number("longitudinal_slip", 0.0, -0.5, 0.9, "(fraction)");
  t.yaw_slip = s.number("yaw_slip", 0.0, -0.5, 0.9, "(fraction)");
  t.slip_noise = s.number("slip_noise", 0.0, 0, 0.5, "(fraction, std)");
  t.slip_correlation_time =
      s.number("slip_correlation_time", t.slip_correlation_time, 0, 100, "s", false, true);
  t.hitch_disturbance =
      s.number("hitch_disturbance", 0.0, 0, 90, "deg/s per m/s (std)", false, false, kDeg);
  t.hitch_correlation_time =
      s.number("hitch_correlation_time", t.hitch_correlation_time, 0, 100, "s", false, true);
  s.rejectUnknown();
  return t;
}

}  // namespace

bool insidePolygon(const std::vector<Vec2>& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

const TerrainType& World::terrainAt(double x, double y) const {
  for (const auto& z : zones)
    if (insidePolygon(z.polygon, x, y)) return terrains[z.terrain];
  return terrains[default_terrain];
}

World parseWorld(const std::string& text, const std::string& source) {
  const YAML::Node root = sim_detail::parseYamlText(text, source, "world");
  World w;
  YamlReader top(root, "", source);
  w.name = top.text("name", "");
  w.description = top.text("description", "");
  w.start = readPose(top, "start", true);

  // Terrains: a mapping name -> properties; zones refer to them by name.
  top.markSeen("terrains");
  if (!top.has("terrains") || !top.child("terrains").IsMap() || top.child("terrains").size() == 0)
    top.fail("terrains", "is required: a mapping of terrain names to their properties");
  for (const auto& kv : top.child("terrains")) {
    const std::string name = sim_detail::keyName(kv.first, "terrains", source);
    w.terrains.push_back(readTerrain(kv.second, name, "terrains." + name, source));
  }
  auto terrainIndex = [&](const std::string& name, const std::string& key) {
    std::string known;
    for (std::size_t i = 0; i < w.terrains.size(); ++i) {
      if (w.terrains[i].name == name) return i;
      known += (known.empty() ? "" : ", ") + w.terrains[i].name;
    }
    top.fail(key, "= '" + name + "' is not a terrain of this world (known: " + known + ")");
  };
  w.default_terrain = terrainIndex(top.text("default_terrain", "", true), "default_terrain");

  const YAML::Node zones = listOf(top, "zones");
  for (std::size_t i = 0; zones && i < zones.size(); ++i) {
    const std::string k = "zones[" + std::to_string(i) + "]";
    YamlReader s(zones[i], k, source);
    Zone z;
    z.name = s.text("name", k);
    z.terrain = terrainIndex(s.text("terrain", "", true), k + ".terrain");
    s.markSeen("polygon");
    const YAML::Node poly = s.child("polygon");
    if (!poly || !poly.IsSequence() || poly.size() < 3)
      s.fail(k + ".polygon", "is required: a list of at least 3 points [x, y] in m");
    for (std::size_t j = 0; j < poly.size(); ++j)
      z.polygon.push_back(readPoint(s, poly[j], k + ".polygon[" + std::to_string(j) + "]"));
    s.rejectUnknown();
    w.zones.push_back(z);
  }

  const YAML::Node lanes = listOf(top, "lanes");
  for (std::size_t i = 0; lanes && i < lanes.size(); ++i) {
    const std::string k = "lanes[" + std::to_string(i) + "]";
    YamlReader s(lanes[i], k, source);
    buildLane(s, k, w);
  }

  const YAML::Node cones = listOf(top, "cones");
  for (std::size_t i = 0; cones && i < cones.size(); ++i) {
    const std::string k = "cones[" + std::to_string(i) + "]";
    YamlReader s(cones[i], k, source);
    Cone c;
    c.p.x = s.number("x", 0, -kBig, kBig, "m", true);
    c.p.y = s.number("y", 0, -kBig, kBig, "m", true);
    c.radius = s.number("radius", c.radius, 0, 5, "m", false, true);
    c.height = s.number("height", c.height, 0, 5, "m", false, true);
    s.rejectUnknown();
    w.cones.push_back(c);
  }

  const YAML::Node trees = listOf(top, "trees");
  for (std::size_t i = 0; trees && i < trees.size(); ++i) {
    const std::string k = "trees[" + std::to_string(i) + "]";
    YamlReader s(trees[i], k, source);
    Tree t;
    t.p.x = s.number("x", 0, -kBig, kBig, "m", true);
    t.p.y = s.number("y", 0, -kBig, kBig, "m", true);
    t.radius = s.number("radius", t.radius, 0, 5, "m", false, true);
    t.height = s.number("height", t.height, 0, 100, "m", false, true);
    t.crown_radius = s.number("crown_radius", t.crown_radius, 0, 20, "m");
    s.rejectUnknown();
    w.trees.push_back(t);
  }

  const YAML::Node walls = listOf(top, "walls");
  for (std::size_t i = 0; walls && i < walls.size(); ++i) {
    const std::string k = "walls[" + std::to_string(i) + "]";
    YamlReader s(walls[i], k, source);
    Wall wall;
    s.markSeen("from");
    s.markSeen("to");
    for (const char* end : {"from", "to"})
      if (!s.has(end)) s.fail(s.key(end), "is required: a point [x, y] in m");
    wall.a = readPoint(s, s.child("from"), k + ".from");
    wall.b = readPoint(s, s.child("to"), k + ".to");
    if (std::hypot(wall.b.x - wall.a.x, wall.b.y - wall.a.y) < 1e-6)
      s.fail(s.key("to"), "equals '" + s.key("from") + "' (a wall of zero length)");
    wall.height = s.number("height", wall.height, 0, 100, "m", false, true);
    wall.thickness = s.number("thickness", wall.thickness, 0, 10, "m", false, true);
    s.rejectUnknown();
    w.walls.push_back(wall);
  }
  top.rejectUnknown();
  return w;
}

World loadWorld(const std::string& path) {
  World w = parseWorld(sim_detail::readTextFile(path, "world"), path);
  if (w.name.empty()) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    w.name = stem.substr(0, stem.find_last_of('.'));
  }
  return w;
}

Pose2D laneEndStart(const World& world, const VehicleConfig& vehicle, std::size_t lane) {
  if (lane >= world.lanes.size() || world.lanes[lane].centre_line.size() < 2)
    throw ConfigError("world '" + world.name + "': no lane " + std::to_string(lane) +
                      " to start at the end of");
  const auto& c = world.lanes[lane].centre_line;
  // The last sample distinct from the end gives the direction (a path element may be shorter
  // than the resolution of the coordinates).
  std::size_t j = c.size() - 1;
  while (j > 0 && c[j - 1].x == c.back().x && c[j - 1].y == c.back().y) --j;
  if (j == 0)
    throw ConfigError("world '" + world.name + "': lane " + std::to_string(lane) +
                      " has no length to start at the end of");
  const Vec2 end = c.back(), before = c[j - 1];
  const double len = std::hypot(end.x - before.x, end.y - before.y);
  const double dx = (end.x - before.x) / len, dy = (end.y - before.y) / len;
  // Tractor axle to the last trailer's axle, the vehicle straight.
  double total = 0.0;
  for (std::size_t i = 1; i <= vehicle.trailers.size(); ++i)
    total += vehicle.hitchOffset(i - 1) + vehicle.length(i);
  return {end.x - dx * total, end.y - dy * total, std::atan2(-dy, -dx)};
}

Pose2D namedStart(const World& world, const VehicleConfig& vehicle, const std::string& which) {
  if (which == "world") return world.start;
  if (which == "lane_end") return laneEndStart(world, vehicle);
  throw ConfigError("start '" + which + "' is not one of: world, lane_end");
}

}  // namespace sim
}  // namespace auriga_trailers
