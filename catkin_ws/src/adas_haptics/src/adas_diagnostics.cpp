#include "adas_haptics/adas_diagnostics.h"

#include <auriga_common/range.h>
#include <diagnostic_msgs/DiagnosticStatus.h>

#include <string>

namespace adas_haptics {
namespace {
std::string num(double x) { return auriga_common::formatFixed(x, 3); }
}  // namespace

void fillStatus(const AdasOutput& o, bool assist, diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const bool waiting =
      o.reason == StopReason::kNoDirection || o.reason == StopReason::kWaitingPedalRelease;
  if (o.stopped && !waiting)
    st.summary(DiagnosticStatus::ERROR, std::string("safety stop: ") + toString(o.reason) +
                                            (o.detail.empty() ? "" : " (" + o.detail + ")"));
  else if (o.stopped)
    st.summary(DiagnosticStatus::WARN, std::string("standing: ") + toString(o.reason));
  else if (!o.envelope_safe)
    st.summary(DiagnosticStatus::WARN, "safety envelope recovering: speed limited");
  else
    st.summary(DiagnosticStatus::OK,
               o.envelope_active ? "running, the safety envelope steering" : "running");
  st.add("assist", assist ? "true" : "false");
  st.add("direction", o.direction > 0 ? "forward" : o.direction < 0 ? "reverse" : "none");
  st.add("stop reason", toString(o.reason));
  st.add("g_m [1/m]", num(o.g_m));
  st.add("g_s [1/m]", num(o.g_s));
  st.add("v_s [m/s]", num(o.v_s));
  st.add("wheel at its bound", o.wheel_at_limit ? "true" : "false");
  st.add("envelope active", o.envelope_active ? "true" : "false");
  st.add("envelope admissible [1/m]", "[" + num(o.g_lower) + ", " + num(o.g_upper) + "]");
  st.add("envelope predictions", std::to_string(o.predictions));
  st.add("curvature gain (slip)",
         num(o.curvature_gain) + (o.curvature_gain_at_limit ? " (at its bound)" : ""));
}

}  // namespace adas_haptics
