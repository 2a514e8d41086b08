// laser_odom's health on /diagnostics (diagnostic_updater): what the adapter knows, gathered in a
// snapshot (LaserOdomRos::health()), and how it is written into a DiagnosticStatus. The status is
// a pure function of the snapshot (tested without a roscore); the nodelet only owns the updater.
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/node_handle.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace laser_odom {

/// What laser_odom is doing, at one moment. Times on the node's clock (simulated time under
/// /use_sim_time) unless marked wall.
struct LaserOdomHealth {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::string status{"WAITING: no scan yet"};  ///< the last /laser_odom/status text
  bool degraded{false};        ///< the status is a degraded state (DEGENERATE, ODOM_FALLBACK, ...)
  std::string mode{"NORMAL"};  ///< NORMAL, ODOM_ONLY (no scan), ICP_ONLY (no odometry)
  std::uint64_t scans{0}, scans_refused{0};  ///< scans given to the adapter, refused of them
  std::uint64_t odom{0}, odom_refused{0};    ///< odometry messages, refused of them
  int dropped{0};                     ///< scans odometry could not cover (too old, too far ahead)
  int stamp_glitches{0};              ///< messages dropped as clock glitches
  double now{kUnknown};               ///< [s] the node's clock
  double since_scan{kUnknown};        ///< [s] since a scan was last received
  double since_odom{kUnknown};        ///< [s] since odometry was last received
  double scan_interval{0.0};          ///< [s] typical interval of the scans (0: not known yet)
  double odom_interval{0.0};          ///< [s] typical interval of odometry (0: not known yet)
  double scan_timeout{0.0};           ///< [s] silence after which the laser counts as out
  double odom_timeout{0.0};           ///< [s] the same for odometry
  double scan_rate{kUnknown};         ///< [Hz] scans received per second since the last status
  double odom_rate{kUnknown};         ///< [Hz] odometry received per second since the last status
  std::optional<double> last_icp;     ///< [s] stamp of the last scan matched by ICP
  double last_icp_wall{kUnknown};     ///< [s of wall time] how long that match took
  int points{0}, correspondences{0};  ///< of the last match
  double goodness{kUnknown};          ///< CICP goodness of the last match
};

/// [Hz] (n1 - n0) / (t1 - t0); NaN when the clock did not advance or a value is unknown.
double messageRate(std::uint64_t n0, double t0, std::uint64_t n1, double t1);

/// The status: OK while scans are matched with odometry (OK, INITIALISED); WARN in a degraded
/// state (DEGENERATE, ODOM_FALLBACK, ODOM_ONLY, ICP_ONLY) and while no scan has been matched;
/// ERROR when neither scans nor odometry have come for longer than their timeouts. The message is
/// the /laser_odom/status text; key/values for every figure.
void fillStatus(const LaserOdomHealth& h, diagnostic_updater::DiagnosticStatusWrapper& status);

/// The status "<node>: laser odometry" on /diagnostics, every ~diagnostic_period (1 s) of wall
/// time (also while the clock stands still). `snapshot` is called on the timer's thread and
/// must lock what it reads; the rates are measured between two snapshots.
class LaserOdomDiagnostics {
 public:
  LaserOdomDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& name,
                       const std::string& hardware_id, std::function<LaserOdomHealth()> snapshot);
  ~LaserOdomDiagnostics();

 private:
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  diagnostic_updater::Updater updater_;
  std::function<LaserOdomHealth()> snapshot_;
  std::optional<LaserOdomHealth> previous_;  // timer thread
  ros::WallTimer timer_;
};

}  // namespace laser_odom
