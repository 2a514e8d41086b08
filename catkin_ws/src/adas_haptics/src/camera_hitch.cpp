#include "adas_haptics/camera_hitch.h"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace adas_haptics {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
constexpr double kDeg = M_PI / 180.0;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& name, double value, const std::string& range) {
  throw CameraHitchError(name + " = " + num(value) + ": must be " + range);
}

void requireIn(const std::string& name, double v, double lo, double hi, bool lo_open,
               bool hi_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok)
    fail(name, v,
         std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
             (hi_open ? ")" : "]"));
}

/// Marker frame (ArUco: x right, y up as seen from the printed side, z out of it) in the child's
/// frame.
Eigen::Isometry3d markerInChild(const auriga_trailers::MarkerConfig& m) {
  Eigen::Matrix3d r;
  const double c = std::cos(m.yaw), s = std::sin(m.yaw);
  r.col(0) = V3(-s, c, 0.0);
  r.col(1) = V3(0.0, 0.0, 1.0);
  r.col(2) = V3(c, s, 0.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = V3(m.x, m.y, m.z);
  return t;
}

/// The child's body frame in the parent's for hitch angle beta (see the header).
Eigen::Isometry3d childInParent(double lh, double length, double beta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(V3(-lh, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(-beta, V3::UnitZ()));
  t.translate(V3(-length, 0.0, 0.0));
  return t;
}

/// Everything of a view that does not depend on beta.
struct Model {
  std::array<V3, 4> corners_child;  // marker corners in the child's frame
  Eigen::Isometry3d parent_in_optical;
  double lh, length;
  double fx, fy, skew, cx, cy;

  Model(const HitchView& v, const std::array<double, 9>& K) {
    const double h = 0.5 * v.marker.size;
    const Eigen::Isometry3d m = markerInChild(v.marker);
    const std::array<V3, 4> local{V3(-h, h, 0), V3(h, h, 0), V3(h, -h, 0), V3(-h, -h, 0)};
    for (int i = 0; i < 4; ++i) corners_child[i] = m * local[i];
    parent_in_optical = v.optical_in_parent.inverse();
    lh = v.parent_hitch_offset;
    length = v.length;
    fx = K[0];
    skew = K[1];
    cx = K[2];
    fy = K[4];
    cy = K[5];
  }

  /// Projected corners for beta; false when a corner is not in front of the camera.
  bool project(double beta, std::array<V2, 4>& out) const {
    const Eigen::Isometry3d t = parent_in_optical * childInParent(lh, length, beta);
    for (int i = 0; i < 4; ++i) {
      const V3 p = t * corners_child[i];
      if (!(p.z() > 1e-3)) return false;
      const double x = p.x() / p.z(), y = p.y() / p.z();
      out[i] = V2(fx * x + skew * y + cx, fy * y + cy);
    }
    return true;
  }

  /// Sum of squared corner residuals [px^2]; +inf when not projectable.
  double cost(double beta, const std::array<V2, 4>& obs) const {
    std::array<V2, 4> p;
    if (!project(beta, p)) return std::numeric_limits<double>::infinity();
    double s = 0.0;
    for (int i = 0; i < 4; ++i) s += (p[i] - obs[i]).squaredNorm();
    return s;
  }
};

}  // namespace

void validateCalibration(const CameraCalibration& c) {
  if (c.width <= 0 || c.width > 16384) fail("camera_info.width", c.width, "in [1, 16384]");
  if (c.height <= 0 || c.height > 16384) fail("camera_info.height", c.height, "in [1, 16384]");
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(c.K[i])) fail("camera_info.K[" + std::to_string(i) + "]", c.K[i], "finite");
  if (!(c.K[0] > 0)) fail("camera_info.K[0] (fx)", c.K[0], "> 0");
  if (!(c.K[4] > 0)) fail("camera_info.K[4] (fy)", c.K[4], "> 0");
  requireIn("camera_info.K[2] (cx)", c.K[2], -0.5, c.width - 0.5, false, false);
  requireIn("camera_info.K[5] (cy)", c.K[5], -0.5, c.height - 0.5, false, false);
  if (c.K[3] != 0.0 || c.K[6] != 0.0 || c.K[7] != 0.0 || c.K[8] != 1.0)
    throw CameraHitchError("camera_info.K: the last row must be (0, 0, 1) and K[3] = 0");
  const std::size_t n = c.D.size();
  if (!(n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14))
    fail("camera_info.D size", static_cast<double>(n), "0, 4, 5, 8, 12 or 14");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(c.D[i])) fail("camera_info.D[" + std::to_string(i) + "]", c.D[i], "finite");
}

void validateParams(const CameraHitchParams& p) {
  requireIn("min_side_px", p.min_side_px, 2, 1000, true, true);
  requireIn("max_rms_px", p.max_rms_px, 0, 50, true, false);
  requireIn("fit_scale_px", p.fit_scale_px, 0, 50, true, false);
  requireIn("sigma_px", p.sigma_px, 0, 10, true, false);
  requireIn("sigma_ref", p.sigma_ref, 0, 10 * kDeg, true, false);
  requireIn("max_angle", p.max_angle, 0, 90 * kDeg, true, true);
  requireIn("roi_margin_px", p.roi_margin_px, 0, 10000, false, false);
}

std::vector<HitchView> hitchViews(const auriga_trailers::VehicleConfig& vehicle,
                                  const std::vector<Eigen::Isometry3d>& optical_in_parent,
                                  int first_hitch) {
  std::vector<HitchView> out;
  for (std::size_t k = 0; k < optical_in_parent.size(); ++k) {
    const std::size_t i = static_cast<std::size_t>(first_hitch) + k;
    if (first_hitch < 1 || i > vehicle.numTrailers())
      throw CameraHitchError("hitchViews: hitch " + std::to_string(i) + " does not exist (" +
                             std::to_string(vehicle.numTrailers()) + " trailers)");
    const auto& tr = vehicle.trailers[i - 1];
    if (!tr.marker.present)
      throw CameraHitchError("trailers[" + std::to_string(i - 1) + "] ('" + tr.name +
                             "') has no 'marker' in the vehicle file: hitch " + std::to_string(i) +
                             " cannot be measured by camera");
    HitchView v;
    v.hitch = static_cast<int>(i);
    v.optical_in_parent = optical_in_parent[k];
    v.parent_hitch_offset = vehicle.hitchOffset(i - 1);
    v.length = tr.length;
    v.marker = tr.marker;
    out.push_back(v);
  }
  return out;
}

HitchReading fitHitchAngle(const HitchView& view, const std::array<double, 9>& K,
                           const std::array<Eigen::Vector2d, 4>& obs,
                           const CameraHitchParams& params) {
  HitchReading r;
  r.hitch = view.hitch;
  const Model m(view, K);
  double side = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) side = std::min(side, (obs[i] - obs[(i + 1) % 4]).norm());
  r.side_px = side;
  if (!(side >= params.min_side_px)) {
    r.reason = "marker too small (" + num(std::round(side * 10) / 10) + " px < " +
               num(params.min_side_px) + " px)";
    return r;
  }
  // Coarse scan over the search range (1 deg), then Gauss-Newton on the 8 residuals.
  double best = std::numeric_limits<double>::infinity(), beta = 0.0;
  const int steps = static_cast<int>(std::ceil(params.max_angle / kDeg));
  for (int k = -steps; k <= steps; ++k) {
    const double b = std::clamp(k * kDeg, -params.max_angle, params.max_angle);
    const double c = m.cost(b, obs);
    if (c < best) {
      best = c;
      beta = b;
    }
  }
  if (!std::isfinite(best)) {
    r.reason = "the marker cannot be in front of the camera at any hitch angle";
    return r;
  }
  double jtj = 0.0;
  for (int it = 0; it < 20; ++it) {
    std::array<V2, 4> p0, p1, p2;
    const double h = 1e-6;
    if (!m.project(beta, p0) || !m.project(beta + h, p1) || !m.project(beta - h, p2)) break;
    double jtr = 0.0;
    jtj = 0.0;
    for (int i = 0; i < 4; ++i) {
      const V2 j = (p1[i] - p2[i]) / (2 * h);
      jtj += j.squaredNorm();
      jtr += j.dot(p0[i] - obs[i]);
    }
    if (!(jtj > 0)) break;
    const double step = -jtr / jtj;
    const double next = beta + step;
    if (m.cost(next, obs) > m.cost(beta, obs)) break;
    beta = next;
    if (std::abs(step) < 1e-9) break;
  }
  const double cost = m.cost(beta, obs);
  r.rms_px = std::sqrt(cost / 4.0);
  r.sigma = jtj > 0 ? params.sigma_px / std::sqrt(jtj) : std::numeric_limits<double>::infinity();
  if (!(r.rms_px <= params.max_rms_px)) {
    r.reason = "marker does not fit the hitch geometry (corner residual " +
               num(std::round(r.rms_px * 100) / 100) + " px > " + num(params.max_rms_px) + " px)";
    return r;
  }
  if (!(std::abs(beta) <= params.max_angle)) {
    r.reason = "fitted angle outside the search range";
    return r;
  }
  r.valid = true;
  r.angle = beta;
  const double q = r.rms_px / params.fit_scale_px, s = r.sigma / params.sigma_ref;
  r.confidence = std::exp(-q * q) / (1.0 + s * s);
  return r;
}

struct CameraHitchEstimator::Detector {
  cv::Ptr<cv::aruco::Dictionary> dict;
  cv::Ptr<cv::aruco::DetectorParameters> params;
  cv::Mat gray;
  std::vector<std::vector<cv::Point2f>> corners, rejected;
  std::vector<int> ids;
  std::vector<cv::Rect> last_box;  // per view, empty when not seen in the last image
  std::vector<cv::Point2f> distorted, undistorted;
};

CameraHitchEstimator::CameraHitchEstimator(const CameraHitchParams& params,
                                           std::vector<HitchView> views)
    : params_(params), views_(std::move(views)), detector_(std::make_unique<Detector>()) {
  validateParams(params_);
  for (std::size_t k = 0; k < views_.size(); ++k) {
    const HitchView& v = views_[k];
    const std::string n = "views[" + std::to_string(k) + "]";
    if (!v.marker.present)
      throw CameraHitchError(n + ": hitch " + std::to_string(v.hitch) + " has no marker");
    if (!v.optical_in_parent.matrix().allFinite())
      throw CameraHitchError(n + ".optical_in_parent: not finite");
    requireIn(n + ".length", v.length, 0, 50, true, false);
    requireIn(n + ".parent_hitch_offset", v.parent_hitch_offset, 0, 20, false, false);
    requireIn(n + ".marker.id", v.marker.id, 0, 49, false, false);
    requireIn(n + ".marker.size", v.marker.size, 0, 2, true, false);
    for (std::size_t j = 0; j < k; ++j)
      if (views_[j].marker.id == v.marker.id)
        throw CameraHitchError(n + ".marker.id = " + std::to_string(v.marker.id) +
                               ": already the marker of views[" + std::to_string(j) + "]");
  }
  Detector& d = *detector_;
  d.dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  d.params = cv::aruco::DetectorParameters::create();
  d.params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  d.params->cornerRefinementWinSize = 4;
  d.last_box.assign(views_.size(), cv::Rect());
}

CameraHitchEstimator::~CameraHitchEstimator() = default;
CameraHitchEstimator::CameraHitchEstimator(CameraHitchEstimator&&) noexcept = default;
CameraHitchEstimator& CameraHitchEstimator::operator=(CameraHitchEstimator&&) noexcept = default;

std::vector<HitchReading> CameraHitchEstimator::estimate(const cv::Mat& image,
                                                         const CameraCalibration& calib) {
  validateCalibration(calib);
  if (image.cols != calib.width || image.rows != calib.height)
    throw CameraHitchError("image is " + std::to_string(image.cols) + "x" +
                           std::to_string(image.rows) + ", camera_info says " +
                           std::to_string(calib.width) + "x" + std::to_string(calib.height));
  Detector& d = *detector_;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, d.gray, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC1) {
    d.gray = image;
  } else {
    throw CameraHitchError("image type " + std::to_string(image.type()) +
                           ": must be CV_8UC3 (bgr8) or CV_8UC1 (mono8)");
  }

  // Where to look: around the last detections when every view was seen, else the whole image.
  cv::Rect roi(0, 0, image.cols, image.rows);
  bool tracked = params_.roi_margin_px > 0 && !views_.empty();
  cv::Rect u;
  for (const cv::Rect& b : d.last_box) {
    if (b.area() == 0) tracked = false;
    u = u.area() == 0 ? b : (u | b);
  }
  if (tracked) {
    const int m = static_cast<int>(params_.roi_margin_px);
    roi = cv::Rect(u.x - m, u.y - m, u.width + 2 * m, u.height + 2 * m) & roi;
  }
  auto detect = [&](const cv::Rect& r) {
    d.corners.clear();
    d.ids.clear();
    cv::aruco::detectMarkers(d.gray(r), d.dict, d.corners, d.ids, d.params, d.rejected);
    for (auto& c : d.corners)
      for (auto& p : c) p += cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y));
  };
  detect(roi);
  auto allFound = [&]() {
    for (const HitchView& v : views_)
      if (std::find(d.ids.begin(), d.ids.end(), v.marker.id) == d.ids.end()) return false;
    return true;
  };
  if (tracked && !allFound()) detect(cv::Rect(0, 0, image.cols, image.rows));

  const cv::Matx33d k(calib.K.data());
  bool distorted = false;
  for (double x : calib.D) distorted = distorted || x != 0.0;

  std::vector<HitchReading> out;
  for (std::size_t vi = 0; vi < views_.size(); ++vi) {
    const HitchView& v = views_[vi];
    HitchReading best;
    best.hitch = v.hitch;
    best.reason = "marker " + std::to_string(v.marker.id) + " not detected";
    for (std::size_t j = 0; j < d.ids.size(); ++j) {
      if (d.ids[j] != v.marker.id) continue;
      std::array<V2, 4> obs;
      if (distorted) {
        d.distorted.assign(d.corners[j].begin(), d.corners[j].end());
        cv::undistortPoints(d.distorted, d.undistorted, k, calib.D, cv::noArray(), k);
        for (int i = 0; i < 4; ++i) obs[i] = V2(d.undistorted[i].x, d.undistorted[i].y);
      } else {
        for (int i = 0; i < 4; ++i) obs[i] = V2(d.corners[j][i].x, d.corners[j][i].y);
      }
      HitchReading r = fitHitchAngle(v, calib.K, obs, params_);
      const bool better = r.valid ? (!best.valid || r.confidence > best.confidence)
                                  : (!best.valid && best.side_px == 0.0);
      if (better) best = r;
    }
    d.last_box[vi] = cv::Rect();
    if (best.valid)
      for (std::size_t j = 0; j < d.ids.size(); ++j)
        if (d.ids[j] == v.marker.id) d.last_box[vi] = cv::boundingRect(d.corners[j]);
    out.push_back(best);
  }
  return out;
}

}  // namespace adas_haptics
