// The simulator's health on /diagnostics (diagnostic_updater): what the stepping thread measures,
// gathered in a snapshot, and how it is written into a DiagnosticStatus. The nodelet fills the
// snapshot; the status is a pure function of it (tested without a roscore).
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/node_handle.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "auriga_trailers/sim/lockstep.h"

namespace auriga_trailers {
namespace sim_ros {

struct SimulatorHealth {
  /// "starting", "waiting for subscribers", "waiting for publishers", "running", "stopped"
  std::string phase = "starting";
  double sim_time = 0.0;                                           ///< [s]
  double target_rtf = 1.0;                                         ///< 0: as fast as possible
  double achieved_rtf = std::numeric_limits<double>::quiet_NaN();  ///< over the last period
  std::uint64_t steps = 0;
  std::uint64_t pacing_resets = 0;  ///< the run fell more than 0.1 s behind its schedule
  bool lockstep_on = false;
  sim::Lockstep lockstep{0.0, 0.0};                  ///< a copy of its state when on
  std::map<std::string, std::uint64_t> published;    ///< messages per topic
  std::map<std::string, std::uint32_t> subscribers;  ///< per topic, when the snapshot was taken
  std::uint64_t frames_rendered = 0;
  std::uint64_t frames_unwatched = 0;  ///< camera frames due with no subscriber (not rendered)
  std::vector<std::string> faults;     ///< faults injected now (sim::activeFaults)
};

/// The status: OK while running on schedule; WARN when the achieved real-time factor is below
/// 90 % of its target, or when the lockstep let a topic go; key/values for every figure.
/// Roscpp does not report publishers' dropped or queued messages: the status says so.
void fillStatus(const SimulatorHealth& h, diagnostic_updater::DiagnosticStatusWrapper& status);

/// The status "<name>: simulator" on /diagnostics, published every ~diagnostic_period (1 s) of
/// wall time by a timer, also while the simulation waits to start. The stepping thread updates
/// the snapshot; `now` completes a copy of it when the status is written (subscriber counts).
class SimulatorDiagnostics {
 public:
  SimulatorDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& name,
                       const std::string& hardware_id, std::function<void(SimulatorHealth&)> now);
  ~SimulatorDiagnostics();

  /// Changes the snapshot under its lock (any thread).
  void update(const std::function<void(SimulatorHealth&)>& change);

 private:
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  diagnostic_updater::Updater updater_;
  std::function<void(SimulatorHealth&)> now_;
  std::mutex mutex_;
  SimulatorHealth health_;
  double last_sim_ = 0.0;  // timer thread
  std::optional<double> last_wall_;
  ros::WallTimer timer_;
};

}  // namespace sim_ros
}  // namespace auriga_trailers
