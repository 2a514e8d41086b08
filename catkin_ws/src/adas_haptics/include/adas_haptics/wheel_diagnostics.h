// The haptic wheel's health on /diagnostics (diagnostic_updater): a snapshot the nodelet fills
// and a pure function that writes it into a DiagnosticStatus (tested without a roscore).
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include <cstdint>
#include <limits>
#include <string>

namespace adas_haptics {

struct WheelHealth {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::string backend{"sim"};  ///< sim | evdev
  // --- evdev ---
  std::string device;       ///< the mapping's device path
  bool device_open{false};  ///< the device is open (controls published)
  bool device_ever_open{false};
  std::string device_event;  ///< the last open / loss / failed open, as the driver said it
  std::uint64_t losses{0};   ///< times the device was lost (unplugged)
  // --- sim ---
  double input_age{kUnknown};  ///< [s] since the last wheel/driver_input (NaN: none yet)
  double input_timeout{0.0};   ///< [s] older input counts as none
  // --- both ---
  std::uint64_t published{0};  ///< wheel/controls messages
  std::uint64_t withheld{0};  ///< periods with nothing published (the ADAS stops on stale controls)
  double angle{0.0};          ///< [rad] + = left
  double rate{0.0};           ///< [rad/s]
  double limit{0.0};          ///< [rad] the bound rendered each side (adas/wheel_limit)
  double range{0.0};          ///< [rad] the wheel's travel each side
  bool at_limit{false};       ///< held against the bound (saturated: not a fault)
  std::uint64_t at_limit_periods{0};  ///< publish periods spent at the bound
};

/// The status: ERROR while wheel/controls are withheld (evdev: the device not open, lost or never
/// opened; sim: the driver's input older than input_timeout), with the reason; OK otherwise (also
/// before the first driver input: pedal up, lever neutral). A wheel held at its bound is OK and
/// says so ("at the bound +-30.0 deg"): the control saturates there by design.
void fillStatus(const WheelHealth& h, diagnostic_updater::DiagnosticStatusWrapper& status);

}  // namespace adas_haptics
