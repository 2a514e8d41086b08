#include "laser_odom/pose_recorder.h"

#include <cmath>
#include <iterator>

namespace laser_odom {
bool OdomBuffer::add(double t, const Pose2D& pose) {
  if (!std::isfinite(t) || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.theta))
    return false;
  if (!buf_.empty() && t <= buf_.back().first) return false;
  buf_.emplace_back(t, pose);
  while (buf_.size() > 2 && buf_.front().first < t - duration_) buf_.pop_front();
  return true;
}

bool OdomBuffer::at(double t, Pose2D& out, double* gap) const {
  if (buf_.empty() || t < buf_.front().first || t > buf_.back().first) return false;
  if (gap) *gap = 0.0;
  if (buf_.size() == 1) {
    out = buf_.front().second;
    return true;
  }
  // binary search for the first entry with time >= t
  size_t lo = 0, hi = buf_.size() - 1;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (buf_[mid].first < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == 0 || buf_[lo].first == t) {  // a pose's own time: nothing interpolated
    out = buf_[lo].second;
    return true;
  }
  const auto& a = buf_[lo - 1];
  const auto& b = buf_[lo];
  out = normalized(interpolate(a.second, b.second, (t - a.first) / (b.first - a.first)));
  if (gap) *gap = b.first - a.first;
  return true;
}

void SensorPeriod::add(double t) {
  if (!std::isfinite(t) || (!stamps_.empty() && !(t > stamps_.back()))) return;
  stamps_.push_back(t);
  while (stamps_.size() > window_ + 1) stamps_.pop_front();
  update();
}

void SensorPeriod::update() {
  if (stamps_.size() < 2) {
    typical_ = 0.0;
    return;
  }
  std::vector<double> v;
  v.reserve(stamps_.size() - 1);
  for (size_t i = 1; i < stamps_.size(); ++i) v.push_back(stamps_[i] - stamps_[i - 1]);
  const auto k = static_cast<size_t>(0.9 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  typical_ = v[k];
}

void SensorPeriod::clear() {
  stamps_.clear();
  typical_ = 0.0;
}

bool OdomBuffer::before(double t, Pose2D& out) const {
  for (auto it = buf_.rbegin(); it != buf_.rend(); ++it)
    if (it->first <= t) {
      out = it->second;
      return true;
    }
  return false;
}

std::vector<std::pair<double, Pose2D>> OdomBuffer::after(double t) const {
  std::vector<std::pair<double, Pose2D>> out;
  auto it = buf_.end();
  while (it != buf_.begin() && std::prev(it)->first > t) --it;
  out.assign(it, buf_.end());
  return out;
}

std::vector<RecordedPose> PoseRecorder::add(double t, const Pose2D& pose) {
  std::vector<RecordedPose> out;
  if (!std::isfinite(t)) return out;
  if (!started_) {
    started_ = true;
    t0_ = t;
    next_k_ = 1;
    last_t_ = t;
    last_pose_ = pose;
    out.push_back({t, pose});
    return out;
  }
  if (t <= last_t_) return out;
  for (;;) {
    const double tk = t0_ + static_cast<double>(next_k_) * period_;
    if (tk > t) break;
    const double s = (tk - last_t_) / (t - last_t_);
    out.push_back({tk, normalized(interpolate(last_pose_, pose, s))});
    ++next_k_;
  }
  last_t_ = t;
  last_pose_ = pose;
  return out;
}
}  // namespace laser_odom
