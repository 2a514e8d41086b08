#include "auriga_trailers/sim_ros/simulator_diagnostics.h"

#include <auriga_common/range.h>

#include <cmath>

#include "auriga_trailers/sim/pacing.h"

namespace auriga_trailers {
namespace sim_ros {
namespace {

std::string fixed(double v, int digits) { return auriga_common::formatFixed(v, digits); }

}  // namespace

void fillStatus(const SimulatorHealth& h, diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const bool running = h.phase == "running";
  const std::string target =
      h.target_rtf > 0 ? "x" + fixed(h.target_rtf, 2) : "as fast as possible";
  std::string msg = h.phase;
  if (running) msg += " at x" + fixed(h.achieved_rtf, 2) + " of real time (target " + target + ")";
  unsigned char level = DiagnosticStatus::OK;
  if (running && h.target_rtf > 0 && std::isfinite(h.achieved_rtf) &&
      h.achieved_rtf < 0.9 * h.target_rtf) {
    level = DiagnosticStatus::WARN;
    msg += "; behind schedule";
  }
  std::string lost;
  if (h.lockstep_on)
    for (const auto& c : h.lockstep.channels())
      if (c.lost) lost += (lost.empty() ? "" : ", ") + c.topic;
  if (!lost.empty()) {
    level = DiagnosticStatus::WARN;
    msg += "; lockstep not waiting for " + lost + " (silent past the timeout)";
  }
  if (!h.faults.empty()) msg += "; faults injected";
  st.summary(level, msg);

  st.add("phase", h.phase);
  st.add("simulated time [s]", fixed(h.sim_time, 3));
  st.add("real-time factor target", target);
  st.add("real-time factor achieved", fixed(h.achieved_rtf, 3));
  st.add("steps", h.steps);
  st.add("fell behind schedule (times)", h.pacing_resets);
  st.add("lockstep", h.lockstep_on ? "on" : "off");
  if (h.lockstep_on) {
    st.add("lockstep timeout [s of wall time]", fixed(h.lockstep.timeout(), 2));
    st.add("lockstep held [s of wall time]", fixed(h.lockstep.heldWallTime(), 3));
    for (const auto& c : h.lockstep.channels()) {
      const std::string state = !c.ever  ? "not arrived yet"
                                : c.lost ? "let go (silent)"
                                         : "waited for";
      st.add("lockstep " + c.topic, state + ", window " + fixed(c.window, 3) + " s, last at " +
                                        fixed(c.last, 3) + " s, " + std::to_string(c.arrivals) +
                                        " arrivals, " + std::to_string(c.holds) + " holds, " +
                                        std::to_string(c.timeouts) + " timeouts");
    }
  }
  for (const auto& [topic, n] : h.published) {
    const auto s = h.subscribers.find(topic);
    st.add("published " + topic,
           std::to_string(n) + " messages" +
               (s == h.subscribers.end() ? "" : ", " + std::to_string(s->second) + " subscribers"));
  }
  st.add("publisher queues", "dropped and queued messages are not reported by roscpp");
  st.add("camera frames rendered", h.frames_rendered);
  st.add("camera frames not rendered (no subscriber)", h.frames_unwatched);
  std::string faults;
  for (const auto& f : h.faults) faults += (faults.empty() ? "" : "; ") + f;
  st.add("fault injection", faults.empty() ? "none" : faults);
}

SimulatorDiagnostics::SimulatorDiagnostics(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                           const std::string& name, const std::string& hardware_id,
                                           std::function<void(SimulatorHealth&)> now)
    : updater_(nh, pnh, name), now_(std::move(now)) {
  updater_.setHardwareID(hardware_id);
  updater_.add("simulator", this, &SimulatorDiagnostics::diagnose);
  timer_ = nh.createWallTimer(ros::WallDuration(updater_.getPeriod()),
                              [this](const ros::WallTimerEvent&) { updater_.force_update(); });
}

SimulatorDiagnostics::~SimulatorDiagnostics() { timer_.stop(); }

void SimulatorDiagnostics::update(const std::function<void(SimulatorHealth&)>& change) {
  std::lock_guard<std::mutex> lock(mutex_);
  change(health_);
}

void SimulatorDiagnostics::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  SimulatorHealth h;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    h = health_;
  }
  const double wall = sim::SharedLockstep::wallNow();
  if (last_wall_)
    h.achieved_rtf = sim::achievedRealTimeFactor(last_sim_, *last_wall_, h.sim_time, wall);
  last_sim_ = h.sim_time;
  last_wall_ = wall;
  if (now_) now_(h);
  fillStatus(h, status);
}

}  // namespace sim_ros
}  // namespace auriga_trailers
