#include "auriga_trailers/camera/camera_model.h"

#include <cmath>

#include "checks.h"

namespace auriga_trailers {
namespace camera {

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
using detail::fail;
using detail::fmt;
using detail::requireFinite;
using detail::requirePositive;

constexpr double kPi = 3.14159265358979323846;

bool finite(const V3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

}  // namespace

void validateCameraParams(const CameraParams& p) {
  if (p.width < 16 || p.width > 4096) fail("width", p.width, "in [16, 4096] px");
  if (p.height < 16 || p.height > 4096) fail("height", p.height, "in [16, 4096] px");
  if (!(p.hfov > 0.0 && p.hfov < 170.0 * kPi / 180.0))
    fail("hfov", p.hfov, "in (0, 2.967) rad, i.e. (0, 170) deg");
  requirePositive("near_clip", p.near_clip);
  if (!(p.far_clip > p.near_clip) || !std::isfinite(p.far_clip))
    fail("far_clip", p.far_clip, "finite and > near_clip (" + fmt(p.near_clip) + " m)");
  requireFinite("mount.x", p.mount.x);
  requireFinite("mount.y", p.mount.y);
  requireFinite("mount.z", p.mount.z);
  requireFinite("mount.yaw", p.mount.yaw);
  if (!(std::abs(p.mount.pitch) <= kPi / 2))
    fail("mount.pitch", p.mount.pitch, "in [-pi/2, pi/2] rad");
  const PtzLimits& l = p.ptz_limits;
  requireFinite("ptz_limits.pan_min", l.pan_min);
  requireFinite("ptz_limits.pan_max", l.pan_max);
  if (!(l.pan_min <= l.pan_max)) fail("ptz_limits.pan_max", l.pan_max, ">= pan_min");
  if (!(l.tilt_min >= -kPi / 2 - 1e-9)) fail("ptz_limits.tilt_min", l.tilt_min, ">= -pi/2 rad");
  if (!(l.tilt_max <= kPi / 2 + 1e-9)) fail("ptz_limits.tilt_max", l.tilt_max, "<= pi/2 rad");
  if (!(l.tilt_min <= l.tilt_max)) fail("ptz_limits.tilt_max", l.tilt_max, ">= tilt_min");
  if (!(l.zoom_min >= 1.0) || !std::isfinite(l.zoom_min))
    fail("ptz_limits.zoom_min", l.zoom_min, ">= 1 and finite");
  if (!(l.zoom_max >= l.zoom_min) || !(l.zoom_max <= 100.0))
    fail("ptz_limits.zoom_max", l.zoom_max, "in [zoom_min, 100]");
  try {
    validatePtz(p.ptz_initial, l);
  } catch (const CameraError& e) {
    throw CameraError(std::string("ptz_initial: ") + e.what());
  }
}

void validatePtz(const PtzState& ptz, const PtzLimits& l) {
  if (!(std::isfinite(ptz.pan) && ptz.pan >= l.pan_min && ptz.pan <= l.pan_max))
    fail("pan", ptz.pan, "in [" + fmt(l.pan_min) + ", " + fmt(l.pan_max) + "] rad");
  if (!(std::isfinite(ptz.tilt) && ptz.tilt >= l.tilt_min && ptz.tilt <= l.tilt_max))
    fail("tilt", ptz.tilt, "in [" + fmt(l.tilt_min) + ", " + fmt(l.tilt_max) + "] rad");
  if (!(std::isfinite(ptz.zoom) && ptz.zoom >= l.zoom_min && ptz.zoom <= l.zoom_max))
    fail("zoom", ptz.zoom, "in [" + fmt(l.zoom_min) + ", " + fmt(l.zoom_max) + "]");
}

std::array<double, 9> Intrinsics::K() const { return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0}; }

std::array<double, 12> Intrinsics::P() const {
  return {fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0};
}

double Intrinsics::hfov() const { return 2.0 * std::atan(0.5 * width / fx); }

Intrinsics intrinsicsFor(const CameraParams& params, double zoom) {
  if (!(std::isfinite(zoom) && zoom > 0.0)) fail("zoom", zoom, "> 0 and finite");
  Intrinsics k;
  k.width = params.width;
  k.height = params.height;
  k.fx = k.fy = zoom * 0.5 * params.width / std::tan(0.5 * params.hfov);
  k.cx = 0.5 * (params.width - 1);
  k.cy = 0.5 * (params.height - 1);
  return k;
}

Eigen::Matrix3d opticalInLinkRotation() {
  Eigen::Matrix3d r;
  // Columns: optical x (right) = -y_link, optical y (down) = -z_link, optical z (ahead) = x_link.
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return r;
}

Eigen::Isometry3d mountInUnit(const CameraMount& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(V3(m.x, m.y, m.z));
  t.rotate(Eigen::AngleAxisd(m.yaw, V3::UnitZ()));
  t.rotate(Eigen::AngleAxisd(m.pitch, V3::UnitY()));
  return t;
}

Eigen::Isometry3d linkInMount(const PtzState& ptz) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(ptz.pan, V3::UnitZ()));
  t.rotate(Eigen::AngleAxisd(ptz.tilt, V3::UnitY()));
  return t;
}

Eigen::Isometry3d opticalInUnit(const CameraMount& mount, const PtzState& ptz) {
  Eigen::Isometry3d t = mountInUnit(mount) * linkInMount(ptz);
  t.rotate(opticalInLinkRotation());
  return t;
}

Eigen::Isometry3d unitInWorld(const Pose2D& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(V3(pose.x, pose.y, 0.0));
  t.rotate(Eigen::AngleAxisd(pose.theta, V3::UnitZ()));
  return t;
}

Eigen::Isometry3d opticalInWorld(const Pose2D& unit_pose, const CameraMount& mount,
                                 const PtzState& ptz) {
  return unitInWorld(unit_pose) * opticalInUnit(mount, ptz);
}

std::optional<Eigen::Vector2d> projectPoint(const Intrinsics& k,
                                            const Eigen::Isometry3d& optical_in_world,
                                            const Eigen::Vector3d& p_world, double near_clip) {
  const V3 p = optical_in_world.inverse(Eigen::Isometry) * p_world;
  if (!(p.z() > near_clip) || !finite(p)) return std::nullopt;
  return V2(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

std::optional<Eigen::Vector3d> pixelToGround(const Intrinsics& k,
                                             const Eigen::Isometry3d& optical_in_world,
                                             const Eigen::Vector2d& pixel, double ground_z) {
  const V3 d_opt((pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy, 1.0);
  const V3 d = optical_in_world.linear() * d_opt;
  const V3 o = optical_in_world.translation();
  if (!finite(d) || !(std::abs(d.z()) > 1e-12)) return std::nullopt;
  const double s = (ground_z - o.z()) / d.z();
  if (!(s > 0.0)) return std::nullopt;
  return V3(o + s * d);
}

}  // namespace camera
}  // namespace auriga_trailers
