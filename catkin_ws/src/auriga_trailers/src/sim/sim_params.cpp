#include "auriga_trailers/sim/sim_params.h"

#include <algorithm>
#include <cmath>

#include "yaml_reader.h"

namespace auriga_trailers {
namespace sim {
namespace {

using sim_detail::fmt;
using sim_detail::YamlReader;
constexpr double kDeg = M_PI / 180.0;

void readCamera(YamlReader& top, const std::string& k, CameraParams& c) {
  top.markSeen(k);
  if (!top.has(k)) return;
  YamlReader s(top.child(k), k, top.source());
  c.enabled = s.flag("enabled", c.enabled);
  c.x = s.number("x", c.x, -50, 50, "m");
  c.y = s.number("y", c.y, -50, 50, "m");
  c.z = s.number("z", c.z, 0, 20, "m");
  c.yaw = s.number("yaw", c.yaw / kDeg, -360, 360, "deg", false, false, kDeg);
  c.pan = s.number("pan", c.pan / kDeg, -360, 360, "deg", false, false, kDeg);
  c.tilt = s.number("tilt", c.tilt / kDeg, -90, 90, "deg", false, false, kDeg);
  c.zoom = s.number("zoom", c.zoom, 1, 100, "(focal-length factor)");
  c.hfov = s.number("hfov", c.hfov / kDeg, 1, 170, "deg", false, false, kDeg);
  c.pan_limit = s.number("pan_limit", c.pan_limit / kDeg, 0, 360, "deg", false, false, kDeg);
  c.tilt_min = s.number("tilt_min", c.tilt_min / kDeg, -90, 90, "deg", false, false, kDeg);
  c.tilt_max = s.number("tilt_max", c.tilt_max / kDeg, -90, 90, "deg", false, false, kDeg);
  c.zoom_max = s.number("zoom_max", c.zoom_max, 1, 100, "(focal-length factor)");
  c.width = static_cast<int>(s.integer("width", c.width, 16, 4096));
  c.height = static_cast<int>(s.integer("height", c.height, 16, 4096));
  c.rate = s.number("rate", c.rate, 0, 60, "Hz", false, true);
  s.rejectUnknown();
}

// Allowed ranges of the perturbation fields (YAML units).
constexpr double kScaleLo = 0.5, kScaleHi = 2.0;     // length / hitch-offset factors
constexpr double kOffsetLo = -1.0, kOffsetHi = 1.0;  // [m]
constexpr double kMotorLo = 0.1, kMotorHi = 10.0;    // motor time-constant factor
constexpr double kBiasLo = -10.0, kBiasHi = 10.0;    // [deg]

// A number (fixed) or {min: a, max: b} (drawn per run), each in [lo, hi].
PerturbationValue readValue(const YAML::Node& n, const std::string& key, double lo, double hi,
                            const std::string& unit, double scale, const std::string& source) {
  YamlReader r(n.IsMap() ? n : YAML::Node(), key, source);
  if (!n.IsMap()) {
    const double x = r.checked(n, key, lo, hi, unit) * scale;
    return {x, x};
  }
  if (!r.has("min") || !r.has("max"))
    r.fail(key + (r.has("min") ? ".max" : ".min"),
           "is required: '" + key + "' is a number or a range {min, max} (" + unit + ")");
  PerturbationValue v;
  v.min = r.number("min", 0, lo, hi, unit) * scale;
  v.max = r.number("max", 0, lo, hi, unit) * scale;
  r.rejectUnknown();
  if (v.min > v.max)
    r.fail(key, "= {min: " + fmt(v.min / scale) + ", max: " + fmt(v.max / scale) +
                    "} is invalid: min must not exceed max");
  return v;
}

// A per-hitch field: one value for every hitch, or a list of one value per hitch.
void readPerHitch(YamlReader& s, const std::string& k, std::vector<PerturbationValue>& field,
                  double lo, double hi, const std::string& unit, double scale = 1.0) {
  s.markSeen(k);
  if (!s.has(k)) return;
  const YAML::Node n = s.child(k);
  const std::string key = s.key(k);
  field.clear();
  if (!n.IsSequence()) {
    field.push_back(readValue(n, key, lo, hi, unit, scale, s.source()));
    return;
  }
  if (n.size() == 0)
    s.fail(key, "is an empty list: give one value for every hitch, or one per hitch");
  for (std::size_t i = 0; i < n.size(); ++i)
    field.push_back(
        readValue(n[i], key + "[" + std::to_string(i) + "]", lo, hi, unit, scale, s.source()));
}

template <class Fail>
void validatePlant(const PlantPerturbation& q, const VehicleConfig& v, const Fail& fail) {
  const std::size_t n = v.numTrailers();
  auto value = [&](const std::string& key, const PerturbationValue& x, double lo, double hi,
                   double scale) {
    if (!(x.min >= lo * scale && x.max <= hi * scale && x.min <= x.max))
      fail(key, (x.min > x.max ? x.min : (x.min < lo * scale ? x.min : x.max)) / scale,
           "allowed [" + fmt(lo) + ", " + fmt(hi) + "] with min <= max");
  };
  auto field = [&](const std::string& name, const std::vector<PerturbationValue>& f, double lo,
                   double hi, double scale) {
    const std::string key = "plant.perturbation." + name;
    if (f.size() != 1 && f.size() != n)
      fail(key, static_cast<double>(f.size()),
           "give one value for every hitch or a list of one per hitch (" + std::to_string(n) +
               " values)");
    for (std::size_t i = 0; i < f.size(); ++i)
      value(f.size() == 1 ? key : key + "[" + std::to_string(i) + "]", f[i], lo, hi, scale);
  };
  field("length_scale", q.length_scale, kScaleLo, kScaleHi, 1.0);
  field("length_offset", q.length_offset, kOffsetLo, kOffsetHi, 1.0);
  field("hitch_offset_scale", q.hitch_offset_scale, kScaleLo, kScaleHi, 1.0);
  field("hitch_offset_offset", q.hitch_offset_offset, kOffsetLo, kOffsetHi, 1.0);
  field("hitch_sensor_bias_deg", q.hitch_sensor_bias, kBiasLo, kBiasHi, kDeg);
  value("plant.perturbation.motor_time_constant_factor", q.motor_time_constant_factor, kMotorLo,
        kMotorHi, 1.0);
  // Both ends of every range must leave a valid vehicle (the loader's ranges).
  for (std::size_t i = 1; i <= n; ++i) {
    const auto& s = PlantPerturbation::of(q.length_scale, i);
    const auto& o = PlantPerturbation::of(q.length_offset, i);
    const double len = v.length(i);
    const double lo = len * s.min + o.min, hi = len * s.max + o.max;
    if (!(lo > 0 && hi <= 50))
      fail(q.length_offset.size() == 1
               ? "plant.perturbation.length_offset"
               : "plant.perturbation.length_offset[" + std::to_string(i - 1) + "]",
           lo > 0 ? o.max : o.min,
           "trailer " + std::to_string(i) + "'s length " + fmt(len) + " m would become " +
               fmt(lo > 0 ? hi : lo) + " m (allowed (0, 50] m)");
    const double lh = v.hitchOffset(i - 1);
    if (lh == 0.0) continue;  // on-axle stays on-axle
    const auto& hs = PlantPerturbation::of(q.hitch_offset_scale, i);
    const auto& ho = PlantPerturbation::of(q.hitch_offset_offset, i);
    const double hlo = lh * hs.min + ho.min, hhi = lh * hs.max + ho.max;
    if (!(hlo > 0 && hhi <= 20))
      fail(q.hitch_offset_offset.size() == 1
               ? "plant.perturbation.hitch_offset_offset"
               : "plant.perturbation.hitch_offset_offset[" + std::to_string(i - 1) + "]",
           hlo > 0 ? ho.max : ho.min,
           "the off-axle hitch offset " + fmt(lh) + " m in front of trailer " + std::to_string(i) +
               " would become " + fmt(hlo > 0 ? hhi : hlo) +
               " m (allowed (0, 20] m: an off-axle hitch stays off-axle)");
  }
  const double tau = v.tractor.motor_time_constant;
  if (!(tau * q.motor_time_constant_factor.max <= 5))
    fail("plant.perturbation.motor_time_constant_factor", q.motor_time_constant_factor.max,
         "the tractor's motor_time_constant " + fmt(tau) + " s would exceed 5 s");
}

}  // namespace

std::size_t LaserParams::beams() const {
  return static_cast<std::size_t>(std::lround(M_PI / resolution)) + 1;
}

std::size_t stepsIn(double period, double step) {
  return static_cast<std::size_t>(std::lround(period / step));
}

void defaultCameraMounts(const VehicleConfig& v, SimParams& p) {
  // Front: on the tractor's top, looking ahead and slightly down.
  auto& f = p.front_camera;
  f.x = v.tractor.body.front - 0.05;
  f.y = 0.0;
  f.z = v.tractor.body.height + 0.2;
  f.yaw = 0.0;
  f.tilt = 10 * kDeg;
  f.hfov = 60 * kDeg;
  // Rear: on a mast over the last trailer, looking back and down, the trailer's rear in view.
  const auto& last = v.trailers.back();
  auto& r = p.rear_camera;
  r.x = 0.5 * last.body.front;
  r.y = 0.0;
  r.z = last.body.height + 0.9;
  r.yaw = M_PI;
  r.tilt = 40 * kDeg;
  r.hfov = 70 * kDeg;
}

void validateSimParams(const SimParams& p, const VehicleConfig& v, const std::string& source) {
  auto fail = [&](const std::string& key, double value, const std::string& allowed) {
    throw ConfigError(source + ": '" + key + "' = " + fmt(value) + " is invalid: " + allowed);
  };
  const auto& s = p.simulation;
  if (!(s.step > 0 && s.step <= 0.01)) fail("simulation.step", s.step, "allowed (0, 0.01] s");
  const double cp = v.tractor.control_period;
  const double ratio = cp / s.step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1)
    fail("simulation.step", s.step,
         "the vehicle's tractor.control_period (" + fmt(cp) + " s) must be a multiple of it");
  if (!(s.real_time_factor >= 0 && s.real_time_factor <= 1000))
    fail("simulation.real_time_factor", s.real_time_factor, "allowed [0, 1000] (0 = fastest)");
  auto period = [&](const std::string& key, double value, double hi) {
    if (!(value >= s.step && value <= hi))
      fail(key, value, "allowed [simulation.step = " + fmt(s.step) + ", " + fmt(hi) + "] s");
  };
  period("simulation.clock_period", s.clock_period, 0.1);
  period("simulation.ground_truth_period", s.ground_truth_period, 1.0);
  period("odometry.period", p.odometry.period, 1.0);
  period("hitch_sensors.period", p.hitch_sensors.period, 1.0);
  if (!(s.cmd_timeout > 0 && s.cmd_timeout <= 10))
    fail("simulation.cmd_timeout", s.cmd_timeout, "allowed (0, 10] s");
  if (!(s.duration >= 0)) fail("simulation.duration", s.duration, "allowed >= 0 s (0 = forever)");
  if (!s.initial_hitch_angles.empty() && s.initial_hitch_angles.size() != v.numTrailers())
    fail("simulation.initial_hitch_angles", static_cast<double>(s.initial_hitch_angles.size()),
         "must list one angle per trailer (" + std::to_string(v.numTrailers()) + ") or be empty");
  for (std::size_t i = 0; i < s.initial_hitch_angles.size(); ++i)
    if (!(std::abs(s.initial_hitch_angles[i]) < v.trailers[i].hitch_limit))
      fail(
          "simulation.initial_hitch_angles[" + std::to_string(i) + "]",
          s.initial_hitch_angles[i] / kDeg,
          "|beta| must be below the hitch limit " + fmt(v.trailers[i].hitch_limit / kDeg) + " deg");

  const auto& o = p.odometry;
  if (!(o.tick_distance > 0 && o.tick_distance <= 0.05))
    fail("odometry.tick_distance", o.tick_distance, "allowed (0, 0.05] m");
  if (!(o.scale_error_std >= 0 && o.scale_error_std <= 0.1))
    fail("odometry.scale_error_std", o.scale_error_std, "allowed [0, 0.1]");
  if (!(o.track_width_error_std >= 0 && o.track_width_error_std <= 0.2))
    fail("odometry.track_width_error_std", o.track_width_error_std, "allowed [0, 0.2]");
  if (!(o.speed_noise_std >= 0 && o.speed_noise_std <= 1))
    fail("odometry.speed_noise_std", o.speed_noise_std, "allowed [0, 1] m/s");
  if (!(o.reported_v_std > 0) || !(o.reported_w_std > 0))
    fail("odometry.reported_v_std / reported_w_std", std::min(o.reported_v_std, o.reported_w_std),
         "must be > 0");

  const auto& h = p.hitch_sensors;
  if (!(h.front_arm > 0 && h.rear_arm > 0 && h.lateral > 0))
    fail("hitch_sensors.front_arm / rear_arm / lateral",
         std::min({h.front_arm, h.rear_arm, h.lateral}), "every arm must be > 0 m");
  if (!(h.length_noise_std >= 0 && h.length_noise_std <= 0.01))
    fail("hitch_sensors.length_noise_std", h.length_noise_std, "allowed [0, 0.01] m");
  if (!(h.resolution >= 0 && h.resolution <= 0.01))
    fail("hitch_sensors.resolution", h.resolution, "allowed [0, 0.01] m");
  validatePlant(p.plant.perturbation, v, fail);
  {
    // The wire length must be monotonic over each hitch's whole range (plus 2 deg of margin and
    // the largest bias of its sensor: it measures beta + bias).
    const double k = h.front_arm * h.rear_arm - h.lateral * h.lateral;
    const double m = h.lateral * (h.front_arm + h.rear_arm);
    const double phi = std::atan2(m, k);
    for (std::size_t i = 0; i < v.numTrailers(); ++i) {
      const auto& bias = PlantPerturbation::of(p.plant.perturbation.hitch_sensor_bias, i + 1);
      const double lim =
          v.trailers[i].hitch_limit + 2 * kDeg + std::max(std::abs(bias.min), std::abs(bias.max));
      if (!(-phi < -lim && M_PI - phi > lim))
        fail("hitch_sensors.lateral", h.lateral,
             "the draw wire is not invertible over hitch " + std::to_string(i + 1) + "'s +-" +
                 fmt(v.trailers[i].hitch_limit / kDeg) + " deg (range [" + fmt(-phi / kDeg) + ", " +
                 fmt((M_PI - phi) / kDeg) + "] deg); make lateral^2 close to front*rear");
    }
  }

  const auto& l = p.laser;
  const double res_deg = l.resolution / kDeg;
  if (std::abs(res_deg - 0.5) > 1e-9 && std::abs(res_deg - 1.0) > 1e-9)
    fail("laser.resolution", res_deg, "the LMS 200 scans 180 deg at 0.5 or 1 deg");
  const double max_rate = std::abs(res_deg - 1.0) < 1e-9 ? 75.0 : 37.5;
  if (!(l.rate > 0 && l.rate <= max_rate))
    fail("laser.rate", l.rate, "allowed (0, " + fmt(max_rate) + "] Hz at " + fmt(res_deg) + " deg");
  if (!(1.0 / l.rate >= s.step)) fail("laser.rate", l.rate, "its period must be >= the step");
  if (!(l.range_min >= 0 && l.range_min < l.range_max))
    fail("laser.range_min", l.range_min, "allowed [0, range_max)");
  if (!(l.range_max > 0 && l.range_max <= 80))
    fail("laser.range_max", l.range_max, "allowed (0, 80] m (LMS 200)");
  if (!(l.range_noise_std >= 0 && l.range_noise_std <= 1))
    fail("laser.range_noise_std", l.range_noise_std, "allowed [0, 1] m");
  if (!(l.range_resolution >= 0 && l.range_resolution <= 0.1))
    fail("laser.range_resolution", l.range_resolution, "allowed [0, 0.1] m");
  if (!(l.invalid_probability >= 0 && l.invalid_probability <= 1))
    fail("laser.invalid_probability", l.invalid_probability, "allowed [0, 1]");
  if (!(l.mount_height > 0 && l.mount_height <= 5))
    fail("laser.mount_height", l.mount_height, "allowed (0, 5] m");

  for (const auto* cam : {&p.front_camera, &p.rear_camera}) {
    const std::string n = cam == &p.front_camera ? "front_camera" : "rear_camera";
    if (!(cam->tilt_min <= cam->tilt && cam->tilt <= cam->tilt_max))
      fail(n + ".tilt", cam->tilt / kDeg,
           "allowed [tilt_min, tilt_max] = [" + fmt(cam->tilt_min / kDeg) + ", " +
               fmt(cam->tilt_max / kDeg) + "] deg");
    if (!(std::abs(cam->pan) <= cam->pan_limit))
      fail(n + ".pan", cam->pan / kDeg,
           "allowed |pan| <= pan_limit = " + fmt(cam->pan_limit / kDeg) + " deg");
    if (!(cam->zoom >= 1 && cam->zoom <= cam->zoom_max))
      fail(n + ".zoom", cam->zoom, "allowed [1, zoom_max = " + fmt(cam->zoom_max) + "]");
    if (!(1.0 / cam->rate >= s.step))
      fail(n + ".rate", cam->rate, "its period must be >= the step");
  }

  const auto& f = p.faults;
  if (!(f.noise_scale >= 0 && f.noise_scale <= 100))
    fail("faults.noise_scale", f.noise_scale, "allowed [0, 100]");
  const std::pair<const char*, double> drops[] = {{"faults.dropout.odom", f.dropout_odom},
                                                  {"faults.dropout.hitch_angles", f.dropout_hitch},
                                                  {"faults.dropout.scan", f.dropout_scan},
                                                  {"faults.dropout.cameras", f.dropout_camera}};
  for (const auto& d : drops)
    if (!(d.second >= 0 && d.second <= 1)) fail(d.first, d.second, "allowed [0, 1] (probability)");
  for (std::size_t i = 0; i < f.hitch.size(); ++i) {
    const auto& hf = f.hitch[i];
    if (hf.hitch < 1 || hf.hitch > v.numTrailers())
      fail("faults.hitch_sensors[" + std::to_string(i) + "].hitch", static_cast<double>(hf.hitch),
           "allowed 1.." + std::to_string(v.numTrailers()));
    if (!(hf.start >= 0))
      fail("faults.hitch_sensors[" + std::to_string(i) + "].start", hf.start, "allowed >= 0 s");
    if (!std::isfinite(hf.value))
      fail("faults.hitch_sensors[" + std::to_string(i) + "].value_deg", hf.value, "must be finite");
  }
  for (std::size_t i = 0; i < f.outages.size(); ++i) {
    const auto& o = f.outages[i];
    if (!(o.start >= 0))
      fail("faults.outages[" + std::to_string(i) + "].start", o.start, "allowed >= 0 s");
    if (!(o.duration > 0))
      fail("faults.outages[" + std::to_string(i) + "].duration", o.duration, "allowed > 0 s");
  }
}

SimParams parseSimParams(const std::string& text, const VehicleConfig& v,
                         const std::string& source) {
  const YAML::Node root = sim_detail::parseYamlText(text, source, "simulator parameter");
  SimParams p;
  defaultCameraMounts(v, p);
  YamlReader top(root, "", source);

  top.markSeen("simulation");
  {
    YamlReader s(top.child("simulation"), "simulation", source);
    auto& q = p.simulation;
    q.step = s.number("step", q.step, 0, 0.01, "s", false, true);
    q.real_time_factor = s.number("real_time_factor", q.real_time_factor, 0, 1000, "(0 = fastest)");
    q.clock_period = s.number("clock_period", q.clock_period, 0, 0.1, "s", false, true);
    q.seed = static_cast<std::uint64_t>(s.integer("seed", 1, 0, 4294967295L));
    q.cmd_timeout = s.number("cmd_timeout", q.cmd_timeout, 0, 10, "s", false, true);
    q.ground_truth_period =
        s.number("ground_truth_period", q.ground_truth_period, 0, 1, "s", false, true);
    q.duration = s.number("duration", q.duration, 0, 1e7, "s");
    s.markSeen("initial_hitch_angles");
    const YAML::Node ih = s.child("initial_hitch_angles");
    if (s.has("initial_hitch_angles")) {
      if (!ih.IsSequence()) s.fail("simulation.initial_hitch_angles", "must be a list in deg");
      for (std::size_t i = 0; i < ih.size(); ++i)
        q.initial_hitch_angles.push_back(
            s.checked(ih[i], "simulation.initial_hitch_angles[" + std::to_string(i) + "]", -90, 90,
                      "deg") *
            kDeg);
    }
    s.rejectUnknown();
  }
  top.markSeen("odometry");
  {
    YamlReader s(top.child("odometry"), "odometry", source);
    auto& o = p.odometry;
    o.period = s.number("period", o.period, 0, 1, "s", false, true);
    o.tick_distance = s.number("tick_distance", o.tick_distance, 0, 0.05, "m", false, true);
    o.scale_error_std = s.number("scale_error_std", o.scale_error_std, 0, 0.1, "");
    o.track_width_error_std =
        s.number("track_width_error_std", o.track_width_error_std, 0, 0.2, "");
    o.speed_noise_std = s.number("speed_noise_std", o.speed_noise_std, 0, 1, "m/s");
    o.reported_v_std = s.number("reported_v_std", o.reported_v_std, 0, 10, "m/s", false, true);
    o.reported_w_std = s.number("reported_w_std", o.reported_w_std, 0, 10, "rad/s", false, true);
    o.reported_position_drift =
        s.number("reported_position_drift", o.reported_position_drift, 0, 1, "(fraction)");
    o.reported_heading_drift =
        s.number("reported_heading_drift", o.reported_heading_drift, 0, 1, "(fraction)");
    s.rejectUnknown();
  }
  top.markSeen("hitch_sensors");
  {
    YamlReader s(top.child("hitch_sensors"), "hitch_sensors", source);
    auto& h = p.hitch_sensors;
    h.period = s.number("period", h.period, 0, 1, "s", false, true);
    h.front_arm = s.number("front_arm", h.front_arm, 0, 2, "m", false, true);
    h.rear_arm = s.number("rear_arm", h.rear_arm, 0, 2, "m", false, true);
    h.lateral = s.number("lateral", h.lateral, 0, 2, "m", false, true);
    h.length_noise_std = s.number("length_noise_std", h.length_noise_std, 0, 0.01, "m");
    h.resolution = s.number("resolution", h.resolution, 0, 0.01, "m");
    s.rejectUnknown();
  }
  top.markSeen("laser");
  {
    YamlReader s(top.child("laser"), "laser", source);
    auto& l = p.laser;
    l.mount_forward = s.number("mount_forward", l.mount_forward, -2, 2, "m");
    l.mount_height = s.number("mount_height", l.mount_height, 0, 5, "m", false, true);
    l.resolution = s.number("resolution", 0.5, 0.5, 1.0, "deg (0.5 or 1)", false, false, kDeg);
    l.rate = s.number("rate", l.rate, 0, 75, "Hz", false, true);
    l.range_min = s.number("range_min", l.range_min, 0, 80, "m");
    l.range_max = s.number("range_max", l.range_max, 0, 80, "m", false, true);
    l.range_noise_std = s.number("range_noise_std", l.range_noise_std, 0, 1, "m");
    l.range_resolution = s.number("range_resolution", l.range_resolution, 0, 0.1, "m");
    l.invalid_probability = s.number("invalid_probability", l.invalid_probability, 0, 1, "");
    l.see_vehicle = s.flag("see_vehicle", l.see_vehicle);
    s.rejectUnknown();
  }
  readCamera(top, "front_camera", p.front_camera);
  readCamera(top, "rear_camera", p.rear_camera);
  top.markSeen("faults");
  {
    YamlReader s(top.child("faults"), "faults", source);
    auto& f = p.faults;
    f.noise_scale = s.number("noise_scale", f.noise_scale, 0, 100, "");
    s.markSeen("dropout");
    {
      YamlReader d(s.child("dropout"), "faults.dropout", source);
      f.dropout_odom = d.number("odom", 0, 0, 1, "(probability)");
      f.dropout_hitch = d.number("hitch_angles", 0, 0, 1, "(probability)");
      f.dropout_scan = d.number("scan", 0, 0, 1, "(probability)");
      f.dropout_camera = d.number("cameras", 0, 0, 1, "(probability)");
      d.rejectUnknown();
    }
    s.markSeen("hitch_sensors");
    const YAML::Node hs = s.child("hitch_sensors");
    if (s.has("hitch_sensors") && !hs.IsSequence())
      s.fail("faults.hitch_sensors", "must be a list of {hitch, mode: stuck|nan, start}");
    for (std::size_t i = 0; hs.IsSequence() && i < hs.size(); ++i) {
      const std::string k = "faults.hitch_sensors[" + std::to_string(i) + "]";
      YamlReader h(hs[i], k, source);
      HitchFault hf;
      hf.hitch = static_cast<std::size_t>(h.integer("hitch", 1, 1, 100, true));
      const std::string mode = h.text("mode", "", true);
      if (mode == "stuck") {
        hf.mode = HitchFaultMode::kStuck;
      } else if (mode == "nan") {
        hf.mode = HitchFaultMode::kNan;
      } else if (mode == "out_of_range") {
        hf.mode = HitchFaultMode::kOutOfRange;
      } else {
        h.fail(k + ".mode", "= '" + mode + "' is not one of: stuck, nan, out_of_range");
      }
      hf.start = h.number("start", 0, 0, 1e7, "s");
      hf.value = h.number("value_deg", hf.mode == HitchFaultMode::kOutOfRange ? 120.0 : 0.0, -1e3,
                          1e3, "deg", false, false, kDeg);
      if (hf.mode != HitchFaultMode::kOutOfRange && h.has("value_deg"))
        h.fail(k + ".value_deg", "is only for mode: out_of_range");
      h.rejectUnknown();
      f.hitch.push_back(hf);
    }
    s.markSeen("outages");
    const YAML::Node os = s.child("outages");
    if (s.has("outages") && !os.IsSequence())
      s.fail("faults.outages",
             "must be a list of {sensor: odom|hitch_angles|scan|cameras, start, duration}");
    for (std::size_t i = 0; os.IsSequence() && i < os.size(); ++i) {
      const std::string k = "faults.outages[" + std::to_string(i) + "]";
      YamlReader o(os[i], k, source);
      SensorOutage so;
      const std::string sensor = o.text("sensor", "", true);
      if (sensor == "odom") {
        so.sensor = SensorOutage::Sensor::kOdom;
      } else if (sensor == "hitch_angles") {
        so.sensor = SensorOutage::Sensor::kHitch;
      } else if (sensor == "scan") {
        so.sensor = SensorOutage::Sensor::kScan;
      } else if (sensor == "cameras") {
        so.sensor = SensorOutage::Sensor::kCameras;
      } else {
        o.fail(k + ".sensor",
               "= '" + sensor + "' is not one of: odom, hitch_angles, scan, cameras");
      }
      so.start = o.number("start", 0, 0, 1e7, "s", true);
      so.duration = o.number("duration", 0, 0, 1e7, "s", true);
      o.rejectUnknown();
      f.outages.push_back(so);
    }
    s.rejectUnknown();
  }
  top.markSeen("plant");
  {
    YamlReader s(top.child("plant"), "plant", source);
    s.markSeen("perturbation");
    YamlReader d(s.child("perturbation"), "plant.perturbation", source);
    auto& q = p.plant.perturbation;
    readPerHitch(d, "length_scale", q.length_scale, kScaleLo, kScaleHi, "(factor)");
    readPerHitch(d, "length_offset", q.length_offset, kOffsetLo, kOffsetHi, "m");
    readPerHitch(d, "hitch_offset_scale", q.hitch_offset_scale, kScaleLo, kScaleHi, "(factor)");
    readPerHitch(d, "hitch_offset_offset", q.hitch_offset_offset, kOffsetLo, kOffsetHi, "m");
    readPerHitch(d, "hitch_sensor_bias_deg", q.hitch_sensor_bias, kBiasLo, kBiasHi, "deg", kDeg);
    d.markSeen("motor_time_constant_factor");
    if (d.has("motor_time_constant_factor")) {
      const YAML::Node m = d.child("motor_time_constant_factor");
      const std::string key = "plant.perturbation.motor_time_constant_factor";
      if (m.IsSequence()) d.fail(key, "is a number or a range {min, max}, not a list");
      q.motor_time_constant_factor = readValue(m, key, kMotorLo, kMotorHi, "(factor)", 1.0, source);
    }
    d.rejectUnknown();
    s.rejectUnknown();
  }
  top.rejectUnknown();
  validateSimParams(p, v, source);
  return p;
}

SimParams loadSimParams(const std::string& path, const VehicleConfig& v) {
  return parseSimParams(sim_detail::readTextFile(path, "simulator parameter"), v, path);
}

}  // namespace sim
}  // namespace auriga_trailers
