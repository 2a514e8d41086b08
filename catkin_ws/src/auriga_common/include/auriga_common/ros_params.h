// Private ROS parameters of the stack's nodelets, read with their type checked (the ROS adapter
// side of the configuration toolkit). roscpp's NodeHandle::param() and getParam() silently keep
// the default when a parameter is set with another type (`_max_duration:=long`,
// `_quality:=50.5`, `_assist:=maybe`); here that is a ConfigError naming the parameter, so the
// nodelet refuses to start. Ranged reads refuse a value outside its range with the shape of the
// YAML reader: "'~cmd_sync' = 2 is out of range: allowed [0, 1] s".
#pragma once

#include <auriga_common/error.h>
#include <auriga_common/field_spec.h>
#include <auriga_common/range.h>
#include <ros/ros.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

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

/// Reads ~key as a list of strings (topic names...) when it is set.
inline bool get(const ros::NodeHandle& pnh, const std::string& key, std::vector<std::string>& v) {
  XmlRpc::XmlRpcValue x;
  if (!pnh.getParam(key, x)) return false;
  bool ok = x.getType() == XmlRpc::XmlRpcValue::TypeArray;
  for (int i = 0; ok && i < x.size(); ++i) ok = x[i].getType() == XmlRpc::XmlRpcValue::TypeString;
  if (!ok) throw ConfigError("~" + key + " = " + shown(x) + " must be a list of strings");
  v.clear();
  for (int i = 0; i < x.size(); ++i) v.push_back(static_cast<std::string>(x[i]));
  return true;
}

/// ConfigError "'~key' = value is out of range: allowed <range> <unit>" unless `range` holds it.
inline void checkRange(const std::string& key, double value, const Range& range,
                       const std::string& unit) {
  if (range.contains(value)) return;
  throw ConfigError("'~" + key + "' = " + formatNumber(value) + " is out of range: allowed " +
                    range.str() + (unit.empty() ? "" : " " + unit));
}

/// Reads ~key (a number) into `v` when it is set, refusing it outside `range` ([unit]).
inline bool get(const ros::NodeHandle& pnh, const std::string& key, double& v, const Range& range,
                const std::string& unit) {
  double x = v;
  if (!get(pnh, key, x)) return false;
  checkRange(key, x, range, unit);
  v = x;
  return true;
}

/// Reads ~key (an integer) into `v` when it is set, refusing it outside `range`.
inline bool get(const ros::NodeHandle& pnh, const std::string& key, int& v, const Range& range) {
  int x = v;
  if (!get(pnh, key, x)) return false;
  checkRange(key, x, range, "");
  v = x;
  return true;
}

/// The string ~key, which must be set and not empty: ConfigError "parameter '<resolved name>' is
/// required (<what>)" otherwise.
inline std::string required(const ros::NodeHandle& pnh, const std::string& key,
                            const std::string& what) {
  std::string v;
  if (!get(pnh, key, v) || v.empty())
    throw ConfigError("parameter '" + pnh.resolveName(key) + "' is required (" + what + ")");
  return v;
}

/// Reads every field of `table` that is set in `pnh`'s namespace into `out` (absent: the member
/// keeps its value): a number (an int field: an integer) in the field's range, in the field's unit
/// (times its scale). Refusals as get() and checkRange() give them.
template <class T>
void readFields(const ros::NodeHandle& pnh, T& out, const std::vector<FieldSpec<T>>& table) {
  for (const auto& f : table) {
    if (std::holds_alternative<double T::*>(f.member)) {
      double v = 0.0;
      if (get(pnh, f.key, v, f.spec.range, f.spec.unit)) setField(out, f, v);
    } else {
      int v = 0;
      if (get(pnh, f.key, v, f.spec.range)) setField(out, f, v);
    }
  }
}

/// ConfigError "~key = value is out of range: range" unless `ok` (the unquoted shape the
/// adas_haptics nodelets' messages have).
inline void check(bool ok, const std::string& key, double value, const std::string& range) {
  if (ok) return;
  std::ostringstream o;
  o << "~" << key << " = " << value << " is out of range: " << range;
  throw ConfigError(o.str());
}

}  // namespace ros_params
}  // namespace auriga_common
