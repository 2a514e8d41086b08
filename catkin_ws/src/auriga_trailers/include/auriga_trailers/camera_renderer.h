// Offscreen PTZ camera: pinhole model, poses of the optical frame, and a CPU renderer of a simple
// outdoor scene (ground zones, paint, traffic cones, walls, trees, vehicle boxes) with OpenCV.
// ROS-free (OpenCV + Eigen). SI units and radians; frames follow REP-103 (map/unit frames: x
// forward, y left, z up) and the REP-103 optical convention (z forward, x right, y down).
//
// Frames of one camera, from the unit that carries it (tractor base_link or trailer_i):
//   unit --(mount: x, y, z, then yaw about z, then pitch about the new y)--> mount
//   mount --(pan about z, then tilt about the new y)--> camera link (the moving head, x = view)
//   camera link --(fixed rotation opticalInLinkRotation(); URDF rpy -pi/2 0 -pi/2)--> optical
// Positive pitch/tilt look down (REP-103: positive rotation about y turns x towards -z); positive
// pan turns the view to the left. A zoom factor z multiplies the focal length (optical zoom), so
// tan(hfov_eff / 2) = tan(hfov / 2) / z, i.e. hfov_eff ~= hfov / z for small angles.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "auriga_trailers/kinematics.h"  // Pose2D

namespace auriga_trailers {
namespace camera {

/// Thrown on an invalid parameter, PTZ command or scene item; the message names it, its value and
/// the allowed range.
class CameraError : public std::invalid_argument {
 public:
  explicit CameraError(const std::string& what) : std::invalid_argument(what) {}
};

/// 8-bit colour, red/green/blue (the renderer writes BGR images, as OpenCV and `bgr8` expect).
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// ------------------------------------------------------------------------------------------------
// Scene, in the map frame (z up, ground plane z = 0)
// ------------------------------------------------------------------------------------------------

/// A flat region of the ground (paved road, soil, grass...). Later zones are painted over earlier
/// ones. Simple polygon (convex or not), vertices in order.
struct GroundZone {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  ///< [m] at least 3 vertices
  Rgb color{110, 110, 110};
};

/// Paint on the ground: a polyline of the given width (lane markings, a start line).
struct GroundLine {
  std::vector<Eigen::Vector2d> points;  ///< [m] at least 2 points
  double width = 0.1;                   ///< [m] > 0
  Rgb color{240, 240, 240};
};

/// Traffic cone standing on the ground, drawn as a shaded cone with an optional white band.
struct Cone {
  double x = 0.0, y = 0.0;    ///< [m] centre of the base
  double base_radius = 0.15;  ///< [m] > 0
  double height = 0.5;        ///< [m] > 0
  Rgb color{235, 70, 20};     ///< the paper's lane: red/orange cones
  bool stripe = true;         ///< white retro-reflective band between 45 % and 70 % of the height
};

/// Vertical wall on a 2D segment (fences, building fronts), drawn as a thin box.
struct Wall {
  Eigen::Vector2d a{0.0, 0.0}, b{1.0, 0.0};  ///< [m] end points, distinct
  double height = 2.0;                       ///< [m] > 0
  double thickness = 0.2;                    ///< [m] > 0
  Rgb color{170, 160, 145};
};

/// Tree: a cylindrical trunk and a crown (a faceted double cone) on top.
struct Tree {
  double x = 0.0, y = 0.0;     ///< [m]
  double trunk_radius = 0.15;  ///< [m] > 0
  double height = 5.0;         ///< [m] total, > 0
  double crown_radius = 1.5;   ///< [m] >= 0 (0: bare trunk)
  Rgb trunk_color{100, 70, 40};
  Rgb crown_color{50, 110, 45};
};

/// Oriented box standing on (or above) the ground: vehicle bodies, crates.
/// Same convention as the vehicle YAML's `body`: extents measured from a reference point
/// (a unit's axle midpoint), `front` ahead of it and `rear` behind it along the box's x axis.
struct Box {
  double x = 0.0, y = 0.0;  ///< [m] reference point in the map
  double yaw = 0.0;         ///< [rad] heading of the box's x axis
  double front = 0.5;       ///< [m] reference point to front face (front + rear > 0)
  double rear = 0.5;        ///< [m] reference point to rear face
  double width = 1.0;       ///< [m] > 0
  double height = 1.0;      ///< [m] > 0
  double base = 0.0;        ///< [m] height of the bottom face above the ground (>= 0)
  Rgb color{60, 90, 160};
};

struct Scene {
  Rgb sky_zenith{95, 145, 215};    ///< colour at the top of the sky
  Rgb sky_horizon{200, 220, 240};  ///< colour at the horizon
  Rgb ground{96, 128, 70};         ///< ground outside every zone (grass)
  std::vector<GroundZone> zones;
  std::vector<GroundLine> lines;
  std::vector<Cone> cones;
  std::vector<Wall> walls;
  std::vector<Tree> trees;
  std::vector<Box> boxes;  ///< static boxes; vehicle bodies are passed to render() separately
};

/// Checks every item (finite numbers, positive sizes, enough vertices). Throws CameraError naming
/// the item, e.g. "cones[3].height = -0.5: must be > 0".
void validateScene(const Scene& scene);

/// Boxes of a vehicle (tractor and trailers) from its unit poses and the vehicle YAML's bodies.
/// `unit_poses` has config.numTrailers() + 1 entries (unit 0 the tractor). Colours: `tractor` for
/// unit 0, `trailer` for the others.
std::vector<Box> vehicleBoxes(const VehicleConfig& config, const std::vector<Pose2D>& unit_poses,
                              Rgb tractor = {200, 60, 40}, Rgb trailer = {70, 110, 170});

/// The paper's course as an example (demos, benchmarks, tests): a lane 3 m wide and about 60 m
/// long with two 90 deg turns (left, then right), red cones every `cone_spacing` [m] on both
/// sides, a paved stretch then irregular soil, grass around, walls and trees that a 2D laser would
/// see. The lane starts at the map origin heading +x. Throws CameraError unless
/// 0.5 <= cone_spacing <= 20 m.
Scene exampleLaneScene(double cone_spacing = 3.0);

/// Centre line of exampleLaneScene() (for placing a vehicle on it): points every ~0.5 m.
std::vector<Eigen::Vector2d> exampleLaneCentreLine();

// ------------------------------------------------------------------------------------------------
// Camera model
// ------------------------------------------------------------------------------------------------

/// Where a camera sits on its unit (tractor base_link or trailer_i), in that unit's frame.
struct CameraMount {
  double x = 0.0, y = 0.0, z = 1.0;  ///< [m]
  double yaw = 0.0;                  ///< [rad] about z: pi looks backwards
  double pitch = 0.0;                ///< [rad] about y, positive looks down
};

/// Pan/tilt/zoom of the camera head relative to its mount.
struct PtzState {
  double pan = 0.0;   ///< [rad] about the mount's z, positive to the left
  double tilt = 0.0;  ///< [rad] about the head's y after panning, positive down
  double zoom = 1.0;  ///< focal-length factor (>= 1 narrows the field of view)
};

/// Range of the PTZ head. A command outside it is refused (validatePtz), never clamped.
struct PtzLimits {
  double pan_min = -3.14159265358979, pan_max = 3.14159265358979;  ///< [rad]
  double tilt_min = -1.5707963267949, tilt_max = 1.5707963267949;  ///< [rad]
  double zoom_min = 1.0, zoom_max = 10.0;                          ///< [-]
};

/// Parameters of one camera (one per camera: front on the tractor, rear on the last trailer).
struct CameraParams {
  int width = 640;                ///< [px] 16..4096
  int height = 480;               ///< [px] 16..4096
  double hfov = 1.0471975511966;  ///< [rad] horizontal field of view at zoom 1, (0, 170 deg)
  double near_clip = 0.05;        ///< [m] near plane, > 0
  double far_clip = 150.0;        ///< [m] objects further away are not drawn, > near_clip
  CameraMount mount;
  PtzLimits ptz_limits;
  PtzState ptz_initial;  ///< state before the first command (must satisfy the limits)
};

/// Throws CameraError naming the parameter, its value and the allowed range.
void validateCameraParams(const CameraParams& params);
/// Throws CameraError if a PTZ command is not finite or outside `limits`.
void validatePtz(const PtzState& ptz, const PtzLimits& limits);

/// Pinhole intrinsics, square pixels, no distortion; pixel centres at integer coordinates.
struct Intrinsics {
  int width = 0, height = 0;  ///< [px]
  double fx = 0.0, fy = 0.0;  ///< [px]
  double cx = 0.0, cy = 0.0;  ///< [px] principal point, the image centre ((w-1)/2, (h-1)/2)
  /// Row-major 3x3 camera matrix, as sensor_msgs/CameraInfo::K.
  std::array<double, 9> K() const;
  /// Row-major 3x4 projection matrix of a monocular camera, as sensor_msgs/CameraInfo::P.
  std::array<double, 12> P() const;
  /// Effective horizontal field of view [rad].
  double hfov() const;
};

/// Intrinsics at a zoom factor: fx = fy = zoom * (w / 2) / tan(hfov / 2).
Intrinsics intrinsicsFor(const CameraParams& params, double zoom);

/// Rotation from the camera link (x forward, y left, z up) to the optical frame (z forward,
/// x right, y down): p_link = opticalInLinkRotation() * p_optical.
Eigen::Matrix3d opticalInLinkRotation();

/// Mount in the unit frame (fixed; the URDF's camera joint).
Eigen::Isometry3d mountInUnit(const CameraMount& mount);
/// Camera link in the mount frame after pan and tilt (the moving head).
Eigen::Isometry3d linkInMount(const PtzState& ptz);
/// Optical frame in the unit frame: mountInUnit * linkInMount * opticalInLinkRotation.
Eigen::Isometry3d opticalInUnit(const CameraMount& mount, const PtzState& ptz);
/// A unit standing on flat ground at `pose` (map frame), as a 3D transform.
Eigen::Isometry3d unitInWorld(const Pose2D& pose);
/// Optical frame in the world for a unit pose, mount and PTZ state.
Eigen::Isometry3d opticalInWorld(const Pose2D& unit_pose, const CameraMount& mount,
                                 const PtzState& ptz);

/// Projects a world point into the image. Empty when the point is at or behind the near plane
/// (`near_clip` [m] along the optical axis). The result may lie outside the image bounds.
std::optional<Eigen::Vector2d> projectPoint(const Intrinsics& k,
                                            const Eigen::Isometry3d& optical_in_world,
                                            const Eigen::Vector3d& p_world,
                                            double near_clip = 1e-6);

/// Inverse ground-plane projection: the point of the plane z = ground_z hit by the ray through
/// pixel (u, v). Empty when the ray does not go down to the plane (sky, horizon).
std::optional<Eigen::Vector3d> pixelToGround(const Intrinsics& k,
                                             const Eigen::Isometry3d& optical_in_world,
                                             const Eigen::Vector2d& pixel, double ground_z = 0.0);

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

// ------------------------------------------------------------------------------------------------
// Renderer
// ------------------------------------------------------------------------------------------------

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
