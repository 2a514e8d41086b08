#include "auriga_trailers/camera/rasterizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "checks.h"

namespace auriga_trailers {
namespace camera {

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;
using detail::fail;
using detail::fmt;
using detail::requirePositive;

constexpr double kPi = 3.14159265358979323846;
constexpr int kShift = 4;               // sub-pixel bits of the rasteriser (1/16 px)
constexpr double kScale = 1 << kShift;  // fixed-point scale
constexpr double kGuard = 16.0;         // [px] guard band of the side clipping planes
constexpr int kConeFacets = 16;
constexpr int kTrunkFacets = 8;
constexpr int kCrownFacets = 8;
constexpr double kAmbient = 0.6;  // share of the light that does not depend on orientation

cv::Scalar bgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

cv::Scalar shaded(const Rgb& c, double factor) {
  factor = std::clamp(factor, 0.0, 1.0);
  return cv::Scalar(std::round(c.b * factor), std::round(c.g * factor), std::round(c.r * factor));
}

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

bool finite(const V3& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/// Half-space n.p + d >= 0, in camera (optical) coordinates; n is a unit vector.
struct Plane {
  V3 n;
  double d;
  double eval(const V3& p) const { return n.dot(p) + d; }
};

/// Sutherland-Hodgman: the part of `in` inside `pl` into `out`.
void clipPolygon(const std::vector<V3>& in, const Plane& pl, std::vector<V3>& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  V3 prev = in[n - 1];
  double dp = pl.eval(prev);
  for (std::size_t i = 0; i < n; ++i) {
    const V3& cur = in[i];
    const double dc = pl.eval(cur);
    if (dc >= 0.0) {
      if (dp < 0.0) out.push_back(prev + (dp / (dp - dc)) * (cur - prev));
      out.push_back(cur);
    } else if (dp >= 0.0) {
      out.push_back(prev + (dp / (dp - dc)) * (cur - prev));
    }
    prev = cur;
    dp = dc;
  }
}

/// The view volume in camera coordinates: near plane and four side planes with a guard band.
std::array<Plane, 5> viewPlanes(const Intrinsics& k, double near_clip) {
  const double left = k.cx + kGuard, right = (k.width - 1) - k.cx + kGuard;
  const double top = k.cy + kGuard, bottom = (k.height - 1) - k.cy + kGuard;
  return {Plane{V3(0, 0, 1), -near_clip}, Plane{V3(k.fx, 0, left).normalized(), 0.0},
          Plane{V3(-k.fx, 0, right).normalized(), 0.0}, Plane{V3(0, k.fy, top).normalized(), 0.0},
          Plane{V3(0, -k.fy, bottom).normalized(), 0.0}};
}

/// Clips polygon `a` (camera coordinates; `b` is scratch) to `planes`, projects and fills it.
/// Returns false when nothing of it is in view.
bool clipAndFill(cv::Mat& image, const Intrinsics& k, const std::array<Plane, 5>& planes,
                 std::vector<V3>& a, std::vector<V3>& b, std::vector<cv::Point>& pts,
                 const cv::Scalar& color, bool convex) {
  for (const Plane& pl : planes) {
    clipPolygon(a, pl, b);
    std::swap(a, b);
    if (a.size() < 3) return false;
  }
  pts.clear();
  for (const V3& p : a) {
    const double u = k.fx * p.x() / p.z() + k.cx, w = k.fy * p.y() / p.z() + k.cy;
    pts.emplace_back(static_cast<int>(std::lround(u * kScale)),
                     static_cast<int>(std::lround(w * kScale)));
  }
  if (convex) {
    cv::fillConvexPoly(image, pts.data(), static_cast<int>(pts.size()), color, cv::LINE_8, kShift);
  } else {
    const cv::Point* ptr = pts.data();
    const int npts = static_cast<int>(pts.size());
    cv::fillPoly(image, &ptr, &npts, 1, color, cv::LINE_8, kShift);
  }
  return true;
}

/// Bounding volume of a solid for ordering and culling: an oriented box on the ground plane.
struct Bounds {
  double cx, cy, yaw, hx, hy, z0, z1;
  /// Closest distance [m] from `p` to the box.
  double distance(const V3& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double dx = p.x() - cx, dy = p.y() - cy;
    const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
    const double ex = std::max(0.0, std::abs(lx) - hx);
    const double ey = std::max(0.0, std::abs(ly) - hy);
    const double ez = p.z() < z0 ? z0 - p.z() : (p.z() > z1 ? p.z() - z1 : 0.0);
    return std::sqrt(ex * ex + ey * ey + ez * ez);
  }
  V3 centre() const { return {cx, cy, 0.5 * (z0 + z1)}; }
  double radius() const {
    const double hz = 0.5 * (z1 - z0);
    return std::sqrt(hx * hx + hy * hy + hz * hz);
  }
};

Bounds boundsOf(const Cone& c) {
  const double plate = 1.2 * c.base_radius;
  return {c.x, c.y, 0.0, plate, plate, 0.0, c.height};
}
Bounds boundsOf(const Tree& t) {
  const double r = std::max(t.trunk_radius, t.crown_radius);
  return {t.x, t.y, 0.0, r, r, 0.0, t.height};
}
Bounds boundsOf(const Box& b) {
  const double off = 0.5 * (b.front - b.rear);
  return {b.x + off * std::cos(b.yaw),
          b.y + off * std::sin(b.yaw),
          b.yaw,
          0.5 * (b.front + b.rear),
          0.5 * b.width,
          b.base,
          b.base + b.height};
}
/// A wall as boxes of at most kWallPiece [m]: ordering solids by their closest distance works for
/// pieces of the size of the other objects, not for a 50 m wall running past a cone.
constexpr double kWallPiece = 2.0;
void appendWallBoxes(const Wall& w, std::vector<Box>& out) {
  const V2 d = w.b - w.a;
  const double len = d.norm();
  if (!(len > 0.0) || !std::isfinite(len)) return;
  const V2 u = d / len;
  const int n = std::max(1, static_cast<int>(std::ceil(len / kWallPiece)));
  for (int i = 0; i < n; ++i) {
    // Piece [s0, s1] along the wall; the end pieces are lengthened by half the thickness so that
    // walls meeting at a corner close it.
    const double s0 = len * i / n - (i == 0 ? 0.5 * w.thickness : 0.0);
    const double s1 = len * (i + 1) / n + (i == n - 1 ? 0.5 * w.thickness : 0.0);
    const V2 m = w.a + u * (0.5 * (s0 + s1));
    Box b;
    b.x = m.x();
    b.y = m.y();
    b.yaw = std::atan2(d.y(), d.x());
    b.front = b.rear = 0.5 * (s1 - s0);
    b.width = w.thickness;
    b.height = w.height;
    b.base = 0.0;
    b.color = w.color;
    out.push_back(b);
  }
}

struct SolidRef {
  enum Kind { kCone, kTree, kWall, kBox, kExtraBox } kind;
  int index;
  double key;  // [m] closest distance to the camera
};

V3 sunDirection() { return V3(-0.35, 0.45, 0.82).normalized(); }

}  // namespace

int drawGroundPolyline(cv::Mat& image, const Intrinsics& k,
                       const Eigen::Isometry3d& optical_in_world,
                       const std::vector<Eigen::Vector2d>& points, double width, Rgb color,
                       double near_clip) {
  if (image.rows != k.height || image.cols != k.width || image.type() != CV_8UC3)
    throw CameraError("drawGroundPolyline: the image is " + std::to_string(image.cols) + "x" +
                      std::to_string(image.rows) + " (type " + std::to_string(image.type()) +
                      "), the intrinsics " + std::to_string(k.width) + "x" +
                      std::to_string(k.height) + " CV_8UC3");
  requirePositive("width", width);
  requirePositive("near_clip", near_clip);
  if (!optical_in_world.matrix().allFinite())
    throw CameraError("optical_in_world: the camera pose is not finite");
  const Eigen::Matrix3d r_cw = optical_in_world.linear().transpose();
  const V3 t_cw = -(r_cw * optical_in_world.translation());
  const auto planes = viewPlanes(k, near_clip);
  std::vector<V3> a, b;
  std::vector<cv::Point> pts;
  int drawn = 0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const V2& p = points[i];
    const V2& q = points[i + 1];
    const V2 d = q - p;
    const double len = d.norm();
    if (!std::isfinite(len) || !(len > 1e-9)) continue;
    const V2 n = V2(-d.y(), d.x()) * (0.5 * width / len);
    a.clear();
    for (const V2& c : {V2(p + n), V2(q + n), V2(q - n), V2(p - n)})
      a.push_back(r_cw * V3(c.x(), c.y(), 0.0) + t_cw);
    if (clipAndFill(image, k, planes, a, b, pts, bgr(color), true)) ++drawn;
  }
  return drawn;
}

struct CameraRenderer::Scratch {
  std::vector<V3> a, b;          // clipping buffers (camera coordinates)
  std::vector<cv::Point> pts;    // projected, fixed point
  std::vector<SolidRef> solids;  // draw list
  std::vector<Box> wall_boxes;
  std::array<V3, kConeFacets + 1> ring;  // unit circle table for cones
  std::array<V3, 16> face;               // one face in world coordinates

  // Per-frame state.
  Eigen::Matrix3d r_cw;  // world -> camera rotation
  V3 t_cw;               // world -> camera translation
  V3 cam_w;              // camera position in the world
  Intrinsics k;
  std::array<Plane, 5> planes;
  cv::Mat* image = nullptr;
  RenderStats* stats = nullptr;
  V3 sun_c;  // sun direction in camera coordinates

  /// Fills the polygon `v[0..n)` given in world coordinates (convex unless `convex` is false).
  void fillWorld(const V3* v, int n, const cv::Scalar& color, bool convex) {
    a.clear();
    for (int i = 0; i < n; ++i) {
      if (!finite(v[i])) return;
      a.push_back(r_cw * v[i] + t_cw);
    }
    fillCamera(color, convex);
  }

  /// Clips `a` (camera coordinates) to the view volume and fills it.
  void fillCamera(const cv::Scalar& color, bool convex) {
    if (clipAndFill(*image, k, planes, a, b, pts, color, convex)) {
      ++stats->polygons_drawn;
    } else {
      ++stats->polygons_clipped;
    }
  }

  /// A face of a convex solid with interior point `inside`: culled when it faces away from the
  /// camera, otherwise shaded (ambient + Lambert) and filled.
  void solidFace(const V3* v, int n, const V3& inside, const Rgb& color) {
    a.clear();
    for (int i = 0; i < n; ++i) {
      if (!finite(v[i])) return;
      a.push_back(r_cw * v[i] + t_cw);
    }
    // Newell normal, oriented away from the interior.
    V3 nrm = V3::Zero();
    for (int i = 0; i < n; ++i) {
      const V3& p = a[i];
      const V3& q = a[(i + 1) % n];
      nrm += V3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                (p.x() - q.x()) * (p.y() + q.y()));
    }
    const double len = nrm.norm();
    if (!(len > 1e-12)) return;
    nrm /= len;
    const V3 in_c = r_cw * inside + t_cw;
    if (nrm.dot(a[0] - in_c) < 0.0) nrm = -nrm;
    if (nrm.dot(a[0]) >= 0.0) {  // camera at the origin is behind the face's plane
      ++stats->faces_culled;
      return;
    }
    const double lambert = std::max(0.0, nrm.dot(sun_c));
    fillCamera(shaded(color, kAmbient + (1.0 - kAmbient) * lambert), true);
  }

  void drawBox(const Box& bx) {
    const double c = std::cos(bx.yaw), s = std::sin(bx.yaw);
    const double xs[2] = {-bx.rear, bx.front};
    const double ys[2] = {-0.5 * bx.width, 0.5 * bx.width};
    const double zs[2] = {bx.base, bx.base + bx.height};
    V3 corner[8];  // index = ix + 2 iy + 4 iz
    for (int i = 0; i < 8; ++i) {
      const double lx = xs[i & 1], ly = ys[(i >> 1) & 1];
      corner[i] = V3(bx.x + c * lx - s * ly, bx.y + s * lx + c * ly, zs[(i >> 2) & 1]);
    }
    const V3 inside = 0.5 * (corner[0] + corner[7]);
    static const int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& f : kFaces) {
      for (int j = 0; j < 4; ++j) face[j] = corner[f[j]];
      solidFace(face.data(), 4, inside, bx.color);
    }
    if (bx.decal) drawDecal(bx, *bx.decal);
  }

  /// The decal printed on box `bx`: skipped when its printed side faces away from the camera;
  /// otherwise the quiet zone, the black grid, then each row's runs of white cells, shaded like a
  /// face with the decal's normal.
  void drawDecal(const Box& bx, const Decal& d) {
    const int n = d.cells_per_side;
    if (n < 1 || d.cells.size() != static_cast<std::size_t>(n) * n) return;
    const double c = std::cos(bx.yaw), s = std::sin(bx.yaw);
    const V3 centre(bx.x + c * d.x - s * d.y, bx.y + s * d.x + c * d.y, d.z);
    const double a = bx.yaw + d.yaw;
    const V3 normal(std::cos(a), std::sin(a), 0.0);
    const V3 right(-std::sin(a), std::cos(a), 0.0);  // seen from the front, to the viewer's right
    const V3 up(0.0, 0.0, 1.0);
    if (!finite(centre)) return;
    const V3 centre_c = r_cw * centre + t_cw;
    const V3 normal_c = r_cw * normal;
    if (normal_c.dot(centre_c) >= 0.0) return;  // printed side faces away
    const double f = kAmbient + (1.0 - kAmbient) * std::max(0.0, normal_c.dot(sun_c));
    const double lift = 1e-3;  // [m] in front of the face it is printed on
    // Quad spanning [u0, u1] x [v0, v1] of the decal's plane (u right, v up, from the centre).
    auto quad = [&](double u0, double u1, double v0, double v1, const Rgb& col) {
      const V3 o = centre + lift * normal;
      face[0] = o + u0 * right + v1 * up;
      face[1] = o + u1 * right + v1 * up;
      face[2] = o + u1 * right + v0 * up;
      face[3] = o + u0 * right + v0 * up;
      fillWorld(face.data(), 4, shaded(col, f), true);
    };
    const double h = 0.5 * d.size, m = d.margin, cell = d.size / n;
    if (m > 0.0) quad(-h - m, h + m, -h - m, h + m, d.white);
    quad(-h, h, -h, h, d.black);
    for (int r = 0; r < n; ++r) {
      const double v1 = h - r * cell, v0 = v1 - cell;
      for (int k = 0; k < n;) {
        if (d.cells[r * n + k] == 0) {
          ++k;
          continue;
        }
        int e = k;
        while (e < n && d.cells[r * n + e] != 0) ++e;
        quad(-h + k * cell, -h + e * cell, v0, v1, d.white);
        k = e;
      }
    }
  }

  /// Frustum of revolution (cone band) between heights z0 and z1, radii r0 and r1 (r1 may be 0).
  /// Faceted frustum of revolution about the vertical through (x, y) between heights z0 and z1,
  /// radii r0 and r1 (either may be 0), with kConeFacets / step facets.
  void drawBand(double x, double y, double z0, double r0, double z1, double r1, int step,
                const Rgb& color, const V3& inside) {
    for (int i = 0; i < kConeFacets; i += step) {
      const V3& p = ring[i];
      const V3& q = ring[std::min(i + step, kConeFacets)];
      face[0] = V3(x + r0 * p.x(), y + r0 * p.y(), z0);
      face[1] = V3(x + r0 * q.x(), y + r0 * q.y(), z0);
      if (r1 > 1e-9 && r0 > 1e-9) {
        face[2] = V3(x + r1 * q.x(), y + r1 * q.y(), z1);
        face[3] = V3(x + r1 * p.x(), y + r1 * p.y(), z1);
        solidFace(face.data(), 4, inside, color);
      } else if (r0 > 1e-9) {
        face[2] = V3(x, y, z1);
        solidFace(face.data(), 3, inside, color);
      } else {
        face[0] = V3(x, y, z0);
        face[1] = V3(x + r1 * q.x(), y + r1 * q.y(), z1);
        face[2] = V3(x + r1 * p.x(), y + r1 * p.y(), z1);
        solidFace(face.data(), 3, inside, color);
      }
    }
  }

  void drawCone(const Cone& c) {
    // Square base plate, then the cone (seen from above the plate covers nothing of the cone).
    Box plate;
    plate.x = c.x;
    plate.y = c.y;
    plate.front = plate.rear = 1.2 * c.base_radius;
    plate.width = 2.4 * c.base_radius;
    plate.height = std::min(0.03, 0.1 * c.height);
    plate.color = mix(c.color, {20, 20, 20}, 0.55);
    drawBox(plate);
    const double z0 = plate.height, h = c.height - z0, r = c.base_radius;
    const V3 inside(c.x, c.y, z0 + 0.25 * h);
    auto rad = [&](double z) { return r * (1.0 - (z - z0) / h); };
    if (c.stripe) {
      const double za = z0 + 0.45 * h, zb = z0 + 0.7 * h;
      drawBand(c.x, c.y, z0, r, za, rad(za), 1, c.color, inside);
      drawBand(c.x, c.y, za, rad(za), zb, rad(zb), 1, {240, 240, 240}, inside);
      drawBand(c.x, c.y, zb, rad(zb), c.height, 0.0, 1, c.color, inside);
    } else {
      drawBand(c.x, c.y, z0, r, c.height, 0.0, 1, c.color, inside);
    }
  }

  void drawTree(const Tree& t) {
    const int trunk_step = kConeFacets / kTrunkFacets;
    const double z_trunk = t.crown_radius > 0.0 ? t.height - t.crown_radius : t.height;
    const V3 trunk_in(t.x, t.y, 0.5 * z_trunk);
    drawBand(t.x, t.y, 0.0, t.trunk_radius, z_trunk, t.trunk_radius, trunk_step, t.trunk_color,
             trunk_in);
    if (t.crown_radius <= 0.0) {  // bare trunk: close its top
      for (int i = 0; i < kConeFacets; i += trunk_step)
        face[i / trunk_step] =
            V3(t.x + t.trunk_radius * ring[i].x(), t.y + t.trunk_radius * ring[i].y(), z_trunk);
      solidFace(face.data(), kTrunkFacets, trunk_in, t.trunk_color);
      return;
    }
    // Crown: a faceted double cone, widest at z_eq, from z_bot up to the top.
    const double z_eq = t.height - 1.1 * t.crown_radius;
    const double z_bot = std::max(0.3 * t.height, t.height - 2.8 * t.crown_radius);
    const V3 crown_in(t.x, t.y, z_eq);
    const int step = std::max(1, kConeFacets / kCrownFacets);
    drawBand(t.x, t.y, z_bot, 0.0, z_eq, t.crown_radius, step, t.crown_color, crown_in);
    drawBand(t.x, t.y, z_eq, t.crown_radius, t.height, 0.0, step, t.crown_color, crown_in);
  }
};

CameraRenderer::CameraRenderer(const CameraParams& params)
    : params_(params), scratch_(std::make_unique<Scratch>()) {
  validateCameraParams(params_);
  for (int i = 0; i <= kConeFacets; ++i) {
    const double a = 2.0 * kPi * i / kConeFacets;
    scratch_->ring[i] = V3(std::cos(a), std::sin(a), 0.0);
  }
}

CameraRenderer::~CameraRenderer() = default;
CameraRenderer::CameraRenderer(CameraRenderer&&) noexcept = default;
CameraRenderer& CameraRenderer::operator=(CameraRenderer&&) noexcept = default;

void CameraRenderer::render(const Scene& scene, const std::vector<Box>& extra_boxes,
                            const Pose2D& unit_pose, const PtzState& ptz, cv::Mat& image) {
  validatePtz(ptz, params_.ptz_limits);
  render(scene, extra_boxes, opticalInWorld(unit_pose, params_.mount, ptz), ptz.zoom, image);
}

void CameraRenderer::render(const Scene& scene, const std::vector<Box>& extra_boxes,
                            const Eigen::Isometry3d& optical_in_world, double zoom,
                            cv::Mat& image) {
  const PtzLimits& lim = params_.ptz_limits;
  if (!(std::isfinite(zoom) && zoom >= lim.zoom_min && zoom <= lim.zoom_max))
    fail("zoom", zoom, "in [" + fmt(lim.zoom_min) + ", " + fmt(lim.zoom_max) + "]");
  if (!optical_in_world.matrix().allFinite())
    throw CameraError("optical_in_world: the camera pose is not finite");

  Scratch& S = *scratch_;
  stats_ = RenderStats{};
  S.stats = &stats_;
  S.image = &image;
  S.k = intrinsicsFor(params_, zoom);
  const Intrinsics& k = S.k;
  const Eigen::Matrix3d r_wc = optical_in_world.linear();
  S.r_cw = r_wc.transpose();
  S.cam_w = optical_in_world.translation();
  S.t_cw = -(S.r_cw * S.cam_w);
  S.sun_c = S.r_cw * sunDirection();
  image.create(params_.height, params_.width, CV_8UC3);

  S.planes = viewPlanes(k, params_.near_clip);

  // Sky: vertical gradient by the elevation of the ray through the image's central column.
  for (int v = 0; v < k.height; ++v) {
    const V3 d = r_wc * V3(0.0, (v - k.cy) / k.fy, 1.0);
    const double e = std::clamp(d.z() / d.norm(), 0.0, 1.0);
    image.row(v).setTo(bgr(mix(scene.sky_horizon, scene.sky_zenith, std::sqrt(e))));
  }

  // Ground plane up to the exact horizon: pixels whose ray goes down, i.e. up_c . d(u, v) < 0.
  if (S.cam_w.z() > 0.0) {
    const V3 up = S.r_cw * V3::UnitZ();
    const double ga = up.x() / k.fx, gb = up.y() / k.fy;
    const double gc = up.z() - ga * k.cx - gb * k.cy;  // h(u, v) = ga u + gb v + gc
    const V2 rect[4] = {{-0.5, -0.5},
                        {k.width - 0.5, -0.5},
                        {k.width - 0.5, k.height - 0.5},
                        {-0.5, k.height - 0.5}};
    S.pts.clear();
    for (int i = 0; i < 4; ++i) {
      const V2& p = rect[i];
      const V2& q = rect[(i + 1) % 4];
      const double hp = -(ga * p.x() + gb * p.y() + gc), hq = -(ga * q.x() + gb * q.y() + gc);
      auto push = [&S](const V2& x) {
        S.pts.emplace_back(static_cast<int>(std::lround(x.x() * kScale)),
                           static_cast<int>(std::lround(x.y() * kScale)));
      };
      if (hp >= 0.0) push(p);
      if ((hp >= 0.0) != (hq >= 0.0)) push(p + (hp / (hp - hq)) * (q - p));
    }
    if (S.pts.size() >= 3) {
      cv::fillConvexPoly(image, S.pts.data(), static_cast<int>(S.pts.size()), bgr(scene.ground),
                         cv::LINE_8, kShift);
      ++stats_.polygons_drawn;
    }
    // Ground zones in their order, then paint. Seen from above they need no depth sorting.
    for (const GroundZone& z : scene.zones) {
      S.a.clear();
      bool ok = z.polygon.size() >= 3;
      for (const V2& p : z.polygon) {
        const V3 pw(p.x(), p.y(), 0.0);
        if (!finite(pw)) ok = false;
        S.a.push_back(S.r_cw * pw + S.t_cw);
      }
      if (ok) S.fillCamera(bgr(z.color), false);
    }
    for (const GroundLine& l : scene.lines) {
      for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
        const V2 p = l.points[i], q = l.points[i + 1];
        const V2 d = q - p;
        const double len = d.norm();
        if (!(len > 1e-9) || !(l.width > 0.0)) continue;
        const V2 nrm = V2(-d.y(), d.x()) * (0.5 * l.width / len);
        const V3 quad[4] = {{p.x() + nrm.x(), p.y() + nrm.y(), 0.0},
                            {q.x() + nrm.x(), q.y() + nrm.y(), 0.0},
                            {q.x() - nrm.x(), q.y() - nrm.y(), 0.0},
                            {p.x() - nrm.x(), p.y() - nrm.y(), 0.0}};
        S.fillWorld(quad, 4, bgr(l.color), true);
      }
    }
  }

  // Solids, from far to near.
  S.wall_boxes.clear();
  for (const Wall& w : scene.walls) appendWallBoxes(w, S.wall_boxes);
  S.solids.clear();
  const double far = params_.far_clip;
  auto consider = [&](SolidRef::Kind kind, int index, const Bounds& b) {
    const V3 centre = b.centre();
    if (!finite(centre) || !std::isfinite(b.radius())) return;
    const double key = b.distance(S.cam_w);
    if (key > far) {
      ++stats_.objects_far;
      return;
    }
    const V3 cc = S.r_cw * centre + S.t_cw;
    const double rad = b.radius();
    for (const Plane& pl : S.planes) {
      if (pl.eval(cc) < -rad) {
        ++stats_.objects_outside;
        return;
      }
    }
    S.solids.push_back({kind, index, key});
  };
  for (std::size_t i = 0; i < scene.cones.size(); ++i)
    consider(SolidRef::kCone, static_cast<int>(i), boundsOf(scene.cones[i]));
  for (std::size_t i = 0; i < scene.trees.size(); ++i)
    consider(SolidRef::kTree, static_cast<int>(i), boundsOf(scene.trees[i]));
  for (std::size_t i = 0; i < S.wall_boxes.size(); ++i)
    consider(SolidRef::kWall, static_cast<int>(i), boundsOf(S.wall_boxes[i]));
  for (std::size_t i = 0; i < scene.boxes.size(); ++i)
    consider(SolidRef::kBox, static_cast<int>(i), boundsOf(scene.boxes[i]));
  for (std::size_t i = 0; i < extra_boxes.size(); ++i)
    consider(SolidRef::kExtraBox, static_cast<int>(i), boundsOf(extra_boxes[i]));
  std::sort(S.solids.begin(), S.solids.end(), [](const SolidRef& x, const SolidRef& y) {
    if (x.key != y.key) return x.key > y.key;
    if (x.kind != y.kind) return x.kind < y.kind;
    return x.index < y.index;
  });
  for (const SolidRef& s : S.solids) {
    switch (s.kind) {
      case SolidRef::kCone:
        S.drawCone(scene.cones[s.index]);
        break;
      case SolidRef::kTree:
        S.drawTree(scene.trees[s.index]);
        break;
      case SolidRef::kWall:
        S.drawBox(S.wall_boxes[s.index]);
        break;
      case SolidRef::kBox:
        S.drawBox(scene.boxes[s.index]);
        break;
      case SolidRef::kExtraBox:
        S.drawBox(extra_boxes[s.index]);
        break;
    }
  }
  S.image = nullptr;
  S.stats = nullptr;
}

}  // namespace camera
}  // namespace auriga_trailers
