// Private ROS parameters of the stack's nodelets, read with their type checked (the ROS adapter
// side of the configuration toolkit). roscpp's NodeHandle::param() and getParam() silently keep
// the default when a parameter is set with another type (`_max_duration:=long`,
// `_quality:=50.5`, `_assist:=maybe`); here that is a ConfigError naming the parameter, so the
// nodelet refuses to start.
#pragma once

#include <auriga_common/error.h>
#include <ros/ros.h>

#include <cmath>
#include <sstream>
#include <string>

namespace auriga_common {
namespace ros_params {

inline std::string shown(const XmlRpc::XmlRpcValue& x) {
  std::ostringstream o;
  x.write(o);
  return "'" + o.str() + "'";
}

/// Reads ~key into `v` when it is set (true) or leaves `v` (false). An int is accepted.
inline bool get(const ros::NodeHandle& pnh, const std::string& key, double& v) {
  XmlRpc::XmlRpcValue x;
  if (!pnh.getParam(key, x)) return false;
  if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    v = static_cast<double>(x);
  else if (x.getType() == XmlRpc::XmlRpcValue::TypeInt)
    v = static_cast<int>(x);
  else
    throw ConfigError("~" + key + " = " + shown(x) + " is not a number");
  return true;
}

inline bool get(const ros::NodeHandle& pnh, const std::string& key, int& v) {
  XmlRpc::XmlRpcValue x;
  if (!pnh.getParam(key, x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeInt)
    throw ConfigError("~" + key + " = " + shown(x) + " is not an integer");
  v = static_cast<int>(x);
  return true;
}

inline bool get(const ros::NodeHandle& pnh, const std::string& key, bool& v) {
  XmlRpc::XmlRpcValue x;
  if (!pnh.getParam(key, x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    throw ConfigError("~" + key + " = " + shown(x) + " is not true or false");
  v = static_cast<bool>(x);
  return true;
}

inline bool get(const ros::NodeHandle& pnh, const std::string& key, std::string& v) {
  XmlRpc::XmlRpcValue x;
  if (!pnh.getParam(key, x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeString)
    throw ConfigError("~" + key + " = " + shown(x) + " is not a string");
  v = static_cast<std::string>(x);
  return true;
}

/// ConfigError "~key = value is out of range: range" unless `ok`.
inline void check(bool ok, const std::string& key, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream o;
  o << "~" << key << " = " << value << " is out of range: " << range;
  throw ConfigError(o.str());
}

}  // namespace ros_params
}  // namespace auriga_common
