#include "auriga_trailers/vehicle_config.h"

#include <auriga_common/units.h>
#include <auriga_common/yaml_reader.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace auriga_trailers {
namespace {

using auriga_common::formatNumber;
using auriga_common::kDeg;
using auriga_common::NumberSpec;
using auriga_common::Range;
using auriga_common::YamlSection;
constexpr double kInf = std::numeric_limits<double>::infinity();

BodyBox readBody(YamlSection& parent, const std::string& k, const BodyBox& def) {
  YamlSection body = parent.section(k);
  if (!body.exists()) return def;
  BodyBox b;
  b.front = body.number("front", def.front, {"m", Range::closed(-20, 20)});
  b.rear = body.number("rear", def.rear, {"m", Range::closed(-20, 20)});
  b.width = body.number("width", def.width, {"m", Range::leftOpen(0, 10)});
  b.height = body.number("height", def.height, {"m", Range::leftOpen(0, 10)});
  body.rejectUnknown();
  if (b.front + b.rear <= 0)  // names both fields: either may be the wrong one
    parent.fail(body.key("front") + "' + '" + body.key("rear"),
                "<= 0 m: the box of '" + parent.key(k) + "' has no length");
  return b;
}

MarkerConfig readMarker(YamlSection& parent, const std::string& k) {
  MarkerConfig m;
  YamlSection s = parent.section(k);
  if (!s.exists()) return m;
  m.present = true;
  m.id = static_cast<int>(s.integer("id", m.id, 0, 49));
  m.size = s.required("size", {"m", Range::closed(0.02, 2)});
  m.x = s.required("x", {"m (in the trailer's frame, positive ahead)", Range::closed(-20, 20)});
  m.y = s.number("y", m.y, {"m (positive left)", Range::closed(-10, 10)});
  m.z = s.required("z", {"m (above the ground)", Range::closed(0, 10)});
  m.yaw = s.number("yaw", m.yaw, {"deg (0: facing forwards)", Range::closed(-180, 180), kDeg});
  s.rejectUnknown();
  if (m.z < 0.5 * m.size)
    parent.fail(s.key("z"), "= " + formatNumber(m.z) + " m is below half the marker's size (" +
                                formatNumber(0.5 * m.size) +
                                " m): the marker would cut the ground");
  return m;
}

}  // namespace

void validateVehicleConfig(const VehicleConfig& c, const std::string& source) {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw ConfigError(source + ": '" + key + "' " + why);
  };
  if (c.trailers.empty()) fail("trailers", "must list at least one trailer");
  const auto& t = c.tractor;
  if (t.type == SteeringType::kAckermann) {
    if (!std::isfinite(t.max_curvature))
      fail("tractor.max_curvature", "= .inf is invalid for an ackermann tractor: give its bound");
    if (!(t.wheelbase > 0))
      fail("tractor.wheelbase", "is required (> 0 m) for an ackermann tractor");
  }
  if (!(t.max_curvature > 0)) fail("tractor.max_curvature", "must be > 0 1/m");
  for (std::size_t i = 0; i < c.trailers.size(); ++i) {
    const auto& tr = c.trailers[i];
    const std::string k = "trailers[" + std::to_string(i) + "]";
    if (tr.name.empty()) fail(k + ".name", "must not be empty");
    for (std::size_t j = 0; j < i; ++j)
      if (c.trailers[j].name == tr.name) fail(k + ".name", "= '" + tr.name + "' is used twice");
    if (!(tr.length > 0)) fail(k + ".length", "must be > 0 m");
    if (!(tr.hitch_limit > 0 && tr.hitch_limit < M_PI / 2))
      fail(k + ".hitch_limit", "must be in (0, 90) deg");
    if (!(tr.hitch_offset >= 0)) fail(k + ".hitch_offset", "must be >= 0 m");
    if (tr.marker.present) {
      if (tr.marker.id < 0 || tr.marker.id > 49)
        fail(k + ".marker.id", "= " + std::to_string(tr.marker.id) + " must be in [0, 49]");
      if (!(tr.marker.size >= 0.02 && tr.marker.size <= 2))
        fail(k + ".marker.size", "= " + formatNumber(tr.marker.size) + " must be in [0.02, 2] m");
      for (std::size_t j = 0; j < i; ++j)
        if (c.trailers[j].marker.present && c.trailers[j].marker.id == tr.marker.id)
          fail(k + ".marker.id", "= " + std::to_string(tr.marker.id) +
                                     " is already the marker of trailers[" + std::to_string(j) +
                                     "]: each hitch needs its own id");
    }
  }
  if (!(c.reverse.on_axle_gain > 1.0))
    fail("reverse.on_axle_gain", "= " + formatNumber(c.reverse.on_axle_gain) +
                                     " must exceed 1 (pushed on-axle hitches diverge otherwise)");
  if (!(c.envelope.recovery_depth <= c.envelope.margin + c.envelope.allowance))
    fail("envelope.recovery_depth",
         "= " + formatNumber(c.envelope.recovery_depth / kDeg) +
             " deg must not exceed envelope.margin + envelope.allowance = " +
             formatNumber((c.envelope.margin + c.envelope.allowance) / kDeg) + " deg");
  if (!(c.envelope.horizon > 10 * c.envelope.prediction_step))
    fail("envelope.horizon", "= " + formatNumber(c.envelope.horizon) +
                                 " m must exceed 10 prediction steps (envelope.prediction_step = " +
                                 formatNumber(c.envelope.prediction_step) + " m)");
  const auto& tc = c.transient;
  if (!(tc.speed > 0 && tc.speed <= t.max_track_speed))
    fail("transient.speed", "= " + formatNumber(tc.speed) +
                                " must be in (0, tractor.max_track_speed = " +
                                formatNumber(t.max_track_speed) + "] m/s");
  if (!(tc.integration_step > 0 && tc.integration_step <= t.control_period))
    fail("transient.integration_step", "must be in (0, tractor.control_period] s");
}

VehicleConfig parseVehicleConfig(const std::string& yaml_text, const std::string& source) {
  VehicleConfig c;
  YamlSection top(auriga_common::parseYamlText(yaml_text, source, "vehicle"), "", source);
  c.name = top.text("name", "");
  c.description = top.text("description", "");

  // --- tractor ---------------------------------------------------------------------------------
  YamlSection tr = top.requiredSection("tractor");
  c.tractor.type = tr.requiredChoice("type", {"differential", "ackermann"}) == "ackermann"
                       ? SteeringType::kAckermann
                       : SteeringType::kDifferential;
  auto& t = c.tractor;
  t.max_curvature = tr.required("max_curvature", {"1/m", Range::leftOpen(0, kInf)});
  t.hitch_offset = tr.required("hitch_offset", {"m (positive behind)", Range::closed(0, 20)});
  t.wheelbase = tr.number("wheelbase", 0.0, {"m", Range::closed(0, 20)});
  t.track_width = tr.number("track_width", t.track_width, {"m", Range::leftOpen(0, 10)});
  t.max_track_speed =
      tr.number("max_track_speed", t.max_track_speed, {"m/s", Range::leftOpen(0, 50)});
  t.motor_time_constant =
      tr.number("motor_time_constant", t.motor_time_constant, {"s", Range::closed(0, 5)});
  t.control_period = tr.number("control_period", t.control_period, {"s", Range::leftOpen(0, 1)});
  t.body = readBody(tr, "body", t.body);
  tr.rejectUnknown();

  // --- trailers --------------------------------------------------------------------------------
  const auriga_common::YamlList trailers = top.list("trailers", "a non-empty list of trailers", 1);
  for (std::size_t i = 0; i < trailers.size(); ++i) {
    YamlSection s = trailers.section(i);
    TrailerConfig tc;
    tc.name = s.requiredText("name");
    tc.length = s.required("length", {"m", Range::leftOpen(0, 50)});
    tc.hitch_offset = s.required("hitch_offset", {"m", Range::closed(0, 20)});
    tc.hitch_limit = s.required("hitch_limit", {"deg", Range::leftOpen(0, 89.9), kDeg});
    const BodyBox def{tc.length * 0.75, std::max(tc.hitch_offset, 0.25 * tc.length), 0.6, 0.5};
    tc.body = readBody(s, "body", def);
    tc.marker = readMarker(s, "marker");
    s.rejectUnknown();
    c.trailers.push_back(tc);
  }

  // --- transient refinement of the limits -------------------------------------------------------
  {
    YamlSection s = top.section("transient");
    auto& tt = c.transient;
    tt.speed = s.number("speed", tt.speed, {"m/s", Range::leftOpen(0, 50)});
    tt.wheel_rate = s.number("wheel_rate", tt.wheel_rate, {"deg/s", Range::leftOpen(0, 1e5), kDeg});
    tt.wheel_limit =
        s.number("wheel_limit", tt.wheel_limit, {"deg", Range::leftOpen(0, 180), kDeg});
    tt.settle_distance =
        s.number("settle_distance", tt.settle_distance, {"m", Range::leftOpen(0, 1e3)});
    tt.margin = s.number("margin", tt.margin, {"deg", Range::closed(0, 45), kDeg});
    tt.tolerance = s.number("tolerance", tt.tolerance, {"1/m", Range::closed(1e-9, 0.1)});
    tt.integration_step =
        s.number("integration_step", tt.integration_step, {"s", Range::leftOpen(0, 0.1)});
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("reverse");
    c.reverse.on_axle_gain =
        s.number("on_axle_gain", c.reverse.on_axle_gain, {"(k*L, > 1)", Range::leftOpen(1, 100)});
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("envelope");
    auto& e = c.envelope;
    e.margin = s.number("margin", e.margin, {"deg", Range::closed(0, 20), kDeg});
    e.allowance = s.number("allowance", e.allowance, {"deg", Range::closed(0, 10), kDeg});
    e.prediction_step =
        s.number("prediction_step", e.prediction_step, {"m", Range::closed(0.001, 0.5)});
    e.horizon = s.number("horizon", e.horizon, {"m", Range::closed(1, 1000)});
    e.settle_tolerance =
        s.number("settle_tolerance", e.settle_tolerance, {"deg", Range::closed(0.001, 2), kDeg});
    e.accept_margin =
        s.number("accept_margin", e.accept_margin, {"deg", Range::closed(0, 5), kDeg});
    e.lock_slack = s.number("lock_slack", e.lock_slack, {"deg", Range::closed(0, 20), kDeg});
    e.recovery_depth =
        s.number("recovery_depth", e.recovery_depth, {"deg", Range::closed(0, 20), kDeg});
    e.iterations = static_cast<int>(s.integer("iterations", e.iterations, 1, 20));
    e.wheel_rate = s.number("wheel_rate", e.wheel_rate, {"deg/s", Range::closed(1, 1e5), kDeg});
    e.stop_time = s.number("stop_time", e.stop_time, {"s (0 = computed)", Range::closed(0, 10)});
    e.loop_delay = s.number("loop_delay", e.loop_delay, {"s", Range::closed(0, 0.5)});
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("reference_limits");
    c.reference.forward = s.number("forward", c.reference.forward, {"1/m", Range::closed(0, 1e3)});
    c.reference.backward =
        s.number("backward", c.reference.backward, {"1/m", Range::closed(0, 1e3)});
    s.rejectUnknown();
  }
  // Sections owned by other packages (sensors, simulator, ADAS) are read where they are used.
  for (const char* k : {"sensors", "simulation", "adas", "haptics"}) top.markSeen(k);
  top.rejectUnknown();

  validateVehicleConfig(c, source);
  return c;
}

VehicleConfig loadVehicleConfig(const std::string& path) {
  VehicleConfig c = parseVehicleConfig(auriga_common::readTextFile(path, "vehicle"), path);
  if (c.name.empty()) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    c.name = stem.substr(0, stem.find_last_of('.'));
  }
  return c;
}

}  // namespace auriga_trailers
