// Tables of numeric fields of a parameter struct (ROS-free, no YAML): one row per field with its
// key, unit, allowed range, scale to SI, member and doc. The table is the validation, the
// documentation and the input of the mutation tests at once; the YAML reader (yaml_reader.h,
// readFields) and the ROS parameter reader (ros_params.h, readFields) both read it.
#pragma once

#include <auriga_common/error.h>
#include <auriga_common/range.h>

#include <string>
#include <variant>
#include <vector>

namespace auriga_common {

/// How a number is written in a file or a parameter: its unit as printed in messages ("m",
/// "deg", "1/m", "(fraction)"; may be empty), the allowed range in that unit, and the factor to
/// SI.
struct NumberSpec {
  std::string unit;
  Range range;
  double scale = 1.0;  ///< file unit -> SI: kDeg for degrees
};

/// One row of a table of numeric fields of a struct T.
template <class T>
struct FieldSpec {
  const char* key;
  NumberSpec spec;                             ///< unit and range in the file's unit, scale to SI
  std::variant<double T::*, int T::*> member;  ///< int: an integer in [range.lo, range.hi]
  const char* doc;
};

/// The field's value in the file's unit (SI value / scale; an int as it is).
template <class T>
double fieldValue(const T& value, const FieldSpec<T>& f) {
  if (const auto* d = std::get_if<double T::*>(&f.member)) return value.**d / f.spec.scale;
  return static_cast<double>(value.*std::get<int T::*>(f.member));
}

/// Sets the field from a value in the file's unit (times scale; an int is cast, the caller has
/// checked that it is an integer in range).
template <class T>
void setField(T& out, const FieldSpec<T>& f, double file_value) {
  if (const auto* d = std::get_if<double T::*>(&f.member))
    out.** d = file_value * f.spec.scale;
  else
    out.*std::get<int T::*>(f.member) = static_cast<int>(file_value);
}

/// "'<path.key>' = v is out of range: allowed [lo, hi] <unit>" for every field of `value` outside
/// its range (NaN included), in table order; empty when all are inside.
template <class T>
std::vector<std::string> fieldProblems(const T& value, const std::vector<FieldSpec<T>>& table,
                                       const std::string& path = "") {
  std::vector<std::string> out;
  for (const auto& f : table) {
    const double v = fieldValue(value, f);
    if (f.spec.range.contains(v)) continue;
    const std::string k = path.empty() ? f.key : path + "." + f.key;
    out.push_back("'" + k + "' = " + formatNumber(v) + " is out of range: allowed " +
                  f.spec.range.str() + (f.spec.unit.empty() ? "" : " " + f.spec.unit));
  }
  return out;
}

/// Checks a struct built in code against `table` with the loader's rules (finite, in range):
/// ConfigError "<source>: '<path.key>' = v is out of range: allowed [lo, hi] <unit>" for the first
/// field outside.
template <class T>
void checkFields(const T& value, const std::vector<FieldSpec<T>>& table, const std::string& path,
                 const std::string& source) {
  const auto problems = fieldProblems(value, table, path);
  if (!problems.empty()) throw ConfigError(source + ": " + problems.front());
}

}  // namespace auriga_common
