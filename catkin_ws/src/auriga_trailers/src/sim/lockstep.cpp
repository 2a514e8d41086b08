#include "auriga_trailers/sim/lockstep.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace auriga_trailers {
namespace sim {

Lockstep::Lockstep(double timeout, double start_timeout)
    : timeout_(timeout), start_timeout_(start_timeout) {
  if (!(timeout >= 0) || !(start_timeout >= 0))
    throw std::invalid_argument("Lockstep: timeouts must be >= 0 s");
}

std::size_t Lockstep::addChannel(const std::string& topic, double window) {
  Channel c;
  c.topic = topic;
  c.window = window;
  channels_.push_back(c);
  return channels_.size() - 1;
}

bool Lockstep::arrived(std::size_t i, double sim_time) {
  Channel& c = channels_.at(i);
  c.last = sim_time;
  c.ever = true;
  ++c.arrivals;
  const bool back = c.lost;
  c.lost = false;
  return back;
}

bool Lockstep::holdsAt(double t) const {
  return std::any_of(channels_.begin(), channels_.end(),
                     [&](const Channel& c) { return behind(c, t); });
}

void Lockstep::endHold(double wall) {
  if (!holding_) return;
  held_wall_ += std::max(0.0, wall - hold_since_);
  holding_ = false;
}

Lockstep::Gate Lockstep::gate(double t, double wall) {
  Gate g;
  if (!holdsAt(t)) {
    endHold(wall);
    return g;
  }
  if (!holding_ || hold_t_ != t) {
    endHold(wall);
    holding_ = true;
    hold_t_ = t;
    hold_since_ = wall;
    for (auto& c : channels_)
      if (behind(c, t)) ++c.holds;
  }
  if (wall - hold_since_ >= timeout_) {
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      Channel& c = channels_[i];
      if (!behind(c, t)) continue;
      c.lost = true;
      ++c.timeouts;
      g.released.push_back(i);
    }
    endHold(wall);
    return g;
  }
  g.hold = true;
  g.until = hold_since_ + timeout_;
  return g;
}

Lockstep::Start Lockstep::start(const std::vector<bool>& has_publisher, double wall) {
  if (!start_begun_) {
    start_begun_ = true;
    start_since_ = wall;
  }
  Start s;
  for (std::size_t i = 0; i < channels_.size(); ++i)
    if (i >= has_publisher.size() || !has_publisher[i]) s.missing.push_back(i);
  s.go = s.missing.empty();
  if (!s.go && wall - start_since_ >= start_timeout_) s.go = s.timed_out = true;
  return s;
}

// --- SharedLockstep ------------------------------------------------------------------------------

double SharedLockstep::wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool SharedLockstep::arrived(std::size_t i, double sim_time) {
  bool back = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    back = ls_.arrived(i, sim_time);
  }
  cv_.notify_all();
  return back;
}

std::vector<std::size_t> SharedLockstep::waitAt(double t) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopped_) {
    Lockstep::Gate g = ls_.gate(t, wallNow());
    if (!g.hold) return g.released;
    const auto until = std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(g.until)));
    cv_.wait_until(lock, until);
  }
  return {};
}

void SharedLockstep::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

Lockstep SharedLockstep::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ls_;
}

}  // namespace sim
}  // namespace auriga_trailers
