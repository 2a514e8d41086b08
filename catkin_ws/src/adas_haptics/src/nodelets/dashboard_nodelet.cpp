// Nodelet adas_haptics/Dashboard: the driver's view (see adas_haptics/dashboard.h).
//
// Subscribes adas/state (AdasState), front_camera/image_raw and rear_camera/image_raw
// (image_transport, ~image_transport selects raw|compressed) with their camera_info, and TF from
// each camera's optical frame (the image's frame_id) to the unit that carries it
// (~front_unit_frame, ~rear_unit_frame). Only the cameras the view needs now are subscribed (auto:
// the camera of the current direction), and only while dashboard/image has subscribers (the
// simulator renders a camera only while subscribed).
// Publishes, at ~rate of ROS time (simulated time under /use_sim_time):
//   dashboard/image (image_transport: raw + compressed, composed only while subscribed),
//   dashboard/predicted_path (nav_msgs/Path in the leading unit's frame, stamped with the state's
//   time: the path drawn into the image, for RViz and tests).
// Parameters: ~dashboard_file (config/adas/dashboard.yaml), ~view (overrides the file's: auto,
// front, rear, both), ~front_unit_frame (base_link), ~rear_unit_frame (trailer_2).
// A camera whose frames stop is shown as NO SIGNAL with the age of its last frame, and comes back
// as soon as frames arrive again.
#include <adas_haptics/AdasState.h>
#include <auriga_common/ros_params.h>
#include <auriga_trailers/vehicle_config.h>
#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adas_haptics/dashboard.h"

namespace adas_haptics {

namespace db = dashboard;

class DashboardNodelet : public nodelet::Nodelet {
 private:
  struct Cam {
    std::string name, topic, unit_frame;
    image_transport::Subscriber image_sub;
    ros::Subscriber info_sub;
    cv::Mat image;
    std::string optical_frame;
    ros::Time received, stamp;
    sensor_msgs::CameraInfo info;
    bool have_info = false;
    bool subscribed = false;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string file, view;
    try {
      namespace pp = auriga_common::ros_params;
      if (!pp::get(pnh, "dashboard_file", file))
        throw auriga_trailers::ConfigError("parameter ~dashboard_file is required");
      params_ = db::loadDashboardParams(file);
      if (pp::get(pnh, "view", view) && !view.empty()) params_.view = db::parseView(view, "~view");
      cams_[0].unit_frame = "base_link";
      cams_[1].unit_frame = "trailer_2";
      pp::get(pnh, "front_unit_frame", cams_[0].unit_frame);
      pp::get(pnh, "rear_unit_frame", cams_[1].unit_frame);
      composer_ = std::make_unique<db::DashboardComposer>(params_);
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid configuration, not starting: %s", e.what());
      throw;  // the loader reports the failure: nodelet standalone / load exit non-zero
    }
    cams_[0].name = "front camera";
    cams_[0].topic = "front_camera";
    cams_[1].name = "rear camera";
    cams_[1].topic = "rear_camera";
    NODELET_INFO("dashboard: %dx%d px at %.1f Hz, view %s, hitch margins %.1f/%.1f deg",
                 params_.width, params_.height, params_.rate, db::toString(params_.view),
                 params_.hitch_warn_margin * 180 / M_PI, params_.hitch_danger_margin * 180 / M_PI);

    tf_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    it_ = std::make_unique<image_transport::ImageTransport>(nh);
    image_pub_ = it_->advertise("dashboard/image", 1);
    path_pub_ = nh.advertise<nav_msgs::Path>("dashboard/predicted_path", 1);
    state_sub_ = nh.subscribe("adas/state", 5, &DashboardNodelet::onState, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.rate), &DashboardNodelet::onTimer, this);
  }

  /// Lazy: only the cameras the view needs now (auto: the camera of the current direction) are
  /// subscribed, and only while someone watches dashboard/image (the simulator renders a camera
  /// only while it has subscribers).
  void updateCameraSubscriptions(bool watched, int direction) {
    ros::NodeHandle& nh = getNodeHandle();
    const int wanted = watched ? composer_->camerasFor(direction) : 0;  // bit 1 front, bit 2 rear
    for (int c = 0; c < 2; ++c) {
      Cam& cam = cams_[c];
      const bool want = (wanted & (1 << c)) != 0;
      if (want == cam.subscribed) continue;
      cam.subscribed = want;
      if (!want) {
        cam.image_sub.shutdown();
        cam.info_sub.shutdown();
        NODELET_INFO("dashboard: unsubscribed from the %s", cam.name.c_str());
        continue;
      }
      const boost::function<void(const sensor_msgs::ImageConstPtr&)> on_image =
          [this, c](const sensor_msgs::ImageConstPtr& m) { onImage(c, m); };
      cam.image_sub = it_->subscribe(cam.topic + "/image_raw", 1, on_image);
      cam.info_sub = nh.subscribe<sensor_msgs::CameraInfo>(
          cam.topic + "/camera_info", 1,
          [this, c](const sensor_msgs::CameraInfo::ConstPtr& m) { onInfo(c, m); });
      NODELET_INFO("dashboard: subscribed to the %s", cam.name.c_str());
    }
  }

  void onState(const AdasState::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = *m;
    state_received_ = ros::Time::now();
    have_state_ = true;
  }

  void onImage(int c, const sensor_msgs::ImageConstPtr& m) {
    cv::Mat img;
    try {
      img = cv_bridge::toCvShare(m, "bgr8")->image.clone();
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "%s: cannot convert image (%s): %s", cams_[c].name.c_str(),
                             m->encoding.c_str(), e.what());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    cams_[c].image = img;
    cams_[c].optical_frame = m->header.frame_id;
    cams_[c].stamp = m->header.stamp;
    cams_[c].received = ros::Time::now();
  }

  void onInfo(int c, const sensor_msgs::CameraInfo::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    cams_[c].info = *m;
    cams_[c].have_info = true;
  }

  /// The camera's geometry from camera_info and TF; false (path not drawn) when either is missing
  /// or not a plain pinhole.
  bool geometry(Cam& cam, db::CameraView& v) {
    if (!cam.have_info || cam.optical_frame.empty()) return false;
    const auto& K = cam.info.K;
    if (!(K[0] > 0 && K[4] > 0) || cam.info.width != static_cast<unsigned>(cam.image.cols) ||
        cam.info.height != static_cast<unsigned>(cam.image.rows))
      return false;
    for (double d : cam.info.D)
      if (d != 0.0) {
        NODELET_WARN_THROTTLE(10.0, "%s: distortion is not modelled; no predicted path",
                              cam.name.c_str());
        return false;
      }
    v.k.width = static_cast<int>(cam.info.width);
    v.k.height = static_cast<int>(cam.info.height);
    v.k.fx = K[0];
    v.k.fy = K[4];
    v.k.cx = K[2];
    v.k.cy = K[5];
    try {
      // Latest transform: the PTZ joints move, the mount is fixed.
      const auto t = tf_->lookupTransform(cam.unit_frame, cam.optical_frame, ros::Time(0));
      const auto& q = t.transform.rotation;
      const auto& p = t.transform.translation;
      v.optical_in_unit =
          Eigen::Translation3d(p.x, p.y, p.z) * Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(5.0, "%s: no TF %s -> %s (%s); no predicted path", cam.name.c_str(),
                            cam.unit_frame.c_str(), cam.optical_frame.c_str(), e.what());
      return false;
    }
    return true;
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    updateCameraSubscriptions(image_pub_.getNumSubscribers() > 0,
                              have_state_ ? state_.direction : 0);
    db::DashboardInput in;
    db::StateView& s = in.state;
    if (have_state_) {
      s.valid = true;
      s.age = (now - state_received_).toSec();
      s.direction = state_.direction;
      s.leading_unit = state_.leading_unit;
      s.assist = state_.assist;
      s.g_m = state_.g_m;
      s.g_s = state_.g_s;
      s.v_s = state_.v_s;
      s.wheel_angle = state_.wheel_angle;
      s.wheel_limit = state_.wheel_limit;
      s.wheel_at_limit = state_.wheel_at_limit;
      s.envelope_active = state_.envelope_active;
      s.envelope_safe = state_.envelope_safe;
      s.g_request = state_.g_request;
      s.g_lower = state_.g_lower;
      s.g_upper = state_.g_upper;
      s.pedal = state_.pedal;
      s.hitch_angles = state_.hitch_angles;
      s.hitch_limits = state_.hitch_limits;
      s.hitch_margins = state_.hitch_margins;
      s.stopped = state_.stopped;
      s.stop_reason = state_.stop_reason;
      s.stop_detail = state_.stop_detail;
      s.hitch_source = state_.hitch_source;
      s.hitch_degraded = state_.hitch_degraded;
    }
    const int direction = have_state_ ? state_.direction : 0;
    db::CameraView* views[2] = {&in.front, &in.rear};
    for (int c = 0; c < 2; ++c) {
      Cam& cam = cams_[c];
      db::CameraView& v = *views[c];
      v.name = cam.name;
      v.on_leading_unit = (c == 0) == (direction >= 0);
      if (cam.image.empty()) continue;
      v.image = cam.image;  // shared, not copied
      v.age = (now - cam.received).toSec();
      if (v.age < 0) v.age = 0;  // simulated time restarted
      if (v.on_leading_unit && direction != 0) v.have_geometry = geometry(cam, v);
    }
    if (have_state_ && direction != 0) publishPath(direction, now);
    if (image_pub_.getNumSubscribers() == 0) return;  // compose only for someone
    const cv::Mat& out = composer_->compose(in);
    cv_bridge::CvImage msg;
    msg.header.stamp = now;
    msg.header.frame_id = "dashboard";
    msg.encoding = "bgr8";
    msg.image = out;
    image_pub_.publish(msg.toImageMsg());
  }

  void publishPath(int direction, const ros::Time& now) {
    if (path_pub_.getNumSubscribers() == 0) return;
    nav_msgs::Path path;
    path.header.stamp = state_.header.stamp.isZero() ? now : state_.header.stamp;
    path.header.frame_id = cams_[direction < 0 ? 1 : 0].unit_frame;
    for (const auto& p :
         db::predictedPath(state_.g_s, direction, params_.path_length, params_.path_step)) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose.position.x = p.x();
      ps.pose.position.y = p.y();
      ps.pose.orientation.w = 1.0;
      path.poses.push_back(ps);
    }
    path_pub_.publish(path);
  }

  db::DashboardParams params_;
  std::unique_ptr<db::DashboardComposer> composer_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::Publisher image_pub_;
  ros::Publisher path_pub_;
  ros::Subscriber state_sub_;
  ros::Timer timer_;
  std::mutex mutex_;
  Cam cams_[2];
  AdasState state_;
  ros::Time state_received_;
  bool have_state_ = false;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::DashboardNodelet, nodelet::Nodelet)
