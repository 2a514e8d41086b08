// Nodelet adas_haptics/AdasTransform: ROS adapter of AdasTransform (adas_core.h).
//
// Subscribes  wheel/controls (adas_haptics/DriverControls), hitch_angles (sensor_msgs/JointState),
//             cmd_vel (to detect a second publisher), odom (nav_msgs/Odometry: the track
//             encoders' twist, for the slip compensation; optional), camera_hitch/hitch_angles
//             (sensor_msgs/JointState from adas_haptics/CameraHitch: position = angle, effort =
//             confidence, the image's stamp; optional: the draw-wire cross-check, HITCH_DISAGREE)
// Publishes   cmd_vel (geometry_msgs/Twist) every control period, adas/state (AdasState),
//             adas/wheel_bounds (WheelBounds, every control period: the end stops the wheel must
//             render, the safety envelope's admissible interval), adas/wheel_limit
//             (std_msgs/Float64, latched: theta_m, the outer bound)
// Parameters  ~vehicle_file, ~adas_file (YAML), ~assist (overrides the file when set)
#include <adas_haptics/AdasState.h>
#include <adas_haptics/DriverControls.h>
#include <adas_haptics/WheelBounds.h>
#include <auriga_common/ros_params.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>

#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adas_haptics/adas_core.h"
#include "adas_haptics/adas_diagnostics.h"

namespace adas_haptics {

class AdasTransformNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string vehicle_file, adas_file;
    try {
      namespace pp = auriga_common::ros_params;
      if (!pp::get(pnh, "vehicle_file", vehicle_file) || !pp::get(pnh, "adas_file", adas_file))
        throw auriga_trailers::ConfigError("parameters ~vehicle_file and ~adas_file are required");
      const auto vehicle = auriga_trailers::loadVehicleConfig(vehicle_file);
      AdasParams params = loadAdasParams(adas_file);
      bool assist;
      if (pp::get(pnh, "assist", assist)) params.assist = assist;
      adas_ = std::make_unique<AdasTransform>(vehicle, params);
      NODELET_INFO(
          "ADAS for '%s' (%zu trailers), assist %s, safety envelope %s (margin %.1f deg): g_m "
          "forward %.3f 1/m, backward %.3f 1/m, theta_m %.1f deg, max speed %.2f m/s, cycle %.0f "
          "ms, slip compensation %s",
          vehicle.name.c_str(), vehicle.trailers.size(), params.assist ? "on" : "OFF (unaided)",
          adas_->envelope() ? "on" : "off", vehicle.envelope.margin * 180 / M_PI,
          adas_->forwardLimit(), adas_->backwardLimit(), params.wheel_limit * 180 / M_PI,
          params.max_speed, params.control_period * 1e3,
          params.assist && params.slip_adaptation > 0 ? "on" : "off");
      for (std::size_t i = 0; i < vehicle.trailers.size(); ++i)
        hitch_names_.push_back("hitch_" + std::to_string(i + 1));
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid configuration, not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone / load exit non-zero
    }
    const auto& p = adas_->params();
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    state_pub_ = nh.advertise<AdasState>("adas/state", 10);
    limit_pub_ = nh.advertise<std_msgs::Float64>("adas/wheel_limit", 1, true);
    bounds_pub_ = nh.advertise<WheelBounds>("adas/wheel_bounds", 10);
    std_msgs::Float64 lim;
    lim.data = p.wheel_limit;
    limit_pub_.publish(lim);
    controls_sub_ = nh.subscribe("wheel/controls", 10, &AdasTransformNodelet::onControls, this,
                                 ros::TransportHints().tcpNoDelay());
    hitch_sub_ = nh.subscribe("hitch_angles", 10, &AdasTransformNodelet::onHitch, this,
                              ros::TransportHints().tcpNoDelay());
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &AdasTransformNodelet::onCommandSeen, this);
    odom_sub_ = nh.subscribe("odom", 10, &AdasTransformNodelet::onOdom, this,
                             ros::TransportHints().tcpNoDelay());
    camera_sub_ =
        nh.subscribe("camera_hitch/hitch_angles", 10, &AdasTransformNodelet::onCameraHitch, this,
                     ros::TransportHints().tcpNoDelay());
    state_.hitch_limits = adas_->hitchLimits();
    state_.wheel_limit = p.wheel_limit;
    state_.assist = p.assist;
    timer_ = nh.createTimer(ros::Duration(p.control_period), &AdasTransformNodelet::onTimer, this);
    // /diagnostics once a second of wall time, from the last cycle's output.
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("ADAS transform");
    updater_->add("ADAS transform", [this](diagnostic_updater::DiagnosticStatusWrapper& st) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!have_output_)
        st.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no control cycle yet");
      else
        fillStatus(last_output_, adas_->params().assist, st);
    });
    diag_timer_ = nh.createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
  }

  /// The age of an input counts from the older of its stamp and its arrival: a delayed message
  /// (link delay, a backlog after an outage) is as old as its stamp, and a stamp from the future
  /// (the interface PC's clock ahead of ours) cannot make an input look fresh for longer.
  static double sampleTime(const ros::Time& stamp) {
    const ros::Time arrival = ros::Time::now();
    return (stamp.isZero() || stamp > arrival ? arrival : stamp).toSec();
  }

  void onControls(const DriverControls::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    ControlsSample c;
    c.stamp = sampleTime(m->header.stamp);
    c.wheel_angle = m->wheel_angle;
    c.pedal = m->pedal;
    c.lever = m->lever;
    c.wheel_range = m->wheel_range;
    adas_->setControls(c);
  }

  void onHitch(const sensor_msgs::JointState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    beta_.assign(hitch_names_.size(), std::numeric_limits<double>::quiet_NaN());
    std::size_t found = 0;
    for (std::size_t i = 0; i < m->name.size() && i < m->position.size(); ++i) {
      for (std::size_t j = 0; j < hitch_names_.size(); ++j) {
        if (m->name[i] == hitch_names_[j]) {
          beta_[j] = m->position[i];
          ++found;
        }
      }
    }
    if (found != hitch_names_.size()) beta_.resize(found);  // reported as a count mismatch
    adas_->setHitchAngles(sampleTime(m->header.stamp), beta_);
  }

  /// Camera readings by name (a message may carry only some hitches: the others have no opinion).
  void onCameraHitch(const sensor_msgs::JointState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    cam_beta_.assign(hitch_names_.size(), std::numeric_limits<double>::quiet_NaN());
    cam_conf_.assign(hitch_names_.size(), 0.0);
    for (std::size_t i = 0; i < m->name.size() && i < m->position.size(); ++i)
      for (std::size_t j = 0; j < hitch_names_.size(); ++j)
        if (m->name[i] == hitch_names_[j]) {
          cam_beta_[j] = m->position[i];
          cam_conf_[j] = i < m->effort.size() ? m->effort[i] : 0.0;
        }
    adas_->setCameraHitchAngles(m->header.stamp.toSec(), cam_beta_, cam_conf_);
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    adas_->setOdometry(
        {sampleTime(m->header.stamp), m->twist.twist.linear.x, m->twist.twist.angular.z});
  }

  void onCommandSeen(const ros::MessageEvent<geometry_msgs::Twist const>& ev) {
    const std::string& who = ev.getPublisherName();
    if (who == ros::this_node::getName()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    other_publisher_ = who;
    other_seen_ = ros::Time::now();
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    const bool other = !other_publisher_.empty() && (now - other_seen_).toSec() < 1.0;
    adas_->setSecondPublisher(other || cmd_sub_.getNumPublishers() > 1, other_publisher_);
    const AdasOutput& o = adas_->step(now.toSec());
    last_output_ = o;
    have_output_ = true;

    geometry_msgs::Twist cmd;
    cmd.linear.x = o.cmd.v;
    cmd.angular.z = o.cmd.w;
    cmd_pub_.publish(cmd);

    // Logged when the reason changes, or its detail (an envelope stop's numbers change every
    // cycle: those at most once a second).
    const bool detail_changed =
        o.stopped && o.detail != last_detail_ && !o.detail.empty() &&
        (o.reason != StopReason::kEnvelopeStop || (now - last_detail_log_).toSec() >= 1.0);
    if (o.reason != last_reason_ || detail_changed) {
      last_detail_log_ = now;
      if (o.stopped && o.reason != StopReason::kWaitingPedalRelease &&
          o.reason != StopReason::kNoDirection)
        NODELET_WARN("STOP: %s (%s)", toString(o.reason), o.detail.c_str());
      else if (o.stopped)
        NODELET_INFO("standing: %s (%s)", toString(o.reason), o.detail.c_str());
      else
        NODELET_INFO("running: direction %s, leading unit %s, g_m %.3f 1/m",
                     o.direction > 0 ? "forward" : "reverse",
                     adas_->leadingUnit(o.direction).c_str(), o.g_m);
      last_reason_ = o.reason;
      last_detail_ = o.detail;
    }

    bounds_.header.stamp = now;
    bounds_.lower = o.wheel_lower;
    bounds_.upper = o.wheel_upper;
    bounds_.wheel_limit = adas_->params().wheel_limit;
    bounds_.envelope_active = o.envelope_active;
    bounds_pub_.publish(bounds_);
    if (o.envelope_active && !last_active_)
      NODELET_INFO_THROTTLE(2.0,
                            "safety envelope steering: wheel asks %.3f 1/m, applied %.3f 1/m "
                            "(admissible [%.3f, %.3f] 1/m)",
                            o.g_request, o.g_s, o.g_lower, o.g_upper);
    last_active_ = o.envelope_active;
    if (o.curvature_gain_at_limit && !last_gain_limit_)
      NODELET_WARN("slip compensation at its bound: set-point gain %.3f (adas.slip_limit)",
                   o.curvature_gain);
    last_gain_limit_ = o.curvature_gain_at_limit;
    // Logged when degraded mode starts or ends (its detail's numbers change every frame).
    if (o.degraded != last_degraded_) {
      if (o.degraded)
        NODELET_WARN("degraded hitch sensing (%.0f %% speed): %s",
                     100.0 * adas_->params().degraded_speed_factor, o.degraded_detail.c_str());
      else
        NODELET_INFO("hitch sensing: every hitch on its draw-wire sensor again");
      last_degraded_ = o.degraded;
    }

    if (state_pub_.getNumSubscribers() == 0) return;
    state_.header.stamp = now;
    state_.direction = static_cast<std::int8_t>(o.direction);
    state_.leading_unit = adas_->leadingUnit(o.direction);
    state_.g_m = o.g_m;
    state_.wheel_angle = adas_->controls().wheel_angle;
    state_.wheel_range = adas_->controls().wheel_range;
    state_.wheel_at_limit = o.wheel_at_limit;
    state_.pedal = adas_->controls().pedal;
    state_.v_s = o.v_s;
    state_.g_s = o.g_s;
    state_.cmd_v = o.cmd.v;
    state_.cmd_w = o.cmd.w;
    state_.saturation = o.saturation;
    state_.hitch_angles = adas_->hitchAnglesUsed();
    state_.hitch_source = toString(o.hitch_source);
    state_.hitch_degraded = o.degraded;
    state_.hitch_degraded_detail = o.degraded_detail;
    state_.hitch_margins = o.margins;
    state_.stopped = o.stopped;
    state_.stop_reason = static_cast<std::uint8_t>(o.reason);
    state_.stop_detail = o.detail;
    const double t = now.toSec(), tc = adas_->controls().stamp, th = adas_->hitchStamp();
    state_.controls_age = tc < 0 ? -1.0 : t - tc;
    state_.hitch_age = th < 0 ? -1.0 : t - th;
    state_.g_request = o.g_request;
    state_.envelope_active = o.envelope_active;
    state_.envelope_safe = o.envelope_safe;
    state_.g_lower = o.g_lower;
    state_.g_upper = o.g_upper;
    state_.wheel_lower = o.wheel_lower;
    state_.wheel_upper = o.wheel_upper;
    state_.predicted_margin = o.predicted_margin;
    state_.envelope_speed_limit = o.speed_limit;
    state_.envelope_predictions = o.predictions;
    state_.curvature_gain = o.curvature_gain;
    state_.curvature_gain_at_limit = o.curvature_gain_at_limit;
    state_pub_.publish(state_);
  }

  std::unique_ptr<AdasTransform> adas_;
  std::vector<std::string> hitch_names_;
  std::vector<double> beta_;
  ros::Publisher cmd_pub_, state_pub_, limit_pub_, bounds_pub_;
  ros::Subscriber controls_sub_, hitch_sub_, cmd_sub_, odom_sub_, camera_sub_;
  std::vector<double> cam_beta_, cam_conf_;  // scratch of onCameraHitch
  WheelBounds bounds_;
  bool last_active_ = false, last_gain_limit_ = false;
  bool last_degraded_ = false;
  ros::Timer timer_;
  std::mutex mutex_;
  std::string other_publisher_;
  ros::Time other_seen_;
  StopReason last_reason_ = StopReason::kOk;
  std::string last_detail_;
  ros::Time last_detail_log_;
  AdasState state_;
  AdasOutput last_output_;  // under mutex_
  bool have_output_ = false;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diag_timer_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::AdasTransformNodelet, nodelet::Nodelet)
