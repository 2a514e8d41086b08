#include "auriga_trailers/vehicle_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace auriga_trailers {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

/// Reads the keys of one YAML mapping, rejecting unknown ones, with range checks.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, std::string source)
      : node_(node), path_(std::move(path)), source_(std::move(source)) {
    if (node_ && !node_.IsMap()) fail(path_, "must be a mapping");
  }

  bool has(const std::string& key) const { return node_ && node_[key]; }
  YAML::Node child(const std::string& key) const { return node_ ? node_[key] : YAML::Node(); }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ConfigError(source_ + ": '" + key + "' " + why);
  }

  /// A number in [lo, hi] (closed unless open_lo/open_hi). `unit` is printed in messages.
  /// `scale` converts the YAML unit to SI (degrees -> radians).
  double number(const std::string& k, double def, double lo, double hi, const std::string& unit,
                bool required = false, bool open_lo = false, double scale = 1.0) {
    seen_.insert(k);
    if (!has(k)) {
      if (required) fail(key(k), "is required (" + unit + ")");
      return def * scale;
    }
    const YAML::Node n = child(k);
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key(k), "= '" + (n.IsScalar() ? n.Scalar() : std::string("<non-scalar>")) +
                       "' is not a number (" + unit + ")");
    }
    const bool below = open_lo ? !(v > lo) : !(v >= lo);
    if (std::isnan(v) || below || v > hi) {
      fail(key(k), "= " + fmt(v) + " is out of range: allowed " + (open_lo ? "(" : "[") + fmt(lo) +
                       ", " + fmt(hi) + "] " + unit);
    }
    return v * scale;
  }

  std::string text(const std::string& k, const std::string& def, bool required = false) {
    seen_.insert(k);
    if (!has(k)) {
      if (required) fail(key(k), "is required");
      return def;
    }
    const YAML::Node n = child(k);
    if (!n.IsScalar()) fail(key(k), "must be a string");
    return n.Scalar();
  }

  void markSeen(const std::string& k) { seen_.insert(k); }
  const std::string& source() const { return source_; }

  /// Rejects keys that were never asked for: a typo must not silently fall back to a default.
  void rejectUnknown() const {
    if (!node_) return;
    for (const auto& kv : node_) {
      if (kv.first.IsSequence() || kv.first.IsMap())
        fail(path_.empty() ? "(top level)" : path_, "has a list or a mapping as a key, not a name");
      const std::string k = kv.first.as<std::string>();
      if (!seen_.count(k)) {
        std::string allowed;
        for (const auto& s : seen_) allowed += (allowed.empty() ? "" : ", ") + s;
        fail(key(k), "is not a known key (known here: " + allowed + ")");
      }
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> seen_;
};

BodyBox readBody(Section& parent, const std::string& k, const BodyBox& def) {
  parent.markSeen(k);
  if (!parent.has(k)) return def;
  Section body(parent.child(k), parent.key(k), parent.source());
  BodyBox b;
  b.front = body.number("front", def.front, -20, 20, "m");
  b.rear = body.number("rear", def.rear, -20, 20, "m");
  b.width = body.number("width", def.width, 0, 10, "m", false, true);
  b.height = body.number("height", def.height, 0, 10, "m", false, true);
  body.rejectUnknown();
  if (b.front + b.rear <= 0)  // names both fields: either may be the wrong one
    parent.fail(body.key("front") + "' + '" + body.key("rear"),
                "<= 0 m: the box of '" + parent.key(k) + "' has no length");
  return b;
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
  }
  if (!(c.reverse.on_axle_gain > 1.0))
    fail("reverse.on_axle_gain", "= " + fmt(c.reverse.on_axle_gain) +
                                     " must exceed 1 (pushed on-axle hitches diverge otherwise)");
  if (!(c.envelope.recovery_depth <= c.envelope.margin))
    fail("envelope.recovery_depth", "= " + fmt(c.envelope.recovery_depth * 180 / M_PI) +
                                        " deg must not exceed envelope.margin = " +
                                        fmt(c.envelope.margin * 180 / M_PI) + " deg");
  if (!(c.envelope.horizon > 10 * c.envelope.prediction_step))
    fail("envelope.horizon", "= " + fmt(c.envelope.horizon) +
                                 " m must exceed 10 prediction steps (envelope.prediction_step = " +
                                 fmt(c.envelope.prediction_step) + " m)");
  const auto& tc = c.transient;
  if (!(tc.speed > 0 && tc.speed <= t.max_track_speed))
    fail("transient.speed", "= " + fmt(tc.speed) + " must be in (0, tractor.max_track_speed = " +
                                fmt(t.max_track_speed) + "] m/s");
  if (!(tc.integration_step > 0 && tc.integration_step <= t.control_period))
    fail("transient.integration_step", "must be in (0, tractor.control_period] s");
}

VehicleConfig parseVehicleConfig(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
  if (!root || !root.IsMap()) throw ConfigError(source + ": the file must be a YAML mapping");

  VehicleConfig c;
  Section top(root, "", source);
  c.name = top.text("name", "");
  c.description = top.text("description", "");

  // --- tractor ---------------------------------------------------------------------------------
  top.markSeen("tractor");
  if (!top.has("tractor")) top.fail("tractor", "is required");
  Section tr(root["tractor"], "tractor", source);
  const std::string type = tr.text("type", "", true);
  if (type == "differential") {
    c.tractor.type = SteeringType::kDifferential;
  } else if (type == "ackermann") {
    c.tractor.type = SteeringType::kAckermann;
  } else {
    tr.fail("tractor.type", "= '" + type + "' is not one of: differential, ackermann");
  }
  c.tractor.max_curvature = tr.number("max_curvature", kInf, 0, kInf, "1/m", true, true);
  c.tractor.hitch_offset = tr.number("hitch_offset", 0, 0, 20, "m (positive behind)", true);
  c.tractor.wheelbase = tr.number("wheelbase", 0, 0, 20, "m");
  c.tractor.track_width = tr.number("track_width", c.tractor.track_width, 0, 10, "m", false, true);
  c.tractor.max_track_speed =
      tr.number("max_track_speed", c.tractor.max_track_speed, 0, 50, "m/s", false, true);
  c.tractor.motor_time_constant =
      tr.number("motor_time_constant", c.tractor.motor_time_constant, 0, 5, "s");
  c.tractor.control_period =
      tr.number("control_period", c.tractor.control_period, 0, 1, "s", false, true);
  c.tractor.body = readBody(tr, "body", c.tractor.body);
  tr.rejectUnknown();

  // --- trailers --------------------------------------------------------------------------------
  top.markSeen("trailers");
  const YAML::Node trailers = root["trailers"];
  if (!trailers) top.fail("trailers", "is required (a list of at least one trailer)");
  if (!trailers.IsSequence() || trailers.size() == 0)
    top.fail("trailers", "must be a non-empty list of trailers");
  for (std::size_t i = 0; i < trailers.size(); ++i) {
    const std::string k = "trailers[" + std::to_string(i) + "]";
    Section s(trailers[i], k, source);
    TrailerConfig t;
    t.name = s.text("name", "", true);
    t.length = s.number("length", 0, 0, 50, "m", true, true);
    t.hitch_offset = s.number("hitch_offset", 0, 0, 20, "m", true);
    t.hitch_limit = s.number("hitch_limit", 0, 0, 89.9, "deg", true, true, kDeg);
    const BodyBox def{t.length * 0.75, std::max(t.hitch_offset, 0.25 * t.length), 0.6, 0.5};
    t.body = readBody(s, "body", def);
    s.rejectUnknown();
    c.trailers.push_back(t);
  }

  // --- transient refinement of the limits -------------------------------------------------------
  top.markSeen("transient");
  {
    Section s(root["transient"], "transient", source);
    auto& t = c.transient;
    t.speed = s.number("speed", t.speed, 0, 50, "m/s", false, true);
    t.wheel_rate = s.number("wheel_rate", t.wheel_rate / kDeg, 0, 1e5, "deg/s", false, true, kDeg);
    t.wheel_limit = s.number("wheel_limit", t.wheel_limit / kDeg, 0, 180, "deg", false, true, kDeg);
    t.settle_distance = s.number("settle_distance", t.settle_distance, 0, 1e3, "m", false, true);
    t.margin = s.number("margin", t.margin / kDeg, 0, 45, "deg", false, false, kDeg);
    t.tolerance = s.number("tolerance", t.tolerance, 1e-9, 0.1, "1/m");
    t.integration_step = s.number("integration_step", t.integration_step, 0, 0.1, "s", false, true);
    s.rejectUnknown();
  }
  top.markSeen("reverse");
  {
    Section s(root["reverse"], "reverse", source);
    c.reverse.on_axle_gain =
        s.number("on_axle_gain", c.reverse.on_axle_gain, 1, 100, "(k*L, > 1)", false, true);
    s.rejectUnknown();
  }
  top.markSeen("envelope");
  {
    Section s(root["envelope"], "envelope", source);
    auto& e = c.envelope;
    e.margin = s.number("margin", e.margin / kDeg, 0, 20, "deg", false, false, kDeg);
    e.prediction_step = s.number("prediction_step", e.prediction_step, 0.001, 0.5, "m");
    e.horizon = s.number("horizon", e.horizon, 1, 1000, "m");
    e.settle_tolerance =
        s.number("settle_tolerance", e.settle_tolerance / kDeg, 0.001, 2, "deg", false, false, kDeg);
    e.accept_margin =
        s.number("accept_margin", e.accept_margin / kDeg, 0, 5, "deg", false, false, kDeg);
    e.lock_slack = s.number("lock_slack", e.lock_slack / kDeg, 0, 20, "deg", false, false, kDeg);
    e.recovery_depth =
        s.number("recovery_depth", e.recovery_depth / kDeg, 0, 20, "deg", false, false, kDeg);
    const double it = s.number("iterations", e.iterations, 1, 20, "(integer)");
    if (it != std::floor(it)) s.fail("envelope.iterations", "= " + fmt(it) + " must be an integer");
    e.iterations = static_cast<int>(it);
    e.wheel_rate = s.number("wheel_rate", e.wheel_rate / kDeg, 1, 1e5, "deg/s", false, false, kDeg);
    e.stop_time = s.number("stop_time", e.stop_time, 0, 10, "s (0 = computed)");
    s.rejectUnknown();
  }
  top.markSeen("reference_limits");
  {
    Section s(root["reference_limits"], "reference_limits", source);
    c.reference.forward = s.number("forward", c.reference.forward, 0, 1e3, "1/m");
    c.reference.backward = s.number("backward", c.reference.backward, 0, 1e3, "1/m");
    s.rejectUnknown();
  }
  // Sections owned by other packages (sensors, simulator, ADAS) are read where they are used.
  for (const char* k : {"sensors", "simulation", "adas", "haptics"}) top.markSeen(k);
  top.rejectUnknown();

  validateVehicleConfig(c, source);
  return c;
}

VehicleConfig loadVehicleConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open vehicle file");
  std::stringstream buf;
  buf << in.rdbuf();
  VehicleConfig c = parseVehicleConfig(buf.str(), path);
  if (c.name.empty()) {
    std::string stem = path.substr(path.find_last_of('/') + 1);
    c.name = stem.substr(0, stem.find_last_of('.'));
  }
  return c;
}

}  // namespace auriga_trailers
