#include "laser_odom/ros_adapter.h"

#include <mrpt/ros1bridge/laser_scan.h>
#include <mrpt/ros1bridge/pose.h>
#include <ros/console.h>
#include <ros/param.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

namespace laser_odom {
std::vector<std::string> validate(const AdapterParams& p) {
  std::vector<std::string> e;
  auto frame = [&](const char* key, const std::string& v) {
    if (v.empty() || v.find(' ') != std::string::npos || v[0] == '/')
      e.push_back(std::string("laser_odom parameter '") + key + "' = '" + v +
                  "' is not a valid frame id (non-empty, no spaces, no leading '/')");
  };
  frame("map_frame", p.map_frame);
  frame("odom_frame", p.odom_frame);
  frame("base_frame", p.base_frame);
  auto range = [&](const char* key, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << "laser_odom parameter '" << key << "' = " << v << " s is out of the allowed range ["
         << lo << ", " << hi << "] s";
      e.push_back(os.str());
    }
  };
  range("transform_tolerance", p.transform_tolerance, 0.0, 10.0);
  range("odom_buffer_duration", p.odom_buffer_duration, 0.1, 600.0);
  range("max_scan_wait", p.max_scan_wait, 0.0, 10.0);
  if (p.map_frame == p.odom_frame || p.odom_frame == p.base_frame || p.map_frame == p.base_frame)
    e.push_back("laser_odom parameters 'map_frame', 'odom_frame', 'base_frame' must differ");
  return e;
}

AdapterParams loadAdapterParams(const ParamSource& src) {
  AdapterParams adapter;
  auto get_double = [&](const std::string& key, double& v) {
    double d = 0.0;
    bool is_int = false;
    if (src.number(key, d, is_int)) v = d;
  };
  src.text("map_frame", adapter.map_frame);
  src.text("odom_frame", adapter.odom_frame);
  src.text("base_frame", adapter.base_frame);
  if (src.flag) src.flag("publish_tf", adapter.publish_tf);
  get_double("transform_tolerance", adapter.transform_tolerance);
  get_double("odom_buffer_duration", adapter.odom_buffer_duration);
  get_double("max_scan_wait", adapter.max_scan_wait);
  const auto errors = validate(adapter);
  if (!errors.empty()) {
    std::string msg;
    for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
    throw ParamError(msg);
  }
  return adapter;
}

void loadParamsYaml(const std::string& path, IcpOdometryParams& core, AdapterParams& adapter) {
  core = loadParamsYaml(path);  // the file is a readable YAML mapping from here on
  const YAML::Node root = YAML::LoadFile(path);
  ParamSource src;
  src.number = [&](const std::string& key, double& v, bool& is_int) {
    if (!root[key]) return false;
    try {
      v = root[key].as<double>();
    } catch (const YAML::Exception&) {
      throw ParamError("laser_odom parameter '" + key + "' = '" +
                       (root[key].IsScalar() ? root[key].Scalar() : "<list or map>") +
                       "' is not a number");
    }
    is_int = false;
    return true;
  };
  src.text = [&](const std::string& key, std::string& v) {
    if (!root[key]) return false;
    if (!root[key].IsScalar())
      throw ParamError("laser_odom parameter '" + key + "' is not a string");
    v = root[key].Scalar();
    return true;
  };
  src.flag = [&](const std::string& key, bool& v) {
    if (!root[key]) return false;
    try {
      v = root[key].as<bool>();
    } catch (const YAML::Exception&) {
      throw ParamError("laser_odom parameter '" + key + "' is not a boolean");
    }
    return true;
  };
  try {
    adapter = loadAdapterParams(src);
  } catch (const ParamError& e) {
    throw ParamError(path + ": " + e.what());
  }
}

void loadParamsFromRos(const ros::NodeHandle& pnh, IcpOdometryParams& core,
                       AdapterParams& adapter) {
  const std::string ns = pnh.getNamespace() + "/";
  ParamSource src;
  src.number = [&](const std::string& key, double& v, bool& is_int) {
    XmlRpc::XmlRpcValue x;
    if (!pnh.getParam(key, x)) return false;
    if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      v = static_cast<int>(x);
      is_int = true;
    } else if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      v = static_cast<double>(x);
      is_int = false;
    } else
      throw ParamError("laser_odom parameter '" + key + "' = " + x.toXml() + " is not a number");
    return true;
  };
  src.text = [&](const std::string& key, std::string& v) {
    XmlRpc::XmlRpcValue x;
    if (!pnh.getParam(key, x)) return false;
    if (x.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw ParamError("laser_odom parameter '" + key + "' is not a string");
    v = static_cast<std::string>(x);
    return true;
  };
  src.keys = [&]() {
    std::vector<std::string> names, keys;
    ros::param::getParamNames(names);
    for (const auto& n : names) {
      if (n.compare(0, ns.size(), ns) != 0) continue;
      const std::string k = n.substr(ns.size());
      if (k.find('/') != std::string::npos) continue;
      keys.push_back(k);
    }
    return keys;
  };
  src.flag = [&](const std::string& key, bool& v) {
    XmlRpc::XmlRpcValue x;
    if (!pnh.getParam(key, x)) return false;
    if (x.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
      throw ParamError("laser_odom parameter '" + key + "' is not a boolean");
    v = static_cast<bool>(x);
    return true;
  };
  core = loadParams(src);
  adapter = loadAdapterParams(src);
}

std::string convertScan(const sensor_msgs::LaserScan& msg,
                        const mrpt::poses::CPose3D& laser_in_base,
                        mrpt::obs::CObservation2DRangeScan& out) {
  const size_t n = msg.ranges.size();
  if (n < 2) return "scan has " + std::to_string(n) + " ranges (at least 2 needed)";
  if (!std::isfinite(msg.angle_min) || !std::isfinite(msg.angle_increment) ||
      msg.angle_increment == 0.0f)
    return "scan has a non-finite angle_min or a zero/non-finite angle_increment";
  if (!std::isfinite(msg.range_max) || !(msg.range_max > msg.range_min) || msg.range_min < 0.0f)
    return "scan has an invalid [range_min, range_max]";
  const double span = static_cast<double>(msg.angle_increment) * static_cast<double>(n - 1);
  if (std::abs(span) > 2.0 * M_PI + 1e-3) return "scan spans more than 360 deg";
  // Re-centre the scan about the laser's x axis (fromROS assumes [-fov/2, fov/2]) and make it
  // counter-clockwise; the centre offset goes into the sensor pose.
  sensor_msgs::LaserScan m = msg;
  double centre = msg.angle_min + 0.5 * span;
  if (msg.angle_increment < 0.0f) std::reverse(m.ranges.begin(), m.ranges.end());
  m.angle_increment = static_cast<float>(std::abs(span) / static_cast<double>(n - 1));
  m.angle_min = static_cast<float>(-0.5 * std::abs(span));
  m.angle_max = -m.angle_min;
  const mrpt::poses::CPose3D shift(0, 0, 0, centre, 0, 0);
  if (!mrpt::ros1bridge::fromROS(m, laser_in_base + shift, out)) return "fromROS failed";
  if (out.getScanSize() != n) return "fromROS returned a scan of another size";
  // fromROS maps MRPT index i to ROS index floor(i * step / step): guard against the float
  // rounding that could turn i into i - 1 by re-copying the ranges in order.
  for (size_t i = 0; i < n; ++i) {
    const float r = m.ranges[i];
    out.setScanRange(i, r);
    out.setScanRangeValidity(i, std::isfinite(r) && r >= m.range_min && r < m.range_max);
  }
  return "";
}

mrpt::poses::CPose3D toCPose3D(const geometry_msgs::Transform& t) {
  geometry_msgs::Pose p;
  p.position.x = t.translation.x;
  p.position.y = t.translation.y;
  p.position.z = t.translation.z;
  p.orientation = t.rotation;
  return mrpt::ros1bridge::fromROS(p);
}

Pose2D toPose2D(const geometry_msgs::Pose& p) {
  return Pose2D(p.position.x, p.position.y, tf2::getYaw(p.orientation));
}

geometry_msgs::Pose toPoseMsg(const Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.position.z = 0.0;
  m.orientation.z = std::sin(0.5 * p.yaw);
  m.orientation.w = std::cos(0.5 * p.yaw);
  return m;
}

LaserOdomRos::LaserOdomRos(const IcpOdometryParams& core, const AdapterParams& adapter)
    : core_params_(core),
      params_(adapter),
      core_(core),
      odom_(adapter.odom_buffer_duration),
      recorder_(core.record_period) {
  const auto errors = validate(adapter);
  if (!errors.empty()) throw ParamError(errors.front());
}

std::string LaserOdomRos::addOdom(const nav_msgs::Odometry& msg) {
  const double t = msg.header.stamp.toSec();
  const auto& q = msg.pose.pose.orientation;
  const double qn = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!std::isfinite(qn) || std::abs(qn - 1.0) > 1e-3) return "odometry has a non-unit orientation";
  const Pose2D p = toPose2D(msg.pose.pose);
  if (!odom_.add(t, p))
    return "odometry at t=" + std::to_string(t) +
           " s is not finite or not newer than t=" + std::to_string(odom_.newest()) + " s";
  return "";
}

std::string LaserOdomRos::addScan(const sensor_msgs::LaserScan& msg,
                                  const mrpt::poses::CPose3D& laser_in_base) {
  Pending p;
  p.stamp = msg.header.stamp.toSec();
  if (!scans_.empty() && p.stamp <= scans_.back().stamp)
    return "scan is not newer than the last one";
  if (prev_ && p.stamp <= prev_->stamp) return "scan is not newer than the last processed one";
  const std::string err = convertScan(msg, laser_in_base, p.obs);
  if (!err.empty()) return err;
  scans_.push_back(std::move(p));
  return "";
}

bool LaserOdomRos::processOne(bool final_flush, std::vector<ScanOutputs>& out) {
  if (scans_.empty()) return false;
  Pending& s = scans_.front();
  Pose2D odom;
  if (odom_.at(s.stamp, odom)) {
    out.push_back(makeOutputs(core_.process(s.stamp, s.obs, odom)));
    scans_.pop_front();
    return true;
  }
  const bool too_old = !odom_.empty() && s.stamp < odom_.oldest();
  const bool waited = !odom_.empty() && odom_.newest() - s.stamp > params_.max_scan_wait;
  const bool newest_scan_late = scans_.back().stamp - s.stamp > params_.max_scan_wait;
  if (too_old || waited || newest_scan_late || final_flush) {
    ++dropped_;
    scans_.pop_front();
    return true;
  }
  return false;  // wait for odometry
}

std::vector<ScanOutputs> LaserOdomRos::processReady() {
  std::vector<ScanOutputs> out;
  while (processOne(false, out)) {
  }
  return out;
}

std::vector<ScanOutputs> LaserOdomRos::flush() {
  std::vector<ScanOutputs> out;
  while (processOne(true, out)) {
  }
  return out;
}

ScanOutputs LaserOdomRos::makeOutputs(const Estimate& e) {
  ScanOutputs o;
  o.estimate = e;
  const ros::Time stamp(e.stamp);
  o.odom.header.stamp = stamp;
  o.odom.header.frame_id = params_.map_frame;
  o.odom.child_frame_id = params_.base_frame;
  o.odom.pose.pose = toPoseMsg(e.pose);
  auto& c = o.odom.pose.covariance;  // row-major 6x6 of (x, y, z, roll, pitch, yaw)
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[idx[r] * 6 + idx[k]] = e.covariance(r, k);
  c[2 * 6 + 2] = c[3 * 6 + 3] = c[4 * 6 + 4] = 1e-9;  // planar: z, roll, pitch held at 0
  if (prev_ && e.stamp > prev_->stamp) {
    const double dt = e.stamp - prev_->stamp;
    // twist of base_link from the odometry increment: the laser corrects the pose, and
    // differentiating its sub-millimetre corrections at 75 Hz would only add noise
    const Pose2D d = between(prev_->odom, e.odom);  // in the previous base frame
    o.odom.twist.twist.linear.x = d.x / dt;
    o.odom.twist.twist.linear.y = d.y / dt;
    o.odom.twist.twist.angular.z = d.yaw / dt;
    const Eigen::Matrix3d q =
        core_.odomIncrementCovariance(between(prev_->odom, e.odom)) / (dt * dt);
    auto& tc = o.odom.twist.covariance;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) tc[idx[r] * 6 + idx[k]] = q(r, k);
    tc[2 * 6 + 2] = tc[3 * 6 + 3] = tc[4 * 6 + 4] = 1e-9;
  }
  o.pose.header = o.odom.header;
  o.pose.pose = o.odom.pose;

  const Pose2D map_to_odom = e.pose * e.odom.inverse();
  o.map_to_odom.header.stamp = ros::Time(e.stamp + params_.transform_tolerance);
  o.map_to_odom.header.frame_id = params_.map_frame;
  o.map_to_odom.child_frame_id = params_.odom_frame;
  const auto pm = toPoseMsg(map_to_odom);
  o.map_to_odom.transform.translation.x = pm.position.x;
  o.map_to_odom.transform.translation.y = pm.position.y;
  o.map_to_odom.transform.rotation = pm.orientation;

  for (const auto& r : recorder_.add(e.stamp, e.pose)) {
    geometry_msgs::PoseStamped ps;
    ps.header.stamp = ros::Time(r.stamp);
    ps.header.frame_id = params_.map_frame;
    ps.pose = toPoseMsg(r.pose);
    o.recorded.push_back(ps);
  }
  o.status = toString(e.status);
  if (!e.detail.empty()) o.status += ": " + e.detail;
  // a change of state (not of the numbers in the detail) is what is reported
  const std::string state = toString(e.status);
  o.status_changed = state != last_status_;
  last_status_ = state;
  prev_ = e;
  return o;
}
}  // namespace laser_odom
