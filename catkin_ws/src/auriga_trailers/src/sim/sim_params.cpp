#include "auriga_trailers/sim/sim_params.h"

#include <auriga_common/units.h>
#include <auriga_common/yaml_reader.h>

#include <algorithm>
#include <cmath>

namespace auriga_trailers {
namespace sim {
namespace {

using auriga_common::FieldSpec;
using auriga_common::kDeg;
using auriga_common::kPi;
using auriga_common::NumberSpec;
using auriga_common::Range;
using auriga_common::YamlSection;
const auto fmt = auriga_common::formatNumber;

NumberSpec degrees(double lo, double hi) { return {"deg", Range::closed(lo, hi), kDeg}; }

const std::vector<FieldSpec<OdometryParams>>& odometryFields() {
  using O = OdometryParams;
  static const std::vector<FieldSpec<O>> t = {
      {"period", {"s", Range::leftOpen(0, 1)}, &O::period, "odometry period"},
      {"tick_distance", {"m", Range::leftOpen(0, 0.05)}, &O::tick_distance, "track per tick"},
      {"scale_error_std", {"", Range::closed(0, 0.1)}, &O::scale_error_std, "track scale error"},
      {"track_width_error_std",
       {"", Range::closed(0, 0.2)},
       &O::track_width_error_std,
       "relative track-width error"},
      {"speed_noise_std", {"m/s", Range::closed(0, 1)}, &O::speed_noise_std, "track speed noise"},
      {"reported_v_std", {"m/s", Range::leftOpen(0, 10)}, &O::reported_v_std, "twist covariance"},
      {"reported_w_std", {"rad/s", Range::leftOpen(0, 10)}, &O::reported_w_std, "twist covariance"},
      {"reported_position_drift",
       {"(fraction)", Range::closed(0, 1)},
       &O::reported_position_drift,
       "pose covariance per distance"},
      {"reported_heading_drift",
       {"(fraction)", Range::closed(0, 1)},
       &O::reported_heading_drift,
       "pose covariance per angle turned"},
  };
  return t;
}

const std::vector<FieldSpec<HitchSensorParams>>& hitchSensorFields() {
  using H = HitchSensorParams;
  static const std::vector<FieldSpec<H>> t = {
      {"period", {"s", Range::leftOpen(0, 1)}, &H::period, "hitch angle period"},
      {"front_arm", {"m", Range::leftOpen(0, 2)}, &H::front_arm, "wire anchor ahead of the hitch"},
      {"rear_arm", {"m", Range::leftOpen(0, 2)}, &H::rear_arm, "wire end behind the hitch"},
      {"lateral", {"m", Range::leftOpen(0, 2)}, &H::lateral, "wire offset to the left"},
      {"length_noise_std",
       {"m", Range::closed(0, 0.01)},
       &H::length_noise_std,
       "wire length noise"},
      {"resolution", {"m", Range::closed(0, 0.01)}, &H::resolution, "wire length quantisation"},
  };
  return t;
}

void readCamera(YamlSection& top, const std::string& k, CameraParams& c) {
  YamlSection s = top.section(k);
  c.enabled = s.flag("enabled", c.enabled);
  c.x = s.number("x", c.x, {"m", Range::closed(-50, 50)});
  c.y = s.number("y", c.y, {"m", Range::closed(-50, 50)});
  c.z = s.number("z", c.z, {"m", Range::closed(0, 20)});
  c.yaw = s.number("yaw", c.yaw, degrees(-360, 360));
  c.pan = s.number("pan", c.pan, degrees(-360, 360));
  c.tilt = s.number("tilt", c.tilt, degrees(-90, 90));
  c.zoom = s.number("zoom", c.zoom, {"(focal-length factor)", Range::closed(1, 100)});
  c.hfov = s.number("hfov", c.hfov, degrees(1, 170));
  c.pan_limit = s.number("pan_limit", c.pan_limit, degrees(0, 360));
  c.tilt_min = s.number("tilt_min", c.tilt_min, degrees(-90, 90));
  c.tilt_max = s.number("tilt_max", c.tilt_max, degrees(-90, 90));
  c.zoom_max = s.number("zoom_max", c.zoom_max, {"(focal-length factor)", Range::closed(1, 100)});
  c.width = static_cast<int>(s.integer("width", c.width, 16, 4096));
  c.height = static_cast<int>(s.integer("height", c.height, 16, 4096));
  c.rate = s.number("rate", c.rate, {"Hz", Range::leftOpen(0, 60)});
  s.rejectUnknown();
}

void readHitchMount(YamlSection& parent, const std::string& k, HitchCameraMount& m) {
  YamlSection s = parent.section(k);
  m.ahead = s.number("ahead", m.ahead, {"m (ahead of the hitch point)", Range::closed(-5, 20)});
  m.y = s.number("y", m.y, {"m", Range::closed(-5, 5)});
  m.z = s.number("z", m.z, {"m", Range::leftOpen(0, 10)});
  m.pitch = s.number("pitch", m.pitch, degrees(-90, 90));
  s.rejectUnknown();
}

void readHitchCameras(YamlSection& top, HitchCameraParams& c) {
  YamlSection s = top.section("hitch_cameras");
  c.enabled = s.flag("enabled", c.enabled);
  c.rate = s.number("rate", c.rate, {"Hz", Range::leftOpen(0, 60)});
  c.width = static_cast<int>(s.integer("width", c.width, 16, 4096));
  c.height = static_cast<int>(s.integer("height", c.height, 16, 4096));
  c.hfov = s.number("hfov", c.hfov, degrees(1, 170));
  readHitchMount(s, "tractor", c.tractor);
  readHitchMount(s, "trailer", c.trailer);
  s.rejectUnknown();
}

// Allowed ranges of the perturbation fields (YAML units).
constexpr double kScaleLo = 0.5, kScaleHi = 2.0;     // length / hitch-offset factors
constexpr double kOffsetLo = -1.0, kOffsetHi = 1.0;  // [m]
constexpr double kMotorLo = 0.1, kMotorHi = 10.0;    // motor time-constant factor
constexpr double kBiasLo = -10.0, kBiasHi = 10.0;    // [deg]

// {min: a, max: b} (drawn per run), each in spec's range.
PerturbationValue readRange(YamlSection r, const NumberSpec& spec) {
  const std::string key = r.path();
  if (!r.has("min") || !r.has("max"))
    r.fail(key + (r.has("min") ? ".max" : ".min"),
           "is required: '" + key + "' is a number or a range {min, max} (" + spec.unit + ")");
  PerturbationValue v;
  v.min = r.required("min", spec);
  v.max = r.required("max", spec);
  r.rejectUnknown();
  if (v.min > v.max)
    r.fail(key, "= {min: " + fmt(v.min / spec.scale) + ", max: " + fmt(v.max / spec.scale) +
                    "} is invalid: min must not exceed max");
  return v;
}

// A number (fixed) or {min: a, max: b} (drawn per run).
PerturbationValue readValue(YamlSection& s, const std::string& k, const NumberSpec& spec) {
  if (s.node(k).IsMap()) return readRange(s.section(k), spec);
  const double x = s.required(k, spec);
  return {x, x};
}
PerturbationValue readValue(const auriga_common::YamlList& l, std::size_t i,
                            const NumberSpec& spec) {
  if (l.node(i).IsMap()) return readRange(l.section(i), spec);
  const double x = l.number(i, spec);
  return {x, x};
}

// A per-hitch field: one value for every hitch, or a list of one value per hitch.
void readPerHitch(YamlSection& s, const std::string& k, std::vector<PerturbationValue>& field,
                  const NumberSpec& spec) {
  if (!s.has(k)) return;
  field.clear();
  if (!s.node(k).IsSequence()) {
    field.push_back(readValue(s, k, spec));
    return;
  }
  const auriga_common::YamlList l =
      s.list(k, "one value for every hitch, or a non-empty list of one value per hitch", 1);
  for (std::size_t i = 0; i < l.size(); ++i) field.push_back(readValue(l, i, spec));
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
  return static_cast<std::size_t>(std::lround(kPi / resolution)) + 1;
}

std::vector<std::string> activeFaults(const FaultParams& f, double t) {
  std::vector<std::string> out;
  if (f.noise_scale != 1.0) out.push_back("noise x" + fmt(f.noise_scale));
  const std::pair<const char*, double> drops[] = {{"odom", f.dropout_odom},
                                                  {"hitch_angles", f.dropout_hitch},
                                                  {"scan", f.dropout_scan},
                                                  {"cameras", f.dropout_camera}};
  for (const auto& d : drops)
    if (d.second > 0)
      out.push_back(std::string("dropout ") + d.first + " " + fmt(100 * d.second) + " %");
  for (const auto& h : f.hitch) {
    if (t < h.start) continue;
    const char* mode = h.mode == HitchFaultMode::kStuck ? "stuck"
                       : h.mode == HitchFaultMode::kNan ? "nan"
                                                        : "out of range";
    out.push_back("hitch " + std::to_string(h.hitch) + " " + mode + " since " + fmt(h.start) +
                  " s");
  }
  for (const auto& o : f.outages) {
    if (!o.covers(t)) continue;
    const char* name = o.sensor == SensorOutage::Sensor::kOdom    ? "odom"
                       : o.sensor == SensorOutage::Sensor::kHitch ? "hitch_angles"
                       : o.sensor == SensorOutage::Sensor::kScan  ? "scan"
                                                                  : "cameras";
    out.push_back(std::string(name) + " outage " + fmt(o.start) + "-" + fmt(o.start + o.duration) +
                  " s");
  }
  return out;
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
  r.yaw = kPi;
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
      if (!(-phi < -lim && kPi - phi > lim))
        fail("hitch_sensors.lateral", h.lateral,
             "the draw wire is not invertible over hitch " + std::to_string(i + 1) + "'s +-" +
                 fmt(v.trailers[i].hitch_limit / kDeg) + " deg (range [" + fmt(-phi / kDeg) + ", " +
                 fmt((kPi - phi) / kDeg) + "] deg); make lateral^2 close to front*rear");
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

  if (!(1.0 / p.hitch_cameras.rate >= s.step))
    fail("hitch_cameras.rate", p.hitch_cameras.rate, "its period must be >= the step");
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
  SimParams p;
  defaultCameraMounts(v, p);
  YamlSection top(auriga_common::parseYamlText(text, source, "simulator parameter"), "", source);
  {
    YamlSection s = top.section("simulation");
    auto& q = p.simulation;
    q.step = s.number("step", q.step, {"s", Range::leftOpen(0, 0.01)});
    q.real_time_factor =
        s.number("real_time_factor", q.real_time_factor, {"(0 = fastest)", Range::closed(0, 1000)});
    q.clock_period = s.number("clock_period", q.clock_period, {"s", Range::leftOpen(0, 0.1)});
    q.seed =
        static_cast<std::uint64_t>(s.integer("seed", static_cast<long>(q.seed), 0, 4294967295L));
    q.cmd_timeout = s.number("cmd_timeout", q.cmd_timeout, {"s", Range::leftOpen(0, 10)});
    q.ground_truth_period =
        s.number("ground_truth_period", q.ground_truth_period, {"s", Range::leftOpen(0, 1)});
    q.duration = s.number("duration", q.duration, {"s", Range::closed(0, 1e7)});
    q.initial_hitch_angles =
        s.list("initial_hitch_angles", "a list in deg").numbers(degrees(-90, 90));
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("odometry");
    auriga_common::readFields(s, p.odometry, odometryFields());
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("hitch_sensors");
    auriga_common::readFields(s, p.hitch_sensors, hitchSensorFields());
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("laser");
    auto& l = p.laser;
    l.mount_forward = s.number("mount_forward", l.mount_forward, {"m", Range::closed(-2, 2)});
    l.mount_height = s.number("mount_height", l.mount_height, {"m", Range::leftOpen(0, 5)});
    l.resolution =
        s.number("resolution", l.resolution, {"deg (0.5 or 1)", Range::closed(0.5, 1.0), kDeg});
    l.rate = s.number("rate", l.rate, {"Hz", Range::leftOpen(0, 75)});
    l.range_min = s.number("range_min", l.range_min, {"m", Range::closed(0, 80)});
    l.range_max = s.number("range_max", l.range_max, {"m", Range::leftOpen(0, 80)});
    l.range_noise_std = s.number("range_noise_std", l.range_noise_std, {"m", Range::closed(0, 1)});
    l.range_resolution =
        s.number("range_resolution", l.range_resolution, {"m", Range::closed(0, 0.1)});
    l.invalid_probability =
        s.number("invalid_probability", l.invalid_probability, {"", Range::closed(0, 1)});
    l.see_vehicle = s.flag("see_vehicle", l.see_vehicle);
    s.rejectUnknown();
  }
  readCamera(top, "front_camera", p.front_camera);
  readCamera(top, "rear_camera", p.rear_camera);
  readHitchCameras(top, p.hitch_cameras);
  {
    YamlSection s = top.section("faults");
    auto& f = p.faults;
    f.noise_scale = s.number("noise_scale", f.noise_scale, {"", Range::closed(0, 100)});
    {
      YamlSection d = s.section("dropout");
      const NumberSpec probability{"(probability)", Range::closed(0, 1)};
      f.dropout_odom = d.number("odom", f.dropout_odom, probability);
      f.dropout_hitch = d.number("hitch_angles", f.dropout_hitch, probability);
      f.dropout_scan = d.number("scan", f.dropout_scan, probability);
      f.dropout_camera = d.number("cameras", f.dropout_camera, probability);
      d.rejectUnknown();
    }
    const auriga_common::YamlList hs =
        s.list("hitch_sensors", "a list of {hitch, mode: stuck|nan|out_of_range, start}");
    for (std::size_t i = 0; i < hs.size(); ++i) {
      YamlSection h = hs.section(i);
      HitchFault hf;
      hf.hitch = static_cast<std::size_t>(h.requiredInteger("hitch", 1, 100));
      const std::string mode = h.requiredChoice("mode", {"stuck", "nan", "out_of_range"});
      hf.mode = mode == "stuck" ? HitchFaultMode::kStuck
                : mode == "nan" ? HitchFaultMode::kNan
                                : HitchFaultMode::kOutOfRange;
      hf.start = h.number("start", 0.0, {"s", Range::closed(0, 1e7)});
      hf.value = h.number("value_deg", hf.mode == HitchFaultMode::kOutOfRange ? 120.0 * kDeg : 0.0,
                          degrees(-1e3, 1e3));
      if (hf.mode != HitchFaultMode::kOutOfRange && h.has("value_deg"))
        h.fail(h.key("value_deg"), "is only for mode: out_of_range");
      h.rejectUnknown();
      f.hitch.push_back(hf);
    }
    const auriga_common::YamlList os =
        s.list("outages", "a list of {sensor: odom|hitch_angles|scan|cameras, start, duration}");
    for (std::size_t i = 0; i < os.size(); ++i) {
      YamlSection o = os.section(i);
      SensorOutage so;
      const std::string sensor =
          o.requiredChoice("sensor", {"odom", "hitch_angles", "scan", "cameras"});
      so.sensor = sensor == "odom"           ? SensorOutage::Sensor::kOdom
                  : sensor == "hitch_angles" ? SensorOutage::Sensor::kHitch
                  : sensor == "scan"         ? SensorOutage::Sensor::kScan
                                             : SensorOutage::Sensor::kCameras;
      so.start = o.required("start", {"s", Range::closed(0, 1e7)});
      so.duration = o.required("duration", {"s", Range::closed(0, 1e7)});
      o.rejectUnknown();
      f.outages.push_back(so);
    }
    s.rejectUnknown();
  }
  {
    YamlSection s = top.section("plant");
    YamlSection d = s.section("perturbation");
    auto& q = p.plant.perturbation;
    const NumberSpec factor{"(factor)", Range::closed(kScaleLo, kScaleHi)};
    const NumberSpec offset{"m", Range::closed(kOffsetLo, kOffsetHi)};
    readPerHitch(d, "length_scale", q.length_scale, factor);
    readPerHitch(d, "length_offset", q.length_offset, offset);
    readPerHitch(d, "hitch_offset_scale", q.hitch_offset_scale, factor);
    readPerHitch(d, "hitch_offset_offset", q.hitch_offset_offset, offset);
    readPerHitch(d, "hitch_sensor_bias_deg", q.hitch_sensor_bias, degrees(kBiasLo, kBiasHi));
    if (d.has("motor_time_constant_factor")) {
      if (d.node("motor_time_constant_factor").IsSequence())
        d.fail(d.key("motor_time_constant_factor"),
               "is a number or a range {min, max}, not a list");
      q.motor_time_constant_factor = readValue(d, "motor_time_constant_factor",
                                               {"(factor)", Range::closed(kMotorLo, kMotorHi)});
    }
    d.rejectUnknown();
    s.rejectUnknown();
  }
  top.rejectUnknown();
  validateSimParams(p, v, source);
  return p;
}

SimParams loadSimParams(const std::string& path, const VehicleConfig& v) {
  return parseSimParams(auriga_common::readTextFile(path, "simulator parameter"), v, path);
}

}  // namespace sim
}  // namespace auriga_trailers
