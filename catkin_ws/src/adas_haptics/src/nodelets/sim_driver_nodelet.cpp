// Nodelet adas_haptics/SimDriver: a simulated driver at the wheel (driver_model.h).
//
// Subscribes wheel/controls (DriverControls: the wheel it holds), adas/state (AdasState: g_m and
//            theta_m of the wheel's current mapping), ~lead_topic (nav_msgs/Odometry in `map`: the
//            leading unit as the driver sees it through the camera; the simulator's ground truth)
// Publishes  wheel/driver_input (DriverInput) at ~rate, driver/finished (std_msgs/Bool, latched)
// Parameters ~mode (sim|unaided|constant|aggressive|noisy|noisy_unaided), ~direction
//            (forward|reverse), ~driver_file (YAML), ~world_file + ~lane (index) +
//            ~path_reversed (lane centre line to follow; not for constant, aggressive),
//            ~wheel_deg, ~pedal (constant mode), ~seed (aggressive holds, noisy hands), ~rate [Hz]
#include <adas_haptics/AdasState.h>
#include <adas_haptics/DriverControls.h>
#include <adas_haptics/DriverInput.h>
#include <auriga_common/ros_params.h>
#include <auriga_trailers/sim/world.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adas_haptics/driver_model.h"
#include "adas_haptics/wheel_model.h"

namespace adas_haptics {

class SimDriverNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      namespace pp = auriga_common::ros_params;
      std::string driver_file, mode = "sim", direction = "reverse", world_file;
      if (!pp::get(pnh, "driver_file", driver_file))
        throw auriga_trailers::ConfigError("~driver_file is required");
      DriverParams p = loadDriverParams(driver_file);
      pp::get(pnh, "mode", mode);
      pp::get(pnh, "direction", direction);
      p.mode = parseDriverMode(mode);
      if (direction != "forward" && direction != "reverse")
        throw auriga_trailers::ConfigError("~direction = '" + direction +
                                           "' is not one of forward, reverse");
      p.lever = direction == "forward" ? 1 : -1;
      double wheel_deg = 0.0;
      pp::get(pnh, "wheel_deg", wheel_deg);
      pp::check(std::abs(wheel_deg) <= 180, "wheel_deg", wheel_deg, "[-180, 180] deg");
      p.constant_pedal = 0.0;
      pp::get(pnh, "pedal", p.constant_pedal);
      pp::check(p.constant_pedal >= 0 && p.constant_pedal <= 1, "pedal", p.constant_pedal,
                "[0, 1]");
      if (pp::get(pnh, "start_delay", p.start_delay))  // overrides the driver file
        pp::check(p.start_delay >= 0 && p.start_delay <= 10, "start_delay", p.start_delay,
                  "[0, 10] s");
      p.constant_wheel = wheel_deg * M_PI / 180.0;
      int seed = 1;
      pp::get(pnh, "seed", seed);
      pp::check(seed >= 0, "seed", seed, ">= 0");
      p.seed = static_cast<std::uint64_t>(seed);
      double rate = 100.0;
      pp::get(pnh, "rate", rate);
      if (!(rate >= 10 && rate <= 1000))
        throw auriga_trailers::ConfigError("~rate must be in [10, 1000] Hz");

      LanePath path;
      if (followsLane(p.mode)) {
        if (!pp::get(pnh, "world_file", world_file))
          throw auriga_trailers::ConfigError("~world_file is required with mode '" + mode + "'");
        int lane = 0;
        bool reversed = false;
        pp::get(pnh, "lane", lane);
        pp::get(pnh, "path_reversed", reversed);
        auto world = auriga_trailers::sim::loadWorld(world_file);
        std::string start = "world", vehicle_file;
        pp::get(pnh, "start", start);
        if (start != "world") {
          if (!pp::get(pnh, "vehicle_file", vehicle_file))
            throw auriga_trailers::ConfigError("~vehicle_file is required with ~start = " + start);
          world.start = auriga_trailers::sim::namedStart(
              world, auriga_trailers::loadVehicleConfig(vehicle_file), start);
        }
        if (lane < 0 || lane >= static_cast<int>(world.lanes.size()))
          throw auriga_trailers::ConfigError(world_file + ": no lane " + std::to_string(lane));
        // The centre line in `map`: the world seen from the tractor's start pose.
        for (const auto& q : auriga_trailers::sim::centreLineInMap(world, lane)) {
          path.x.push_back(q.x);
          path.y.push_back(q.y);
        }
        if (reversed) {
          std::reverse(path.x.begin(), path.x.end());
          std::reverse(path.y.begin(), path.y.end());
        }
        NODELET_INFO("driver follows lane '%s' (%.1f m)%s", world.lanes[lane].name.c_str(),
                     path.length(), reversed ? " from its end" : "");
      }
      WheelFeel feel;  // the stiffness the driver's arm holds against (paper value)
      double k = feel.stiffness;
      pp::get(pnh, "wheel_stiffness", k);
      pp::check(k >= 0 && k < 100, "wheel_stiffness", k, "[0, 100) N m/rad");
      needs_lead_ = followsLane(p.mode);
      driver_ = std::make_unique<SimDriver>(p, path, k);
      NODELET_INFO("simulated driver: mode %s, %s, reaction %.2f s, max torque %.2f N m",
                   mode.c_str(), direction.c_str(), p.reaction_delay, p.max_torque);
      pub_ = nh.advertise<DriverInput>("wheel/driver_input", 10);
      finished_pub_ = nh.advertise<std_msgs::Bool>("driver/finished", 1, true);
      std_msgs::Bool f;
      f.data = false;
      finished_pub_.publish(f);
      std::string lead_topic;
      lead_topic = "ground_truth/base_link";
      pp::get(pnh, "lead_topic", lead_topic);
      controls_sub_ = nh.subscribe("wheel/controls", 10, &SimDriverNodelet::onControls, this);
      state_sub_ = nh.subscribe("adas/state", 10, &SimDriverNodelet::onState, this);
      lead_sub_ = nh.subscribe(lead_topic, 10, &SimDriverNodelet::onLead, this);
      timer_ = nh.createTimer(ros::Duration(1.0 / rate), &SimDriverNodelet::onTimer, this);
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid configuration, not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone / load exit non-zero
    }
  }

  void onControls(const DriverControls::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    controls_ = *m;
    have_controls_ = true;
  }
  void onState(const AdasState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (m->g_m > 0) g_m_ = m->g_m;
    if (m->wheel_limit > 0) theta_m_ = m->wheel_limit;
    // A driver reads the dashboard: after a safety stop it releases the pedal to resume.
    waiting_release_ = m->stop_reason == AdasState::WAITING_PEDAL_RELEASE;
  }
  void onLead(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& q = m->pose.pose.orientation;
    lead_ = {m->pose.pose.position.x, m->pose.pose.position.y,
             std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))};
    have_lead_ = true;
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    DriverInput in;
    in.header.stamp = now;
    if (have_controls_ && (have_lead_ || !needs_lead_)) {
      const DriverCommand c = driver_->step(now.toSec(), lead_, controls_.wheel_angle,
                                            controls_.wheel_rate, g_m_, theta_m_);
      in.torque = c.torque;
      in.pedal = waiting_release_ ? 0.0 : c.pedal;
      in.lever = static_cast<std::int8_t>(c.lever);
      if (c.finished && !finished_) {
        finished_ = true;
        NODELET_INFO("driver: reached the end of the lane (%.1f m)", driver_->progress());
        std_msgs::Bool f;
        f.data = true;
        finished_pub_.publish(f);
      }
    }
    pub_.publish(in);
  }

  bool needs_lead_ = true;  // lane-following modes act on the leading unit's pose

  std::unique_ptr<SimDriver> driver_;
  ros::Publisher pub_, finished_pub_;
  ros::Subscriber controls_sub_, state_sub_, lead_sub_;
  ros::Timer timer_;
  std::mutex mutex_;
  DriverControls controls_;
  bool have_controls_ = false, have_lead_ = false, finished_ = false, waiting_release_ = false;
  Pose2D lead_;
  double g_m_ = 0.4, theta_m_ = 60 * M_PI / 180;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::SimDriverNodelet, nodelet::Nodelet)
