// Synthetic 2D worlds and a ray-casting laser for the tests, the benchmark and the bag fixture
// (test support only; the core does not depend on it). SI units; angles in rad.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "laser_odom/pose2d.h"

namespace synth {
using laser_odom::normalized;
using laser_odom::Pose2D;

struct Segment {
  double x0, y0, x1, y1;
};
struct Circle {
  double cx, cy, r;
};
struct World {
  std::vector<Segment> segments;
  std::vector<Circle> circles;

  void box(double x0, double y0, double x1, double y1) {
    segments.push_back({x0, y0, x1, y0});
    segments.push_back({x1, y0, x1, y1});
    segments.push_back({x1, y1, x0, y1});
    segments.push_back({x0, y1, x0, y0});
  }

  /// Distance along the ray from (ox, oy) in direction a [rad] to the first surface, or +inf.
  double cast(double ox, double oy, double a) const {
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : segments) {
      const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double wx = s.x0 - ox, wy = s.y0 - oy;
      const double t = (wx * ey - wy * ex) / den;
      const double u = (wx * dy - wy * dx) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best) best = t;
    }
    for (const auto& c : circles) {
      const double fx = ox - c.cx, fy = oy - c.cy;
      const double b = fx * dx + fy * dy;
      const double cc = fx * fx + fy * fy - c.r * c.r;
      const double disc = b * b - cc;
      if (disc < 0.0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 1e-9 && t < best) best = t;
    }
    return best;
  }
};

/// A room of 12 x 8 m with pillars and boxes (well constrained everywhere).
inline World roomWorld() {
  World w;
  w.box(-4.0, -4.0, 8.0, 4.0);
  w.box(2.0, 1.5, 3.0, 2.2);
  w.box(5.0, -3.0, 6.5, -2.2);
  w.circles.push_back({1.0, -2.0, 0.25});
  w.circles.push_back({4.0, 0.5, 0.15});
  w.circles.push_back({-2.0, 2.5, 0.3});
  w.segments.push_back({-3.0, -1.0, -2.0, 0.0});
  return w;
}

/// A featureless corridor along x, 3 m wide and 200 m long.
inline World corridorWorld() {
  World w;
  w.segments.push_back({-100.0, -1.5, 100.0, -1.5});
  w.segments.push_back({-100.0, 1.5, 100.0, 1.5});
  return w;
}

/// The lane experiment: an 8 m wide area bounded by walls, traffic cones (r 0.15 m) every 2 m on
/// both edges of a 3 m lane, and a few boxes.
inline World laneWorld() {
  World w;
  w.segments.push_back({-3.0, -4.5, 24.0, -4.5});  // right wall
  w.segments.push_back({-3.0, 5.0, 24.0, 5.0});    // left wall
  w.segments.push_back({24.0, -4.5, 24.0, 5.0});   // end wall
  w.segments.push_back({-3.0, -4.5, -3.0, 5.0});   // back wall
  for (double x = 0.0; x <= 20.0; x += 2.0) {
    w.circles.push_back({x, -1.6, 0.15});
    w.circles.push_back({x + 1.0, 2.6, 0.15});
  }
  w.box(6.0, -4.5, 7.0, -3.6);
  w.box(13.0, 4.0, 14.5, 5.0);
  w.box(19.0, -4.5, 20.0, -3.0);
  return w;
}

/// Laser model of a SICK LMS 200: 361 beams over 180 deg, REP-117 invalid returns.
struct LaserModel {
  int beams{361};
  double fov{M_PI};              ///< [rad]
  double range_min{0.05};        ///< [m]
  double range_max{30.0};        ///< [m] beyond: +inf
  double sigma{0.01};            ///< [m] range noise
  double dropout{0.01};          ///< probability of a NaN return
  Pose2D mount{0.55, 0.0, 0.0};  ///< laser in base_link
};

/// Ranges seen from robot pose `robot` (T_world_base), beam i at -fov/2 + i * fov/(beams-1).
inline std::vector<float> simulateRanges(const World& w, const Pose2D& robot, const LaserModel& m,
                                         std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, m.sigma);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const Pose2D laser = compose(robot, m.mount);
  std::vector<float> r(m.beams);
  for (int i = 0; i < m.beams; ++i) {
    const double a = laser.theta - 0.5 * m.fov + m.fov * i / (m.beams - 1);
    double d = w.cast(laser.x, laser.y, a);
    if (m.sigma > 0.0) d += noise(rng);
    if (m.dropout > 0.0 && uni(rng) < m.dropout)
      r[i] = std::numeric_limits<float>::quiet_NaN();
    else if (!(d < m.range_max))
      r[i] = std::numeric_limits<float>::infinity();
    else if (d < m.range_min)
      r[i] = -std::numeric_limits<float>::infinity();
    else
      r[i] = static_cast<float>(d);
  }
  return r;
}

/// The MRPT observation of `ranges` (what the ROS bridge produces for a symmetric scan),
/// validity per REP-117.
inline void toObservation(const std::vector<float>& ranges, const LaserModel& m,
                          mrpt::obs::CObservation2DRangeScan& obs) {
  obs.aperture = static_cast<float>(m.fov);
  obs.rightToLeft = true;
  obs.maxRange = static_cast<float>(m.range_max);
  obs.sensorPose = mrpt::poses::CPose3D(m.mount.x, m.mount.y, 0.0, m.mount.theta, 0.0, 0.0);
  obs.resizeScan(ranges.size());
  for (size_t i = 0; i < ranges.size(); ++i) {
    obs.setScanRange(i, ranges[i]);
    obs.setScanRangeValidity(
        i, std::isfinite(ranges[i]) && ranges[i] >= m.range_min && ranges[i] < m.range_max);
  }
}

/// Ground-truth motion of the lane experiment: accelerate to 0.6 m/s, drive 5 s straight, a lane
/// change (S-curve) of 8 s, straight again, then brake and stand still for the last 2 s.
struct LaneMotion {
  double duration{20.0};  ///< [s]
  void twist(double t, double& v, double& w) const {
    const double vmax = 0.6;
    v = t < 1.0 ? vmax * t
                : (t > duration - 3.0 ? std::max(0.0, vmax * (duration - 2.0 - t)) : vmax);
    const double t0 = 5.0, tl = 8.0;
    w = (t > t0 && t < t0 + tl) ? 0.25 * std::sin(2.0 * M_PI * (t - t0) / tl) : 0.0;
  }
};

/// Integrates ground truth and a drifting odometry (scale errors, yaw slip proportional to the
/// distance, white noise) with step dt [s].
struct DriftingOdometry {
  double scale_v{1.03};     ///< [-] odometry over-reads distance by 3 %
  double scale_w{0.97};     ///< [-] and under-reads turning by 3 %
  double slip_per_m{0.02};  ///< [rad/m] yaw slip per metre travelled
  double sigma_v{0.01};     ///< [m/s] white noise on v
  double sigma_w{0.01};     ///< [rad/s] white noise on w
};

struct Sample {
  double t;
  Pose2D truth;  ///< T_map_base (map = start pose)
  Pose2D odom;   ///< T_odom_base (odom = start pose)
};

/// Samples every dt [s] over motion.duration.
inline std::vector<Sample> simulateMotion(const LaneMotion& motion, const DriftingOdometry& d,
                                          double dt, std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Sample> out;
  Pose2D truth, odom;
  const int steps = static_cast<int>(std::round(motion.duration / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    out.push_back({t, truth, odom});
    double v, w;
    motion.twist(t, v, w);
    truth = compose(truth, normalized({v * dt, 0.0, w * dt}));
    const double moving = std::abs(v) > 1e-6 ? 1.0 : 0.0;
    const double vo = d.scale_v * v + moving * d.sigma_v * n01(rng);
    const double wo = d.scale_w * w + d.slip_per_m * std::abs(v) + moving * d.sigma_w * n01(rng);
    odom = compose(odom, normalized({vo * dt, 0.0, wo * dt}));
  }
  return out;
}
}  // namespace synth
