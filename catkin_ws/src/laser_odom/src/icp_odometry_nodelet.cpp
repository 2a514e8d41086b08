// Nodelet laser_odom/IcpOdometry: subscribes /scan and /odom, publishes /laser_odom/odom,
// /laser_odom/pose, /recorded_pose, /laser_odom/status, /diagnostics ("<node>: laser odometry",
// ~diagnostic_period, 1 s) and TF map -> odom. All logic lives in LaserOdomRos (adapter),
// diagnostics.h (the status) and IcpOdometry (core).
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <map>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "laser_odom/ros_adapter.h"

namespace laser_odom {
class IcpOdometryNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    IcpOdometryParams core;
    AdapterParams adapter;
    try {
      loadParamsFromRos(pnh, core, adapter);
      impl_ = std::make_unique<LaserOdomRos>(core, adapter);
    } catch (const std::exception& e) {
      NODELET_FATAL("laser_odom: refusing to start: %s", e.what());
      throw;  // the loader reports the failure; the standalone node exits non-zero
    }
    NODELET_INFO_STREAM("laser_odom parameters:\n"
                        << describe(core) << "map_frame: " << adapter.map_frame << "\nodom_frame: "
                        << adapter.odom_frame << "\nbase_frame: " << adapter.base_frame);
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    pub_odom_ = nh.advertise<nav_msgs::Odometry>("laser_odom/odom", 20);
    pub_pose_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("laser_odom/pose", 20);
    pub_record_ = nh.advertise<geometry_msgs::PoseStamped>("recorded_pose", 20);
    pub_status_ = nh.advertise<std_msgs::String>("laser_odom/status", 5, true);
    sub_odom_ = nh.subscribe("odom", 100, &IcpOdometryNodelet::onOdom, this);
    sub_scan_ = nh.subscribe("scan", 20, &IcpOdometryNodelet::onScan, this);
    diagnostics_ = std::make_unique<LaserOdomDiagnostics>(nh, pnh, getName(), "laser_odom", [this] {
      std::lock_guard<std::mutex> lock(mutex_);
      return impl_->health();
    });
    std_msgs::String s;
    s.data = "WAITING: no scan yet";
    pub_status_.publish(s);
  }

  void onOdom(const ros::MessageEvent<nav_msgs::Odometry const>& event) {
    const nav_msgs::Odometry::ConstPtr& msg = event.getMessage();
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = receiptTime(event.getReceiptTime());
    const std::string err = impl_->addOdom(*msg, now);
    if (!err.empty()) NODELET_WARN_THROTTLE(5.0, "laser_odom: odometry ignored: %s", err.c_str());
    if (!published_identity_ && err.empty() && impl_->params().publish_tf) {
      // map -> odom is the identity until the first scan is matched (architecture.md)
      geometry_msgs::TransformStamped t;
      t.header.stamp = msg->header.stamp;
      t.header.frame_id = impl_->params().map_frame;
      t.child_frame_id = impl_->params().odom_frame;
      t.transform.rotation.w = 1.0;
      tf_pub_.sendTransform(t);
      published_identity_ = true;
    }
    publish(impl_->processReady(now));
  }

  void onScan(const ros::MessageEvent<sensor_msgs::LaserScan const>& event) {
    const sensor_msgs::LaserScan::ConstPtr& msg = event.getMessage();
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = laser_pose_.find(msg->header.frame_id);
    if (it == laser_pose_.end()) {
      try {
        const auto t = tf_buffer_->lookupTransform(impl_->params().base_frame, msg->header.frame_id,
                                                   ros::Time(0), ros::Duration(0.0));
        it = laser_pose_.emplace(msg->header.frame_id, toCPose3D(t.transform)).first;
        NODELET_INFO("laser_odom: laser frame '%s' in '%s' at x=%.3f y=%.3f yaw=%.1f deg",
                     msg->header.frame_id.c_str(), impl_->params().base_frame.c_str(),
                     it->second.x(), it->second.y(), it->second.yaw() * 180.0 / M_PI);
      } catch (const tf2::TransformException& e) {
        NODELET_WARN_THROTTLE(2.0, "laser_odom: scan dropped, no TF %s -> %s yet: %s",
                              impl_->params().base_frame.c_str(), msg->header.frame_id.c_str(),
                              e.what());
        return;
      }
    }
    const auto now = receiptTime(event.getReceiptTime());
    const std::string err = impl_->addScan(*msg, it->second, now);
    if (!err.empty()) NODELET_WARN_THROTTLE(5.0, "laser_odom: scan ignored: %s", err.c_str());
    publish(impl_->processReady(now));
  }

  /// When a message was received by the transport (not when its callback runs: a callback
  /// thread held up for a moment does not make a sensor look out), on the node's clock
  /// (simulated time under rosbag play --clock): it tells a sensor that is only late from one
  /// that is out. Unknown before the clock runs.
  static std::optional<double> receiptTime(const ros::Time& receipt) {
    const double t = receipt.toSec();
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
  }

  void publish(const std::vector<ScanOutputs>& outs) {
    for (const auto& o : outs) {
      pub_odom_.publish(o.odom);
      pub_pose_.publish(o.pose);
      for (const auto& r : o.recorded) pub_record_.publish(r);
      if (impl_->params().publish_tf) tf_pub_.sendTransform(o.map_to_odom);
      if (o.status_changed) {
        std_msgs::String s;
        s.data = o.status;
        pub_status_.publish(s);
        if (o.warn)  // DEGENERATE, ODOM_FALLBACK, ODOM_ONLY (no scan), ICP_ONLY (no odometry)
          NODELET_WARN("laser_odom: %s", o.status.c_str());
        else
          NODELET_INFO("laser_odom: %s", o.status.c_str());
      }
    }
  }

  std::mutex mutex_;
  std::unique_ptr<LaserOdomRos> impl_;
  std::unique_ptr<LaserOdomDiagnostics> diagnostics_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_pub_;
  std::map<std::string, mrpt::poses::CPose3D> laser_pose_;
  ros::Publisher pub_odom_, pub_pose_, pub_record_, pub_status_;
  ros::Subscriber sub_odom_, sub_scan_;
  bool published_identity_{false};
};
}  // namespace laser_odom

PLUGINLIB_EXPORT_CLASS(laser_odom::IcpOdometryNodelet, nodelet::Nodelet)
