#include "laser_odom/diagnostics.h"

#include <auriga_common/range.h>

#include <cmath>

namespace laser_odom {
namespace {

std::string fixed(double v, int digits) { return auriga_common::formatFixed(v, digits); }

}  // namespace

double messageRate(std::uint64_t n0, double t0, std::uint64_t n1, double t1) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0) || n1 < n0)
    return LaserOdomHealth::kUnknown;
  return static_cast<double>(n1 - n0) / (t1 - t0);
}

void fillStatus(const LaserOdomHealth& h, diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const bool scans_out = !(h.since_scan <= h.scan_timeout);  // NaN (never received): out
  const bool odom_out = !(h.since_odom <= h.odom_timeout);
  std::string msg = h.status;
  unsigned char level = DiagnosticStatus::OK;
  if (!h.last_icp) {
    level = DiagnosticStatus::WARN;
    if (h.status.rfind("WAITING", 0) != 0) msg = "WAITING: no scan matched yet; " + msg;
  } else if (h.degraded) {
    level = DiagnosticStatus::WARN;
  }
  if (scans_out && odom_out && (h.scans > 0 || h.odom > 0)) {
    level = DiagnosticStatus::ERROR;
    msg = "no scan for " + fixed(h.since_scan, 2) + " s and no odometry for " +
          fixed(h.since_odom, 2) + " s (timeouts " + fixed(h.scan_timeout, 2) + " s, " +
          fixed(h.odom_timeout, 2) + " s); last status " + h.status;
  }
  st.summary(level, msg);

  st.add("status", h.status);
  st.add("sensor mode", h.mode);
  st.add("scans received", h.scans);
  st.add("scans refused", h.scans_refused);
  st.add("scans dropped (odometry could not cover them)", h.dropped);
  st.add("odometry received", h.odom);
  st.add("odometry refused", h.odom_refused);
  st.add("messages dropped as clock glitches", h.stamp_glitches);
  st.add("scan rate [Hz]", fixed(h.scan_rate, 2));
  st.add("odometry rate [Hz]", fixed(h.odom_rate, 2));
  st.add("scan interval, 90th percentile [s]",
         fixed(h.scan_interval > 0 ? h.scan_interval : NAN, 3));
  st.add("odometry interval, 90th percentile [s]",
         fixed(h.odom_interval > 0 ? h.odom_interval : NAN, 3));
  st.add("scan timeout [s]", fixed(h.scan_timeout, 3));
  st.add("odometry timeout [s]", fixed(h.odom_timeout, 3));
  st.add("last scan received [s ago]", fixed(h.since_scan, 3));
  st.add("last odometry received [s ago]", fixed(h.since_odom, 3));
  st.add("last ICP match, scan stamp [s]", h.last_icp ? fixed(*h.last_icp, 3) : "none yet");
  st.add("last ICP match [s ago]", h.last_icp ? fixed(h.now - *h.last_icp, 3) : "n/a");
  st.add("last ICP match took [ms of wall time]", fixed(1e3 * h.last_icp_wall, 2));
  st.add("last ICP match: points, correspondences, goodness",
         std::to_string(h.points) + ", " + std::to_string(h.correspondences) + ", " +
             fixed(h.goodness, 3));
}

LaserOdomDiagnostics::LaserOdomDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                           const std::string& name, const std::string& hardware_id,
                                           std::function<LaserOdomHealth()> snapshot)
    : updater_(nh, pnh, name), snapshot_(std::move(snapshot)) {
  updater_.setHardwareID(hardware_id);
  updater_.add("laser odometry", this, &LaserOdomDiagnostics::diagnose);
  timer_ = nh.createWallTimer(ros::WallDuration(updater_.getPeriod()),
                              [this](const ros::WallTimerEvent&) { updater_.force_update(); });
}

LaserOdomDiagnostics::~LaserOdomDiagnostics() { timer_.stop(); }

void LaserOdomDiagnostics::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  LaserOdomHealth h = snapshot_();
  if (previous_ && !(h.now > previous_->now)) {  // the clock stands: the rates of the last period
    h.scan_rate = previous_->scan_rate;
    h.odom_rate = previous_->odom_rate;
    fillStatus(h, status);
    return;
  }
  if (previous_) {
    h.scan_rate = messageRate(previous_->scans, previous_->now, h.scans, h.now);
    h.odom_rate = messageRate(previous_->odom, previous_->now, h.odom, h.now);
  }
  previous_ = h;
  fillStatus(h, status);
}

}  // namespace laser_odom
