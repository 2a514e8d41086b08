#include "adas_haptics/evdev_wheel.h"

#include <auriga_trailers/vehicle_config.h>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace adas_haptics {

using auriga_trailers::ConfigError;

// ------------------------------------------------------------------------------------------------
// Linux syscalls
// ------------------------------------------------------------------------------------------------
int LinuxEvdevIo::open(const std::string& path, int flags) { return ::open(path.c_str(), flags); }
int LinuxEvdevIo::close(int fd) { return ::close(fd); }
int LinuxEvdevIo::ioctl(int fd, unsigned long request, void* arg) {
  return ::ioctl(fd, request, arg);
}
ssize_t LinuxEvdevIo::read(int fd, void* buf, size_t n) { return ::read(fd, buf, n); }
ssize_t LinuxEvdevIo::write(int fd, const void* buf, size_t n) { return ::write(fd, buf, n); }

const char* toString(FfMode m) {
  switch (m) {
    case FfMode::kAuto:
      return "auto";
    case FfMode::kCondition:
      return "condition";
    case FfMode::kConstant:
      return "constant";
    case FfMode::kNone:
      return "none";
  }
  return "?";
}

// ------------------------------------------------------------------------------------------------
// Mapping file
// ------------------------------------------------------------------------------------------------
namespace {

const std::map<std::string, int>& codeNames() {
  static const std::map<std::string, int> names = {{"ABS_X", ABS_X},
                                                   {"ABS_Y", ABS_Y},
                                                   {"ABS_Z", ABS_Z},
                                                   {"ABS_RX", ABS_RX},
                                                   {"ABS_RY", ABS_RY},
                                                   {"ABS_RZ", ABS_RZ},
                                                   {"ABS_THROTTLE", ABS_THROTTLE},
                                                   {"ABS_RUDDER", ABS_RUDDER},
                                                   {"ABS_WHEEL", ABS_WHEEL},
                                                   {"ABS_GAS", ABS_GAS},
                                                   {"ABS_BRAKE", ABS_BRAKE},
                                                   {"ABS_HAT0X", ABS_HAT0X},
                                                   {"ABS_HAT0Y", ABS_HAT0Y},
                                                   {"BTN_TRIGGER", BTN_TRIGGER},
                                                   {"BTN_THUMB", BTN_THUMB},
                                                   {"BTN_THUMB2", BTN_THUMB2},
                                                   {"BTN_TOP", BTN_TOP},
                                                   {"BTN_TOP2", BTN_TOP2},
                                                   {"BTN_PINKIE", BTN_PINKIE},
                                                   {"BTN_BASE", BTN_BASE},
                                                   {"BTN_BASE2", BTN_BASE2},
                                                   {"BTN_BASE3", BTN_BASE3},
                                                   {"BTN_BASE4", BTN_BASE4},
                                                   {"BTN_BASE5", BTN_BASE5},
                                                   {"BTN_BASE6", BTN_BASE6},
                                                   {"BTN_SOUTH", BTN_SOUTH},
                                                   {"BTN_EAST", BTN_EAST},
                                                   {"BTN_NORTH", BTN_NORTH},
                                                   {"BTN_WEST", BTN_WEST},
                                                   {"BTN_TL", BTN_TL},
                                                   {"BTN_TR", BTN_TR},
                                                   {"BTN_TL2", BTN_TL2},
                                                   {"BTN_TR2", BTN_TR2},
                                                   {"BTN_SELECT", BTN_SELECT},
                                                   {"BTN_START", BTN_START},
                                                   {"none", -1}};
  return names;
}

/// A scalar as text; a list or a mapping is refused with ConfigError naming `key`.
std::string scalarText(const YAML::Node& n, const std::string& key, const std::string& src) {
  if (n.IsSequence() || n.IsMap())
    throw ConfigError(src + ": '" + key + "' must be a single value, not a list or a mapping");
  return n.as<std::string>();
}

int parseCode(const YAML::Node& n, const std::string& key, const std::string& src) {
  const std::string s = scalarText(n, key, src);
  const auto it = codeNames().find(s);
  if (it != codeNames().end()) return it->second;
  try {
    std::size_t used = 0;
    const int v = std::stoi(s, &used, 0);
    if (used == s.size() && v >= -1 && v < KEY_MAX) return v;
  } catch (const std::exception&) {
  }
  throw ConfigError(src + ": '" + key + "' = '" + s +
                    "' is not an evdev code (ABS_X, BTN_BASE, ... or a number)");
}

}  // namespace

EvdevMapping parseEvdevMapping(const std::string& text, const std::string& src) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(src + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(src + ": expected a mapping");
  EvdevMapping m;
  for (const auto& kv : root) {
    const std::string k = scalarText(kv.first, "(a key)", src);
    const YAML::Node& v = kv.second;
    auto num = [&](double lo, double hi, const char* unit) {
      double x;
      try {
        x = v.as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError(src + ": '" + k + "' is not a number");
      }
      if (!(x >= lo && x <= hi)) {
        std::ostringstream s;
        s << src << ": '" << k << "' = " << x << " is out of range: [" << lo << ", " << hi << "] "
          << unit;
        throw ConfigError(s.str());
      }
      return x;
    };
    auto integer = [&](double lo, double hi, const char* unit) {
      const double x = num(lo, hi, unit);
      if (x != std::floor(x)) throw ConfigError(src + ": '" + k + "' must be an integer");
      return static_cast<int>(x);
    };
    if (k == "device") {
      m.device = scalarText(v, k, src);
    } else if (k == "steering_axis") {
      m.steering_axis = parseCode(v, k, src);
    } else if (k == "steering_range_deg") {
      m.steering_range = num(10, 3600, "deg") * M_PI / 180.0;
    } else if (k == "steering_sign") {
      m.steering_sign = integer(-1, 1, "(+1 or -1)");
      if (m.steering_sign == 0) throw ConfigError(src + ": 'steering_sign' must be +1 or -1");
    } else if (k == "pedal_axis") {
      m.pedal_axis = parseCode(v, k, src);
    } else if (k == "pedal_released") {
      m.pedal_released = integer(-65536, 65536, "raw");
    } else if (k == "pedal_pressed") {
      m.pedal_pressed = integer(-65536, 65536, "raw");
    } else if (k == "forward_button") {
      m.forward_button = parseCode(v, k, src);
    } else if (k == "reverse_button") {
      m.reverse_button = parseCode(v, k, src);
    } else if (k == "lever_axis") {
      m.lever_axis = parseCode(v, k, src);
    } else if (k == "lever_threshold") {
      m.lever_threshold = num(0.05, 0.95, "of the half-range");
    } else if (k == "ff_mode") {
      const std::string s = scalarText(v, k, src);
      if (s == "auto")
        m.ff_mode = FfMode::kAuto;
      else if (s == "condition")
        m.ff_mode = FfMode::kCondition;
      else if (s == "constant")
        m.ff_mode = FfMode::kConstant;
      else if (s == "none")
        m.ff_mode = FfMode::kNone;
      else
        throw ConfigError(src + ": 'ff_mode' = '" + s +
                          "' is not one of auto, condition, constant, none");
    } else if (k == "max_torque") {
      m.max_torque = num(0.01, 50, "N m");
    } else if (k == "update_rate") {
      m.update_rate = num(500, 10000, "Hz");
    } else if (k == "stop_stiffness") {
      m.stop_stiffness = num(0.1, 1000, "N m/rad");
    } else {
      throw ConfigError(src + ": '" + k + "' is not a known key of a device mapping");
    }
  }
  if (m.pedal_released == m.pedal_pressed)
    throw ConfigError(src + ": 'pedal_released' and 'pedal_pressed' must differ");
  if (m.steering_axis < 0) throw ConfigError(src + ": 'steering_axis' is required");
  // The device path has no sensible default: without it another wheel's path would be opened.
  bool has_device = false;
  for (const auto& kv : root) has_device |= kv.first.IsScalar() && kv.first.Scalar() == "device";
  if (!has_device) throw ConfigError(src + ": 'device' is required (the /dev/input path)");
  return m;
}

EvdevMapping loadEvdevMapping(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open device mapping");
  std::stringstream s;
  s << in.rdbuf();
  return parseEvdevMapping(s.str(), path);
}

// ------------------------------------------------------------------------------------------------
// Device
// ------------------------------------------------------------------------------------------------
namespace {
bool testBit(const unsigned char* bits, int n) { return bits[n / 8] & (1u << (n % 8)); }
std::int16_t level(double x) {  // [-1, 1] -> s16
  return static_cast<std::int16_t>(std::lround(std::clamp(x, -1.0, 1.0) * 0x7fff));
}
}  // namespace

EvdevWheel::EvdevWheel(EvdevIo& io, const EvdevMapping& m, const WheelFeel& feel)
    : io_(io), map_(m), feel_(feel) {
  validate(feel_);
}

EvdevWheel::~EvdevWheel() { close(); }

void EvdevWheel::readAbs(int code, input_absinfo* info) {
  if (io_.ioctl(fd_, EVIOCGABS(code), info) < 0)
    throw DeviceError(map_.device + ": EVIOCGABS(" + std::to_string(code) +
                      ") failed: " + std::strerror(errno) + " (wrong axis in the mapping?)");
  if (info->maximum <= info->minimum)
    throw DeviceError(map_.device + ": axis " + std::to_string(code) + " has an empty range");
}

void EvdevWheel::upload(ff_effect& e) {
  if (io_.ioctl(fd_, EVIOCSFF, &e) < 0)
    throw DeviceError(map_.device + ": EVIOCSFF (upload effect type " + std::to_string(e.type) +
                      ") failed: " + std::strerror(errno));
}

void EvdevWheel::play(int id) {
  input_event ev{};
  ev.type = EV_FF;
  ev.code = static_cast<std::uint16_t>(id);
  ev.value = 1;
  if (io_.write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev))
    throw DeviceError(map_.device + ": cannot start effect " + std::to_string(id) + ": " +
                      std::strerror(errno));
}

void EvdevWheel::open() {
  fd_ = io_.open(map_.device, O_RDWR | O_NONBLOCK);
  if (fd_ < 0)
    throw DeviceError(map_.device + ": cannot open: " + std::strerror(errno) +
                      " (is the wheel plugged in, and is the user in group 'input'?)");
  readAbs(map_.steering_axis, &steer_);
  if (map_.pedal_axis >= 0) readAbs(map_.pedal_axis, &pedal_);
  if (map_.lever_axis >= 0) readAbs(map_.lever_axis, &lever_);

  unsigned char ff[(FF_MAX + 8) / 8] = {};
  const bool has_ff = io_.ioctl(fd_, EVIOCGBIT(EV_FF, sizeof ff), ff) >= 0;
  const bool spring = has_ff && testBit(ff, FF_SPRING) && testBit(ff, FF_DAMPER);
  const bool constant = has_ff && testBit(ff, FF_CONSTANT);
  switch (map_.ff_mode) {
    case FfMode::kAuto:
      mode_ = spring ? FfMode::kCondition : constant ? FfMode::kConstant : FfMode::kNone;
      break;
    case FfMode::kCondition:
      if (!spring)
        throw DeviceError(map_.device +
                          ": ff_mode 'condition' but the device lacks FF_SPRING/FF_DAMPER");
      mode_ = FfMode::kCondition;
      break;
    case FfMode::kConstant:
      if (!constant)
        throw DeviceError(map_.device + ": ff_mode 'constant' but the device lacks FF_CONSTANT");
      mode_ = FfMode::kConstant;
      break;
    case FfMode::kNone:
      mode_ = FfMode::kNone;
      break;
  }
  if (mode_ == FfMode::kCondition) {
    uploadConditions();
    play(spring_id_);
    play(damper_id_);
    play(stop_id_);
  } else if (mode_ == FfMode::kConstant) {
    ff_effect e{};
    e.type = FF_CONSTANT;
    e.id = -1;
    e.direction = 0x4000;  // along the wheel's axis
    e.u.constant.level = 0;
    upload(e);
    constant_id_ = e.id;
    play(constant_id_);
  }
}

void EvdevWheel::close() {
  if (fd_ < 0) return;
  for (int* id : {&spring_id_, &damper_id_, &stop_id_, &constant_id_}) {
    if (*id >= 0) io_.ioctl(fd_, EVIOCRMFF, reinterpret_cast<void*>(static_cast<long>(*id)));
    *id = -1;
  }
  io_.close(fd_);
  fd_ = -1;
}

void EvdevWheel::uploadConditions() {
  // Condition coefficients are relative to the device's full force over the axis half-range.
  const double half_range = 0.5 * map_.steering_range;  // [rad]
  const double full = map_.max_torque / half_range;     // [N m/rad] at coeff 0x7fff
  auto condition = [&](int type, int* id, double coeff, double deadband_rad, double saturation) {
    ff_effect e{};
    e.type = static_cast<std::uint16_t>(type);
    e.id = static_cast<std::int16_t>(*id);
    e.direction = 0x4000;
    auto& c = e.u.condition[0];
    c.right_coeff = c.left_coeff = level(coeff);
    c.right_saturation = c.left_saturation =
        static_cast<std::uint16_t>(std::lround(std::clamp(saturation, 0.0, 1.0) * 0xffff));
    c.deadband = static_cast<std::uint16_t>(
        std::lround(std::clamp(deadband_rad / half_range, 0.0, 1.0) * 0xffff));
    c.center = 0;
    upload(e);
    *id = e.id;
  };
  condition(FF_SPRING, &spring_id_, feel_.stiffness / full, 0.0, 1.0);
  // Damper coefficients act on the axis speed; scale b like k, per rad/s.
  condition(FF_DAMPER, &damper_id_, feel_.damping / full, 0.0, 1.0);
  // End stop: full stiffness, active only outside +-theta_m (deadband covers both sides).
  condition(FF_SPRING, &stop_id_, 1.0, 2.0 * feel_.limit, 1.0);
}

void EvdevWheel::setFeel(const WheelFeel& feel) {
  validate(feel);
  feel_ = feel;
  if (fd_ >= 0 && mode_ == FfMode::kCondition) uploadConditions();  // ids kept: updates in place
}

double EvdevWheel::steeringAngle(int raw) const {
  const double centre = 0.5 * (steer_.minimum + steer_.maximum);
  const double span = static_cast<double>(steer_.maximum - steer_.minimum);
  return map_.steering_sign * (raw - centre) / span * map_.steering_range;
}

void EvdevWheel::poll(double now) {
  if (fd_ < 0) throw DeviceError(map_.device + ": poll on a closed device");
  input_event ev[64];
  for (;;) {
    const ssize_t n = io_.read(fd_, ev, sizeof ev);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      throw DeviceError(map_.device + ": read failed: " + std::strerror(errno) + " (unplugged?)");
    }
    if (n == 0) break;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n) / sizeof(input_event); ++i) {
      const input_event& e = ev[i];
      if (e.type == EV_ABS) {
        if (e.code == map_.steering_axis) {
          raw_angle_ = steeringAngle(e.value);
        } else if (e.code == map_.pedal_axis) {
          const double p = static_cast<double>(e.value - map_.pedal_released) /
                           (map_.pedal_pressed - map_.pedal_released);
          reading_.pedal = std::clamp(p, 0.0, 1.0);  // the device's own range, not the driver's
        } else if (e.code == map_.lever_axis) {
          const double c = 0.5 * (lever_.minimum + lever_.maximum);
          const double x = (e.value - c) / (0.5 * (lever_.maximum - lever_.minimum));
          reading_.lever = x > map_.lever_threshold ? 1 : x < -map_.lever_threshold ? -1 : 0;
        }
      } else if (e.type == EV_KEY && e.value == 1) {
        if (e.code == map_.forward_button) reading_.lever = reading_.lever == 1 ? 0 : 1;
        if (e.code == map_.reverse_button) reading_.lever = reading_.lever == -1 ? 0 : -1;
      }
    }
    if (static_cast<std::size_t>(n) < sizeof ev) break;
  }
  // The limit: rendered by the device in force modes, applied here for a plain gamepad.
  double angle = raw_angle_;
  reading_.at_limit = std::abs(angle) >= feel_.limit - 1e-9;
  if (mode_ == FfMode::kNone) angle = std::clamp(angle, -feel_.limit, feel_.limit);
  if (last_time_ >= 0 && now > last_time_) {
    const double r = (angle - last_angle_) / (now - last_time_);
    reading_.rate += 0.3 * (r - reading_.rate);  // light low-pass on the differentiated encoder
  }
  last_time_ = now;
  last_angle_ = angle;
  reading_.angle = angle;
}

void EvdevWheel::updateForce() {
  if (fd_ < 0 || mode_ != FfMode::kConstant) return;
  const double th = reading_.angle, rate = reading_.rate;
  double tau = -feel_.stiffness * th - feel_.damping * rate;
  const double over = std::abs(th) - feel_.limit;
  if (over > 0)
    tau -= std::copysign(map_.stop_stiffness * over, th) + 0.05 * map_.stop_stiffness * rate;
  torque_ = std::clamp(tau, -map_.max_torque, map_.max_torque);
  ff_effect e{};
  e.type = FF_CONSTANT;
  e.id = static_cast<std::int16_t>(constant_id_);
  e.direction = 0x4000;
  // FF direction 0x4000 pushes towards +x of the device axis; the angle sign is the mapping's.
  e.u.constant.level = level(map_.steering_sign * torque_ / map_.max_torque);
  upload(e);
}

}  // namespace adas_haptics
