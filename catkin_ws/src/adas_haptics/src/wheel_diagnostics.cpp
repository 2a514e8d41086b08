#include "adas_haptics/wheel_diagnostics.h"

#include <auriga_common/range.h>
#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cmath>
#include <cstdio>

namespace adas_haptics {
namespace {

std::string fixed(double v, int digits) { return auriga_common::formatFixed(v, digits); }

std::string deg(double rad, int digits = 1) { return fixed(rad * 180.0 / M_PI, digits); }

}  // namespace

void fillStatus(const WheelHealth& h, diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  unsigned char level = DiagnosticStatus::OK;
  std::string msg;
  if (h.backend == "evdev") {
    if (!h.device_open) {
      level = DiagnosticStatus::ERROR;
      msg = std::string(h.device_ever_open ? "device lost" : "device not open") +
            (h.device_event.empty() ? "" : ": " + h.device_event) +
            "; wheel/controls withheld (the ADAS stops)";
    } else {
      msg = "device open (" + h.device + ")";
    }
  } else if (std::isnan(h.input_age)) {
    msg = "simulated wheel, no driver input yet (pedal up, lever neutral)";
  } else if (h.input_age > h.input_timeout) {
    level = DiagnosticStatus::ERROR;
    msg = "no driver input for " + fixed(h.input_age, 2) +
          " s; wheel/controls withheld (the ADAS stops)";
  } else {
    msg = "simulated wheel, driver input arriving";
  }
  if (level == DiagnosticStatus::OK && h.at_limit)
    msg += "; at the bound +-" + deg(h.limit) + " deg";
  st.summary(level, msg);

  st.add("backend", h.backend);
  if (h.backend == "evdev") {
    st.add("device", h.device);
    st.add("device state", h.device_open ? "open" : h.device_ever_open ? "lost" : "not opened yet");
    st.add("device last event", h.device_event.empty() ? "none" : h.device_event);
    st.add("device losses", h.losses);
  } else {
    st.add("driver input age [s]", std::isnan(h.input_age) ? "none yet" : fixed(h.input_age, 3));
    st.add("driver input timeout [s]", fixed(h.input_timeout, 3));
  }
  st.add("wheel/controls published", h.published);
  st.add("wheel/controls withheld (periods)", h.withheld);
  st.add("angle [deg]", deg(h.angle, 2));
  st.add("rate [deg/s]", deg(h.rate, 1));
  st.add("bound [deg each side]", deg(h.limit));
  st.add("travel [deg each side]", deg(h.range));
  st.add("at the bound", h.at_limit ? "yes" : "no");
  st.add("periods at the bound", h.at_limit_periods);
}

}  // namespace adas_haptics
