// Nodelet adas_haptics/HapticWheel: the driver's wheel, lever and pedal.
//
// ~backend: sim   SimulatedWheel integrated in 1 ms steps over the elapsed (simulated) time,
//                 driven by wheel/driver_input (adas_haptics/DriverInput: torque, pedal, lever);
//           evdev EvdevWheel on a Linux input device, polled and force-updated in its own thread
//                 at the mapping's update_rate (wall clock), with ~device_file as the mapping. The
//                 bound is a force: the reading goes on past it (at_limit raised) up to the
//                 device's travel (wheel_range). A lost device (unplugged) withholds
//                 wheel/controls, so the ADAS stops on stale controls, and is reopened when it is
//                 back (its path is tried every reconnect_period).
// Publishes wheel/controls (adas_haptics/DriverControls) at ~publish_rate.
// Subscribes adas/wheel_limit (std_msgs/Float64 [rad]): the bound to render; the feel changes.
//            adas/wheel_bounds (adas_haptics/WheelBounds [rad]): the end stops inside it that the
//            ADAS's safety envelope admits now, rendered by the sim backend; older than
//            ~bounds_timeout (0.3 s), the stops go back to +-theta_m.
// Parameters ~wheel_file (YAML: inertia, damping, stiffness, limit_deg, publish_rate,
//            input_timeout), ~backend, ~device_file, ~bounds_timeout [s].
#include <adas_haptics/DriverControls.h>
#include <adas_haptics/DriverInput.h>
#include <adas_haptics/WheelBounds.h>
#include <auriga_common/ros_params.h>
#include <auriga_trailers/vehicle_config.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <thread>

#include "adas_haptics/evdev_wheel.h"
#include "adas_haptics/wheel_diagnostics.h"
#include "adas_haptics/wheel_model.h"

namespace adas_haptics {

class HapticWheelNodelet : public nodelet::Nodelet {
 public:
  ~HapticWheelNodelet() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string wheel_file, backend = "sim";
    try {
      namespace pp = auriga_common::ros_params;
      pp::get(pnh, "backend", backend);
      pp::get(pnh, "bounds_timeout", bounds_timeout_);
      if (!(bounds_timeout_ > 0 && bounds_timeout_ <= 5))
        throw auriga_trailers::ConfigError("~bounds_timeout = " + std::to_string(bounds_timeout_) +
                                           " s outside (0, 5] s");
      if (!pp::get(pnh, "wheel_file", wheel_file))
        throw auriga_trailers::ConfigError("parameter ~wheel_file is required");
      params_ = loadWheelParams(wheel_file);
      if (backend == "sim") {
        sim_ = std::make_unique<SimulatedWheel>(params_.feel);
      } else if (backend == "evdev") {
        std::string device_file;
        if (!pp::get(pnh, "device_file", device_file))
          throw auriga_trailers::ConfigError("~device_file is required with backend 'evdev'");
        mapping_ = loadEvdevMapping(device_file);
        evdev_ = std::make_unique<EvdevWheel>(io_, mapping_, params_.feel);
      } else {
        throw auriga_trailers::ConfigError("~backend = '" + backend + "' is not one of sim, evdev");
      }
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid configuration, not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone / load exit non-zero
    }
    NODELET_INFO("haptic wheel (%s): J %.3g kg m^2, b %.3g, k %.3g, limit +-%.1f deg, %0.f Hz",
                 backend.c_str(), params_.feel.inertia, params_.feel.damping,
                 params_.feel.stiffness, params_.feel.limit * 180 / M_PI, params_.publish_rate);
    pub_ = nh.advertise<DriverControls>("wheel/controls", 10);
    limit_sub_ = nh.subscribe("adas/wheel_limit", 1, &HapticWheelNodelet::onLimit, this);
    bounds_sub_ = nh.subscribe("adas/wheel_bounds", 1, &HapticWheelNodelet::onBounds, this,
                               ros::TransportHints().tcpNoDelay());
    if (sim_) {
      input_sub_ = nh.subscribe("wheel/driver_input", 10, &HapticWheelNodelet::onInput, this,
                                ros::TransportHints().tcpNoDelay());
    } else {
      running_ = true;
      thread_ = std::thread([this] { deviceLoop(); });
    }
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.publish_rate), &HapticWheelNodelet::onTimer,
                            this);
    // /diagnostics once a second of wall time (also while the simulated clock stands still).
    health_.backend = backend;
    health_.device = evdev_ ? mapping_.device : std::string();
    health_.input_timeout = params_.input_timeout;
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID(backend == "evdev" ? mapping_.device : std::string("simulated wheel"));
    updater_->add("haptic wheel", [this](diagnostic_updater::DiagnosticStatusWrapper& st) {
      WheelHealth h;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        h = health_;
        if (sim_ && !input_time_.isZero()) h.input_age = (ros::Time::now() - input_time_).toSec();
      }
      fillStatus(h, st);
    });
    diag_timer_ = nh.createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
  }

  void onInput(const DriverInput::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = *m;
    input_time_ = ros::Time::now();
  }

  void onLimit(const std_msgs::Float64::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    WheelFeel f = params_.feel;
    f.limit = m->data;
    try {
      if (sim_) sim_->setFeel(f);
      if (evdev_) evdev_->setFeel(f);
      params_.feel = f;
      NODELET_INFO("wheel limit now +-%.1f deg", f.limit * 180 / M_PI);
    } catch (const std::exception& e) {
      NODELET_ERROR("refused wheel limit %.3f rad: %s", m->data, e.what());
    }
  }

  void onBounds(const WheelBounds::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!std::isfinite(m->lower) || !std::isfinite(m->upper) || m->lower > m->upper) {
      NODELET_ERROR_THROTTLE(1.0, "refused wheel bounds [%g, %g] rad", m->lower, m->upper);
      return;
    }
    bounds_ = *m;
    bounds_time_ = ros::Time::now();
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    DriverControls c;
    c.header.stamp = now;
    c.wheel_limit = params_.feel.limit;
    if (sim_) {
      const bool fresh =
          !input_time_.isZero() && (now - input_time_).toSec() <= params_.input_timeout;
      const double torque = fresh && std::isfinite(input_.torque) ? input_.torque : 0.0;
      // The ADAS's end stops while they are fresh, else the wheel's own +-theta_m.
      if (!bounds_time_.isZero() && (now - bounds_time_).toSec() <= bounds_timeout_)
        sim_->setBounds(bounds_.lower, bounds_.upper);
      else
        sim_->clearBounds();
      if (!last_.isZero() && now > last_)
        sim_->advance(torque, std::min(0.1, (now - last_).toSec()));
      last_ = now;
      c.wheel_angle = sim_->angle();
      c.wheel_rate = sim_->rate();
      c.at_limit = sim_->atLimit();
      c.wheel_range = params_.feel.limit;  // its stop is inelastic at the bound: nothing beyond
      // Without driver input (the driver's node gone, or its clock stopped with a cut link) the
      // pedal and lever are unknown: nothing is published, so the ADAS stops on stale controls,
      // and only a real pedal release can lift its latch (a made-up "pedal up" would).
      // Before the first driver input nobody is at the controls: pedal up, lever neutral, which
      // is what the ADAS starts from (no latch can be lifted by it).
      if (!fresh && !input_time_.isZero()) {
        NODELET_WARN_THROTTLE(1.0, "no driver input for %.2f s: wheel/controls withheld",
                              (now - input_time_).toSec());
        ++health_.withheld;
        return;
      }
      // Pedal and lever pass through as the driver sets them (a bad value is the ADAS's to refuse).
      c.pedal = fresh ? input_.pedal : 0.0;
      c.lever = fresh ? input_.lever : 0;
    } else {
      if (!device_ok_) {  // nothing to report: the ADAS sees stale controls and stops
        ++health_.withheld;
        return;
      }
      c.wheel_angle = reading_.angle;
      c.wheel_rate = reading_.rate;
      c.at_limit = reading_.at_limit;
      c.wheel_range = range_;
      c.pedal = reading_.pedal;
      c.lever = static_cast<std::int8_t>(reading_.lever);
    }
    pub_.publish(c);
    ++health_.published;
    health_.angle = c.wheel_angle;
    health_.rate = c.wheel_rate;
    health_.limit = c.wheel_limit;
    health_.range = c.wheel_range;
    health_.at_limit = c.at_limit;
    if (c.at_limit) ++health_.at_limit_periods;
  }

  /// evdev: poll and render at update_rate in wall time; EvdevWheel::service reopens a lost
  /// device every reconnect_period.
  void deviceLoop() {
    using clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration<double>(1.0 / mapping_.update_rate);
    auto next = clock::now();
    while (running_) {
      const double t = std::chrono::duration<double>(clock::now().time_since_epoch()).count();
      EvdevWheel::Status st;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        st = evdev_->service(t);
        device_ok_ = evdev_->isOpen();
        health_.device_open = device_ok_;
        health_.device_ever_open = health_.device_ever_open || device_ok_;
        if (st.event != EvdevWheel::Event::kNone) health_.device_event = st.message;
        if (st.event == EvdevWheel::Event::kLost) ++health_.losses;
        if (device_ok_) {
          reading_ = evdev_->reading();
          range_ = evdev_->range();
        }
      }
      switch (st.event) {
        case EvdevWheel::Event::kOpened:
          NODELET_INFO("wheel device %s; wheel/controls published", st.message.c_str());
          break;
        case EvdevWheel::Event::kLost:
          NODELET_ERROR(
              "wheel device lost: %s. wheel/controls withheld: the ADAS stops (WHEEL_STALE) "
              "within its controls timeout. Trying %s every %.1f s; after it is back the pedal "
              "must be released and the direction selected again",
              st.message.c_str(), mapping_.device.c_str(), mapping_.reconnect_period);
          break;
        case EvdevWheel::Event::kOpenFailed:
          NODELET_ERROR_THROTTLE(10.0, "wheel device: %s (retrying every %.1f s)",
                                 st.message.c_str(), mapping_.reconnect_period);
          break;
        case EvdevWheel::Event::kNone:
          break;
      }
      next += std::chrono::duration_cast<clock::duration>(period);
      const auto now = clock::now();
      if (next < now) next = now;  // a late cycle (a loaded machine) is not made up in a burst
      std::this_thread::sleep_until(next);
    }
  }

  WheelParams params_;
  std::unique_ptr<SimulatedWheel> sim_;
  LinuxEvdevIo io_;
  EvdevMapping mapping_;
  std::unique_ptr<EvdevWheel> evdev_;
  WheelReading reading_;
  double range_ = 0.0;  // [rad] the device's travel each side
  std::atomic<bool> running_{false};
  bool device_ok_ = false;
  std::thread thread_;
  std::mutex mutex_;
  DriverInput input_;
  ros::Time input_time_, last_;
  ros::Publisher pub_;
  ros::Subscriber input_sub_, limit_sub_, bounds_sub_;
  WheelBounds bounds_;
  ros::Time bounds_time_;
  double bounds_timeout_ = 0.3;  // [s]
  ros::Timer timer_;
  WheelHealth health_;  // under mutex_
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diag_timer_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::HapticWheelNodelet, nodelet::Nodelet)
