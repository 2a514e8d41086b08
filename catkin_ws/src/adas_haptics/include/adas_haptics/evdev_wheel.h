// Real force-feedback wheel (or plain gamepad) through Linux evdev, ROS-free.
//
// Reads the steering, pedal and lever/button axes from /dev/input/eventN and renders the feel.
// The bound [lower, upper] (+-theta_m unless setLimits() says otherwise) is a force the device
// renders, not a mechanical stop: the driver can push past it. The reading then goes on past the
// bound, with `at_limit` raised, up to the device's own travel (range(): the EVIOCGABS min/max of
// the steering axis mapped through the mapping's degrees lock to lock); the ADAS holds its
// set-point at the bound there and treats only a reading beyond range() as a fault.
//
// Force modes:
//   - `constant` (only FF_CONSTANT, e.g. hid-lg4ff G25/G27/G29 through ff-memless): the centring
//     spring -k theta, the damper -b theta' and the end stop are computed here at `update_rate`
//     and sent as one FF_CONSTANT level, uploaded again only when its 8-bit value changes
//     (ff-memless passes 256 levels from -full to +full on to the wheel);
//   - `condition` (FF_SPRING and FF_DAMPER, e.g. hid-logitech-hidpp G920/G923): the centring
//     spring and the damper are condition effects the wheel renders itself; the end stop is a
//     saturated FF_SPRING whose dead band spans [lower, upper] (rendered by the device without the
//     host, but no stiffer than a condition can be: full force over half the axis travel) and,
//     when the device also has FF_CONSTANT, the software stop of the constant mode on top;
//   - `none` (a gamepad): no force; the angle is held at the bound in software, `at_limit` raised.
// The software end stop is 0 at the bound and reaches the device's full torque `stop_ramp_deg`
// past it (1 deg by default), with `stop_damping` on the rate inside the stop zone.
//
// Condition-effect fields (include/uapi/linux/input.h; hid-pidff rescales them linearly into the
// USB PID Set Condition report, hid-logitech-hidpp sends them to the wheel's firmware halved to
// 15 bits for the unsigned ones): `center` s16 is the dead zone's middle, +-0x7fff at the ends of
// the axis travel (EVIOCGABS min/max); `deadband` u16 is the dead zone's half width, 0xffff = half
// the travel (the PID/DirectInput Dead Band: inactive between center - deadband and
// center + deadband); `*_coeff` s16 0x7fff = the full force after half the travel beyond the dead
// zone's edge; `*_saturation` u16 0xffff = the full force.
//
// At open FF_GAIN is set to full (the torque scale assumes it) and FF_AUTOCENTER to 0 (the
// device's own centring spring would add to the feel). evdev cannot read either back, so close()
// leaves the mapping's `exit_gain` and `exit_autocenter` (also when open() fails part-way).
//
// Kernel events: a frame is applied at its SYN_REPORT. SYN_DROPPED (the client's queue
// overflowed) discards the events up to and including the next SYN_REPORT, then the axes and
// buttons are read again with EVIOCGABS/EVIOCGKEY. A failed read (ENODEV: unplugged) closes the
// device; service() opens it again when its path is back.
// All kernel calls go through EvdevIo so that the logic is tested against a fake (there is no
// /dev/input on the build machines).
#pragma once

#include <linux/input.h>
#include <sys/types.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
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
  double max_torque = 2.2;                ///< [N m] device torque at full level
  double update_rate = 1000;              ///< [Hz] force updates (>= 500)
  double stop_ramp = 1.0 * M_PI / 180.0;  ///< [rad] past the bound the stop reaches full torque
  double stop_damping = 0.02;             ///< [N m s/rad] on the rate inside the stop zone
  double exit_gain = 1.0;                 ///< FF_GAIN left at close, [0, 1] of full
  double exit_autocenter = 0.0;           ///< FF_AUTOCENTER left at close, [0, 1] of full
  double reconnect_period = 0.5;          ///< [s] between open attempts while the device is absent
};

/// Throws auriga_trailers::ConfigError naming the key; axis and key names like ABS_X, BTN_BASE.
EvdevMapping parseEvdevMapping(const std::string& yaml_text, const std::string& source = "<yaml>");
EvdevMapping loadEvdevMapping(const std::string& path);

class DeviceError : public std::runtime_error {
 public:
  DeviceError(const std::string& w, int error = 0) : std::runtime_error(w), error_(error) {}
  /// errno of the failing call (ENODEV: the device is gone), 0 if none.
  int error() const { return error_; }

 private:
  int error_;
};

class EvdevWheel {
 public:
  /// What service() did in one call.
  enum class Event {
    kNone,        ///< polled (or waiting to retry the open)
    kOpened,      ///< the device was opened (first time or back after a loss)
    kLost,        ///< a call failed (ENODEV: unplugged); the device is closed, retried later
    kOpenFailed,  ///< an open attempt failed; retried after `reconnect_period`
  };
  struct Status {
    Event event = Event::kNone;
    std::string message;  ///< what happened, with the device path (empty with kNone)
  };

  EvdevWheel(EvdevIo& io, const EvdevMapping& mapping, const WheelFeel& feel);
  ~EvdevWheel();
  EvdevWheel(const EvdevWheel&) = delete;
  EvdevWheel& operator=(const EvdevWheel&) = delete;

  /// Opens the device, reads axis ranges, the current axis values and buttons, the force
  /// capabilities, sets FF_GAIN/FF_AUTOCENTER, uploads and plays the effects. Throws DeviceError
  /// with the device path and the failing call, after undoing what it had set.
  void open();
  /// Removes the effects and leaves exit_gain/exit_autocenter (unless the device is gone).
  void close();
  bool isOpen() const { return fd_ >= 0; }
  FfMode mode() const { return mode_; }

  /// One cycle of the device loop at time `now` [s]: opens the device when it is closed and an
  /// attempt is due, otherwise polls and renders; a failure closes it. Never throws.
  Status service(double now);

  /// Drains pending input events (non-blocking) and updates the reading at time `now` [s].
  /// Throws DeviceError (error() == ENODEV when unplugged).
  void poll(double now);
  /// Computes and uploads the software torque (constant mode; the stop in condition mode).
  void updateForce();
  /// New feel: k and b, and the bound +-feel.limit (setLimits). Re-uploads what changed.
  void setFeel(const WheelFeel& feel);
  /// New bound [lower, upper] [rad] (+ = left), lower < upper, both within [-pi, pi]; throws
  /// auriga_trailers::ConfigError otherwise. Condition mode: re-uploads the stop spring only when
  /// its encoded center/deadband change; the software stop uses it from the next updateForce().
  void setLimits(double lower, double upper);
  double lower() const { return lower_; }
  double upper() const { return upper_; }

  /// [rad] the largest |angle| the device can report (its travel each side of the centre), from
  /// EVIOCGABS min/max and steering_range_deg; 0 until opened.
  double range() const { return range_; }
  const WheelReading& reading() const { return reading_; }
  /// [N m] the torque last rendered in software (constant mode; the stop in condition mode).
  double renderedTorque() const { return torque_; }
  /// SYN_DROPPED recoveries since construction.
  std::size_t resyncs() const { return resyncs_; }
  /// FF_CONSTANT level uploads since the last open (the first, level 0, included).
  std::size_t forceUploads() const { return force_uploads_; }

 private:
  void readAbs(int code, input_absinfo* info);
  void upload(ff_effect& e);
  void play(int id);
  void writeFf(int code, double fraction);
  void uploadCondition(int type, int* id, std::int16_t coeff, std::uint16_t deadband,
                       std::int16_t center, std::array<int, 3>* cache);
  void uploadConditions();
  void uploadStop();
  void resync(bool edges);
  void handle(const input_event& e);
  void commitFrame();
  void pressed(int code, bool down, bool edges);
  void derive(double now, bool frames);
  double steeringAngle(int raw) const;
  double stopTorque(double angle, double rate) const;

  EvdevIo& io_;
  EvdevMapping map_;
  WheelFeel feel_;
  double lower_, upper_;
  int fd_ = -1;
  bool gone_ = false;  // the last failure was ENODEV: nothing to restore on the device
  FfMode mode_ = FfMode::kNone;
  input_absinfo steer_{}, pedal_{}, lever_{};
  int spring_id_ = -1, damper_id_ = -1, stop_id_ = -1, constant_id_ = -1;
  std::array<int, 3> spring_sent_{}, damper_sent_{}, stop_sent_{};  // coeff, deadband, center
  bool gain_set_ = false, autocenter_set_ = false;
  double range_ = 0.0;

  // Raw device state as of the last applied frame, and the frame being read.
  int steer_raw_ = 0, pedal_raw_ = 0, lever_raw_ = 0;
  bool forward_down_ = false, reverse_down_ = false;
  int toggled_lever_ = 0;
  struct Pending {
    bool steer = false, pedal = false, lever = false;
    int steer_v = 0, pedal_v = 0, lever_v = 0;
    std::vector<std::pair<int, int>> keys;  // (code, value) in order
  } pending_;
  bool dropping_ = false;
  bool frame_applied_ = false;

  WheelReading reading_;
  double last_frame_time_ = -1.0, last_frame_angle_ = 0.0;
  double torque_ = 0.0;
  int sent_step_ = 0;  // FF_CONSTANT level / 256 last uploaded
  std::size_t resyncs_ = 0, force_uploads_ = 0;
  double next_open_ = -1e300, lost_at_ = -1.0;
};

}  // namespace adas_haptics
