// libFuzzer target: the parameter loaders and input decoders of adas_haptics' ROS-free cores.
// The first input byte selects the function; the rest is its input:
//   'a'  parseAdasParams(text)       adas_core.h     -> params passing validate(), or ConfigError
//   'd'  parseDashboardParams(text)  dashboard.h     -> params passing validate(), or ConfigError;
//        and parseView(text)                         -> a view, or ConfigError
//   'k'  parseKeyboardParams(text)   keyboard_driver.h -> params passing validate(), or ConfigError
//   'e'  parseEvdevMapping(text)     evdev_wheel.h   -> a mapping with a steering axis, +-1 sign,
//        distinct pedal ends, or ConfigError (config/adas/devices/*.yaml)
//   'W'  parseWheelParams(text)      wheel_model.h   -> params whose feel passes validate(), rate
//   and
//        timeout in range, or ConfigError; the feel then drives a SimulatedWheel (as 'w')
//   'R'  parseDriverParams(text)     driver_model.h  -> params passing validate(), or ConfigError;
//        a SimDriver built from them gives finite, clamped commands on a straight lane
//   'w'  WheelFeel (decoded numbers) wheel_model.h   -> validate() accepts or ConfigError; an
//        accepted feel drives a SimulatedWheel whose angle stays finite within +-limit
//   'r'  DriverParams (decoded) + parseDriverMode(text)  driver_model.h -> value or ConfigError
//   't'  KeyDecoder::feed(bytes) into a KeyboardDriver  keyboard_driver.h -> the wheel angle stays
//        within +-theta_m, the pedal within [0, 1], the lever in {-1, 0, 1}
// Any other first byte selects by its value modulo 9.
#include <adas_haptics/adas_core.h>
#include <adas_haptics/dashboard.h>
#include <adas_haptics/driver_model.h>
#include <adas_haptics/evdev_wheel.h>
#include <adas_haptics/keyboard_driver.h>
#include <adas_haptics/wheel_model.h>
#include <auriga_trailers/vehicle_config.h>

#include <utility>
#include <vector>

#include "fuzz_common.h"

using auriga_trailers::ConfigError;
using namespace adas_haptics;

namespace {

constexpr double kDeg = M_PI / 180.0;

template <typename F>
void expectConfigErrorOnly(const char* call, F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    fuzz::refused(e);
  } catch (const std::exception& e) {
    fuzz::undocumented(e, call);
  }
}

void adas(const std::string& text) {
  expectConfigErrorOnly("parseAdasParams", [&] {
    const AdasParams p = parseAdasParams(text, "<fuzz>");
    try {
      validate(p, "<fuzz>");
    } catch (const ConfigError& e) {
      fuzz::fail(std::string("parseAdasParams returned invalid params: ") + e.what());
    }
  });
}

void dashboardParams(const std::string& text) {
  expectConfigErrorOnly("parseDashboardParams", [&] {
    const dashboard::DashboardParams p = dashboard::parseDashboardParams(text, "<fuzz>");
    try {
      dashboard::validate(p, "<fuzz>");
    } catch (const ConfigError& e) {
      fuzz::fail(std::string("parseDashboardParams returned invalid params: ") + e.what());
    }
  });
  expectConfigErrorOnly("parseView", [&] { (void)dashboard::parseView(text, "<fuzz>"); });
}

void keyboardParams(const std::string& text) {
  expectConfigErrorOnly("parseKeyboardParams", [&] {
    const keyboard::KeyboardParams p = keyboard::parseKeyboardParams(text, "<fuzz>");
    try {
      keyboard::validate(p, "<fuzz>");
    } catch (const ConfigError& e) {
      fuzz::fail(std::string("parseKeyboardParams returned invalid params: ") + e.what());
    }
  });
}

void evdevMapping(const std::string& text) {
  expectConfigErrorOnly("parseEvdevMapping", [&] {
    const EvdevMapping m = parseEvdevMapping(text, "<fuzz>");
    fuzz::check(m.steering_axis >= 0, "mapping without a steering axis");
    fuzz::check(m.steering_sign == 1 || m.steering_sign == -1,
                "steering_sign " + std::to_string(m.steering_sign));
    fuzz::check(m.pedal_released != m.pedal_pressed, "pedal ends equal");
    fuzz::check(std::isfinite(m.steering_range) && m.steering_range > 0, "steering range");
  });
}

/// Drives a SimulatedWheel of an accepted feel: `torque(k)` is the driver's torque [N m] and
/// `dt(k)` the time [s] of call k (k < calls). The wheel must stay finite and within its stop.
template <typename Torque, typename Dt>
void driveWheel(const WheelFeel& f, double step, int calls, Torque torque, Dt dt) {
  SimulatedWheel w(f, step);
  for (int k = 0; k < calls; ++k) {
    w.advance(torque(k), dt(k));
    fuzz::check(std::isfinite(w.angle()) && std::isfinite(w.rate()),
                "wheel state not finite: angle " + fuzz::num(w.angle()) + ", rate " +
                    fuzz::num(w.rate()) + " (inertia " + fuzz::num(f.inertia) + ", damping " +
                    fuzz::num(f.damping) + ", stiffness " + fuzz::num(f.stiffness) + ")");
    fuzz::check(std::abs(w.angle()) <= f.limit,
                "wheel angle " + fuzz::num(w.angle()) + " beyond its stop " + fuzz::num(f.limit));
    fuzz::check(std::isfinite(w.stopTorque()), "wheel stop torque not finite");
  }
}

void wheel(fuzz::Bytes& in) {
  WheelFeel f;
  if (in.flag()) {  // anything, to exercise validate()
    f.inertia = in.raw();
    f.damping = in.raw();
    f.stiffness = in.raw();
    f.limit = in.raw();
  } else {  // around the documented ranges
    f.inertia = in.range(-1e-4, 1.2);
    f.damping = in.range(-0.1, 12);
    f.stiffness = in.range(-0.1, 120);
    f.limit = in.range(-0.1, 4);
  }
  const double step = in.range(1e-5, 0.01);
  try {
    validate(f, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "validate(WheelFeel)");
  }
  std::vector<std::pair<double, double>> calls;  // (torque, dt)
  while (calls.size() < 32 && in.remaining() >= 4) {
    const double torque = in.range(-20, 20);
    calls.emplace_back(torque, in.range(0, 0.05));
  }
  driveWheel(
      f, step, static_cast<int>(calls.size()), [&](int k) { return calls[k].first; },
      [&](int k) { return calls[k].second; });
}

void wheelParams(const std::string& text) {
  WheelParams p;
  try {
    p = parseWheelParams(text, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "parseWheelParams");
  }
  try {
    validate(p.feel, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::fail(std::string("parseWheelParams returned an invalid feel: ") + e.what());
  }
  fuzz::check(p.publish_rate >= 50 && p.publish_rate <= 1000,
              "parseWheelParams returned publish_rate " + fuzz::num(p.publish_rate));
  fuzz::check(p.input_timeout > 0 && p.input_timeout <= 2,
              "parseWheelParams returned input_timeout " + fuzz::num(p.input_timeout));
  // As the haptic wheel node runs it: 1 ms steps, the driver's strongest pushes both ways
  // (driver.max_torque <= 20 N m), 0.5 s each, in 10 ms calls.
  driveWheel(
      p.feel, 1e-3, 150, [](int k) { return k < 50    ? 20.0
                                            : k < 100 ? -20.0
                                                      : 0.0; },
      [](int) { return 0.01; });
}

void driverParams(const std::string& text) {
  DriverParams p;
  try {
    p = parseDriverParams(text, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::refused(e);
    return;
  } catch (const std::exception& e) {
    fuzz::undocumented(e, "parseDriverParams");
  }
  try {
    validate(p, "<fuzz>");
  } catch (const ConfigError& e) {
    fuzz::fail(std::string("parseDriverParams returned invalid params: ") + e.what());
  }
  // The driver on a 10 m straight lane, its leading unit on the lane 0.3 m to the left, moving
  // 0.5 m/s, for 2 s in 10 ms steps, with the paper's wheel (k = 0.0712 N m/rad, 60 deg, g_m 0.5).
  LanePath lane;
  lane.x = {0.0, 10.0};
  lane.y = {0.0, 0.0};
  SimDriver drv(p, lane, 7.12e-2);
  const double theta_m = 60 * kDeg;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k;
    const DriverCommand c = drv.step(t, Pose2D{0.5 * t, 0.3, 0.0}, 0.0, 0.0, 0.5, theta_m);
    fuzz::check(
        std::isfinite(c.torque) && std::abs(c.torque) <= p.max_torque * (1 + 1e-12),
        "driver torque " + fuzz::num(c.torque) + " beyond max_torque " + fuzz::num(p.max_torque));
    fuzz::check(c.pedal >= 0 && c.pedal <= 1, "driver pedal " + fuzz::num(c.pedal));
    fuzz::check(std::isfinite(c.wanted_angle), "driver wanted angle not finite");
  }
}

void driver(fuzz::Bytes& in) {
  DriverParams p;
  p.lever = static_cast<int>(in.u8() % 4) - 1;  // -1, 0, 1, 2
  double* fields[] = {&p.reaction_delay, &p.lookahead,    &p.max_torque,     &p.torque_rate,
                      &p.arm_stiffness,  &p.arm_damping,  &p.cruise_pedal,   &p.turn_pedal,
                      &p.start_delay,    &p.end_distance, &p.constant_wheel, &p.constant_pedal};
  const bool raw = in.flag();
  for (double* x : fields) *x = raw ? in.raw() : in.range(-1, 25);
  expectConfigErrorOnly("validate(DriverParams)", [&] { validate(p, "<fuzz>"); });
  expectConfigErrorOnly("parseDriverMode", [&] { (void)parseDriverMode(in.rest()); });
}

void terminalKeys(fuzz::Bytes& in) {
  keyboard::KeyboardParams p;
  p.steer_step = in.range(0.1, 30) * kDeg;
  p.release_delay = in.range(0.01, 2);
  p.return_time = in.range(0.01, 5);
  p.pedal_step = in.range(0.01, 1);
  const double limit = in.range(1, 180) * kDeg;
  keyboard::KeyboardDriver drv(p, limit);
  keyboard::KeyDecoder dec;
  const std::string bytes = in.rest();
  double now = 0.0;
  std::size_t i = 0;
  while (i < bytes.size()) {
    // Chunks of 1..4 bytes, as reads from a terminal, 10 ms apart: splits escape sequences.
    const std::size_t n =
        std::min<std::size_t>(1 + (static_cast<unsigned char>(bytes[i]) & 3), bytes.size() - i);
    for (const keyboard::Key k : dec.feed(bytes.data() + i, n)) drv.press(k, now);
    i += n;
    now += 0.01;
    drv.update(now);
    const WheelReading& r = drv.reading();
    fuzz::check(std::isfinite(r.angle) && std::abs(r.angle) <= limit,
                "keyboard wheel angle " + fuzz::num(r.angle) + " beyond " + fuzz::num(limit));
    fuzz::check(r.pedal >= 0 && r.pedal <= 1, "keyboard pedal " + fuzz::num(r.pedal));
    fuzz::check(r.lever >= -1 && r.lever <= 1, "keyboard lever " + std::to_string(r.lever));
    fuzz::check(std::isfinite(r.rate), "keyboard wheel rate not finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char kSelectors[] = "adkeWRwrt";
  constexpr std::size_t kNum = sizeof kSelectors - 1;
  const char* s = static_cast<const char*>(std::memchr(kSelectors, data[0], kNum));
  const char which = s ? *s : kSelectors[data[0] % kNum];
  fuzz::Bytes in(data + 1, size - 1);
  switch (which) {
    case 'a':
      adas(in.rest());
      break;
    case 'd':
      dashboardParams(in.rest());
      break;
    case 'k':
      keyboardParams(in.rest());
      break;
    case 'e':
      evdevMapping(in.rest());
      break;
    case 'W':
      wheelParams(in.rest());
      break;
    case 'R':
      driverParams(in.rest());
      break;
    case 'w':
      wheel(in);
      break;
    case 'r':
      driver(in);
      break;
    default:
      terminalKeys(in);
      break;
  }
  return 0;
}
