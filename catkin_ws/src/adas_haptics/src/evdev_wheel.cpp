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
    } else if (k == "stop_ramp_deg") {
      m.stop_ramp = num(0.1, 5, "deg") * M_PI / 180.0;
    } else if (k == "stop_damping") {
      m.stop_damping = num(0, 1, "N m s/rad");
    } else if (k == "exit_gain") {
      m.exit_gain = num(0, 1, "(fraction of full)");
    } else if (k == "exit_autocenter") {
      m.exit_autocenter = num(0, 1, "(fraction of full)");
    } else if (k == "reconnect_period") {
      m.reconnect_period = num(0.05, 10, "s");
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
constexpr double kDeg = M_PI / 180.0;
bool testBit(const unsigned char* bits, int n) { return bits[n / 8] & (1u << (n % 8)); }
std::int16_t level(double x) {  // [-1, 1] -> s16
  return static_cast<std::int16_t>(std::lround(std::clamp(x, -1.0, 1.0) * 0x7fff));
}
std::uint16_t fraction16(double x) {  // [0, 1] -> u16
  return static_cast<std::uint16_t>(std::lround(std::clamp(x, 0.0, 1.0) * 0xffff));
}
std::string errText(int err) { return std::strerror(err); }
std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}
std::string deg(double rad) { return num(rad / kDeg); }
}  // namespace

EvdevWheel::EvdevWheel(EvdevIo& io, const EvdevMapping& m, const WheelFeel& feel)
    : io_(io), map_(m), feel_(feel), lower_(-feel.limit), upper_(feel.limit) {
  validate(feel_);
  pending_.keys.reserve(16);
}

EvdevWheel::~EvdevWheel() { close(); }

void EvdevWheel::readAbs(int code, input_absinfo* info) {
  if (io_.ioctl(fd_, EVIOCGABS(code), info) < 0) {
    const int err = errno;
    throw DeviceError(map_.device + ": EVIOCGABS(" + std::to_string(code) +
                          ") failed: " + errText(err) + " (wrong axis in the mapping?)",
                      err);
  }
  if (info->maximum <= info->minimum)
    throw DeviceError(map_.device + ": axis " + std::to_string(code) + " has an empty range");
}

void EvdevWheel::upload(ff_effect& e) {
  if (io_.ioctl(fd_, EVIOCSFF, &e) < 0) {
    const int err = errno;
    throw DeviceError(map_.device + ": EVIOCSFF (upload effect type " + std::to_string(e.type) +
                          ") failed: " + errText(err),
                      err);
  }
}

void EvdevWheel::play(int id) {
  input_event ev{};
  ev.type = EV_FF;
  ev.code = static_cast<std::uint16_t>(id);
  ev.value = 1;
  if (io_.write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) {
    const int err = errno;
    throw DeviceError(
        map_.device + ": cannot start effect " + std::to_string(id) + ": " + errText(err), err);
  }
}

// FF_GAIN and FF_AUTOCENTER are written as EV_FF events with a value in 0..0xffff.
void EvdevWheel::writeFf(int code, double fraction) {
  input_event ev{};
  ev.type = EV_FF;
  ev.code = static_cast<std::uint16_t>(code);
  ev.value = fraction16(fraction);
  if (io_.write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev)) {
    const int err = errno;
    throw DeviceError(
        map_.device + ": cannot set " +
            (code == FF_GAIN ? std::string("FF_GAIN") : std::string("FF_AUTOCENTER")) + ": " +
            errText(err),
        err);
  }
}

void EvdevWheel::open() {
  if (fd_ >= 0) return;
  gone_ = false;
  const int fd = io_.open(map_.device, O_RDWR | O_NONBLOCK);
  if (fd < 0) {
    const int err = errno;
    throw DeviceError(map_.device + ": cannot open: " + errText(err) +
                          " (is the wheel plugged in, and is the user in group 'input'?)",
                      err);
  }
  fd_ = fd;
  try {
    readAbs(map_.steering_axis, &steer_);
    range_ =
        std::max(std::abs(steeringAngle(steer_.minimum)), std::abs(steeringAngle(steer_.maximum)));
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
    if (mode_ != FfMode::kNone) {
      // The device's own centring spring would add to the rendered feel, and the torque scale
      // (max_torque at level 0x7fff) holds at full gain only.
      if (testBit(ff, FF_AUTOCENTER)) {
        autocenter_set_ = true;
        writeFf(FF_AUTOCENTER, 0.0);
      }
      if (testBit(ff, FF_GAIN)) {
        gain_set_ = true;
        writeFf(FF_GAIN, 1.0);
      }
    }
    force_uploads_ = 0;
    sent_step_ = 0;
    if (mode_ == FfMode::kCondition) {
      uploadConditions();
      play(spring_id_);
      play(damper_id_);
      play(stop_id_);
    }
    if (mode_ == FfMode::kConstant || (mode_ == FfMode::kCondition && constant)) {
      ff_effect e{};
      e.type = FF_CONSTANT;
      e.id = -1;
      e.direction = 0x4000;  // along the wheel's axis (ff-memless: x = sin(direction) level)
      e.u.constant.level = 0;
      upload(e);
      constant_id_ = e.id;
      ++force_uploads_;
      play(constant_id_);
    }
    // Start from the device's present state: the axes where they are, a button already held is
    // not a press, and the lever neutral until the driver selects a direction.
    toggled_lever_ = 0;
    forward_down_ = reverse_down_ = false;
    pending_ = Pending{};
    dropping_ = false;
    resync(false);
  } catch (const DeviceError& e) {
    gone_ = e.error() == ENODEV;
    close();
    throw;
  }
  reading_ = WheelReading{};
  last_frame_time_ = -1.0;
  torque_ = 0.0;
  derive(0.0, false);
}

void EvdevWheel::close() {
  if (fd_ < 0) return;
  if (!gone_) {  // an unplugged device has dropped its effects and state already
    for (int id : {spring_id_, damper_id_, stop_id_, constant_id_})
      if (id >= 0) io_.ioctl(fd_, EVIOCRMFF, reinterpret_cast<void*>(static_cast<long>(id)));
    try {
      if (autocenter_set_) writeFf(FF_AUTOCENTER, map_.exit_autocenter);
      if (gain_set_) writeFf(FF_GAIN, map_.exit_gain);
    } catch (const DeviceError&) {
      // best effort: the device may be failing; the kernel erases the effects with the file
    }
  }
  spring_id_ = damper_id_ = stop_id_ = constant_id_ = -1;
  gain_set_ = autocenter_set_ = false;
  io_.close(fd_);
  fd_ = -1;
}

EvdevWheel::Status EvdevWheel::service(double now) {
  Status s;
  if (fd_ < 0) {
    if (now < next_open_) return s;
    try {
      open();
    } catch (const std::exception& e) {
      next_open_ = now + map_.reconnect_period;
      s.event = Event::kOpenFailed;
      s.message = e.what();
      return s;
    }
    s.event = Event::kOpened;
    s.message = map_.device + " open: force mode " + toString(mode_) + ", travel +-" + deg(range_) +
                " deg, bound [" + deg(lower_) + ", " + deg(upper_) + "] deg";
    if (lost_at_ >= 0) s.message += ", back " + num(now - lost_at_) + " s after the loss";
    lost_at_ = -1.0;
  }
  try {
    poll(now);
    updateForce();
  } catch (const std::exception& e) {
    const auto* d = dynamic_cast<const DeviceError*>(&e);
    gone_ = d && d->error() == ENODEV;
    close();
    lost_at_ = now;
    next_open_ = now + map_.reconnect_period;
    s.event = Event::kLost;
    s.message = e.what();
  }
  return s;
}

void EvdevWheel::uploadCondition(int type, int* id, std::int16_t coeff, std::uint16_t deadband,
                                 std::int16_t center, std::array<int, 3>* sent) {
  const std::array<int, 3> want{coeff, deadband, center};
  if (*id >= 0 && *sent == want) return;  // unchanged: nothing to send
  ff_effect e{};
  e.type = static_cast<std::uint16_t>(type);
  e.id = static_cast<std::int16_t>(*id);
  e.direction = 0x4000;
  auto& c = e.u.condition[0];  // [1] (a second axis) stays all zero: no force
  c.right_coeff = c.left_coeff = coeff;
  c.right_saturation = c.left_saturation = 0xffff;
  c.deadband = deadband;
  c.center = center;
  upload(e);
  *id = e.id;
  *sent = want;
}

void EvdevWheel::uploadConditions() {
  // A coefficient of 0x7fff is the full force after half the axis travel (range_).
  const double full = map_.max_torque / range_;  // [N m/rad]
  uploadCondition(FF_SPRING, &spring_id_, level(feel_.stiffness / full), 0, 0, &spring_sent_);
  // The damper's velocity scale is the device's own (no driver documents it): b is scaled like k,
  // per rad/s, which is a guess to be checked on the device.
  uploadCondition(FF_DAMPER, &damper_id_, level(feel_.damping / full), 0, 0, &damper_sent_);
  uploadStop();
}

void EvdevWheel::uploadStop() {
  // Dead zone [lower, upper]: its middle as `center` (the axis grows with steering_sign), its half
  // width as `deadband`, both over the half travel.
  const double middle = 0.5 * (lower_ + upper_), half = 0.5 * (upper_ - lower_);
  const auto center = level(map_.steering_sign * middle / range_);
  const auto band = fraction16(half / range_);
  uploadCondition(FF_SPRING, &stop_id_, 0x7fff, band, center, &stop_sent_);
}

void EvdevWheel::setFeel(const WheelFeel& feel) {
  validate(feel);
  feel_ = feel;
  if (fd_ >= 0 && mode_ == FfMode::kCondition) {
    const double full = map_.max_torque / range_;
    uploadCondition(FF_SPRING, &spring_id_, level(feel_.stiffness / full), 0, 0, &spring_sent_);
    uploadCondition(FF_DAMPER, &damper_id_, level(feel_.damping / full), 0, 0, &damper_sent_);
  }
  setLimits(-feel.limit, feel.limit);
}

void EvdevWheel::setLimits(double lower, double upper) {
  if (!(std::isfinite(lower) && std::isfinite(upper) && lower < upper && lower >= -M_PI &&
        upper <= M_PI))
    throw ConfigError(map_.device + ": wheel bound [" + deg(lower) + ", " + deg(upper) +
                      "] deg is not an interval lower < upper within [-180, 180] deg");
  lower_ = lower;
  upper_ = upper;
  if (fd_ >= 0 && mode_ == FfMode::kCondition) uploadStop();  // ids kept: updated in place
}

double EvdevWheel::steeringAngle(int raw) const {
  const double centre = 0.5 * (steer_.minimum + steer_.maximum);
  const double span = static_cast<double>(steer_.maximum - steer_.minimum);
  return map_.steering_sign * (raw - centre) / span * map_.steering_range;
}

void EvdevWheel::pressed(int code, bool down, bool edges) {
  if (code < 0 || map_.lever_axis >= 0) return;
  const bool fwd = code == map_.forward_button;
  bool& state = fwd ? forward_down_ : reverse_down_;
  if (down && !state && edges) {
    const int dir = fwd ? 1 : -1;
    toggled_lever_ = toggled_lever_ == dir ? 0 : dir;  // a press selects, a second one clears
  }
  state = down;
}

void EvdevWheel::resync(bool edges) {
  input_absinfo a{};
  readAbs(map_.steering_axis, &a);
  steer_raw_ = a.value;
  if (map_.pedal_axis >= 0) {
    readAbs(map_.pedal_axis, &a);
    pedal_raw_ = a.value;
  } else {
    pedal_raw_ = map_.pedal_released;
  }
  if (map_.lever_axis >= 0) {
    readAbs(map_.lever_axis, &a);
    lever_raw_ = a.value;
  }
  if (map_.forward_button >= 0 || map_.reverse_button >= 0) {
    unsigned char keys[KEY_MAX / 8 + 1] = {};
    if (io_.ioctl(fd_, EVIOCGKEY(sizeof keys), keys) < 0) {
      const int err = errno;
      throw DeviceError(map_.device + ": EVIOCGKEY failed: " + errText(err), err);
    }
    // A button held now but released as far as we know counts as a press (its event was lost);
    // a press and release both lost cannot be seen.
    if (map_.forward_button >= 0)
      pressed(map_.forward_button, testBit(keys, map_.forward_button), edges);
    if (map_.reverse_button >= 0)
      pressed(map_.reverse_button, testBit(keys, map_.reverse_button), edges);
  }
  // The angle may have jumped over the lost events: no rate from it.
  reading_.rate = 0.0;
  last_frame_time_ = -1.0;
}

void EvdevWheel::handle(const input_event& e) {
  if (e.type == EV_SYN) {
    if (e.code == SYN_DROPPED) {
      // The kernel dropped events from this client's queue: what follows up to the next
      // SYN_REPORT is the tail of a frame whose start is lost.
      dropping_ = true;
      pending_.steer = pending_.pedal = pending_.lever = false;
      pending_.keys.clear();
    } else if (e.code == SYN_REPORT) {
      if (dropping_) {
        dropping_ = false;
        resync(true);
        ++resyncs_;
      } else {
        commitFrame();
      }
      frame_applied_ = true;
    }
    return;
  }
  if (dropping_) return;
  if (e.type == EV_ABS) {
    if (e.code == map_.steering_axis) {
      pending_.steer = true;
      pending_.steer_v = e.value;
    } else if (e.code == map_.pedal_axis) {
      pending_.pedal = true;
      pending_.pedal_v = e.value;
    } else if (e.code == map_.lever_axis) {
      pending_.lever = true;
      pending_.lever_v = e.value;
    }
  } else if (e.type == EV_KEY && e.value != 2) {  // 2: autorepeat
    if (e.code == map_.forward_button || e.code == map_.reverse_button)
      pending_.keys.emplace_back(e.code, e.value);
  }
}

void EvdevWheel::commitFrame() {
  if (pending_.steer) steer_raw_ = pending_.steer_v;
  if (pending_.pedal) pedal_raw_ = pending_.pedal_v;
  if (pending_.lever) lever_raw_ = pending_.lever_v;
  for (const auto& k : pending_.keys) pressed(k.first, k.second != 0, true);
  pending_.steer = pending_.pedal = pending_.lever = false;
  pending_.keys.clear();
}

void EvdevWheel::derive(double now, bool frames) {
  double angle = steeringAngle(steer_raw_);
  if (map_.pedal_axis >= 0) {
    const double p = static_cast<double>(pedal_raw_ - map_.pedal_released) /
                     (map_.pedal_pressed - map_.pedal_released);
    reading_.pedal = std::clamp(p, 0.0, 1.0);  // the device's own range, not the driver's
  } else {
    reading_.pedal = 0.0;
  }
  if (map_.lever_axis >= 0) {
    const double c = 0.5 * (lever_.minimum + lever_.maximum);
    const double x = (lever_raw_ - c) / (0.5 * (lever_.maximum - lever_.minimum));
    reading_.lever = x > map_.lever_threshold ? 1 : x < -map_.lever_threshold ? -1 : 0;
  } else {
    reading_.lever = toggled_lever_;
  }
  // The bound: rendered by the device in force modes (the reading goes on past it), held here
  // for a plain gamepad.
  reading_.at_limit = angle >= upper_ - 1e-9 || angle <= lower_ + 1e-9;
  if (mode_ == FfMode::kNone) angle = std::clamp(angle, lower_, upper_);
  // evdev reports changes only: without a frame for a while the wheel stands still.
  constexpr double kStill = 0.02;  // [s]
  if (frames) {
    if (last_frame_time_ >= 0 && now > last_frame_time_) {
      const double r = (angle - last_frame_angle_) / (now - last_frame_time_);
      reading_.rate += 0.3 * (r - reading_.rate);  // light low-pass on the differentiated encoder
    }
    last_frame_time_ = now;
    last_frame_angle_ = angle;
  } else if (last_frame_time_ >= 0 && now - last_frame_time_ > kStill) {
    reading_.rate = 0.0;
    last_frame_time_ = now;
    last_frame_angle_ = angle;
  }
  reading_.angle = angle;
}

void EvdevWheel::poll(double now) {
  if (fd_ < 0) throw DeviceError(map_.device + ": poll on a closed device", EBADF);
  input_event ev[64];
  frame_applied_ = false;
  for (;;) {
    const ssize_t n = io_.read(fd_, ev, sizeof ev);
    if (n < 0) {
      const int err = errno;
      if (err == EAGAIN || err == EWOULDBLOCK) break;
      if (err == EINTR) continue;
      throw DeviceError(
          map_.device + ": read failed: " + errText(err) + (err == ENODEV ? " (unplugged)" : ""),
          err);
    }
    if (n == 0) break;
    const std::size_t count = static_cast<std::size_t>(n) / sizeof(input_event);
    for (std::size_t i = 0; i < count; ++i) handle(ev[i]);
    if (static_cast<std::size_t>(n) < sizeof ev) break;
  }
  derive(now, frame_applied_);
}

double EvdevWheel::stopTorque(double angle, double rate) const {
  double over = 0.0;
  if (angle > upper_)
    over = angle - upper_;
  else if (angle < lower_)
    over = angle - lower_;
  if (over == 0.0) return 0.0;
  const double f = std::min(1.0, std::abs(over) / map_.stop_ramp);
  return -std::copysign(f * map_.max_torque, over) - map_.stop_damping * rate;
}

void EvdevWheel::updateForce() {
  if (fd_ < 0 || constant_id_ < 0) return;  // no FF_CONSTANT in use (none, or condition only)
  const double th = reading_.angle, rate = reading_.rate;
  const double stop = stopTorque(th, rate);
  double tau = stop;
  if (mode_ == FfMode::kConstant) tau += -feel_.stiffness * th - feel_.damping * rate;
  torque_ = std::clamp(tau, -map_.max_torque, map_.max_torque);
  reading_.stop_torque = std::clamp(stop, -map_.max_torque, map_.max_torque);
  // FF direction 0x4000 pushes towards +x of the device axis; the angle sign is the mapping's.
  const std::int16_t lv = level(map_.steering_sign * torque_ / map_.max_torque);
  const int step = static_cast<int>(std::floor(lv / 256.0));
  if (step == sent_step_) return;  // below the resolution ff-memless passes on: nothing to send
  ff_effect e{};
  e.type = FF_CONSTANT;
  e.id = static_cast<std::int16_t>(constant_id_);
  e.direction = 0x4000;
  e.u.constant.level = lv;
  upload(e);
  sent_step_ = step;
  ++force_uploads_;
}

}  // namespace adas_haptics
