// Keyboard driver (see keyboard_driver.h).
#include "adas_haptics/keyboard_driver.h"

#include <auriga_trailers/vehicle_config.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "param_check.h"

namespace adas_haptics {
namespace keyboard {

namespace {
constexpr double kDeg = M_PI / 180.0;
using auriga_trailers::ConfigError;

using detail::check;
using detail::num;
}  // namespace

const char* toString(Key k) {
  switch (k) {
    case Key::kLeft:
      return "left";
    case Key::kRight:
      return "right";
    case Key::kUp:
      return "up";
    case Key::kDown:
      return "down";
    case Key::kBrake:
      return "brake";
    case Key::kForward:
      return "forward";
    case Key::kReverse:
      return "reverse";
    case Key::kNeutral:
      return "neutral";
    case Key::kCentre:
      return "centre";
  }
  return "?";
}

std::vector<Key> KeyDecoder::feed(const char* data, std::size_t n) {
  std::vector<Key> keys;
  pending_.append(data, n);
  std::size_t i = 0;
  while (i < pending_.size()) {
    const char c = pending_[i];
    if (c == '\x1b') {
      if (i + 1 >= pending_.size()) break;  // wait for the rest of the sequence
      const char c1 = pending_[i + 1];
      if (c1 != '[' && c1 != 'O') {  // a lone ESC followed by something else
        ++i;
        continue;
      }
      if (i + 2 >= pending_.size()) break;
      const char c2 = pending_[i + 2];
      if (c2 == 'A')
        keys.push_back(Key::kUp);
      else if (c2 == 'B')
        keys.push_back(Key::kDown);
      else if (c2 == 'C')
        keys.push_back(Key::kRight);
      else if (c2 == 'D')
        keys.push_back(Key::kLeft);
      i += 3;
      continue;
    }
    switch (c) {
      case 'a':
      case 'A':
        keys.push_back(Key::kLeft);
        break;
      case 'd':
      case 'D':
        keys.push_back(Key::kRight);
        break;
      case 'w':
      case 'W':
        keys.push_back(Key::kUp);
        break;
      case 's':
      case 'S':
        keys.push_back(Key::kDown);
        break;
      case ' ':
        keys.push_back(Key::kBrake);
        break;
      case 'f':
      case 'F':
        keys.push_back(Key::kForward);
        break;
      case 'r':
      case 'R':
        keys.push_back(Key::kReverse);
        break;
      case 'n':
      case 'N':
        keys.push_back(Key::kNeutral);
        break;
      case 'c':
      case 'C':
        keys.push_back(Key::kCentre);
        break;
      default:
        break;
    }
    ++i;
  }
  pending_.erase(0, i);
  if (pending_.size() > 8) pending_.clear();  // garbage: never grows
  return keys;
}

void validate(const KeyboardParams& p, const std::string& src) {
  // The fields as in keyboard.yaml: 'keyboard.<key>'.
  check(std::isfinite(p.steer_step) && p.steer_step > 0 && p.steer_step <= 30 * kDeg, src,
        "keyboard.steer_step_deg", p.steer_step / kDeg, "(0, 30] deg");
  check(std::isfinite(p.release_delay) && p.release_delay > 0 && p.release_delay <= 2, src,
        "keyboard.release_delay", p.release_delay, "(0, 2] s");
  check(std::isfinite(p.return_time) && p.return_time > 0 && p.return_time <= 5, src,
        "keyboard.return_time", p.return_time, "(0, 5] s");
  check(std::isfinite(p.pedal_step) && p.pedal_step > 0 && p.pedal_step <= 1, src,
        "keyboard.pedal_step", p.pedal_step, "(0, 1]");
  check(std::isfinite(p.publish_rate) && p.publish_rate >= 10 && p.publish_rate <= 1000, src,
        "keyboard.publish_rate", p.publish_rate, "[10, 1000] Hz");
}

KeyboardParams parseKeyboardParams(const std::string& text, const std::string& src) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(src + ": " + e.what());
  }
  // Beside the section, nothing: a sibling (a misspelt second section) would be ignored.
  if (n.IsMap() && n["keyboard"])
    for (const auto& kv : n)
      if (!kv.first.IsScalar() || kv.first.Scalar() != "keyboard")
        throw ConfigError(src + ": '" + (kv.first.IsScalar() ? kv.first.Scalar() : "?") +
                          "' is not a known key (known here: keyboard)");
  if (n.IsMap() && n["keyboard"]) n = n["keyboard"];
  KeyboardParams p;
  if (n.IsNull()) return p;
  if (!n.IsMap()) throw ConfigError(src + ": 'keyboard' is not a mapping");
  for (const auto& kv : n) {
    if (kv.first.IsSequence() || kv.first.IsMap())
      throw ConfigError(src + ": 'keyboard' has a list or a mapping as a key, not a name");
    const std::string k = kv.first.as<std::string>();
    double v;
    try {
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(src + ": 'keyboard." + k + "' is not a number");
    }
    if (k == "steer_step_deg")
      p.steer_step = v * kDeg;
    else if (k == "release_delay")
      p.release_delay = v;
    else if (k == "return_time")
      p.return_time = v;
    else if (k == "pedal_step")
      p.pedal_step = v;
    else if (k == "publish_rate")
      p.publish_rate = v;
    else
      throw ConfigError(src + ": 'keyboard." + k +
                        "' is not a known key (steer_step_deg, release_delay, return_time, "
                        "pedal_step, publish_rate)");
  }
  validate(p, src);
  return p;
}

KeyboardParams loadKeyboardParams(const std::string& path) {
  return parseKeyboardParams(detail::readFile(path, "keyboard parameter"), path);
}

KeyboardDriver::KeyboardDriver(const KeyboardParams& params, double limit)
    : params_(params), limit_(1.0) {
  validate(params_);
  setLimit(limit);
}

void KeyboardDriver::setLimit(double limit) {
  if (!(std::isfinite(limit) && limit > 0 && limit <= M_PI))
    throw ConfigError("keyboard driver: wheel limit = " + num(limit) + " rad outside (0, pi]");
  limit_ = limit;
  setAngle(reading_.angle);
}

void KeyboardDriver::setAngle(double a) {
  reading_.at_limit = std::abs(a) >= limit_;
  reading_.angle = std::max(-limit_, std::min(limit_, a));  // the software end stop
}

void KeyboardDriver::press(Key k, double now) {
  update(now);
  switch (k) {
    case Key::kLeft:
      setAngle(reading_.angle + params_.steer_step);
      last_steer_ = now;
      break;
    case Key::kRight:
      setAngle(reading_.angle - params_.steer_step);
      last_steer_ = now;
      break;
    case Key::kUp:
      reading_.pedal = std::min(1.0, reading_.pedal + params_.pedal_step);
      break;
    case Key::kDown:
      reading_.pedal = std::max(0.0, reading_.pedal - params_.pedal_step);
      if (reading_.pedal < 1e-9) reading_.pedal = 0.0;
      break;
    case Key::kBrake:
      reading_.pedal = 0.0;
      break;
    case Key::kForward:
      reading_.lever = 1;
      break;
    case Key::kReverse:
      reading_.lever = -1;
      break;
    case Key::kNeutral:
      reading_.lever = 0;
      break;
    case Key::kCentre:
      setAngle(0.0);
      break;
  }
}

void KeyboardDriver::update(double now) {
  if (!std::isfinite(now)) return;
  if (last_update_ < 0) {
    last_update_ = now;
    last_angle_ = reading_.angle;
    return;
  }
  if (now < last_update_) return;  // time went back: ignore
  const double dt = now - last_update_;
  // Spring back once released, from the moment of release (not from the last update).
  const double released_at = last_steer_ + params_.release_delay;
  if (now > released_at) {
    const double t = now - std::max(released_at, last_update_);
    double a = reading_.angle * std::exp(-t / params_.return_time);
    if (std::abs(a) < 0.05 * kDeg) a = 0.0;
    setAngle(a);
  }
  if (dt > 0) reading_.rate = (reading_.angle - last_angle_) / dt;
  last_angle_ = reading_.angle;
  last_update_ = now;
}

RawTerminal::RawTerminal(const std::string& path) {
  if (path.empty()) {
    fd_ = STDIN_FILENO;
  } else {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (fd_ < 0) throw std::runtime_error("keyboard: open(" + path + "): " + std::strerror(errno));
    own_ = true;
  }
  const std::string name = path.empty() ? std::string("standard input") : path;
  if (!::isatty(fd_)) {
    if (own_) ::close(fd_);
    throw std::runtime_error("keyboard: " + name +
                             " is not a terminal (run it in a terminal, or pass tty:=$(tty))");
  }
  if (::tcgetattr(fd_, &saved_) != 0) {
    const std::string e = std::strerror(errno);
    if (own_) ::close(fd_);
    throw std::runtime_error("keyboard: tcgetattr(" + name + "): " + e);
  }
  termios raw = saved_;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);  // ISIG kept: Ctrl-C still works
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  if (::tcsetattr(fd_, TCSANOW, &raw) != 0) {
    const std::string e = std::strerror(errno);
    if (own_) ::close(fd_);
    throw std::runtime_error("keyboard: tcsetattr(" + name + "): " + e);
  }
}

RawTerminal::~RawTerminal() {
  ::tcsetattr(fd_, TCSANOW, &saved_);
  if (own_) ::close(fd_);
}

std::size_t RawTerminal::read(char* buf, std::size_t n, double timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, static_cast<int>(std::max(0.0, timeout) * 1000));
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw std::runtime_error(std::string("keyboard: poll: ") + std::strerror(errno));
  }
  if (r == 0) return 0;
  if (p.revents & (POLLERR | POLLHUP | POLLNVAL))
    throw std::runtime_error("keyboard: the terminal was closed");
  const ssize_t k = ::read(fd_, buf, n);
  if (k < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw std::runtime_error(std::string("keyboard: read: ") + std::strerror(errno));
  }
  return static_cast<std::size_t>(k);
}

void RawTerminal::write(const std::string& text) {
  const ssize_t r = ::write(fd_, text.data(), text.size());
  (void)r;
}

}  // namespace keyboard
}  // namespace adas_haptics
