// Haptic steering wheel, ROS-free: the simulated wheel's dynamics and the device interface.
//
// Inside its bound the wheel is a centring spring-damper (paper equation 2):
//     J theta'' + b theta' + k theta = tau_driver
// At +-theta_m it meets a mechanical stop: a perfectly inelastic constraint (the angle stays at
// the bound and the outward rate is cancelled); the stop's reaction is what the driver feels.
// The ADAS may narrow the stops to [lower, upper] inside +-theta_m (its safety envelope's
// admissible interval, adas/wheel_bounds); a stop that moves onto the wheel pushes it along.
#pragma once

#include <cmath>
#include <string>

namespace adas_haptics {

struct WheelFeel {
  double inertia = 2.50e-4;            ///< J [kg m^2] (paper)
  double damping = 7.18e-3;            ///< b [kg m^2/s] = [N m s/rad] (paper)
  double stiffness = 7.12e-2;          ///< k [kg m^2/s^2] = [N m/rad] (paper)
  double limit = 60.0 * M_PI / 180.0;  ///< theta_m [rad] (paper: 60 deg)
};

/// Throws auriga_trailers::ConfigError naming the field ('wheel.limit_deg', as in the file).
void validate(const WheelFeel& f, const std::string& source = "wheel feel");

/// The haptic wheel's parameter file (config/adas/wheel.yaml, section `wheel:`).
struct WheelParams {
  WheelFeel feel;
  double publish_rate = 200.0;  ///< [Hz] wheel/controls, [50, 1000]
  double input_timeout =
      2.0;  ///< [s] the last simulated driver input holds; older: withheld, (0, 2]
};

/// Parses a `wheel:` mapping (limit_deg in degrees). Missing keys keep the defaults; unknown keys,
/// non-numbers and out-of-range values throw ConfigError naming the source and the field.
WheelParams parseWheelParams(const std::string& yaml_text, const std::string& source = "<yaml>");
WheelParams loadWheelParams(const std::string& path);

/// One reading of the driver's controls, whatever the device.
struct WheelReading {
  double angle = 0.0;  ///< [rad] + = left
  double rate = 0.0;   ///< [rad/s]
  double pedal = 0.0;  ///< [0..1]
  int lever = 0;       ///< +1 forward, -1 reverse, 0 neutral
  bool at_limit = false;
  double stop_torque = 0.0;  ///< [N m] reaction of the end stop on the wheel (0 inside)
};

/// The simulated wheel: integrates the dynamics with a fixed step (1 ms by default).
class SimulatedWheel {
 public:
  explicit SimulatedWheel(const WheelFeel& feel, double step = 1e-3);

  /// Changes the feel; the stops go to the new +-theta_m, which pushes the wheel back to it if
  /// it is beyond.
  void setFeel(const WheelFeel& feel);
  const WheelFeel& feel() const { return feel_; }

  /// End stops at [lower, upper] [rad], within +-theta_m (clamped to it; lower > upper is taken
  /// as both at their mean). A stop that has moved past the wheel pushes it to the stop.
  void setBounds(double lower, double upper);
  /// Back to +-theta_m.
  void clearBounds();
  double lowerBound() const { return lower_; }
  double upperBound() const { return upper_; }

  /// Advances by `dt` (a multiple of the step is exact; the rest is carried over) under a
  /// driver torque held constant. Semi-implicit Euler, then the stop constraint.
  void advance(double driver_torque, double dt);

  double angle() const { return angle_; }
  double rate() const { return rate_; }
  bool atLimit() const { return at_limit_; }
  double stopTorque() const { return stop_torque_; }
  void reset(double angle = 0.0, double rate = 0.0);

 private:
  void integrateStep(double torque);
  WheelFeel feel_;
  double step_;
  double carry_ = 0.0;
  double angle_ = 0.0, rate_ = 0.0;
  double lower_ = 0.0, upper_ = 0.0;  // [rad] end stops now
  bool at_limit_ = false;
  double stop_torque_ = 0.0;
};

}  // namespace adas_haptics
