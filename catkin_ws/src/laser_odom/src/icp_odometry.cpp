#include "laser_odom/icp_odometry.h"

#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussian.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace laser_odom {
const char* toString(MatchStatus s) {
  switch (s) {
    case MatchStatus::kInitialised:
      return "INITIALISED";
    case MatchStatus::kOk:
      return "OK";
    case MatchStatus::kDegenerate:
      return "DEGENERATE";
    case MatchStatus::kFallback:
      return "ODOM_FALLBACK";
    case MatchStatus::kOdomOnly:
      return "ODOM_ONLY";
  }
  return "UNKNOWN";
}

bool boundMotion(const IcpOdometryParams& p, double dt, Pose2D& d) {
  const double t = std::max(dt, 0.0);
  const double max_trans = p.max_speed * t, max_rot = p.max_yaw_rate * t;
  bool bounded = false;
  const double n = translationNorm(d);
  if (n > max_trans) {
    const double k = n > 0.0 ? max_trans / n : 0.0;
    d.x *= k;
    d.y *= k;
    bounded = true;
  }
  if (std::abs(d.theta) > max_rot) {
    d.theta = std::copysign(max_rot, d.theta);
    bounded = true;
  }
  return bounded;
}

void VelocityEstimator::add(double t, const Pose2D& pose) {
  if (!std::isfinite(t) || (!poses_.empty() && t <= poses_.back().first)) return;
  poses_.emplace_back(t, pose);
  // keep the poses of the window and, before them, the newest one older than the window
  const double keep = std::max(window_, p_.min_prior_dt);
  while (poses_.size() > 2 && poses_[1].first <= t - keep) poses_.pop_front();
  // the reference: the oldest pose of the window, or the newest one at least min_prior_dt older
  const std::pair<double, Pose2D>* ref = nullptr;
  for (const auto& q : poses_)
    if (q.first >= t - window_) {
      ref = &q;
      break;
    }
  if (!ref || t - ref->first < p_.min_prior_dt) {
    ref = nullptr;
    for (auto it = poses_.rbegin(); it != poses_.rend(); ++it)
      if (it->first <= t - p_.min_prior_dt) {
        ref = &*it;
        break;
      }
  }
  if (!ref) return;  // no pair far enough apart: the previous estimate stands
  const double span = t - ref->first;
  const Pose2D d = between(ref->second, pose);
  Velocity v;
  v.vx = d.x / span;
  v.vy = d.y / span;
  v.w = d.theta / span;
  v.stamp = t;
  v.valid = true;
  if (v_.valid && t > v_.stamp) {  // the change since the previous estimate: max_acceleration
    const double max_dv = p_.max_acceleration * (t - v_.stamp);
    const double dvx = v.vx - v_.vx, dvy = v.vy - v_.vy, dv = std::hypot(dvx, dvy);
    if (dv > max_dv) {
      v.vx = v_.vx + dvx * max_dv / dv;
      v.vy = v_.vy + dvy * max_dv / dv;
      v.bounded = true;
    }
  }
  const double speed = std::hypot(v.vx, v.vy);
  if (speed > p_.max_speed) {
    v.vx *= p_.max_speed / speed;
    v.vy *= p_.max_speed / speed;
    v.bounded = true;
  }
  if (std::abs(v.w) > p_.max_yaw_rate) {
    v.w = std::copysign(p_.max_yaw_rate, v.w);
    v.bounded = true;
  }
  v_ = v;
}

Pose2D VelocityEstimator::increment(double dt) const {
  if (!v_.valid || !(dt > 0.0)) return Pose2D();
  return normalized({v_.vx * dt, v_.vy * dt, v_.w * dt});
}

void VelocityEstimator::clear() {
  poses_.clear();
  v_ = Velocity();
}

void scanToPoints(const mrpt::obs::CObservation2DRangeScan& scan, int decimation,
                  double min_point_distance, ScanPoints& out) {
  out.spacing.clear();
  const size_t n = scan.getScanSize();
  std::vector<float> xs, ys;
  xs.reserve(n);
  ys.reserve(n);
  if (n >= 2) {
    const double sx = scan.sensorPose.x(), sy = scan.sensorPose.y();
    const double syaw = scan.sensorPose.yaw();
    const double step = scan.aperture / static_cast<double>(n - 1);
    const double min_d2 = min_point_distance * min_point_distance;
    int valid_count = 0;
    for (size_t k = 0; k < n; ++k) {
      if (!scan.getScanRangeValidity(k)) continue;
      const double r = scan.getScanRange(k);
      if (!std::isfinite(r) || r <= 0.0) continue;
      if (valid_count++ % decimation != 0) continue;
      const double a_local = -0.5 * scan.aperture + step * static_cast<double>(k);
      const double a = syaw + (scan.rightToLeft ? a_local : -a_local);
      const double x = sx + r * std::cos(a), y = sy + r * std::sin(a);
      if (min_d2 > 0.0 && !xs.empty()) {
        const double dx = x - xs.back(), dy = y - ys.back();
        if (dx * dx + dy * dy < min_d2) continue;
      }
      xs.push_back(static_cast<float>(x));
      ys.push_back(static_cast<float>(y));
      out.spacing.push_back(static_cast<float>(r * step * decimation));
    }
  }
  out.map.setAllPoints(xs, ys);
  out.normals.assign(xs.size(), Eigen::Vector2d::Zero());
}

void computeNormals(ScanPoints& pts, int window, double max_gap, double gap_beams) {
  const auto& xs = pts.map.getPointsBufferRef_x();
  const auto& ys = pts.map.getPointsBufferRef_y();
  const int n = static_cast<int>(xs.size());
  pts.normals.assign(n, Eigen::Vector2d::Zero());
  auto gap2 = [&](int j) {  // squared allowed distance between points j and j + 1
    double g = max_gap;
    if (static_cast<int>(pts.spacing.size()) == n)
      g = std::max(g, gap_beams * std::max(pts.spacing[j], pts.spacing[j + 1]));
    return g * g;
  };
  for (int i = 0; i < n; ++i) {
    double mx = 0, my = 0;
    int cnt = 0;
    int lo = i, hi = i;
    // grow the neighbourhood while consecutive points stay closer than max_gap
    while (lo > 0 && i - lo < window) {
      const double dx = xs[lo - 1] - xs[lo], dy = ys[lo - 1] - ys[lo];
      if (dx * dx + dy * dy > gap2(lo - 1)) break;
      --lo;
    }
    while (hi < n - 1 && hi - i < window) {
      const double dx = xs[hi + 1] - xs[hi], dy = ys[hi + 1] - ys[hi];
      if (dx * dx + dy * dy > gap2(hi)) break;
      ++hi;
    }
    if (hi - lo + 1 < 3) continue;
    for (int j = lo; j <= hi; ++j) {
      mx += xs[j];
      my += ys[j];
      ++cnt;
    }
    mx /= cnt;
    my /= cnt;
    double a = 0, b = 0, c = 0;
    for (int j = lo; j <= hi; ++j) {
      const double dx = xs[j] - mx, dy = ys[j] - my;
      a += dx * dx;
      b += dx * dy;
      c += dy * dy;
    }
    if (a + c <= 0.0) continue;
    const double phi = 0.5 * std::atan2(2.0 * b, a - c);  // principal direction
    pts.normals[i] = Eigen::Vector2d(-std::sin(phi), std::cos(phi));
  }
}

IcpOdometry::IcpOdometry(const IcpOdometryParams& params) : params_(params) {
  validateOrThrow(params_);
  auto& o = icp_.options;
  o.ICP_algorithm =
      params_.icp_algorithm == "lm" ? mrpt::slam::icpLevenbergMarquardt : mrpt::slam::icpClassic;
  o.maxIterations = static_cast<unsigned>(params_.icp_max_iterations);
  o.thresholdDist = params_.icp_threshold_dist;
  o.thresholdAng = params_.icp_threshold_ang;
  o.ALFA = params_.icp_alfa;
  o.smallestThresholdDist = params_.icp_smallest_threshold_dist;
  o.minAbsStep_trans = params_.icp_min_abs_step_trans;
  o.minAbsStep_rot = params_.icp_min_abs_step_rot;
  o.corresponding_points_decimation =
      static_cast<uint32_t>(params_.icp_corresponding_points_decimation);
  o.skip_cov_calculation = true;  // the covariance comes from the point-to-line information
  o.skip_quality_calculation = true;
  o.doRANSAC = false;
}

void IcpOdometry::reset() {
  initialised_ = false;
  degenerate_ = false;
  keyframes_ = 0;
  last_ = Estimate();
}

Eigen::Matrix3d IcpOdometry::odomIncrementCovariance(const Pose2D& d) const {
  const double dist = translationNorm(d);
  const double st = std::max(
      params_.odom_sigma_trans_min,
      params_.odom_sigma_trans_per_m * dist + params_.odom_sigma_trans_per_rad * std::abs(d.theta));
  const double sr =
      std::max(params_.odom_sigma_rot_min, params_.odom_sigma_rot_per_rad * std::abs(d.theta) +
                                               params_.odom_sigma_rot_per_m * dist);
  return Eigen::Vector3d(st * st, st * st, sr * sr).asDiagonal();
}

void IcpOdometry::setKeyframe(ScanPoints&& pts, const Pose2D& pose_map,
                              const Eigen::Matrix3d& cov_map) {
  std::swap(kf_, pts);
  computeNormals(kf_, params_.normal_window, params_.normal_max_gap, params_.normal_gap_beams);
  kf_pose_ = pose_map;
  kf_cov_ = cov_map;
  rel_ = Pose2D();
  rel_cov_.setZero();
  ++keyframes_;
}

IcpOdometry::Refinement IcpOdometry::refine(const Pose2D& start, const Pose2D& prior,
                                            const Eigen::Matrix3d& prior_info,
                                            const ScanPoints& cur) const {
  Refinement out;
  out.x = start;
  const auto& xs = cur.map.getPointsBufferRef_x();
  const auto& ys = cur.map.getPointsBufferRef_y();
  const auto& kx = kf_.map.getPointsBufferRef_x();
  const auto& ky = kf_.map.getPointsBufferRef_y();
  const double maxd2 = params_.max_correspondence_dist * params_.max_correspondence_dist;
  const double k2 = params_.robust_kernel * params_.robust_kernel;
  const double inv_var = 1.0 / (params_.point_sigma * params_.point_sigma);
  const int iters = params_.refine_iterations;
  for (int it = 0; it <= iters; ++it) {
    const double c = std::cos(out.x.theta), s = std::sin(out.x.theta);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int n = 0;
    double sse = 0.0;
    for (size_t i = 0; i < xs.size(); ++i) {
      const double px = xs[i], py = ys[i];
      const double qx = out.x.x + c * px - s * py, qy = out.x.y + s * px + c * py;
      float d2 = 0.f;
      const size_t j =
          kf_.map.kdTreeClosestPoint2D(static_cast<float>(qx), static_cast<float>(qy), d2);
      if (d2 > maxd2) continue;
      const Eigen::Vector2d& nrm = kf_.normals[j];
      if (nrm.x() == 0.0 && nrm.y() == 0.0) continue;
      const double r = nrm.x() * (qx - kx[j]) + nrm.y() * (qy - ky[j]);
      const double w = 1.0 / (1.0 + r * r / k2);
      const Eigen::Vector3d jac(nrm.x(), nrm.y(),
                                nrm.x() * (-s * px - c * py) + nrm.y() * (c * px - s * py));
      h.noalias() += w * jac * jac.transpose();
      g.noalias() += w * r * jac;
      sse += r * r;
      ++n;
    }
    out.laser_info = h;
    out.correspondences = n;
    out.rms = n > 0 ? std::sqrt(sse / n) : 0.0;
    if (it == iters || n < 3) break;
    const Eigen::Vector3d dp(out.x.x - prior.x, out.x.y - prior.y,
                             wrapAngle(out.x.theta - prior.theta));
    const Eigen::Matrix3d a = h * inv_var + prior_info;
    const Eigen::Vector3d b = g * inv_var + prior_info * dp;
    const Eigen::Vector3d delta = -a.ldlt().solve(b);
    if (!delta.allFinite()) break;
    out.x = normalized({out.x.x + delta(0), out.x.y + delta(1), out.x.theta + delta(2)});
    if (delta.head<2>().norm() < 1e-6 && std::abs(delta(2)) < 1e-7) it = iters - 1;  // converged
  }
  return out;
}

Estimate IcpOdometry::process(double stamp, const mrpt::obs::CObservation2DRangeScan& scan,
                              const Pose2D& odom, const std::optional<MotionPrior>& prior) {
  if (!std::isfinite(stamp) || !std::isfinite(odom.x) || !std::isfinite(odom.y) ||
      !std::isfinite(odom.theta))
    throw std::invalid_argument("laser_odom: non-finite scan stamp or odometry pose");
  if (prior && (!toVector(prior->increment).allFinite() || !(prior->cov_inflation > 0.0) ||
                !std::isfinite(prior->cov_inflation)))
    throw std::invalid_argument("laser_odom: non-finite motion prior or cov_inflation <= 0");
  if (initialised_ && stamp <= last_.stamp) {
    std::ostringstream os;
    os << "laser_odom: scan at t=" << stamp
       << " s is not newer than the previous one (t=" << last_.stamp << " s)";
    throw std::invalid_argument(os.str());
  }
  scanToPoints(scan, params_.scan_decimation, params_.min_point_distance, cur_);
  Estimate e;
  e.stamp = stamp;
  e.odom = odom;
  e.points = static_cast<int>(cur_.map.size());

  if (!initialised_) {
    initialised_ = true;
    keyframes_ = 0;
    // map coincides with odom when laser_odom starts (map -> odom is the identity until then,
    // REP-105/architecture.md): the first pose is the odometry's, so map -> odom does not jump
    setKeyframe(std::move(cur_), odom, Eigen::Matrix3d::Zero());
    last_odom_ = odom;
    e.pose = odom;
    e.covariance.setZero();
    e.status = MatchStatus::kInitialised;
    e.new_keyframe = true;
    if (e.points < params_.min_points)
      e.detail = "first scan has only " + std::to_string(e.points) + " valid points";
    last_ = e;
    return e;
  }

  // the motion since the previous scan: odometry's, or the caller's prior when odometry is silent
  // (bounded by what the vehicle can do in the time since the previous scan)
  Pose2D d_odom = prior ? prior->increment : between(last_odom_, odom);
  std::string bound_note;
  if (prior && !prior->measured) {
    const Pose2D asked = d_odom;
    if (boundMotion(params_, stamp - last_.stamp, d_odom)) {
      std::ostringstream os;
      os << "motion prior of " << translationNorm(asked) << " m / " << asked.theta * 180.0 / M_PI
         << " deg in " << stamp - last_.stamp << " s bounded to max_speed " << params_.max_speed
         << " m/s, max_yaw_rate " << params_.max_yaw_rate * 180.0 / M_PI << " deg/s";
      bound_note = os.str();
    }
  }
  const Eigen::Matrix3d q = odomIncrementCovariance(d_odom) * (prior ? prior->cov_inflation : 1.0);
  e.odometry_prior = !prior;
  const Pose2D x_pred = normalized(compose(rel_, d_odom));
  const Eigen::Matrix3d p_pred = composeCovariance(rel_, rel_cov_, d_odom, q);

  std::string reason;
  Pose2D x = x_pred;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  e.status = MatchStatus::kOk;
  const int kf_points = static_cast<int>(kf_.map.size());
  if (e.points < params_.min_points) {
    reason = "scan has " + std::to_string(e.points) + " valid points (min_points " +
             std::to_string(params_.min_points) + ")";
  } else if (kf_points < params_.min_points) {
    reason = "keyframe has " + std::to_string(kf_points) + " valid points (min_points " +
             std::to_string(params_.min_points) + ")";
  } else {
    mrpt::poses::CPosePDFGaussian init(mrpt::poses::CPose2D(x_pred.x, x_pred.y, x_pred.theta));
    mrpt::slam::CICP::TReturnInfo info;
    const auto pdf = icp_.AlignPDF(&kf_.map, &cur_.map, init, info);
    const auto m = pdf->getMeanVal();
    e.goodness = info.goodness;
    if (!(info.goodness >= params_.min_goodness)) {
      std::ostringstream os;
      os << "CICP goodness " << info.goodness << " < min_goodness " << params_.min_goodness;
      reason = os.str();
    } else {
      const Eigen::Matrix3d prior_info = (p_pred + 1e-12 * Eigen::Matrix3d::Identity()).inverse();
      const Refinement ref = refine(normalized({m.x(), m.y(), m.phi()}), x_pred,
                                    params_.odom_prior_weight * prior_info, cur_);
      e.correspondences = ref.correspondences;
      e.residual_rms = ref.rms;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(ref.laser_info.topLeftCorner<2, 2>());
      e.weakest_constraints = es.eigenvalues()(0);
      // Degeneracy first (with hysteresis), so that the jump test sees the pose that would be used.
      Pose2D x_cand = ref.x;
      Eigen::Matrix3d info = ref.laser_info;
      const double threshold =
          params_.degenerate_min_constraints * (degenerate_ ? params_.degenerate_exit_factor : 1.0);
      degenerate_ = e.weakest_constraints < threshold;
      if (degenerate_) {
        // Too little information along `dir`: treat it as none (what there is comes from noise
        // in the normals) and let the odometry prior alone place the pose along it.
        const Eigen::Vector2d dir = es.eigenvectors().col(0);
        Eigen::Matrix3d proj = Eigen::Matrix3d::Identity();
        proj.topLeftCorner<2, 2>() -= dir * dir.transpose();
        info = proj * info * proj;
        const Eigen::Vector2d t_ref(x_cand.x, x_cand.y);
        const Eigen::Vector2d t =
            t_ref + dir * dir.dot(Eigen::Vector2d(x_pred.x, x_pred.y) - t_ref);
        x_cand = normalized({t.x(), t.y(), x_cand.theta});
        std::ostringstream os;
        os << "weak along (" << dir.x() << ", " << dir.y()
           << ") of the robot: " << e.weakest_constraints << " < " << threshold
           << " (degenerate_min_constraints x hysteresis); odometry fills that direction";
        e.status = MatchStatus::kDegenerate;
        e.detail = os.str();
      }
      const Pose2D dev = between(x_pred, x_cand);
      // the gate: max_correction_*, widened by the uncertainty of the motion since the previous
      // scan (negligible scan to scan; after seconds without scans, what odometry may have drifted)
      const double gate_trans =
          params_.max_correction_trans +
          params_.max_correction_sigmas * std::sqrt(std::max(q(0, 0), q(1, 1)));
      const double gate_rot =
          params_.max_correction_rot + params_.max_correction_sigmas * std::sqrt(q(2, 2));
      if (ref.correspondences < params_.min_correspondences) {
        reason = "too few correspondences: " + std::to_string(ref.correspondences) +
                 " (min_correspondences " + std::to_string(params_.min_correspondences) + ")";
      } else if (translationNorm(dev) > gate_trans || std::abs(dev.theta) > gate_rot) {
        std::ostringstream os;
        os << "correction of " << translationNorm(dev) << " m / " << dev.theta * 180.0 / M_PI
           << " deg from the odometry guess exceeds " << gate_trans << " m / "
           << gate_rot * 180.0 / M_PI << " deg (max_correction_trans/rot + max_correction_sigmas)";
        reason = os.str();
      } else {
        x = x_cand;
        const double inv_var = 1.0 / (params_.point_sigma * params_.point_sigma);
        cov = (info * inv_var + prior_info).inverse();
        cov = 0.5 * (cov + cov.transpose());
      }
    }
  }
  if (!reason.empty()) {
    x = x_pred;
    cov = composeCovariance(rel_, rel_cov_, d_odom, q * params_.fallback_cov_inflation);
    e.status = MatchStatus::kFallback;
    e.detail = reason;
  }
  if (!bound_note.empty()) e.detail += (e.detail.empty() ? "" : "; ") + bound_note;
  rel_ = x;
  rel_cov_ = cov;
  last_odom_ = odom;
  e.pose = normalized(compose(kf_pose_, rel_));
  e.covariance = composeCovariance(kf_pose_, kf_cov_, rel_, rel_cov_);

  const bool moved =
      translationNorm(rel_) > params_.keyframe_trans || std::abs(rel_.theta) > params_.keyframe_rot;
  // overlap = CICP's paired fraction (the refinement pairs only points whose reference has a
  // normal)
  const bool low_overlap =
      e.status != MatchStatus::kFallback && e.goodness < params_.keyframe_min_overlap;
  const bool replace_failed = e.status == MatchStatus::kFallback && e.points >= params_.min_points;
  if (moved || low_overlap || replace_failed || params_.keyframe_trans <= 0.0) {
    setKeyframe(std::move(cur_), e.pose, e.covariance);
    e.new_keyframe = true;
  }
  last_ = e;
  return e;
}
}  // namespace laser_odom
