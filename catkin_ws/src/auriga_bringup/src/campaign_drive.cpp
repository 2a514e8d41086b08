#include "auriga_bringup/campaign_drive.h"

#include <adas_haptics/adas_core.h>
#include <adas_haptics/driver_model.h>
#include <adas_haptics/wheel_model.h>
#include <auriga_trailers/curvature_limits.h>
#include <auriga_trailers/sim/simulation.h>
#include <auriga_trailers/sim/world.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>

#include "auriga_bringup/experiment_monitor.h"

namespace auriga_bringup {
namespace campaign {

using auriga_trailers::ConfigError;
namespace at = auriga_trailers;
namespace sim = auriga_trailers::sim;
namespace ah = adas_haptics;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open " + what + " file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// --- spec ---------------------------------------------------------------------------------------

std::string scalarOf(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) throw ConfigError("drive spec: '" + key + "' must be a string or a number");
  return n.Scalar();
}

double numberOf(const YAML::Node& n, const std::string& key, double lo, double hi) {
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError("drive spec: '" + key + "' is not a number");
  }
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "drive spec: '" << key << "' = " << v << " is out of range [" << lo << ", " << hi << "]";
    throw ConfigError(s.str());
  }
  return v;
}

bool flagOf(const YAML::Node& n, const std::string& key) {
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError("drive spec: '" + key + "' must be true or false");
  }
}

// --- limits: computed once per vehicle and process (the shipped vehicles recur in a batch) -----

std::pair<double, double> limitsOf(const at::VehicleConfig& v, const std::string& key) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<double, double>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  const auto l = at::computeLimits(v);
  const std::pair<double, double> r{l.forward.limit, l.backward.limit};
  std::lock_guard<std::mutex> lock(mutex);
  cache[key] = r;
  return r;
}

// --- JSON output --------------------------------------------------------------------------------

std::string quoted(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        o << "\\\"";
        break;
      case '\\':
        o << "\\\\";
        break;
      case '\n':
        o << "\\n";
        break;
      case '\t':
        o << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
            << std::dec;
        else
          o << c;
    }
  }
  o << '"';
  return o.str();
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream o;
  o << std::setprecision(10) << x;
  return o.str();
}

std::string numbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + number(v[i]);
  return s + "]";
}

class Json {
 public:
  Json& key(const std::string& k) {
    s_ += (first_ ? "" : ",") + quoted(k) + ":";
    first_ = false;
    return *this;
  }
  Json& raw(const std::string& k, const std::string& v) {
    key(k);
    s_ += v;
    return *this;
  }
  Json& str(const std::string& k, const std::string& v) { return raw(k, quoted(v)); }
  Json& num(const std::string& k, double v) { return raw(k, number(v)); }
  Json& flag(const std::string& k, bool v) { return raw(k, v ? "true" : "false"); }
  std::string done() const { return "{" + s_ + "}"; }

 private:
  std::string s_;
  bool first_ = true;
};

}  // namespace

DriveSpec parseDriveSpec(const std::string& json) {
  YAML::Node root;
  try {
    root = YAML::Load(json);
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string("drive spec: not valid JSON: ") + e.what());
  }
  if (!root.IsMap()) throw ConfigError("drive spec: must be a JSON object");
  DriveSpec d;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (k == "id") {
      d.id = scalarOf(v, k);
    } else if (k == "seed") {
      d.seed = static_cast<std::uint64_t>(numberOf(v, k, 0, 4294967295.0));
    } else if (k == "vehicle_file") {
      d.vehicle_file = scalarOf(v, k);
    } else if (k == "vehicle_yaml") {
      d.vehicle_yaml = scalarOf(v, k);
    } else if (k == "plant_file") {
      d.plant_file = scalarOf(v, k);
    } else if (k == "plant_yaml") {
      d.plant_yaml = scalarOf(v, k);
    } else if (k == "world_file") {
      d.world_file = scalarOf(v, k);
    } else if (k == "world_yaml") {
      d.world_yaml = scalarOf(v, k);
    } else if (k == "sim_file") {
      d.sim_file = scalarOf(v, k);
    } else if (k == "mismatch") {
      d.mismatch = flagOf(v, k);
    } else if (k == "adas_file") {
      d.adas_file = scalarOf(v, k);
    } else if (k == "wheel_file") {
      d.wheel_file = scalarOf(v, k);
    } else if (k == "driver_file") {
      d.driver_file = scalarOf(v, k);
    } else if (k == "driver") {
      d.driver = scalarOf(v, k);
      ah::parseDriverMode(d.driver);  // refuses an unknown mode now
    } else if (k == "driver_params") {
      if (!v.IsMap()) throw ConfigError("drive spec: 'driver_params' must be an object");
      for (const auto& p : v) {
        const std::string name = p.first.as<std::string>();
        d.driver_params[name] = numberOf(p.second, "driver_params." + name, -1e9, 1e9);
      }
    } else if (k == "direction") {
      const std::string s = scalarOf(v, k);
      if (s != "forward" && s != "reverse")
        throw ConfigError("drive spec: 'direction' = '" + s + "' is not one of forward, reverse");
      d.direction = s == "forward" ? 1 : -1;
    } else if (k == "assist") {
      d.assist = flagOf(v, k);
    } else if (k == "duration") {
      d.duration = numberOf(v, k, 0.01, 1e5);
    } else if (k == "lane") {
      d.lane = static_cast<std::size_t>(numberOf(v, k, 0, 1000));
    } else if (k == "trace_period") {
      d.trace_period = numberOf(v, k, 0, 100);
    } else {
      throw ConfigError("drive spec: '" + k +
                        "' is not a known key (id, seed, vehicle_file, vehicle_yaml, plant_file, "
                        "plant_yaml, world_file, world_yaml, sim_file, mismatch, adas_file, "
                        "wheel_file, driver_file, driver, driver_params, direction, assist, "
                        "duration, lane, trace_period)");
    }
  }
  if (d.vehicle_file.empty() == d.vehicle_yaml.empty())
    throw ConfigError("drive spec: give one of 'vehicle_file' and 'vehicle_yaml'");
  if (!d.plant_file.empty() && !d.plant_yaml.empty())
    throw ConfigError("drive spec: give at most one of 'plant_file' and 'plant_yaml'");
  if (d.world_file.empty() == d.world_yaml.empty())
    throw ConfigError("drive spec: give one of 'world_file' and 'world_yaml'");
  for (const auto& [key, value] :
       {std::pair<const char*, const std::string*>{"sim_file", &d.sim_file},
        {"adas_file", &d.adas_file},
        {"wheel_file", &d.wheel_file},
        {"driver_file", &d.driver_file}})
    if (value->empty()) throw ConfigError(std::string("drive spec: '") + key + "' is required");
  return d;
}

DriveResult runDrive(const DriveSpec& spec) {
  DriveResult r;
  r.id = spec.id;
  r.seed = spec.seed;
  r.driver = spec.driver;
  r.direction = spec.direction;
  r.assist = spec.assist;
  const std::clock_t cpu0 = std::clock();
  try {
    // --- the vehicle the ADAS believes, the true train, the world
    // ---------------------------------
    const std::string vsrc = spec.vehicle_yaml.empty() ? spec.vehicle_file : "drive " + spec.id;
    at::VehicleConfig believed = spec.vehicle_yaml.empty()
                                     ? at::loadVehicleConfig(spec.vehicle_file)
                                     : at::parseVehicleConfig(spec.vehicle_yaml, vsrc);
    if (believed.name.empty()) believed.name = "random_" + spec.id;
    at::VehicleConfig plant = believed;
    if (!spec.plant_file.empty()) plant = at::loadVehicleConfig(spec.plant_file);
    if (!spec.plant_yaml.empty()) plant = at::parseVehicleConfig(spec.plant_yaml, vsrc + " plant");
    sim::World world = spec.world_yaml.empty()
                           ? sim::loadWorld(spec.world_file)
                           : sim::parseWorld(spec.world_yaml, "drive " + spec.id + " world");
    r.vehicle = believed.name;
    r.trailers = believed.numTrailers();
    r.tractor =
        believed.tractor.type == at::SteeringType::kAckermann ? "ackermann" : "differential";
    for (std::size_t i = 1; i <= believed.numTrailers(); ++i) {
      r.on_axle.push_back(believed.onAxle(i));
      r.limit_deg.push_back(believed.trailers[i - 1].hitch_limit / kDeg);
    }

    // --- simulator parameters: the sim file with this drive's seed (mismatch drawn from it)
    // -------
    YAML::Node sn = YAML::Load(readFile(spec.sim_file, "simulator parameter"));
    if (!sn.IsMap()) throw ConfigError(spec.sim_file + ": the simulator file must be a mapping");
    sn["simulation"]["seed"] = spec.seed;
    if (!spec.mismatch) sn.remove("plant");
    const sim::SimParams params = sim::parseSimParams(YAML::Dump(sn), plant, spec.sim_file);

    // --- driver --------------------------------------------------------------------------------
    const ah::DriverMode mode = ah::parseDriverMode(spec.driver);
    const bool lane_driver = ah::followsLane(mode);
    if (lane_driver && spec.lane >= world.lanes.size())
      throw ConfigError("drive " + spec.id + ": world '" + world.name + "' has no lane " +
                        std::to_string(spec.lane) + " for driver '" + spec.driver + "'");
    if (lane_driver && spec.direction > 0) world.start = sim::laneEndStart(world, plant, spec.lane);
    YAML::Node dn = YAML::Load(readFile(spec.driver_file, "driver parameter"));
    YAML::Node section = dn["driver"] ? dn["driver"] : dn;
    for (const auto& [k, v] : spec.driver_params) section[k] = v;
    ah::DriverParams dp = ah::parseDriverParams(YAML::Dump(dn), spec.driver_file + " + drive spec");
    dp.mode = mode;
    dp.lever = spec.direction;
    dp.seed = spec.seed;
    ah::LanePath path;
    if (lane_driver) {
      for (const auto& q : world.lanes[spec.lane].centre_line) {
        path.x.push_back(q.x);
        path.y.push_back(q.y);
      }
      if (spec.direction > 0) {
        std::reverse(path.x.begin(), path.x.end());
        std::reverse(path.y.begin(), path.y.end());
      }
    }

    sim::Simulation simulation(believed, plant, world, params);
    for (const auto& [name, values] :
         {std::pair<const char*, const std::vector<double>*>{
              "length_scale", &simulation.perturbation().length_scale},
          {"length_offset", &simulation.perturbation().length_offset},
          {"hitch_offset_scale", &simulation.perturbation().hitch_offset_scale},
          {"hitch_offset_offset", &simulation.perturbation().hitch_offset_offset}})
      r.perturbation[name] = *values;
    for (double b : simulation.perturbation().hitch_sensor_bias)
      r.perturbation["hitch_sensor_bias_deg"].push_back(b / kDeg);
    r.perturbation["motor_time_constant_factor"] = {
        simulation.perturbation().motor_time_constant_factor};

    // --- ADAS: the limits of the believed vehicle, computed as the nodelet does
    // ----------------------
    ah::AdasParams ap = ah::loadAdasParams(spec.adas_file);
    ap.assist = spec.assist;
    if (!spec.assist) {
      // Unaided the wheel maps to unaided_max_curvature and the limits are not used: they are not
      // computed (they cost more than most drives).
      if (ap.forward_limit == 0.0) ap.forward_limit = ap.unaided_max_curvature;
      if (ap.backward_limit == 0.0) ap.backward_limit = ap.unaided_max_curvature;
    }
    if (ap.forward_limit == 0.0 || ap.backward_limit == 0.0) {
      const auto lim = limitsOf(
          believed,
          YAML::Dump(YAML::Load(spec.vehicle_yaml.empty() ? readFile(spec.vehicle_file, "vehicle")
                                                          : spec.vehicle_yaml)));
      if (ap.forward_limit == 0.0) ap.forward_limit = lim.first;
      if (ap.backward_limit == 0.0) ap.backward_limit = lim.second;
    }
    const double g_dir = spec.direction < 0 ? ap.backward_limit : ap.forward_limit;
    if (!(ap.forward_limit > 0 && ap.backward_limit > 0)) {
      // The ADAS refuses a vehicle without a usable limit (AdasTransform's constructor): a
      // finding about the vehicle, not a failed drive.
      r.ok = true;
      r.outcome = "no_limit";
      std::ostringstream s;
      s << "no usable curvature limit (forward " << ap.forward_limit << ", backward "
        << ap.backward_limit << " 1/m): the ADAS refuses this vehicle";
      r.detail = s.str();
      r.g_m = g_dir;
      r.cpu_time = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      return r;
    }
    ah::AdasTransform adas(believed, ap);
    r.g_m = spec.assist ? g_dir : ap.unaided_max_curvature;

    // --- wheel: the haptic wheel's feel, its bound the ADAS's theta_m ----------------------------
    ah::WheelParams wp = ah::loadWheelParams(spec.wheel_file);
    wp.feel.limit = ap.wheel_limit;
    const double dt = params.simulation.step;
    ah::SimulatedWheel wheel(wp.feel, dt);
    ah::SimDriver driver(dp, path, wp.feel.stiffness);

    std::unique_ptr<ExperimentMonitor> monitor;
    if (lane_driver) {
      MonitorParams mp;
      mp.direction = spec.direction;
      mp.lane_half_width = 0.5 * world.lanes[spec.lane].width;
      mp.max_duration = spec.duration;
      monitor = std::make_unique<ExperimentMonitor>(simulation.vehicle(), path, mp);
    }

    // --- the drive -----------------------------------------------------------------------------
    const std::size_t n = believed.numTrailers();
    const std::size_t lead = spec.direction < 0 ? n : 0;
    const auto& truth = simulation.vehicle();
    std::vector<double> max_true(n, 0.0), max_meas(n, 0.0);
    const std::size_t per_cycle = sim::stepsIn(ap.control_period, dt);
    if (per_cycle < 1 || std::abs(per_cycle * dt - ap.control_period) > 1e-9)
      throw ConfigError(spec.adas_file +
                        ": 'adas.control_period' must be a multiple of the "
                        "simulator's step");
    double torque = 0.0, hitch_stamp = -1.0, g_m = 0.0, next_trace = 0.0;
    bool waiting_release = false, hitch_fresh = true;
    std::uint64_t k = 0;
    std::string outcome;
    auto trace = [&](double t) {
      if (spec.trace_period <= 0 || t + 1e-9 < next_trace) return;
      next_trace += spec.trace_period;
      auto& tr = r.trace;
      tr["t"].push_back(t);
      for (std::size_t i = 0; i < n; ++i) {
        tr["beta_" + std::to_string(i + 1) + "_deg"].push_back(simulation.plant().state().beta[i] /
                                                               kDeg);
        tr["meas_" + std::to_string(i + 1) + "_deg"].push_back(simulation.hitchAngles()[i] / kDeg);
      }
      const auto& o = adas.output();
      tr["wheel_deg"].push_back(wheel.angle() / kDeg);
      tr["pedal"].push_back(adas.controls().pedal);
      tr["g_s"].push_back(o.g_s);
      tr["v_cmd"].push_back(o.cmd.v);
      tr["w_cmd"].push_back(o.cmd.w);
      tr["stopped"].push_back(o.stopped ? static_cast<double>(o.reason) : 0.0);
    };

    while (simulation.time() + 1e-9 < spec.duration) {
      const double t = simulation.time();
      if (k % per_cycle == 0) {
        const auto& poses = simulation.plant().poses();
        if (!(g_m > 0)) g_m = r.g_m;
        const ah::DriverCommand c =
            driver.step(t, poses[lead], wheel.angle(), wheel.rate(), g_m, ap.wheel_limit);
        torque = c.torque;
        ah::ControlsSample cs;
        cs.stamp = t;
        cs.wheel_angle = wheel.angle();
        cs.pedal = waiting_release ? 0.0 : c.pedal;  // a driver releases the pedal to resume
        cs.lever = c.lever;
        adas.setControls(cs);
        if (hitch_fresh)
          adas.setHitchAngles(hitch_stamp < 0 ? t : hitch_stamp, simulation.hitchAngles());
        hitch_fresh = false;
        const ah::AdasOutput& o = adas.step(t);
        simulation.setCommand(o.cmd, t);
        // The wheel's end stops follow the envelope's admissible set-points (adas/wheel_bounds).
        wheel.setBounds(o.wheel_lower, o.wheel_upper);
        if (o.g_m > 0) g_m = o.g_m;
        waiting_release = o.reason == ah::StopReason::kWaitingPedalRelease;
        const double cp = ap.control_period;
        const bool fault = o.stopped && o.reason != ah::StopReason::kWaitingPedalRelease &&
                           o.reason != ah::StopReason::kNoDirection;
        if (fault) {
          r.time_stopped += cp;
          r.stop_time[ah::toString(o.reason)] += cp;
        }
        if (!o.stopped && o.v_s > 0) {
          const double theta = std::clamp(cs.wheel_angle, -ap.wheel_limit, ap.wheel_limit);
          const double linear = o.g_m * theta / ap.wheel_limit;
          if (o.envelope_active || std::abs(o.g_s - linear) > 1e-9 ||
              o.v_s < cs.pedal * ap.max_speed - 1e-9)
            r.time_envelope += cp;
          if (o.saturation < 1.0 - 1e-9) r.time_saturated += cp;
        }
        if (monitor) {
          monitor->updateAdas(t, fault, o.detail);
          monitor->updateFinished(t, c.finished);
          monitor->updatePoses(t, poses);
          if (monitor->evaluate(t) != Outcome::kRunning) {
            outcome = toString(monitor->outcome());
            r.detail = monitor->detail();
            break;
          }
        } else if (fault && r.stop_time[ah::toString(o.reason)] >= 1.0 &&
                   o.reason != ah::StopReason::kHitchAtLimit) {
          // A fault stop lasting 1 s ends a free drive, as the referee ends a lane run. A stop
          // at the hitch limit is watched on: the true hitch may still reach its limit.
          outcome = "safety_stop";
          r.detail = o.detail;
          break;
        }
      }
      trace(t);

      wheel.advance(torque, dt);
      const sim::StepEvents& ev = simulation.step();
      ++k;
      if (ev.hitch) {
        hitch_stamp = simulation.time();
        hitch_fresh = true;
        for (std::size_t i = 0; i < n; ++i)
          if (std::isfinite(simulation.hitchAngles()[i]))
            max_meas[i] = std::max(max_meas[i], std::abs(simulation.hitchAngles()[i]));
      }
      const auto& beta = simulation.plant().state().beta;
      for (std::size_t i = 0; i < n; ++i) max_true[i] = std::max(max_true[i], std::abs(beta[i]));
      if (wheel.atLimit()) r.time_at_wheel_limit += dt;
      r.max_wheel_rate_deg_s = std::max(r.max_wheel_rate_deg_s, std::abs(wheel.rate()) / kDeg);
      const auto& tw = simulation.plant().twists();
      r.distance += std::abs(tw[lead].v) * dt;
      if (std::abs(tw[0].v) > 0.05)
        r.max_tractor_curvature = std::max(r.max_tractor_curvature, std::abs(tw[0].w / tw[0].v));
      if (simulation.plant().hitchContacts() > 0) {
        r.time_to_violation = simulation.time();
        for (std::size_t i = 0; i < n && r.violation_hitch == 0; ++i)
          if (std::abs(beta[i]) >= truth.trailers[i].hitch_limit) r.violation_hitch = int(i) + 1;
        std::ostringstream s;
        s << "hitch_" << r.violation_hitch << " reached its limit "
          << truth.trailers[r.violation_hitch - 1].hitch_limit / kDeg
          << " deg (true angle) at t = " << simulation.time() << " s";
        r.detail = s.str();
        outcome = "hitch_limit";
        break;
      }
    }
    trace(simulation.time());
    if (outcome.empty() && monitor) {
      std::ostringstream s;
      s << "the lane not finished in " << spec.duration << " s (" << driver.progress() << " of "
        << path.length() << " m)";
      outcome = "timeout";
      r.detail = s.str();
    }
    if (outcome.empty()) outcome = "completed";
    r.outcome = outcome;
    r.sim_time = simulation.time();
    r.steps = simulation.stepCount();
    for (std::size_t i = 0; i < n; ++i) {
      r.min_margin_deg.push_back((truth.trailers[i].hitch_limit - max_true[i]) / kDeg);
      r.min_margin_meas_deg.push_back((believed.trailers[i].hitch_limit - max_meas[i]) / kDeg);
    }
    if (monitor) r.lane_max_distance = monitor->largestLaneDistance();
    r.ok = true;
  } catch (const std::exception& e) {
    r.ok = false;
    r.outcome = "error";
    r.error = e.what();
  }
  r.cpu_time = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

std::string toJson(const DriveResult& r, bool timing) {
  Json j;
  j.str("id", r.id).num("seed", static_cast<double>(r.seed)).flag("ok", r.ok);
  if (!r.ok) j.str("error", r.error);
  j.str("outcome", r.outcome).str("detail", r.detail);
  j.str("vehicle", r.vehicle).num("trailers", static_cast<double>(r.trailers));
  j.str("tractor", r.tractor);
  std::vector<double> on_axle(r.on_axle.begin(), r.on_axle.end());
  j.raw("on_axle", numbers(on_axle));
  j.str("driver", r.driver).str("direction", r.direction > 0 ? "forward" : "reverse");
  j.flag("assist", r.assist).num("g_m", r.g_m).num("sim_time", r.sim_time);
  j.num("steps", static_cast<double>(r.steps));
  j.raw("limit_deg", numbers(r.limit_deg));
  j.raw("min_margin_deg", numbers(r.min_margin_deg));
  j.raw("min_margin_meas_deg", numbers(r.min_margin_meas_deg));
  j.num("min_margin_all_deg", r.min_margin_deg.empty() ? std::nan("")
                                                       : *std::min_element(r.min_margin_deg.begin(),
                                                                           r.min_margin_deg.end()));
  j.raw("time_to_violation", r.time_to_violation < 0 ? "null" : number(r.time_to_violation));
  j.num("violation_hitch", r.violation_hitch);
  j.num("distance", r.distance).num("max_tractor_curvature", r.max_tractor_curvature);
  j.num("max_wheel_rate_deg_s", r.max_wheel_rate_deg_s);
  j.num("time_at_wheel_limit", r.time_at_wheel_limit).num("time_envelope", r.time_envelope);
  j.num("time_saturated", r.time_saturated).num("time_stopped", r.time_stopped);
  {
    Json s;
    for (const auto& [k, v] : r.stop_time) s.num(k, v);
    j.raw("stop_time", s.done());
  }
  j.raw("lane_max_distance", r.lane_max_distance < 0 ? "null" : number(r.lane_max_distance));
  {
    Json p;
    for (const auto& [k, v] : r.perturbation) p.raw(k, numbers(v));
    j.raw("perturbation", p.done());
  }
  if (timing) j.num("cpu_time", r.cpu_time);
  if (!r.trace.empty()) {
    Json t;
    for (const auto& [k, v] : r.trace) t.raw(k, numbers(v));
    j.raw("trace", t.done());
  }
  return j.done();
}

}  // namespace campaign
}  // namespace auriga_bringup
