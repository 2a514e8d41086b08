#include "auriga_trailers/sim/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auriga_trailers {
namespace sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

void appendBox(const Pose2D& u, const BodyBox& box, std::vector<Segment>& out) {
  const double c = std::cos(u.theta), s = std::sin(u.theta), h = 0.5 * box.width;
  const double xs[4] = {box.front, box.front, -box.rear, -box.rear};
  const double ys[4] = {h, -h, -h, h};
  Vec2 p[4];
  for (int i = 0; i < 4; ++i) p[i] = {u.x + c * xs[i] - s * ys[i], u.y + s * xs[i] + c * ys[i]};
  for (int i = 0; i < 4; ++i) out.push_back({p[i], p[(i + 1) % 4]});
}

RayCaster::RayCaster(std::vector<Circle> circles, std::vector<Segment> segments)
    : circles_(std::move(circles)), segments_(std::move(segments)) {}

RayCaster::RayCaster(const World& world, double z) {
  for (const auto& c : world.cones) {
    const double r = c.radiusAt(z);
    if (r > 0) circles_.push_back({c.p, r});
  }
  for (const auto& t : world.trees)
    if (t.height > z) circles_.push_back({t.p, t.radius});
  for (const auto& w : world.walls)
    if (w.height > z) segments_.push_back({w.a, w.b});
}

void RayCaster::prepareFan(const Fan& fan) const {
  if (cos_.size() == fan.beams && cached_.angle_min == fan.angle_min &&
      cached_.increment == fan.increment)
    return;
  cos_.resize(fan.beams);
  sin_.resize(fan.beams);
  for (std::size_t i = 0; i < fan.beams; ++i) {
    const double a = fan.angle_min + fan.increment * static_cast<double>(i);
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
  cached_ = fan;
}

namespace {
/// Beam index range [lo, hi] of the angular interval [a0, a0 + span] (sensor frame, rad),
/// trying the interval shifted by -2pi, 0, 2pi. Calls f(lo, hi) for each non-empty overlap.
template <class F>
void forBeams(double a0, double span, const Fan& fan, F&& f) {
  const double last = fan.angle_min + fan.increment * static_cast<double>(fan.beams - 1);
  for (double shift : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
    const double lo = a0 + shift, hi = a0 + span + shift;
    if (hi < fan.angle_min || lo > last) continue;
    const long i0 =
        std::max(0L, static_cast<long>(std::ceil((lo - fan.angle_min) / fan.increment)));
    const long i1 = std::min(static_cast<long>(fan.beams) - 1,
                             static_cast<long>(std::floor((hi - fan.angle_min) / fan.increment)));
    if (i0 <= i1) f(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1));
  }
}
}  // namespace

void RayCaster::castCircle(const Circle& w, const Fan& fan, double* ranges) const {
  // circle centre in the sensor frame
  const double dx = w.c.x - sensor_.x, dy = w.c.y - sensor_.y;
  const double cs = std::cos(sensor_.theta), sn = std::sin(sensor_.theta);
  const double cx = cs * dx + sn * dy, cy = -sn * dx + cs * dy;
  const double d2 = cx * cx + cy * cy, r2 = w.r * w.r;
  const double d = std::sqrt(d2);
  if (d - w.r > fan.max_range) return;
  if (d2 <= r2) {  // the sensor is inside: everything is blocked at once
    for (std::size_t i = 0; i < fan.beams; ++i) ranges[i] = 0.0;
    return;
  }
  const double half = std::asin(w.r / d), mid = std::atan2(cy, cx);
  forBeams(mid - half, 2.0 * half, fan, [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i <= i1; ++i) {
      const double b = cos_[i] * cx + sin_[i] * cy;
      const double disc = b * b - (d2 - r2);
      if (disc < 0 || b <= 0) continue;
      const double t = b - std::sqrt(disc);
      if (t >= 0 && t < ranges[i]) ranges[i] = t;
    }
  });
}

void RayCaster::castSegment(const Segment& s, const Fan& fan, double* ranges) const {
  const double cs = std::cos(sensor_.theta), sn = std::sin(sensor_.theta);
  const double ax0 = s.a.x - sensor_.x, ay0 = s.a.y - sensor_.y;
  const double bx0 = s.b.x - sensor_.x, by0 = s.b.y - sensor_.y;
  const double ax = cs * ax0 + sn * ay0, ay = -sn * ax0 + cs * ay0;
  const double bx = cs * bx0 + sn * by0, by = -sn * bx0 + cs * by0;
  const double ex = bx - ax, ey = by - ay;
  // cull by the distance from the sensor to the segment
  const double len2 = ex * ex + ey * ey;
  const double u = len2 > 0 ? std::clamp(-(ax * ex + ay * ey) / len2, 0.0, 1.0) : 0.0;
  if (std::hypot(ax + u * ex, ay + u * ey) > fan.max_range) return;
  // a segment seen from a point off its line subtends the shorter arc between its ends
  const double a1 = std::atan2(ay, ax), a2 = std::atan2(by, bx);
  double diff = std::remainder(a2 - a1, 2.0 * M_PI);
  const double lo = diff >= 0 ? a1 : a2;
  diff = std::abs(diff);
  forBeams(lo, diff, fan, [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i <= i1; ++i) {
      const double dx = cos_[i], dy = sin_[i];
      const double den = cross(dx, dy, ex, ey);
      if (std::abs(den) < 1e-15) continue;
      const double t = cross(ax, ay, ex, ey) / den;
      const double v = cross(ax, ay, dx, dy) / den;
      if (t >= 0 && v >= -1e-12 && v <= 1 + 1e-12 && t < ranges[i]) ranges[i] = t;
    }
  });
}

void RayCaster::cast(const Pose2D& sensor, const Fan& fan, const std::vector<Segment>& dynamic,
                     double* ranges) const {
  prepareFan(fan);
  sensor_ = sensor;
  std::fill(ranges, ranges + fan.beams, kInf);
  for (const auto& c : circles_) castCircle(c, fan, ranges);
  for (const auto& s : segments_) castSegment(s, fan, ranges);
  for (const auto& s : dynamic) castSegment(s, fan, ranges);
  for (std::size_t i = 0; i < fan.beams; ++i)
    if (ranges[i] > fan.max_range) ranges[i] = kInf;
}

}  // namespace sim
}  // namespace auriga_trailers
