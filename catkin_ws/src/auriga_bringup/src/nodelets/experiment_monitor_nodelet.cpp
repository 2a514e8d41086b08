// Nodelet auriga_bringup/ExperimentMonitor: referee of a lane experiment (experiment_monitor.h).
//
// Subscribes ground_truth/base_link, ground_truth/trailer_1..N (nav_msgs/Odometry in `map`),
//            adas/state (AdasState), driver/finished (std_msgs/Bool)
// Publishes  experiment/outcome (std_msgs/String, latched): "<outcome>: <detail>"
// Parameters ~vehicle_file, ~world_file, ~lane, ~path_reversed, ~direction (forward|reverse),
//            ~max_duration [s], ~lane_tolerance [m], ~outcome_file (also written there as JSON)
// When the outcome is decided it is logged and published, and the process shuts down, which ends
// a launch that marks this node required (the recorder then closes its bag).
#include <adas_haptics/AdasState.h>
#include <auriga_common/ros_params.h>
#include <auriga_trailers/sim/world.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "auriga_bringup/experiment_monitor.h"

namespace auriga_bringup {

class ExperimentMonitorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      namespace pp = auriga_common::ros_params;
      std::string vehicle_file, world_file, direction = "reverse";
      if (!pp::get(pnh, "vehicle_file", vehicle_file) || !pp::get(pnh, "world_file", world_file))
        throw auriga_trailers::ConfigError("~vehicle_file and ~world_file are required");
      const auto vehicle = auriga_trailers::loadVehicleConfig(vehicle_file);
      auto world = auriga_trailers::sim::loadWorld(world_file);
      std::string start = "world";
      pp::get(pnh, "start", start);
      world.start = auriga_trailers::sim::namedStart(world, vehicle, start);
      pp::get(pnh, "direction", direction);
      if (direction != "forward" && direction != "reverse")
        throw auriga_trailers::ConfigError("~direction = '" + direction +
                                           "' is not one of forward, reverse");
      MonitorParams p;
      p.direction = direction == "forward" ? 1 : -1;
      pp::get(pnh, "max_duration", p.max_duration);
      pp::check(p.max_duration > 0 && std::isfinite(p.max_duration), "max_duration", p.max_duration,
                "(0, inf) s");
      pp::get(pnh, "lane_tolerance", p.lane_tolerance);
      pp::check(p.lane_tolerance >= 0 && p.lane_tolerance <= 10, "lane_tolerance", p.lane_tolerance,
                "[0, 10] m");
      outcome_file_.clear();
      pp::get(pnh, "outcome_file", outcome_file_);
      if (!outcome_file_.empty()) {
        const auto dir = std::filesystem::path(outcome_file_).parent_path();
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
          throw auriga_trailers::ConfigError("cannot create " + dir.string() + ": " + ec.message());
      }
      int lane = 0;
      bool reversed = false;
      pp::get(pnh, "lane", lane);
      pp::get(pnh, "path_reversed", reversed);
      if (lane < 0 || lane >= static_cast<int>(world.lanes.size()))
        throw auriga_trailers::ConfigError(world_file + ": no lane " + std::to_string(lane));
      p.lane_half_width = 0.5 * world.lanes[lane].width;
      adas_haptics::LanePath path;  // the centre line in `map`, where the ground truth is
      for (const auto& q : auriga_trailers::sim::centreLineInMap(world, lane)) {
        path.x.push_back(q.x);
        path.y.push_back(q.y);
      }
      (void)reversed;  // distance to the centre line does not depend on the direction of travel
      monitor_ = std::make_unique<ExperimentMonitor>(vehicle, path, p);
      poses_.resize(vehicle.trailers.size() + 1);
      seen_.assign(poses_.size(), false);
      for (std::size_t u = 0; u < poses_.size(); ++u) {
        const std::string topic =
            u == 0 ? "ground_truth/base_link" : "ground_truth/trailer_" + std::to_string(u);
        subs_.push_back(nh.subscribe<nav_msgs::Odometry>(
            topic, 20, [this, u](const nav_msgs::Odometry::ConstPtr& m) { onPose(u, m); }));
      }
      NODELET_INFO("experiment monitor: %s, lane '%s' half width %.2f m, max %.0f s",
                   direction.c_str(), world.lanes[lane].name.c_str(), p.lane_half_width,
                   p.max_duration);
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid configuration, not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone / load exit non-zero
    }
    outcome_pub_ = nh.advertise<std_msgs::String>("experiment/outcome", 1, true);
    state_sub_ = nh.subscribe("adas/state", 20, &ExperimentMonitorNodelet::onState, this);
    finished_sub_ = nh.subscribe("driver/finished", 1, &ExperimentMonitorNodelet::onFinished, this);
    timer_ = nh.createTimer(ros::Duration(0.05), &ExperimentMonitorNodelet::onTimer, this);
  }

  void onPose(std::size_t u, const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& q = m->pose.pose.orientation;
    poses_[u] = {m->pose.pose.position.x, m->pose.pose.position.y,
                 std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))};
    seen_[u] = true;
    if (u + 1 == poses_.size() && std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; }))
      monitor_->updatePoses(m->header.stamp.toSec(), poses_);
  }
  void onState(const adas_haptics::AdasState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool fault = m->stopped &&
                       m->stop_reason != adas_haptics::AdasState::WAITING_PEDAL_RELEASE &&
                       m->stop_reason != adas_haptics::AdasState::NO_DIRECTION;
    // Until the ADAS has had all its inputs once, the run has not started: a wheel nodelet that
    // loads late is no safety stop (a run that never starts ends at ~max_duration).
    if (!fault) adas_ready_ = true;
    if (!adas_ready_) return;
    monitor_->updateAdas(m->header.stamp.toSec(), fault, m->stop_detail);
  }
  void onFinished(const std_msgs::Bool::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_->updateFinished(ros::Time::now().toSec(), m->data);
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = ros::Time::now().toSec();
    if (start_ < 0) start_ = t;
    if (t - last_progress_ >= 10.0) {
      last_progress_ = t;
      NODELET_INFO("experiment: t = %.0f s, largest distance from the lane centre %.2f m",
                   t - start_, monitor_->largestLaneDistance());
    }
    if (done_ || monitor_->evaluate(t) == Outcome::kRunning) return;
    done_ = true;
    std_msgs::String s;
    s.data = std::string(toString(monitor_->outcome())) + ": " + monitor_->detail();
    outcome_pub_.publish(s);
    if (monitor_->outcome() == Outcome::kCompleted)
      NODELET_INFO("EXPERIMENT OUTCOME: %s", s.data.c_str());
    else
      NODELET_WARN("EXPERIMENT OUTCOME: %s", s.data.c_str());
    if (!outcome_file_.empty()) {
      std::ofstream f(outcome_file_);
      f << "{\"outcome\": \"" << toString(monitor_->outcome()) << "\", \"detail\": \""
        << monitor_->detail() << "\", \"duration\": " << t - start_ << "}\n";
    }
    // Give the recorder a moment (wall time) to store the outcome, then end the launch.
    shutdown_timer_ = getNodeHandle().createWallTimer(
        ros::WallDuration(1.5), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
  }

  std::unique_ptr<ExperimentMonitor> monitor_;
  std::vector<auriga_trailers::Pose2D> poses_;
  std::vector<bool> seen_;
  std::vector<ros::Subscriber> subs_;
  ros::Subscriber state_sub_, finished_sub_;
  ros::Publisher outcome_pub_;
  ros::Timer timer_;
  ros::WallTimer shutdown_timer_;
  std::mutex mutex_;
  std::string outcome_file_;
  double start_ = -1.0, last_progress_ = -1e9;
  bool done_ = false;
  bool adas_ready_ = false;
};

}  // namespace auriga_bringup

PLUGINLIB_EXPORT_CLASS(auriga_bringup::ExperimentMonitorNodelet, nodelet::Nodelet)
