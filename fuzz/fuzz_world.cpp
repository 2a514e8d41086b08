// libFuzzer target: the simulator's world loader (auriga_trailers/sim/world.h).
//   parseWorld(text) returns a world or throws ConfigError (header). On a returned world:
//   terrainAt() answers for any point, every generated cone and lane point is finite, and the
//   lane-end start pose (laneEndStart, used by the lane experiments) is finite or ConfigError.
#include <auriga_trailers/sim/world.h>
#include <auriga_trailers/vehicle_config.h>

#include "fuzz_common.h"

using namespace auriga_trailers;

namespace {
const VehicleConfig& vehicle() {
  static const VehicleConfig v = loadVehicleConfig(FUZZ_CONFIG_DIR "/vehicles/auriga_off_on.yaml");
  return v;
}
bool finite(const sim::Vec2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vehicle();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::World w;
  try {
    w = sim::parseWorld(text, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return 0;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "parseWorld");
  }
  fuzz::check(!w.terrains.empty() && w.default_terrain < w.terrains.size(),
              "world without a valid default terrain");
  for (const auto& z : w.zones) fuzz::check(z.terrain < w.terrains.size(), "zone terrain index");
  for (const auto& c : w.cones) fuzz::check(finite(c.p), "cone position not finite");
  for (const auto& l : w.lanes) {
    fuzz::check(std::isfinite(l.length) && l.length > 0, "lane length not finite and > 0");
    for (const auto& p : l.centre_line) fuzz::check(finite(p), "lane centre line not finite");
  }
  (void)w.terrainAt(w.start.x, w.start.y);
  if (!w.zones.empty() && !w.zones[0].polygon.empty())
    (void)w.terrainAt(w.zones[0].polygon[0].x, w.zones[0].polygon[0].y);
  for (const char* which : {"world", "lane_end"}) {
    try {
      const Pose2D p = sim::namedStart(w, vehicle(), which);
      fuzz::check(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta),
                  std::string("namedStart(") + which + ") is not finite: (" + fuzz::num(p.x) +
                      ", " + fuzz::num(p.y) + ", " + fuzz::num(p.theta) + ")");
    } catch (const ConfigError& e) {
      fuzz::refused(e);
    } catch (const std::exception& e) {
      fuzz::undocumented(e, "namedStart");
    }
  }
  return 0;
}
