// Nodelet adas_haptics/CameraHitch: ROS adapter of CameraHitchEstimator (camera_hitch.h).
//
// Subscribes  hitch_camera_k/image_raw + camera_info (image_transport CameraSubscriber, bgr8 or
//             mono8), k = 1..N: the camera of hitch k, fixed on unit k-1, seeing trailer k's
//             marker (the vehicle file's trailers[k-1].marker)
// Publishes   camera_hitch/hitch_angles (sensor_msgs/JointState), one message per image, the
//             image's stamp: name hitch_k, position = beta_k [rad] (NaN: no reading), velocity
//             = 1-sigma of the angle [rad] (NaN: none), effort = confidence in [0, 1] (0: none)
// TF          the optical frame of each image (header.frame_id) in its unit's frame (base_link
//             for k = 1, trailer_{k-1} otherwise), looked up once (a fixed mount: the URDF)
// Parameters  ~vehicle_file (string, required), ~hitches (int list, default 1..N: the cameras
//             to use), ~min_side_px, ~max_rms_px, ~fit_scale_px, ~sigma_px, ~roi_margin_px
//             (CameraHitchParams; a value out of range stops the nodelet naming it),
//             ~frame_timeout (0.5 s: older or later frames are STALE), ~min_confidence (0.5:
//             below it WARN, as the ADAS's camera_min_confidence)
// Diagnostics /diagnostics, one status per hitch camera ("<node>: hitch_k camera", 1 Hz of wall
//             time; camera_hitch_diagnostics.h): OK, WARN with the reason of no reading
//             (occluded or dirty marker, covered lens), STALE for missing or late frames
#include <auriga_common/ros_params.h>
#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <image_transport/image_transport.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adas_haptics/camera_hitch.h"
#include "adas_haptics/camera_hitch_diagnostics.h"

namespace adas_haptics {

class CameraHitchNodelet : public nodelet::Nodelet {
 private:
  struct Camera {
    int hitch = 0;
    std::string unit_frame;
    std::unique_ptr<CameraHitchEstimator> estimator;  // once the mount is known from TF
    image_transport::CameraSubscriber sub;
    CameraHitchHealth health;
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      namespace pp = auriga_common::ros_params;
      std::string vehicle_file;
      if (!pp::get(pnh, "vehicle_file", vehicle_file))
        throw auriga_trailers::ConfigError("parameter ~vehicle_file is required");
      vehicle_ = auriga_trailers::loadVehicleConfig(vehicle_file);
      pp::get(pnh, "min_side_px", params_.min_side_px);
      pp::get(pnh, "max_rms_px", params_.max_rms_px);
      pp::get(pnh, "fit_scale_px", params_.fit_scale_px);
      pp::get(pnh, "sigma_px", params_.sigma_px);
      pp::get(pnh, "roi_margin_px", params_.roi_margin_px);
      validateParams(params_);
      pp::get(pnh, "frame_timeout", frame_timeout_);
      pp::get(pnh, "min_confidence", min_confidence_);
      if (!(frame_timeout_ > 0 && frame_timeout_ <= 10))
        throw auriga_trailers::ConfigError(pnh.resolveName("frame_timeout") + " = " +
                                           std::to_string(frame_timeout_) +
                                           " is out of range: (0, 10] s");
      if (!(min_confidence_ > 0 && min_confidence_ <= 1))
        throw auriga_trailers::ConfigError(pnh.resolveName("min_confidence") + " = " +
                                           std::to_string(min_confidence_) +
                                           " is out of range: (0, 1]");
      std::vector<int> hitches;
      if (!pnh.getParam("hitches", hitches))
        for (std::size_t k = 1; k <= vehicle_.numTrailers(); ++k)
          hitches.push_back(static_cast<int>(k));
      for (int k : hitches) {
        if (k < 1 || k > static_cast<int>(vehicle_.numTrailers()))
          throw auriga_trailers::ConfigError(pnh.resolveName("hitches") + ": hitch " +
                                             std::to_string(k) + " is not in [1, " +
                                             std::to_string(vehicle_.numTrailers()) + "]");
        // Refused now when the trailer has no marker (names the trailer).
        hitchViews(vehicle_, {Eigen::Isometry3d::Identity()}, k);
        auto c = std::make_unique<Camera>();
        c->hitch = k;
        c->unit_frame = k == 1 ? "base_link" : "trailer_" + std::to_string(k - 1);
        c->health.hitch = k;
        cameras_.push_back(std::move(c));
      }
    } catch (const std::exception& e) {
      NODELET_FATAL("camera hitch: invalid configuration, not starting: %s", e.what());
      throw;
    }
    tf_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_, nh);
    pub_ = nh.advertise<sensor_msgs::JointState>("camera_hitch/hitch_angles", 20);
    image_transport::ImageTransport it(nh);
    for (auto& c : cameras_) {
      Camera* cam = c.get();
      cam->sub = it.subscribeCamera(
          "hitch_camera_" + std::to_string(cam->hitch) + "/image_raw", 2,
          [this, cam](const sensor_msgs::ImageConstPtr& img,
                      const sensor_msgs::CameraInfoConstPtr& info) { onImage(*cam, img, info); });
      cam->health.topic = cam->sub.getTopic();
      NODELET_INFO("camera hitch: hitch_%d from %s (marker %d, %.3f m, on '%s')", cam->hitch,
                   cam->sub.getTopic().c_str(), vehicle_.trailers[cam->hitch - 1].marker.id,
                   vehicle_.trailers[cam->hitch - 1].marker.size,
                   vehicle_.trailers[cam->hitch - 1].name.c_str());
    }
    // /diagnostics once a second of wall time (also while the simulated clock stands still).
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, getPrivateNodeHandle(), getName());
    updater_->setHardwareID("hitch cameras");
    for (auto& c : cameras_) {
      Camera* cam = c.get();
      updater_->add("hitch_" + std::to_string(cam->hitch) + " camera",
                    [this, cam](diagnostic_updater::DiagnosticStatusWrapper& st) {
                      std::lock_guard<std::mutex> lock(mutex_);
                      fillStatus(cam->health, ros::Time::now().toSec(), frame_timeout_,
                                 min_confidence_, st);
                    });
    }
    diag_timer_ = nh.createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
  }

  void onImage(Camera& cam, const sensor_msgs::ImageConstPtr& img,
               const sensor_msgs::CameraInfoConstPtr& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    CameraHitchHealth& h = cam.health;
    ++h.frames;
    h.last_arrival = ros::Time::now().toSec();
    h.last_stamp = img->header.stamp.toSec();
    h.last_valid = false;
    if (!cam.estimator) {
      geometry_msgs::TransformStamped t;
      try {
        t = tf_->lookupTransform(cam.unit_frame, img->header.frame_id, ros::Time(0));
      } catch (const tf2::TransformException& e) {
        NODELET_WARN_THROTTLE(2.0, "camera hitch: hitch_%d: no mount yet (%s in %s): %s", cam.hitch,
                              img->header.frame_id.c_str(), cam.unit_frame.c_str(), e.what());
        h.last_reason = "no camera mount in TF";
        return;
      }
      const auto& q = t.transform.rotation;
      const auto& p = t.transform.translation;
      Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
      m.linear() = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
      m.translation() = Eigen::Vector3d(p.x, p.y, p.z);
      cam.estimator =
          std::make_unique<CameraHitchEstimator>(params_, hitchViews(vehicle_, {m}, cam.hitch));
      h.mount_known = true;
      NODELET_INFO("camera hitch: hitch_%d camera %s at (%.3f, %.3f, %.3f) m in %s", cam.hitch,
                   img->header.frame_id.c_str(), p.x, p.y, p.z, cam.unit_frame.c_str());
    }
    CameraCalibration calib;
    calib.width = static_cast<int>(info->width);
    calib.height = static_cast<int>(info->height);
    std::copy(info->K.begin(), info->K.end(), calib.K.begin());
    calib.D = info->D;
    HitchReading r;
    r.hitch = cam.hitch;
    try {
      const cv_bridge::CvImageConstPtr cv = cv_bridge::toCvShare(img);
      r = cam.estimator->estimate(cv->image, calib)[0];
    } catch (const std::exception& e) {  // cv_bridge or the estimator: a bad image or calibration
      r.reason = e.what();
    }
    if (!r.valid)
      NODELET_WARN_THROTTLE(5.0, "camera hitch: hitch_%d: no reading: %s", cam.hitch,
                            r.reason.c_str());
    else
      ++h.readings;
    h.last_valid = r.valid;
    h.last_reason = r.reason;
    h.angle = r.valid ? r.angle : 0.0;
    h.confidence = r.valid ? r.confidence : 0.0;
    sensor_msgs::JointState m;
    m.header.stamp = img->header.stamp;
    m.name.push_back("hitch_" + std::to_string(cam.hitch));
    m.position.push_back(r.valid ? r.angle : std::numeric_limits<double>::quiet_NaN());
    m.velocity.push_back(r.valid ? r.sigma : std::numeric_limits<double>::quiet_NaN());
    m.effort.push_back(r.valid ? r.confidence : 0.0);
    pub_.publish(m);
  }

  auriga_trailers::VehicleConfig vehicle_;
  CameraHitchParams params_;
  std::vector<std::unique_ptr<Camera>> cameras_;
  std::unique_ptr<tf2_ros::Buffer> tf_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher pub_;
  double frame_timeout_ = 0.5, min_confidence_ = 0.5;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diag_timer_;
  std::mutex mutex_;  // callbacks may run on several threads of the manager
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::CameraHitchNodelet, nodelet::Nodelet)
