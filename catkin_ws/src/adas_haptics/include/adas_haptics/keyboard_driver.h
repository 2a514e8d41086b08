// Keyboard driver for a machine without a wheel, ROS-free: a person drives from a terminal.
//
// Keys (case-insensitive; arrows as ANSI escape sequences ESC [ A..D or ESC O A..D):
//   Left / A, Right / D   steer: each key event (press or autorepeat) turns the wheel by
//                         steer_step; while no steering key has come for release_delay (longer
//                         than the keyboard's autorepeat delay), a simulated spring brings the
//                         wheel back to centre, first order with time constant return_time.
//   Up / W, Down / S      pedal +- pedal_step, within [0, 1] (the pedal's travel)
//   Space                 pedal to 0 (brake: the ADAS commands zero speed)
//   F, R, N               lever forward, reverse, neutral
//   C                     wheel to centre at once
// The wheel's bound theta_m (adas/wheel_limit) is applied in software as on a gamepad: the angle
// stays within +-theta_m and `at_limit` is raised there.
// Terminal input: RawTerminal puts a tty into non-canonical, no-echo mode (signals kept, so
// Ctrl-C still stops roslaunch) and restores it on destruction.
#pragma once

#include <termios.h>

#include <string>
#include <vector>

#include "adas_haptics/wheel_model.h"  // WheelReading

namespace adas_haptics {
namespace keyboard {

enum class Key { kLeft, kRight, kUp, kDown, kBrake, kForward, kReverse, kNeutral, kCentre };
const char* toString(Key k);

/// Turns raw terminal bytes into keys; an escape sequence split over two reads is completed by
/// the next one. Unknown bytes and sequences are ignored.
class KeyDecoder {
 public:
  std::vector<Key> feed(const char* data, std::size_t n);

 private:
  std::string pending_;
};

struct KeyboardParams {
  double steer_step = 0.05235987755982988;  ///< [rad] per key event (3 deg), (0, 30 deg]
  double release_delay = 0.6;               ///< [s] no steering key for this long: released, (0, 2]
  double return_time = 0.25;    ///< [s] time constant of the spring back to centre, (0, 5]
  double pedal_step = 0.1;      ///< per key event, (0, 1]
  double publish_rate = 100.0;  ///< [Hz] wheel/controls, [10, 1000]
};

/// Throws auriga_trailers::ConfigError naming the field, its value and the allowed range.
void validate(const KeyboardParams& p, const std::string& source = "keyboard params");
/// Reads a `keyboard:` YAML mapping (config/adas/keyboard.yaml; steer_step_deg in degrees).
KeyboardParams parseKeyboardParams(const std::string& yaml_text,
                                   const std::string& source = "<yaml>");
KeyboardParams loadKeyboardParams(const std::string& path);

/// The key -> wheel/pedal/lever logic. Time `now` [s] must not go backwards (a step back is
/// ignored).
class KeyboardDriver {
 public:
  /// `limit` [rad] is theta_m; throws ConfigError if params or limit are invalid.
  KeyboardDriver(const KeyboardParams& params, double limit);
  void press(Key k, double now);
  /// Advances the spring back to centre to time `now` and updates the rate.
  void update(double now);
  /// New bound (adas/wheel_limit); throws ConfigError unless finite and in (0, pi]; the angle
  /// is brought within it.
  void setLimit(double limit);
  double limit() const { return limit_; }
  const WheelReading& reading() const { return reading_; }

 private:
  void setAngle(double a);
  KeyboardParams params_;
  double limit_;
  WheelReading reading_;
  double last_steer_ = -1e9;  // [s] time of the last steering key
  double last_update_ = -1.0;
  double last_angle_ = 0.0;
};

/// A terminal in raw (non-canonical, no-echo) mode, read without blocking.
class RawTerminal {
 public:
  /// `path` empty: standard input (must be a terminal). Throws std::runtime_error naming the path
  /// and the failing call.
  explicit RawTerminal(const std::string& path);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  /// Waits up to `timeout` [s] for input; returns the bytes read (0 on timeout). Throws on error.
  std::size_t read(char* buf, std::size_t n, double timeout);
  /// Writes a line to the terminal (help, status); errors are ignored.
  void write(const std::string& text);

 private:
  int fd_ = -1;
  bool own_ = false;
  termios saved_{};
};

}  // namespace keyboard
}  // namespace adas_haptics
