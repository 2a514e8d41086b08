// Lockstep of the simulator with the nodes of its control loop, ROS-free.
//
// Each channel is a topic the simulator waits for (/cmd_vel, wheel/controls, laser_odom/odom...):
// simulated time does not run more than the channel's `window` past the simulated time at which
// the channel's last message arrived, so a consumer slowed by a loaded machine is waited for
// instead of seeing stale data. Nothing is waited for before its first message. A hold that lasts
// `timeout` seconds of wall time lets the channels still behind go (a real loss is simulated as
// one) until they arrive again. Before the first step, the start wait holds until every channel
// has a publisher, or `start_timeout` seconds of wall time have passed.
//
// Lockstep is the state machine, with wall time passed in (seconds of a monotonic clock), so that
// tests drive it without a clock. SharedLockstep wraps it for two threads: subscriber callbacks
// call arrived(), the stepping thread blocks in waitAt() (std::chrono::steady_clock).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace auriga_trailers {
namespace sim {

class Lockstep {
 public:
  struct Channel {
    std::string topic;
    double window = 0.0;  ///< [s] of simulated time allowed past its last arrival
    double last = 0.0;    ///< [s] simulated time of its last arrival
    bool ever = false;    ///< it has arrived once (nothing is waited for before)
    bool lost = false;    ///< let go after a timeout, until it arrives again
    std::uint64_t arrivals = 0;
    std::uint64_t holds = 0;     ///< steps it held back
    std::uint64_t timeouts = 0;  ///< times it was let go
  };

  /// What the stepping thread does before the next step.
  struct Gate {
    bool hold = false;   ///< wait (for an arrival, at most until `until`)
    double until = 0.0;  ///< [s of wall time] end of the hold: then call gate() again
    std::vector<std::size_t> released;  ///< channels let go now (timeout reached)
  };

  /// The start wait's answer.
  struct Start {
    bool go = false;                   ///< step now
    bool timed_out = false;            ///< going although some channels have no publisher yet
    std::vector<std::size_t> missing;  ///< channels without a publisher
  };

  /// `timeout`, `start_timeout` [s of wall time], both >= 0.
  Lockstep(double timeout, double start_timeout);

  /// Adds a channel; returns its index (the order of the calls).
  std::size_t addChannel(const std::string& topic, double window);
  const std::vector<Channel>& channels() const { return channels_; }
  double timeout() const { return timeout_; }
  double startTimeout() const { return start_timeout_; }

  /// A message of channel i arrived when simulated time was `sim_time`. Returns true when the
  /// channel had been let go: it is waited for again from now on.
  bool arrived(std::size_t i, double sim_time);

  /// True when simulated time `t` is more than its window past channel c's last arrival and c is
  /// waited for (it has arrived and is not lost).
  bool behind(const Channel& c, double t) const {
    return c.ever && !c.lost && t - c.last > c.window;
  }
  /// True when some channel is behind at `t`.
  bool holdsAt(double t) const;

  /// Before stepping past simulated time `t`, at wall time `wall`: hold while a channel is
  /// behind, for at most `timeout` from the first hold at this `t`; past it the channels still
  /// behind are let go (Gate::released) and the step goes on.
  Gate gate(double t, double wall);

  /// Before the first step, at wall time `wall`, given which channels have a publisher now: go
  /// when all have one, or (timed_out) once `start_timeout` has passed since the first call.
  Start start(const std::vector<bool>& has_publisher, double wall);

  /// [s of wall time] spent holding so far (holds that have ended).
  double heldWallTime() const { return held_wall_; }
  /// True while the stepping thread is held (between a gate() that held and the one that goes).
  bool holding() const { return holding_; }

 private:
  void endHold(double wall);
  double timeout_, start_timeout_;
  std::vector<Channel> channels_;
  bool holding_ = false;
  double hold_t_ = 0.0, hold_since_ = 0.0;
  double held_wall_ = 0.0;
  bool start_begun_ = false;
  double start_since_ = 0.0;
};

/// A Lockstep shared by the subscriber callbacks and the stepping thread, in wall time of
/// std::chrono::steady_clock.
class SharedLockstep {
 public:
  explicit SharedLockstep(Lockstep lockstep) : ls_(std::move(lockstep)) {}

  /// See Lockstep::arrived; wakes the stepping thread.
  bool arrived(std::size_t i, double sim_time);
  /// Blocks while the lockstep holds at `t` (until an arrival releases it, the timeout passes or
  /// stop() is called). Returns the channels let go.
  std::vector<std::size_t> waitAt(double t);
  /// Ends every wait now and for good (the nodelet is unloading).
  void stop();
  /// A copy of the state (for diagnostics).
  Lockstep snapshot() const;

  /// Seconds of std::chrono::steady_clock.
  static double wallNow();

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  Lockstep ls_;
  bool stopped_ = false;
};

}  // namespace sim
}  // namespace auriga_trailers
