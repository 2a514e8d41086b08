#include "adas_haptics/camera_hitch_diagnostics.h"

#include <auriga_common/range.h>
#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cmath>

namespace adas_haptics {
namespace {
std::string num(double x, int digits = 3) { return auriga_common::formatFixed(x, digits); }
}  // namespace

void fillStatus(const CameraHitchHealth& h, double now, double frame_timeout, double min_confidence,
                diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const std::string name = "hitch_" + std::to_string(h.hitch);
  const double age = h.last_arrival < 0 ? -1.0 : now - h.last_arrival;
  const double latency = h.last_arrival < 0 ? -1.0 : h.last_arrival - h.last_stamp;
  if (h.last_arrival < 0)
    st.summary(DiagnosticStatus::STALE, name + ": no image yet on " + h.topic);
  else if (age > frame_timeout)
    st.summary(DiagnosticStatus::STALE, name + ": last image " + num(age, 2) + " s ago (timeout " +
                                            num(frame_timeout, 2) + " s)");
  else if (latency > frame_timeout)
    st.summary(DiagnosticStatus::STALE, name + ": frames late: the last arrived " +
                                            num(latency, 2) + " s after its stamp (timeout " +
                                            num(frame_timeout, 2) + " s)");
  else if (!h.mount_known)
    st.summary(DiagnosticStatus::WARN, name + ": no camera mount in TF yet");
  else if (!h.last_valid)
    st.summary(DiagnosticStatus::WARN,
               name + ": no reading: " + (h.last_reason.empty() ? "unknown" : h.last_reason));
  else if (!(h.confidence >= min_confidence))
    st.summary(DiagnosticStatus::WARN, name + ": confidence " + num(h.confidence, 2) + " below " +
                                           num(min_confidence, 2) + " (not used by the ADAS)");
  else
    st.summary(DiagnosticStatus::OK, name + ": " + num(h.angle * 180.0 / M_PI, 2) + " deg");
  st.add("topic", h.topic);
  st.add("angle [deg]", h.last_valid ? num(h.angle * 180.0 / M_PI, 2) : std::string("none"));
  st.add("confidence", num(h.last_valid ? h.confidence : 0.0, 2));
  st.add("frame age [s]", age < 0 ? std::string("never") : num(age));
  st.add("latency [s]", h.last_arrival < 0 ? std::string("never") : num(latency));
  st.add("frames", std::to_string(h.frames));
  st.add("readings", std::to_string(h.readings));
}

}  // namespace adas_haptics
