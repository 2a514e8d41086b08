// Real force-feedback wheel (or plain gamepad) through Linux evdev, ROS-free.
//
// Reads the steering, pedal and lever/button axes from /dev/input/eventN and renders the feel:
//   - `condition` mode (device has FF_SPRING and FF_DAMPER, e.g. hid-logitech-hidpp G920/G923):
//     a centring FF_SPRING with coefficient from k, an FF_DAMPER from b, and the end stop as a
//     second, saturated FF_SPRING whose deadband is +-theta_m, so that it only acts beyond it;
//   - `constant` mode (only FF_CONSTANT, e.g. hid-lg4ff G25/G27/G29): the torque
//     -k theta - b theta' (+ a stiff spring-damper beyond theta_m) is computed in software and
//     uploaded as an FF_CONSTANT level at `update_rate` (>= 500 Hz);
//   - `none` (a gamepad): no force; the same limit is applied in software (the angle is clamped
//     to +-theta_m and `at_limit` is raised).
// All kernel calls go through EvdevIo so that the logic is tested against a fake (there is no
// /dev/input on the build machines).
#pragma once

#include <linux/input.h>
#include <sys/types.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "adas_haptics/wheel_model.h"

namespace adas_haptics {

/// The few kernel calls the driver makes. The real one forwards to the syscalls.
class EvdevIo {
 public:
  virtual ~EvdevIo() = default;
  virtual int open(const std::string& path, int flags) = 0;
  virtual int close(int fd) = 0;
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual ssize_t read(int fd, void* buf, size_t n) = 0;
  virtual ssize_t write(int fd, const void* buf, size_t n) = 0;
};

class LinuxEvdevIo : public EvdevIo {
 public:
  int open(const std::string& path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  ssize_t read(int fd, void* buf, size_t n) override;
  ssize_t write(int fd, const void* buf, size_t n) override;
};

enum class FfMode { kAuto, kCondition, kConstant, kNone };
const char* toString(FfMode m);

/// Device mapping, one YAML per device (config/adas/devices/*.yaml).
struct EvdevMapping {
  std::string device = "/dev/input/by-id/usb-Logitech_G29-event-joystick";
  int steering_axis = ABS_X;
  double steering_range = 900.0 * M_PI / 180.0;  ///< [rad] lock to lock of the raw axis
  int steering_sign = -1;  ///< raw axis grows to the right on most wheels; + angle = left
  int pedal_axis = ABS_Z;
  int pedal_released = 255;        ///< raw value with the pedal up
  int pedal_pressed = 0;           ///< raw value fully pressed
  int forward_button = BTN_BASE;   ///< key code that selects forward (-1: none)
  int reverse_button = BTN_BASE2;  ///< key code that selects reverse (-1: none)
  int lever_axis = -1;           ///< alternatively an axis: < -threshold reverse, > +threshold fwd
  double lever_threshold = 0.5;  ///< fraction of the axis half-range
  FfMode ff_mode = FfMode::kAuto;
  double max_torque = 2.2;       ///< [N m] device torque at full level
  double update_rate = 1000;     ///< [Hz] constant-force updates (>= 500)
  double stop_stiffness = 20.0;  ///< [N m/rad] software end stop in constant mode
};

/// Throws auriga_trailers::ConfigError naming the key; axis and key names like ABS_X, BTN_BASE.
EvdevMapping parseEvdevMapping(const std::string& yaml_text, const std::string& source = "<yaml>");
EvdevMapping loadEvdevMapping(const std::string& path);

class DeviceError : public std::runtime_error {
 public:
  explicit DeviceError(const std::string& w) : std::runtime_error(w) {}
};

class EvdevWheel {
 public:
  EvdevWheel(EvdevIo& io, const EvdevMapping& mapping, const WheelFeel& feel);
  ~EvdevWheel();
  EvdevWheel(const EvdevWheel&) = delete;
  EvdevWheel& operator=(const EvdevWheel&) = delete;

  /// Opens the device, reads axis ranges and force capabilities, uploads and plays the effects.
  /// Throws DeviceError with the device path and the failing call.
  void open();
  void close();
  bool isOpen() const { return fd_ >= 0; }
  FfMode mode() const { return mode_; }

  /// Drains pending input events (non-blocking) and updates the reading at time `now` [s].
  void poll(double now);
  /// Constant mode: computes and uploads the torque for the current state; no-op otherwise.
  void updateForce();
  /// New feel (e.g. a new limit): re-uploads the condition effects.
  void setFeel(const WheelFeel& feel);

  const WheelReading& reading() const { return reading_; }
  /// [N m] the torque last rendered in constant mode.
  double renderedTorque() const { return torque_; }

 private:
  void readAbs(int code, input_absinfo* info);
  void upload(ff_effect& e);
  void play(int id);
  void uploadConditions();
  double steeringAngle(int raw) const;

  EvdevIo& io_;
  EvdevMapping map_;
  WheelFeel feel_;
  int fd_ = -1;
  FfMode mode_ = FfMode::kNone;
  input_absinfo steer_{}, pedal_{}, lever_{};
  int spring_id_ = -1, damper_id_ = -1, stop_id_ = -1, constant_id_ = -1;
  WheelReading reading_;
  double raw_angle_ = 0.0, last_time_ = -1.0, last_angle_ = 0.0;
  double torque_ = 0.0;
};

}  // namespace adas_haptics
