#include "adas_haptics/adas_core.h"

#include <auriga_trailers/curvature_limits.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "param_check.h"

namespace adas_haptics {

using auriga_trailers::ConfigError;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string str(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// `key` is the parameter's name in adas.yaml ("wheel_limit_deg"), reported as 'adas.<key>'.
void require(bool ok, const std::string& source, const std::string& key, double value,
             const std::string& range) {
  if (!ok)
    throw ConfigError(source + ": 'adas." + key + "' = " + str(value) +
                      " is out of range: " + range);
}
}  // namespace

const char* toString(StopReason r) {
  switch (r) {
    case StopReason::kOk:
      return "ok";
    case StopReason::kWheelStale:
      return "wheel/pedal data stale";
    case StopReason::kHitchStale:
      return "hitch angles stale";
    case StopReason::kNonFiniteInput:
      return "non-finite input";
    case StopReason::kOutOfRangeInput:
      return "input out of range";
    case StopReason::kHitchAtLimit:
      return "hitch at its limit";
    case StopReason::kSecondPublisher:
      return "second publisher on the command topic";
    case StopReason::kWaitingPedalRelease:
      return "waiting for the pedal to be released";
    case StopReason::kNoDirection:
      return "no direction selected";
    case StopReason::kHitchStuck:
      return "hitch sensor stuck";
    case StopReason::kEnvelopeStop:
      return "no admissible set-point (safety envelope)";
    case StopReason::kHitchDisagree:
      return "draw-wire and camera hitch angles disagree";
  }
  return "unknown";
}

const char* toString(DisagreeAction a) {
  switch (a) {
    case DisagreeAction::kStop:
      return "stop";
    case DisagreeAction::kCamera:
      return "camera";
    case DisagreeAction::kDrawWire:
      return "draw_wire";
  }
  return "unknown";
}

DisagreeAction parseDisagreeAction(const std::string& name, const std::string& src) {
  for (auto a : {DisagreeAction::kStop, DisagreeAction::kCamera, DisagreeAction::kDrawWire})
    if (name == toString(a)) return a;
  throw ConfigError(src + ": 'adas.hitch_disagree_action' = '" + name +
                    "' is not one of: stop, camera, draw_wire");
}

const char* toString(HitchSource s) {
  switch (s) {
    case HitchSource::kDrawWire:
      return "draw_wire";
    case HitchSource::kCamera:
      return "camera";
    case HitchSource::kNone:
      return "none";
  }
  return "unknown";
}

void validate(const AdasParams& p, const std::string& src) {
  require(p.control_period > 0 && p.control_period <= 0.1, src, "control_period", p.control_period,
          "(0, 0.1] s");
  require(p.max_speed > 0 && p.max_speed <= 10, src, "max_speed", p.max_speed, "(0, 10] m/s");
  require(p.wheel_limit > 0 && p.wheel_limit <= M_PI, src, "wheel_limit_deg", p.wheel_limit / kDeg,
          "(0, 180] deg");
  require(p.forward_limit >= 0 && std::isfinite(p.forward_limit), src, "forward_limit",
          p.forward_limit, "[0, inf) 1/m (0 = computed)");
  require(p.backward_limit >= 0 && std::isfinite(p.backward_limit), src, "backward_limit",
          p.backward_limit, "[0, inf) 1/m (0 = computed)");
  require(p.unaided_max_curvature > 0 && std::isfinite(p.unaided_max_curvature), src,
          "unaided_max_curvature", p.unaided_max_curvature, "(0, inf) 1/m");
  require(p.controls_timeout > 0 && p.controls_timeout <= 2, src, "controls_timeout",
          p.controls_timeout, "(0, 2] s");
  require(p.hitch_timeout > 0 && p.hitch_timeout <= 2, src, "hitch_timeout", p.hitch_timeout,
          "(0, 2] s");
  require(p.hitch_stop_margin >= 0 && p.hitch_stop_margin < 0.5, src, "hitch_stop_margin_deg",
          p.hitch_stop_margin / kDeg, "[0, 28.6) deg");
  require(p.hitch_sensor_range > 0 && p.hitch_sensor_range <= M_PI, src, "hitch_sensor_range_deg",
          p.hitch_sensor_range / kDeg, "(0, 180] deg");
  require(p.wheel_tolerance >= 0 && p.wheel_tolerance < 0.5, src, "wheel_tolerance_deg",
          p.wheel_tolerance / kDeg, "[0, 28.6) deg");
  require(p.standstill_time >= 0 && p.standstill_time <= 5, src, "standstill_time",
          p.standstill_time, "[0, 5] s");
  require(p.pedal_release >= 0 && p.pedal_release < 1, src, "pedal_release", p.pedal_release,
          "[0, 1)");
  require(p.hitch_stuck_change >= 0 && p.hitch_stuck_change <= 0.5, src, "hitch_stuck_deg",
          p.hitch_stuck_change / kDeg, "[0, 28.6] deg (0 = no check)");
  require(p.slip_adaptation >= 0 && p.slip_adaptation <= 100, src, "slip_adaptation",
          p.slip_adaptation, "[0, 100] 1/m (0 = no compensation)");
  require(p.slip_limit > 0 && p.slip_limit <= 0.5, src, "slip_limit", p.slip_limit, "(0, 0.5]");
  require(p.slip_settle_rate > 0 && p.slip_settle_rate <= 0.5, src, "slip_settle_rate_deg",
          p.slip_settle_rate / kDeg, "(0, 28.6] deg/m");
  require(p.slip_min_curvature > 0 && p.slip_min_curvature <= 10, src, "slip_min_curvature",
          p.slip_min_curvature, "(0, 10] 1/m");
  require(p.odom_timeout > 0 && p.odom_timeout <= 2, src, "odom_timeout", p.odom_timeout,
          "(0, 2] s");
  require(p.hitch_disagree >= 0 && p.hitch_disagree <= 0.5, src, "hitch_disagree_deg",
          p.hitch_disagree / kDeg, "[0, 28.6] deg (0 = no cross-check)");
  require(p.hitch_disagree_time >= 0 && p.hitch_disagree_time <= 5, src, "hitch_disagree_time",
          p.hitch_disagree_time, "[0, 5] s");
  require(p.camera_min_confidence > 0 && p.camera_min_confidence <= 1, src, "camera_min_confidence",
          p.camera_min_confidence, "(0, 1]");
  require(p.camera_timeout > 0 && p.camera_timeout <= 2, src, "camera_timeout", p.camera_timeout,
          "(0, 2] s");
  require(p.degraded_speed_factor > 0 && p.degraded_speed_factor <= 1, src, "degraded_speed_factor",
          p.degraded_speed_factor, "(0, 1]");
  if (p.hitch_disagree_action != DisagreeAction::kStop && p.hitch_disagree <= 0)
    throw ConfigError(src + ": 'adas.hitch_disagree_action' = '" +
                      toString(p.hitch_disagree_action) +
                      "' needs the cross-check ('adas.hitch_disagree_deg' > 0)");
}

AdasParams parseAdasParams(const std::string& text, const std::string& src) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(src + ": not valid YAML: " + e.what());
  }
  // Beside the section, nothing: a sibling (a misspelt second section) would be ignored.
  if (root.IsMap() && root["adas"])
    for (const auto& kv : root)
      if (!kv.first.IsScalar() || kv.first.Scalar() != "adas")
        throw ConfigError(src + ": '" + (kv.first.IsScalar() ? kv.first.Scalar() : "?") +
                          "' is not a known key (known here: adas)");
  const YAML::Node n = root.IsMap() && root["adas"] ? root["adas"] : root;
  if (!n.IsMap()) throw ConfigError(src + ": 'adas' must be a mapping");
  AdasParams p;
  struct Key {
    const char* name;
    double* field;
    double scale;  // YAML unit -> SI
  };
  const Key keys[] = {
      {"control_period", &p.control_period, 1},
      {"max_speed", &p.max_speed, 1},
      {"wheel_limit_deg", &p.wheel_limit, kDeg},
      {"forward_limit", &p.forward_limit, 1},
      {"backward_limit", &p.backward_limit, 1},
      {"unaided_max_curvature", &p.unaided_max_curvature, 1},
      {"controls_timeout", &p.controls_timeout, 1},
      {"hitch_timeout", &p.hitch_timeout, 1},
      {"hitch_stop_margin_deg", &p.hitch_stop_margin, kDeg},
      {"hitch_sensor_range_deg", &p.hitch_sensor_range, kDeg},
      {"wheel_tolerance_deg", &p.wheel_tolerance, kDeg},
      {"standstill_time", &p.standstill_time, 1},
      {"pedal_release", &p.pedal_release, 1},
      {"hitch_stuck_deg", &p.hitch_stuck_change, kDeg},
      {"slip_adaptation", &p.slip_adaptation, 1},
      {"slip_limit", &p.slip_limit, 1},
      {"slip_settle_rate_deg", &p.slip_settle_rate, kDeg},
      {"slip_min_curvature", &p.slip_min_curvature, 1},
      {"odom_timeout", &p.odom_timeout, 1},
      {"hitch_disagree_deg", &p.hitch_disagree, kDeg},
      {"hitch_disagree_time", &p.hitch_disagree_time, 1},
      {"camera_min_confidence", &p.camera_min_confidence, 1},
      {"camera_timeout", &p.camera_timeout, 1},
      {"degraded_speed_factor", &p.degraded_speed_factor, 1},
  };
  for (const auto& kv : n) {
    if (kv.first.IsSequence() || kv.first.IsMap())
      throw ConfigError(src + ": 'adas' has a list or a mapping as a key, not a name");
    const std::string k = kv.first.as<std::string>();
    if (k == "assist" || k == "envelope") {
      try {
        (k == "assist" ? p.assist : p.envelope) = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        throw ConfigError(src + ": 'adas." + k + "' must be true or false");
      }
      continue;
    }
    if (k == "hitch_disagree_action") {
      if (!kv.second.IsScalar())
        throw ConfigError(src +
                          ": 'adas.hitch_disagree_action' must be one of: stop, camera, "
                          "draw_wire");
      p.hitch_disagree_action = parseDisagreeAction(kv.second.Scalar(), src);
      continue;
    }
    const Key* key = nullptr;
    for (const auto& c : keys)
      if (k == c.name) key = &c;
    if (!key) {
      std::string known = "assist, envelope, hitch_disagree_action";
      for (const auto& c : keys) known += std::string(", ") + c.name;
      throw ConfigError(src + ": 'adas." + k + "' is not a known key (known: " + known + ")");
    }
    try {
      *key->field = kv.second.as<double>() * key->scale;
    } catch (const YAML::Exception&) {
      throw ConfigError(src + ": 'adas." + k + "' is not a number");
    }
  }
  validate(p, src);
  return p;
}

AdasParams loadAdasParams(const std::string& path) {
  return parseAdasParams(detail::readFile(path, "ADAS parameter"), path);
}

AdasTransform::AdasTransform(const auriga_trailers::VehicleConfig& vehicle,
                             const AdasParams& params)
    : vehicle_(vehicle),
      params_(params),
      propagator_(auriga_trailers::TrailerChain(vehicle), vehicle.reverse.on_axle_gain),
      chain_(vehicle),
      motors_(vehicle.tractor) {
  validate(params_);
  using auriga_trailers::Direction;
  const bool with_envelope = params_.assist && params_.envelope;
  g_forward_ = params_.forward_limit;
  g_backward_ = params_.backward_limit;
  if (with_envelope) {
    // The envelope keeps the hitches inside whatever the wheel does: the wheel's bound is the
    // steady state that keeps the envelope's margin.
    if (g_forward_ == 0.0)
      g_forward_ = auriga_trailers::envelopeSteadyLimit(vehicle_, Direction::kForward);
    if (g_backward_ == 0.0)
      g_backward_ = auriga_trailers::envelopeSteadyLimit(vehicle_, Direction::kBackward);
    envelope_ = std::make_unique<auriga_trailers::SafetyEnvelope>(vehicle_);
  } else if (g_forward_ == 0.0 || g_backward_ == 0.0) {
    const auto l = auriga_trailers::computeLimits(vehicle_, false);
    if (g_forward_ == 0.0) g_forward_ = l.forward.limit;
    if (g_backward_ == 0.0) g_backward_ = l.backward.limit;
  }
  if (!(g_forward_ > 0 && std::isfinite(g_forward_)) ||
      !(g_backward_ > 0 && std::isfinite(g_backward_)))
    throw ConfigError(vehicle_.name + ": no usable curvature limit (forward " + str(g_forward_) +
                      ", backward " + str(g_backward_) + " 1/m)");
  for (std::size_t i = 0; i < vehicle_.trailers.size(); ++i) {
    limits_.push_back(vehicle_.trailers[i].hitch_limit);
    hitch_names_.push_back("hitch_" + std::to_string(i + 1));
  }
  beta_.assign(limits_.size(), 0.0);
  stuck_reading_.assign(limits_.size(), std::numeric_limits<double>::quiet_NaN());
  stuck_predicted_.assign(limits_.size(), 0.0);
  stuck_found_.assign(limits_.size(), 0.0);
  stuck_model_.assign(limits_.size(), 0.0);
  beta_dot_.assign(limits_.size(), 0.0);
  slip_anchor_.assign(limits_.size(), 0.0);
  out_.margins.assign(limits_.size(), 0.0);
  out_.detail.reserve(128);
  hist_stamp_.assign(kHistory, 0.0);
  hist_beta_.assign(kHistory * limits_.size(), 0.0);
  disagree_since_.assign(limits_.size(), -1.0);
  disagree_wire_.assign(limits_.size(), 0.0);
  disagree_camera_.assign(limits_.size(), 0.0);
  disagree_found_.assign(limits_.size(), false);
  cam_beta_.assign(limits_.size(), 0.0);
  cam_stamp_.assign(limits_.size(), -1.0);
  frozen_value_.assign(limits_.size(), std::numeric_limits<double>::quiet_NaN());
  frozen_cam_min_.assign(limits_.size(), std::numeric_limits<double>::infinity());
  frozen_cam_max_.assign(limits_.size(), -std::numeric_limits<double>::infinity());
  wire_frozen_.assign(limits_.size(), false);
  on_camera_.assign(limits_.size(), false);
  camera_ignored_.assign(limits_.size(), false);
  used_.assign(limits_.size(), 0.0);
  out_.degraded_detail.reserve(128);
}

auriga_trailers::Twist2D AdasTransform::deliveredEstimate() const { return motors_.output(); }

const std::string& AdasTransform::leadingUnit(int direction) const {
  if (direction < 0 && params_.assist) return vehicle_.trailers.back().name;
  return tractor_name_;
}

void AdasTransform::setHitchAngles(double stamp, const std::vector<double>& beta) {
  hitch_stamp_ = stamp;
  ++hitch_messages_;
  hitch_count_received_ = beta.size();
  if (beta.size() == beta_.size()) {
    std::copy(beta.begin(), beta.end(), beta_.begin());
    // A reading that changed (bit for bit) restarts the frozen-while-the-camera-moves evidence.
    for (std::size_t i = 0; i < beta_.size(); ++i) {
      if (beta_[i] == frozen_value_[i]) continue;
      frozen_value_[i] = beta_[i];
      frozen_cam_min_[i] = std::numeric_limits<double>::infinity();
      frozen_cam_max_[i] = -std::numeric_limits<double>::infinity();
      wire_frozen_[i] = false;
    }
    // History for the cross-check, in stamp order (an older stamp restarts it).
    if (hist_size_ > 0 && !(stamp > hist_stamp_[(hist_next_ + kHistory - 1) % kHistory]))
      hist_size_ = 0;
    hist_stamp_[hist_next_] = stamp;
    std::copy(beta.begin(), beta.end(), hist_beta_.begin() + hist_next_ * beta_.size());
    hist_next_ = (hist_next_ + 1) % kHistory;
    hist_size_ = std::min(hist_size_ + 1, kHistory);
  }
}

double AdasTransform::drawWireAt(std::size_t i, double t) const {
  const std::size_t n = beta_.size();
  // Newest to oldest: the first entry at or before t and the one after it.
  for (std::size_t k = 0; k < hist_size_; ++k) {
    const std::size_t j = (hist_next_ + kHistory - 1 - k) % kHistory;
    if (hist_stamp_[j] > t) continue;
    if (k == 0) {  // t after the newest reading: it may be at most one period ahead
      return t - hist_stamp_[j] <= 2.0 * params_.control_period + params_.hitch_timeout
                 ? hist_beta_[j * n + i]
                 : std::numeric_limits<double>::quiet_NaN();
    }
    const std::size_t a = (j + 1) % kHistory;
    const double u = (t - hist_stamp_[j]) / (hist_stamp_[a] - hist_stamp_[j]);
    return hist_beta_[j * n + i] + u * (hist_beta_[a * n + i] - hist_beta_[j * n + i]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

void AdasTransform::setCameraHitchAngles(double stamp, const std::vector<double>& beta,
                                         const std::vector<double>& confidence) {
  if (params_.hitch_disagree <= 0) return;
  // An image older than camera_timeout behind the newest draw-wire reading is not compared.
  if (hist_size_ == 0 ||
      hist_stamp_[(hist_next_ + kHistory - 1) % kHistory] - stamp > params_.camera_timeout)
    return;
  camera_stamp_ = stamp;
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    const bool usable = i < beta.size() && i < confidence.size() && std::isfinite(beta[i]) &&
                        confidence[i] >= params_.camera_min_confidence;
    if (!usable) continue;  // no opinion: the disagreement neither grows nor clears
    cam_beta_[i] = beta[i];
    cam_stamp_[i] = stamp;
    frozen_cam_min_[i] = std::min(frozen_cam_min_[i], beta[i]);
    frozen_cam_max_[i] = std::max(frozen_cam_max_[i], beta[i]);
    const double wire = drawWireAt(i, stamp);
    if (!std::isfinite(wire)) continue;
    disagree_wire_[i] = wire;
    disagree_camera_[i] = beta[i];
    if (std::abs(wire - beta[i]) > params_.hitch_disagree) {
      if (disagree_since_[i] < 0) disagree_since_[i] = stamp;
      if (stamp - disagree_since_[i] >= params_.hitch_disagree_time) disagree_found_[i] = true;
      // The draw-wire reading has not changed (bit for bit) since before the disagreement while
      // the camera's moved more than half the threshold: the draw-wire is the faulty one (until
      // its reading changes). A still hitch read wrongly by the camera is not blamed on it.
      if (disagree_found_[i] &&
          frozen_cam_max_[i] - frozen_cam_min_[i] > 0.5 * params_.hitch_disagree)
        wire_frozen_[i] = true;
    } else {
      disagree_since_[i] = -1.0;
      disagree_found_[i] = false;
    }
  }
}

void AdasTransform::setSecondPublisher(bool present, const std::string& who) {
  second_publisher_ = present;
  second_publisher_name_ = who;
}

void AdasTransform::selectSources(double now) {
  const auto& p = params_;
  out_.degraded = false;
  std::string text;
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    on_camera_[i] = false;
    camera_ignored_[i] = false;
    used_[i] = beta_[i];
    if (p.hitch_disagree_action == DisagreeAction::kStop || p.hitch_disagree <= 0) continue;
    if (p.hitch_disagree_action == DisagreeAction::kCamera) {
      // The draw-wire is set aside only on evidence against it, and only for a camera reading
      // that is confident (setCameraHitchAngles keeps only those) and fresh.
      const char* why = nullptr;
      if (!std::isfinite(beta_[i]))
        why = "non-finite";
      else if (std::abs(beta_[i]) > p.hitch_sensor_range)
        why = "beyond its range";
      else if (p.hitch_stuck_change > 0 && stuck_found_[i] != 0.0)
        why = "stuck";
      else if (wire_frozen_[i])
        why = "frozen while the camera's reading moves";
      const bool camera_fresh = cam_stamp_[i] >= 0 && now - cam_stamp_[i] <= p.camera_timeout;
      if (!why || !camera_fresh || hitch_count_received_ != beta_.size()) continue;
      on_camera_[i] = true;
      used_[i] = cam_beta_[i];
      out_.degraded = true;
      if (!text.empty()) text += "; ";
      text += hitch_names_[i] + " from the camera, draw-wire " + why;
    } else if (disagree_found_[i] && !wire_frozen_[i]) {
      // kDrawWire: a disagreement with nothing against the draw-wire sets the camera aside until
      // they agree again.
      camera_ignored_[i] = true;
      out_.degraded = true;
      if (!text.empty()) text += "; ";
      text += hitch_names_[i] + " camera set aside: " + str(disagree_camera_[i] / kDeg) +
              " deg against draw-wire " + str(disagree_wire_[i] / kDeg) + " deg";
    }
  }
  if (out_.degraded_detail != text) out_.degraded_detail = text;
}

StopReason AdasTransform::checkInputs(double now, std::string* detail, bool* hitch_fault) const {
  const auto& p = params_;
  *hitch_fault = false;
  if (second_publisher_) {
    *detail = "another node publishes the command topic" +
              (second_publisher_name_.empty() ? std::string() : ": " + second_publisher_name_);
    return StopReason::kSecondPublisher;
  }
  if (controls_.stamp < 0 || now - controls_.stamp > p.controls_timeout) {
    *detail = controls_.stamp < 0
                  ? "no wheel/pedal data yet"
                  : "last wheel/pedal data " + str(now - controls_.stamp) + " s old";
    return StopReason::kWheelStale;
  }
  if (hitch_stamp_ < 0 || now - hitch_stamp_ > p.hitch_timeout) {
    *detail = hitch_stamp_ < 0 ? "no hitch angles yet"
                               : "last hitch angles " + str(now - hitch_stamp_) + " s old";
    *hitch_fault = true;
    return StopReason::kHitchStale;
  }
  *hitch_fault = false;
  if (!std::isfinite(controls_.wheel_angle) || !std::isfinite(controls_.pedal) ||
      !std::isfinite(controls_.wheel_range)) {
    *detail = "wheel_angle = " + str(controls_.wheel_angle) + ", pedal = " + str(controls_.pedal) +
              ", wheel_range = " + str(controls_.wheel_range);
    return StopReason::kNonFiniteInput;
  }
  if (hitch_count_received_ != beta_.size()) {
    *detail = "expected " + std::to_string(beta_.size()) + " hitch angles, got " +
              std::to_string(hitch_count_received_);
    *hitch_fault = true;
    return StopReason::kOutOfRangeInput;
  }
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    if (!std::isfinite(beta_[i]) && !on_camera_[i]) {
      *detail = hitch_names_[i] + " = " + str(beta_[i]);
      *hitch_fault = true;
      return StopReason::kNonFiniteInput;
    }
  }
  // Past theta_m is the driver leaning on the bound (g_s saturates); past the wheel's own range
  // the reading cannot be a wheel's.
  if (controls_.wheel_range < 0) {
    *detail = "wheel_range = " + str(controls_.wheel_range / kDeg) + " deg is negative";
    return StopReason::kOutOfRangeInput;
  }
  const double range = controls_.wheel_range > 0 ? controls_.wheel_range : p.wheel_limit;
  if (std::abs(controls_.wheel_angle) > range + p.wheel_tolerance) {
    *detail = "wheel_angle = " + str(controls_.wheel_angle / kDeg) + " deg beyond the wheel's " +
              (controls_.wheel_range > 0 ? "range +-" : "bound (no range given) +-") +
              str(range / kDeg) + " deg";
    return StopReason::kOutOfRangeInput;
  }
  if (controls_.pedal < 0 || controls_.pedal > 1) {
    *detail = "pedal = " + str(controls_.pedal) + " outside [0, 1]";
    return StopReason::kOutOfRangeInput;
  }
  if (controls_.lever < -1 || controls_.lever > 1) {
    *detail = "lever = " + std::to_string(controls_.lever) + " not in {-1, 0, 1}";
    return StopReason::kOutOfRangeInput;
  }
  // From here on every reason but the limit is a hitch-sensing fault.
  *hitch_fault = true;
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    if (std::abs(beta_[i]) > p.hitch_sensor_range && !on_camera_[i]) {
      *detail = hitch_names_[i] + " = " + str(beta_[i] / kDeg) + " deg beyond the sensor range";
      return StopReason::kOutOfRangeInput;
    }
  }
  for (std::size_t i = 0; p.hitch_stuck_change > 0 && i < beta_.size(); ++i) {
    if (stuck_found_[i] != 0.0 && !on_camera_[i]) {
      *detail = hitch_names_[i] + " reads " + str(beta_[i] / kDeg) +
                " deg unchanged while the kinematics predicted " + str(stuck_found_[i] / kDeg) +
                " deg of change";
      return StopReason::kHitchStuck;
    }
  }
  for (std::size_t i = 0; p.hitch_disagree > 0 && i < beta_.size(); ++i) {
    if (disagree_found_[i] && !on_camera_[i] && !camera_ignored_[i]) {
      *detail = hitch_names_[i] + ": draw-wire " + str(disagree_wire_[i] / kDeg) + " deg, camera " +
                str(disagree_camera_[i] / kDeg) + " deg (differ by more than " +
                str(p.hitch_disagree / kDeg) + " deg for " + str(p.hitch_disagree_time) + " s)";
      return StopReason::kHitchDisagree;
    }
  }
  *hitch_fault = false;
  if (params_.assist) {
    for (std::size_t i = 0; i < beta_.size(); ++i) {
      if (std::abs(used_[i]) >= limits_[i] - p.hitch_stop_margin) {
        *detail = hitch_names_[i] + " = " + str(used_[i] / kDeg) + " deg at its limit " +
                  str(limits_[i] / kDeg) + " deg";
        return StopReason::kHitchAtLimit;
      }
    }
  }
  return StopReason::kOk;
}

double AdasTransform::saturationFactor(const Twist2D& t) const {
  const auto& tr = vehicle_.tractor;
  double peak;
  if (tr.type == auriga_trailers::SteeringType::kAckermann) {
    peak = std::abs(t.v);
  } else {
    const double half = 0.5 * tr.track_width;
    peak = std::max(std::abs(t.v - half * t.w), std::abs(t.v + half * t.w));
  }
  return peak > tr.max_track_speed ? tr.max_track_speed / peak : 1.0;
}

void AdasTransform::updateStuckCheck(double now) {
  const double dt = stuck_last_time_ < 0 ? 0.0 : std::clamp(now - stuck_last_time_, 0.0, 0.1);
  stuck_last_time_ = now;
  if (params_.hitch_stuck_change <= 0 || hitch_count_received_ != beta_.size()) return;
  for (double b : beta_)
    if (!std::isfinite(b)) return;
  // An observer from the last change of each reading: the model's angle (reading + predicted
  // change) moves with the hitch rates of the twist commanded last cycle (the motors' lag is small
  // against the threshold), the other hitches at the model's angles too. It follows the real hitch
  // while the reading is frozen, including the open-loop divergence of reversing on a stale
  // reading; a reading frozen at the very angle the kinematics expect cannot be told apart until
  // they expect a change. Once found, the sensor stays stuck until its reading changes: the stop
  // (zero command, no predicted change) must not clear the fault it was made for.
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    if (beta_[i] != stuck_reading_[i]) {
      stuck_reading_[i] = beta_[i];
      stuck_predicted_[i] = 0.0;
      stuck_found_[i] = 0.0;
    }
    stuck_model_[i] = beta_[i] + stuck_predicted_[i];
  }
  if (dt <= 0) return;
  chain_.hitchRates(out_.cmd, stuck_model_.data(), beta_dot_.data());
  // Only a new message that repeats the reading is evidence: between messages (a late or
  // bursty link) the observer moves on, and the next reading decides.
  const bool arrived = hitch_messages_ != stuck_messages_seen_;
  stuck_messages_seen_ = hitch_messages_;
  for (std::size_t i = 0; i < beta_.size(); ++i) {
    if (!std::isfinite(beta_dot_[i]) || beta_[i] != stuck_reading_[i]) continue;
    stuck_predicted_[i] += beta_dot_[i] * dt;
    if (arrived && stuck_found_[i] == 0.0 &&
        std::abs(stuck_predicted_[i]) >= params_.hitch_stuck_change)
      stuck_found_[i] = stuck_predicted_[i];
  }
}

void AdasTransform::runEnvelope(double g_request, bool inputs_ok) {
  out_.g_s = g_request;
  out_.envelope_active = false;
  out_.envelope_safe = true;
  out_.g_lower = -out_.g_m;
  out_.g_upper = out_.g_m;
  out_.predicted_margin = std::numeric_limits<double>::quiet_NaN();
  out_.speed_limit = std::numeric_limits<double>::infinity();
  out_.predictions = 0;
  envelope_stop_ = false;
  if (!envelope_ || direction_ == 0 || !inputs_ok) {
    if (envelope_) envelope_->reset();
  } else {
    const auto d = direction_ > 0 ? auriga_trailers::Direction::kForward
                                  : auriga_trailers::Direction::kBackward;
    const auto& e = envelope_->step(d, g_request, out_.g_m, used_.data(), deliveredEstimate(),
                                    params_.max_speed);
    out_.g_s = e.applied;
    // Active: the envelope cut the request, or the wheel rests on an end stop it narrowed.
    const double eps = 0.01 * out_.g_m;
    const bool at_upper = g_request >= e.upper - eps && e.upper < out_.g_m - eps;
    const bool at_lower = g_request <= e.lower + eps && e.lower > -out_.g_m + eps;
    out_.envelope_active = e.active || at_upper || at_lower;
    out_.envelope_safe = e.safe;
    out_.g_lower = e.lower;
    out_.g_upper = e.upper;
    out_.predicted_margin = e.min_margin;
    out_.speed_limit = e.speed_limit;
    out_.predictions = e.predictions;
    envelope_stop_ = e.stop;
  }
  const double to_wheel = out_.g_m > 0 ? params_.wheel_limit / out_.g_m : 0.0;
  out_.wheel_lower = std::max(-params_.wheel_limit, out_.g_lower * to_wheel);
  out_.wheel_upper = std::min(params_.wheel_limit, out_.g_upper * to_wheel);
}

void AdasTransform::updateSlipEstimate(double now, bool moving) {
  // The travel window of the settle test [m of the last trailer].
  constexpr double kWindow = 0.5;
  const double dt = slip_last_time_ < 0 ? 0.0 : std::clamp(now - slip_last_time_, 0.0, 0.1);
  slip_last_time_ = now;
  auto restart = [&] {
    slip_travel_ = 0.0;
    slip_settled_windows_ = 0;
    std::copy(used_.begin(), used_.end(), slip_anchor_.begin());
  };
  if (!params_.assist || params_.slip_adaptation <= 0.0 || direction_ >= 0 || !moving ||
      hitch_count_received_ != beta_.size()) {
    restart();
    return;
  }
  for (double b : used_)
    if (!std::isfinite(b)) return restart();
  // The last trailer's travel: the tractor's measured speed (odometry while fresh, else the motor
  // model's) times the ratio of the last cycle's set-points (leading unit / tractor).
  const bool odom_fresh =
      odom_.stamp >= 0 && now - odom_.stamp <= params_.odom_timeout && std::isfinite(odom_.v);
  const double v_tractor = std::abs(odom_fresh ? odom_.v : motors_.output().v);
  const double ratio = out_.cmd.v != 0.0 ? out_.v_s * out_.saturation / std::abs(out_.cmd.v) : 0.0;
  slip_travel_ += v_tractor * ratio * dt;
  if (slip_travel_ < kWindow) return;
  double fastest = 0.0;
  for (std::size_t i = 0; i < beta_.size(); ++i)
    fastest = std::max(fastest, std::abs(used_[i] - slip_anchor_[i]) / slip_travel_);
  const double travelled = slip_travel_;
  const double g = out_.g_s;  // the set-point of the cycle that just ran
  std::copy(used_.begin(), used_.end(), slip_anchor_.begin());
  slip_travel_ = 0.0;
  if (fastest > params_.slip_settle_rate || std::abs(g) < params_.slip_min_curvature) {
    slip_settled_windows_ = 0;
    return;
  }
  // Two settled windows in a row: the last hitch angle gives the curvature delivered (the driver's
  // frame: the last trailer faces backwards, its REP-103 curvature is -g).
  if (++slip_settled_windows_ < 2) return;
  const double delivered = -chain_.lastCurvatureAtSteadyState(used_.back());
  if (!std::isfinite(delivered)) return;
  gain_ += params_.slip_adaptation * travelled * (g - delivered) / g;
  const double lo = 1.0 - params_.slip_limit, hi = 1.0 + params_.slip_limit;
  out_.curvature_gain_at_limit = gain_ <= lo || gain_ >= hi;
  gain_ = std::clamp(gain_, lo, hi);
}

const AdasOutput& AdasTransform::step(double now) {
  updateStuckCheck(now);
  selectSources(now);
  for (std::size_t i = 0; i < used_.size(); ++i) out_.margins[i] = limits_[i] - std::abs(used_[i]);

  std::string detail;
  bool hitch_fault = false;
  StopReason reason = checkInputs(now, &detail, &hitch_fault);
  if (hitch_fault) out_.degraded = false;
  out_.hitch_source = hitch_fault ? HitchSource::kNone : HitchSource::kDrawWire;
  for (std::size_t i = 0; !hitch_fault && i < on_camera_.size(); ++i)
    if (on_camera_[i]) out_.hitch_source = HitchSource::kCamera;
  // The wheel and the hitch angles are usable (the envelope can run) when nothing is wrong with
  // them; a latch waiting for the pedal does not make them wrong.
  const bool inputs_ok = reason == StopReason::kOk;
  if (reason != StopReason::kOk) {
    latched_ = true;
  } else if (latched_) {
    if (controls_.pedal > params_.pedal_release) {
      reason = StopReason::kWaitingPedalRelease;
      detail = "release the pedal to resume";
    } else {
      latched_ = false;
    }
  }
  // The slip compensation runs on what the last cycle did.
  const bool was_moving = out_.cmd.v != 0.0 || out_.cmd.w != 0.0;
  updateSlipEstimate(now, was_moving && inputs_ok);
  out_.curvature_gain = gain_;

  // Direction: changes only after the command has been zero for standstill_time.
  const int requested = controls_.lever;
  const bool standing = zero_since_ >= 0 && now - zero_since_ >= params_.standstill_time - 1e-9;
  if (reason == StopReason::kOk && requested != 0 && requested != direction_ &&
      (direction_ == 0 || standing))
    direction_ = requested;

  out_.direction = direction_;
  out_.g_m = direction_ < 0 ? (params_.assist ? g_backward_ : params_.unaided_max_curvature)
                            : (params_.assist ? g_forward_ : params_.unaided_max_curvature);
  const double theta = std::clamp(controls_.wheel_angle, -params_.wheel_limit, params_.wheel_limit);
  out_.g_request = std::isfinite(theta) ? out_.g_m * theta / params_.wheel_limit : 0.0;
  runEnvelope(out_.g_request, inputs_ok);
  out_.wheel_at_limit = std::abs(controls_.wheel_angle) >= params_.wheel_limit;
  out_.v_s = 0.0;
  out_.cmd = {0.0, 0.0};
  out_.saturation = 1.0;

  const bool moving_allowed =
      reason == StopReason::kOk && direction_ != 0 && requested == direction_;
  if (moving_allowed) {
    const double factor = out_.degraded ? params_.degraded_speed_factor : 1.0;
    out_.v_s = std::min(controls_.pedal * params_.max_speed * factor, out_.speed_limit);
    if (envelope_stop_) {
      out_.v_s = 0.0;
      reason = StopReason::kEnvelopeStop;
      char buf[200];
      std::snprintf(buf, sizeof(buf),
                    "no set-point keeps the hitches %.1f deg inside their limits (predicted %.2f "
                    "deg short)%s",
                    (vehicle_.envelope.margin + vehicle_.envelope.allowance) / kDeg,
                    -out_.predicted_margin / kDeg,
                    direction_ < 0 ? "; select forward to straighten the train" : "");
      detail = buf;
    }
    Twist2D cmd;
    if (direction_ > 0) {
      cmd = {out_.v_s, out_.g_s * out_.v_s};
    } else if (params_.assist) {
      // Virtual tractor: the driver faces backwards, so + g_s (left) is + yaw while v < 0.
      // Slip compensation: the set-point's gain brings the last trailer's curvature to g_s.
      const Twist2D last{-out_.v_s, gain_ * out_.g_s * out_.v_s};
      cmd = propagator_.propagate(last, used_.data(), deliveredEstimate());
    } else {
      // Unaided: the wheel steers the tractor as in a car reversing (+ g_s = + w / v).
      cmd = {-out_.v_s, -out_.g_s * out_.v_s};
    }
    if (!std::isfinite(cmd.v) || !std::isfinite(cmd.w)) {
      reason = StopReason::kNonFiniteInput;
      detail = "propagated command is not finite";
      latched_ = true;
      cmd = {0.0, 0.0};
    }
    out_.saturation = saturationFactor(cmd);
    out_.cmd = {cmd.v * out_.saturation, cmd.w * out_.saturation};
  }
  if (reason == StopReason::kOk && direction_ == 0) {
    reason = StopReason::kNoDirection;
    detail = "select forward or reverse";
  }
  motors_.step(out_.cmd, params_.control_period);

  const bool zero = out_.cmd.v == 0.0 && out_.cmd.w == 0.0;
  if (!zero) {
    zero_since_ = -1.0;
  } else if (zero_since_ < 0) {
    zero_since_ = now;
  }
  out_.stopped = reason != StopReason::kOk;
  out_.reason = reason;
  if (out_.detail != detail) out_.detail = detail;
  return out_;
}

}  // namespace adas_haptics
