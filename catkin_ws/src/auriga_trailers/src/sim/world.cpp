#include "auriga_trailers/sim/world.h"

#include <auriga_common/units.h>
#include <auriga_common/yaml_reader.h>

#include <algorithm>
#include <cmath>

namespace auriga_trailers {
namespace sim {
namespace {

using auriga_common::kDeg;
using auriga_common::NumberSpec;
using auriga_common::Range;
using auriga_common::YamlList;
using auriga_common::YamlSection;
const auto fmt = auriga_common::formatNumber;
constexpr double kBig = 1e4;       // [m] world coordinates allowed in [-kBig, kBig]
constexpr double kMaxLanes = 1e4;  // [m] total length of a world's lanes (bounds their samples)
const NumberSpec kCoordinate{"m", Range::closed(-kBig, kBig)};

Vec2 readPoint(const YamlList& point) {
  return {point.number(0, kCoordinate), point.number(1, kCoordinate)};
}

const char* const kPoint = "a point [x, y] in m";

Pose2D readPose(YamlSection& parent, const std::string& k) {
  YamlSection s = parent.requiredSection(k, "{x [m], y [m], yaw [deg]}");
  Pose2D p;
  p.x = s.required("x", kCoordinate);
  p.y = s.required("y", kCoordinate);
  p.theta = s.required("yaw", {"deg", Range::closed(-360, 360), kDeg});
  s.rejectUnknown();
  return p;
}

/// Generates the centre line of a lane and its two rows of cones.
void buildLane(YamlSection& s, World& w) {
  Lane lane;
  lane.name = s.text("name", "lane");
  lane.width = s.required("width", {"m", Range::leftOpen(0.5, 50)});
  lane.cone_spacing = s.required("cone_spacing", {"m", Range::leftOpen(0.2, 100)});
  Cone proto;
  {
    YamlSection c = s.section("cone");
    proto.radius = c.number("radius", proto.radius, {"m", Range::leftOpen(0, 5)});
    proto.height = c.number("height", proto.height, {"m", Range::leftOpen(0, 5)});
    c.rejectUnknown();
  }
  Pose2D p = readPose(s, "start");
  const YamlList path =
      s.list("path", "a list of {straight: m} and {arc: radius m, angle: deg}", 1);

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
    YamlSection e = path.section(i);
    double length = 0.0, curvature = 0.0;
    if (e.has("straight")) {
      length = e.required("straight", {"m", Range::leftOpen(0, kBig)});
    } else if (e.has("arc")) {
      const double r = e.required("arc", {"m (radius)", Range::leftOpen(0, kBig)});
      const double a =
          e.required("angle", {"deg (positive = left)", Range::closed(-360, 360), kDeg});
      if (a == 0.0) e.fail(e.key("angle"), "= 0 deg: an arc must turn");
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
      e.fail(path.key(i), "makes the lanes " + fmt(total) +
                              " m long in all: allowed <= " + fmt(kMaxLanes) + " m");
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

TerrainType readTerrain(YamlSection& s, const std::string& name) {
  TerrainType t;
  t.name = name;
  t.longitudinal_slip =
      s.number("longitudinal_slip", t.longitudinal_slip, {"(fraction)", Range::closed(-0.5, 0.9)});
  t.yaw_slip = s.number("yaw_slip", t.yaw_slip, {"(fraction)", Range::closed(-0.5, 0.9)});
  t.slip_noise = s.number("slip_noise", t.slip_noise, {"(fraction, std)", Range::closed(0, 0.5)});
  t.slip_correlation_time =
      s.number("slip_correlation_time", t.slip_correlation_time, {"s", Range::leftOpen(0, 100)});
  t.hitch_disturbance = s.number("hitch_disturbance", t.hitch_disturbance,
                                 {"deg/s per m/s (std)", Range::closed(0, 90), kDeg});
  t.hitch_correlation_time =
      s.number("hitch_correlation_time", t.hitch_correlation_time, {"s", Range::leftOpen(0, 100)});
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
  World w;
  YamlSection top(auriga_common::parseYamlText(text, source, "world"), "", source);
  w.name = top.text("name", "");
  w.description = top.text("description", "");
  w.start = readPose(top, "start");

  // Terrains: a mapping name -> properties; zones refer to them by name.
  const std::string terrains_what = "a mapping of terrain names to their properties";
  YamlSection terrains = top.requiredSection("terrains", terrains_what);
  for (const auto& name : terrains.keys()) {
    YamlSection t = terrains.section(name);
    w.terrains.push_back(readTerrain(t, name));
  }
  if (w.terrains.empty()) top.fail("terrains", "must be " + terrains_what + " (at least one)");
  auto terrainIndex = [&](const std::string& name, const std::string& key) {
    std::string known;
    for (std::size_t i = 0; i < w.terrains.size(); ++i) {
      if (w.terrains[i].name == name) return i;
      known += (known.empty() ? "" : ", ") + w.terrains[i].name;
    }
    top.fail(key, "= '" + name + "' is not a terrain of this world (known: " + known + ")");
  };
  w.default_terrain = terrainIndex(top.requiredText("default_terrain"), "default_terrain");

  const YamlList zones = top.list("zones", "a list of zones");
  for (std::size_t i = 0; i < zones.size(); ++i) {
    YamlSection s = zones.section(i);
    Zone z;
    z.name = s.text("name", zones.key(i));
    z.terrain = terrainIndex(s.requiredText("terrain"), s.key("terrain"));
    const YamlList poly = s.list("polygon", "a list of at least 3 points [x, y] in m", 3);
    for (std::size_t j = 0; j < poly.size(); ++j)
      z.polygon.push_back(readPoint(poly.list(j, kPoint, 2, 2)));
    s.rejectUnknown();
    w.zones.push_back(z);
  }

  const YamlList lanes = top.list("lanes", "a list of lanes");
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    YamlSection s = lanes.section(i);
    buildLane(s, w);
  }

  const YamlList cones = top.list("cones", "a list of cones");
  for (std::size_t i = 0; i < cones.size(); ++i) {
    YamlSection s = cones.section(i);
    Cone c;
    c.p.x = s.required("x", kCoordinate);
    c.p.y = s.required("y", kCoordinate);
    c.radius = s.number("radius", c.radius, {"m", Range::leftOpen(0, 5)});
    c.height = s.number("height", c.height, {"m", Range::leftOpen(0, 5)});
    s.rejectUnknown();
    w.cones.push_back(c);
  }

  const YamlList trees = top.list("trees", "a list of trees");
  for (std::size_t i = 0; i < trees.size(); ++i) {
    YamlSection s = trees.section(i);
    Tree t;
    t.p.x = s.required("x", kCoordinate);
    t.p.y = s.required("y", kCoordinate);
    t.radius = s.number("radius", t.radius, {"m", Range::leftOpen(0, 5)});
    t.height = s.number("height", t.height, {"m", Range::leftOpen(0, 100)});
    t.crown_radius = s.number("crown_radius", t.crown_radius, {"m", Range::closed(0, 20)});
    s.rejectUnknown();
    w.trees.push_back(t);
  }

  const YamlList walls = top.list("walls", "a list of walls");
  for (std::size_t i = 0; i < walls.size(); ++i) {
    YamlSection s = walls.section(i);
    Wall wall;
    wall.a = readPoint(s.list("from", kPoint, 2, 2));
    wall.b = readPoint(s.list("to", kPoint, 2, 2));
    if (std::hypot(wall.b.x - wall.a.x, wall.b.y - wall.a.y) < 1e-6)
      s.fail(s.key("to"), "equals '" + s.key("from") + "' (a wall of zero length)");
    wall.height = s.number("height", wall.height, {"m", Range::leftOpen(0, 100)});
    wall.thickness = s.number("thickness", wall.thickness, {"m", Range::leftOpen(0, 10)});
    s.rejectUnknown();
    w.walls.push_back(wall);
  }
  top.rejectUnknown();
  return w;
}

World loadWorld(const std::string& path) {
  World w = parseWorld(auriga_common::readTextFile(path, "world"), path);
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

Pose2D toMap(const World& world, const Pose2D& p) { return auriga_common::between(world.start, p); }

Vec2 toMap(const World& world, const Vec2& p) {
  return auriga_common::pointInFrame(world.start, p);
}

std::vector<Vec2> centreLineInMap(const World& world, std::size_t lane) {
  if (lane >= world.lanes.size())
    throw ConfigError("world '" + world.name + "': no lane " + std::to_string(lane) + " (it has " +
                      std::to_string(world.lanes.size()) + ")");
  std::vector<Vec2> out;
  for (const auto& q : world.lanes[lane].centre_line) out.push_back(toMap(world, q));
  return out;
}

Pose2D namedStart(const World& world, const VehicleConfig& vehicle, const std::string& which) {
  if (which == "world") return world.start;
  if (which == "lane_end") return laneEndStart(world, vehicle);
  throw ConfigError("start '" + which + "' is not one of: world, lane_end");
}

}  // namespace sim
}  // namespace auriga_trailers
