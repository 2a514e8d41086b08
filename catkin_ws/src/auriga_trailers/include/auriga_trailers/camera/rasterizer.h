// CPU rasterizer of the camera model (camera_model.h) over a scene (scene.h), ROS-free (OpenCV,
// Eigen): the painter's algorithm with near-plane and frustum clipping, and ground overlays
// (drawGroundPolyline) for dashboards. BGR CV_8UC3 images.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "auriga_trailers/camera/camera_model.h"
#include "auriga_trailers/camera/scene.h"

namespace auriga_trailers {
namespace camera {

/// Overlay for a dashboard: paints a polyline lying on the ground (e.g. the predicted path of the
/// last trailer, map frame [m]) as a strip `width` [m] wide into `image` (BGR, k.width x
/// k.height), seen through the same model as the renderer. Each strip piece is clipped against
/// the near plane (`near_clip` [m]) and the view frustum, so a path passing beside or behind the
/// camera is drawn only where it is in view. Non-finite points are skipped. Returns the number
/// of pieces drawn. Throws CameraError if the image size does not match k or width <= 0.
int drawGroundPolyline(cv::Mat& image, const Intrinsics& k,
                       const Eigen::Isometry3d& optical_in_world,
                       const std::vector<Eigen::Vector2d>& points, double width, Rgb color,
                       double near_clip = 0.05);

/// Counters of the last frame, for tests and tuning.
struct RenderStats {
  int polygons_drawn = 0;    ///< filled polygons, after clipping
  int faces_culled = 0;      ///< back faces skipped
  int polygons_clipped = 0;  ///< polygons entirely outside the view volume
  int objects_far = 0;       ///< objects beyond far_clip, skipped
  int objects_outside = 0;   ///< objects whose bounding sphere is outside the view frustum
};

/// CPU renderer: sky gradient above the exact horizon, ground zones and paint as projected
/// polygons, then 3D objects (convex solids with back-face culling and Lambert shading under a
/// fixed sun) painted from far to near. Every polygon is clipped against the near plane and the
/// view frustum (with a guard band) in camera coordinates before projection, so objects behind or
/// beside the camera are never rasterised. Sub-pixel vertex precision, no anti-aliasing:
/// deterministic, the same inputs give the same image bit for bit.
/// Limitation of the painter's algorithm: objects are ordered by their closest distance to the
/// camera (walls cut into pieces of at most 2 m for that), so two objects that interpenetrate or
/// overlap in a cycle may be drawn in the wrong order; the scenes here (separate cones, trees,
/// walls and vehicle boxes) do not do that.
/// Not thread-safe (holds scratch buffers); one renderer per camera.
class CameraRenderer {
 public:
  /// Throws CameraError on invalid parameters.
  explicit CameraRenderer(const CameraParams& params);
  ~CameraRenderer();
  CameraRenderer(CameraRenderer&&) noexcept;
  CameraRenderer& operator=(CameraRenderer&&) noexcept;

  const CameraParams& params() const { return params_; }

  /// Renders `scene` plus the `extra_boxes` (vehicle bodies, which move) as seen from the optical
  /// frame `optical_in_world` at focal-length factor `zoom`, into `image` (re-allocated to
  /// height x width CV_8UC3, BGR). The scene is not validated here (call validateScene once when
  /// loading it); non-finite vertices are skipped. Throws CameraError if the pose or zoom is not
  /// finite or the zoom is outside the PTZ limits.
  void render(const Scene& scene, const std::vector<Box>& extra_boxes,
              const Eigen::Isometry3d& optical_in_world, double zoom, cv::Mat& image);

  /// Convenience: camera on a unit at `unit_pose` with PTZ state `ptz`.
  void render(const Scene& scene, const std::vector<Box>& extra_boxes, const Pose2D& unit_pose,
              const PtzState& ptz, cv::Mat& image);

  const RenderStats& lastStats() const { return stats_; }

 private:
  struct Scratch;  // per-frame buffers, defined in the .cpp (render() allocates nothing once warm)
  CameraParams params_;
  RenderStats stats_;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace camera
}  // namespace auriga_trailers
