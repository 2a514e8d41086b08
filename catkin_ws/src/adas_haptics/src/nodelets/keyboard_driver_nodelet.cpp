// Nodelet adas_haptics/KeyboardDriver: a person drives from a terminal (no wheel needed).
//
// Design: the keyboard *is* the wheel, lever and pedal, as a plain gamepad is: it publishes
// wheel/controls (DriverControls) itself at ~publish_rate, with the wheel's bound from
// adas/wheel_limit applied in software, so it replaces the HapticWheel nodelet (interface.launch
// driver:=keyboard starts it instead of the wheel and the simulated driver). The key -> wheel /
// pedal / lever logic is keyboard::KeyboardDriver (ROS-free, tested); see keyboard_driver.h for
// the keys.
// Parameters: ~keyboard_file (config/adas/keyboard.yaml), ~tty (terminal to read; empty: standard
// input, which must be a terminal: under roslaunch pass tty:=$(tty)), ~wheel_limit_deg (bound
// before adas/wheel_limit arrives, default 60).
// A terminal that cannot be opened stops the nodelet with the reason; a terminal that closes
// releases everything (pedal 0, wheel centred, lever neutral) and the ADAS then stands still.
#include <adas_haptics/DriverControls.h>
#include <auriga_common/ros_params.h>
#include <auriga_trailers/vehicle_config.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <thread>

#include "adas_haptics/keyboard_driver.h"

namespace adas_haptics {

namespace kb = keyboard;

class KeyboardDriverNodelet : public nodelet::Nodelet {
 public:
  ~KeyboardDriverNodelet() override {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string file, tty;
    double limit_deg = 60.0;
    try {
      namespace pp = auriga_common::ros_params;
      if (!pp::get(pnh, "keyboard_file", file))
        throw auriga_trailers::ConfigError("parameter ~keyboard_file is required");
      params_ = kb::loadKeyboardParams(file);
      pp::get(pnh, "tty", tty);
      pp::get(pnh, "wheel_limit_deg", limit_deg);
      pp::check(limit_deg > 0 && limit_deg <= 180, "wheel_limit_deg", limit_deg, "(0, 180] deg");
      driver_ = std::make_unique<kb::KeyboardDriver>(params_, limit_deg * M_PI / 180.0);
      terminal_ = std::make_unique<kb::RawTerminal>(tty);
    } catch (const std::exception& e) {
      NODELET_FATAL("keyboard driver not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone exits non-zero
    }
    terminal_->write(
        "\r\nkeyboard driver: Left/Right or A/D steer (springs back), Up/Down or W/S pedal,\r\n"
        "  Space brake, F forward, R reverse, N neutral, C centre the wheel, Ctrl-C quit\r\n");
    pub_ = nh.advertise<DriverControls>("wheel/controls", 10);
    limit_sub_ = nh.subscribe("adas/wheel_limit", 1, &KeyboardDriverNodelet::onLimit, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.publish_rate),
                            &KeyboardDriverNodelet::onTimer, this);
    running_ = true;
    thread_ = std::thread([this] { readLoop(); });
  }

  /// Key events are stamped with ROS time (simulated time under /use_sim_time).
  void readLoop() {
    kb::KeyDecoder decoder;
    char buf[64];
    while (running_ && ros::ok()) {
      std::size_t n = 0;
      try {
        n = terminal_->read(buf, sizeof buf, 0.05);
      } catch (const std::exception& e) {
        NODELET_ERROR("%s: releasing the controls (pedal 0, neutral)", e.what());
        std::lock_guard<std::mutex> lock(mutex_);
        const double now = ros::Time::now().toSec();
        driver_->press(kb::Key::kBrake, now);
        driver_->press(kb::Key::kNeutral, now);
        driver_->press(kb::Key::kCentre, now);
        return;
      }
      if (n == 0) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      const double now = ros::Time::now().toSec();
      for (kb::Key k : decoder.feed(buf, n)) driver_->press(k, now);
    }
  }

  void onLimit(const std_msgs::Float64::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      driver_->setLimit(m->data);
      NODELET_INFO("wheel limit now +-%.1f deg", m->data * 180 / M_PI);
    } catch (const std::exception& e) {
      NODELET_ERROR("refused wheel limit: %s", e.what());
    }
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    driver_->update(now.toSec());
    const WheelReading& r = driver_->reading();
    DriverControls c;
    c.header.stamp = now;
    c.wheel_angle = r.angle;
    c.wheel_rate = r.rate;
    c.wheel_limit = driver_->limit();
    c.pedal = r.pedal;
    c.lever = static_cast<std::int8_t>(r.lever);
    c.at_limit = r.at_limit;
    pub_.publish(c);
    if (++ticks_ % static_cast<unsigned>(std::max(1.0, params_.publish_rate / 5)) == 0) {
      char line[128];
      std::snprintf(line, sizeof line, "\r  wheel %+6.1f deg%s  pedal %.2f  %-8s   ",
                    r.angle * 180 / M_PI, r.at_limit ? " (limit)" : "        ", r.pedal,
                    r.lever > 0 ? "FORWARD" : (r.lever < 0 ? "REVERSE" : "NEUTRAL"));
      terminal_->write(line);
    }
  }

  kb::KeyboardParams params_;
  std::unique_ptr<kb::KeyboardDriver> driver_;
  std::unique_ptr<kb::RawTerminal> terminal_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::mutex mutex_;
  unsigned ticks_ = 0;
  ros::Publisher pub_;
  ros::Subscriber limit_sub_;
  ros::Timer timer_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::KeyboardDriverNodelet, nodelet::Nodelet)
