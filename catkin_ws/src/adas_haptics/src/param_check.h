// Private helpers of the dashboard core (dashboard.cpp, keyboard_driver.cpp): the message of a
// refused parameter, naming the source, the field, its value and the allowed range.
#pragma once

#include <auriga_trailers/vehicle_config.h>

#include <sstream>
#include <string>

namespace adas_haptics {
namespace detail {

inline std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// Throws ConfigError "<source>: '<field>' = <value> outside <range>" unless `ok`.
inline void check(bool ok, const std::string& source, const std::string& field, double value,
                  const std::string& range) {
  if (!ok)
    throw auriga_trailers::ConfigError(source + ": '" + field + "' = " + num(value) + " outside " +
                                       range);
}

}  // namespace detail
}  // namespace adas_haptics
