// PTZ camera model, ROS-free (Eigen): pinhole intrinsics, the poses of the optical frame on a
// unit, projection and pixel-to-ground. SI units and radians; frames follow REP-103 (map/unit
// frames: x forward, y left, z up) and the REP-103 optical convention (z forward, x right, y
// down).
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
#include <optional>

#include "auriga_trailers/camera/camera_types.h"
#include "auriga_trailers/kinematics.h"  // Pose2D

namespace auriga_trailers {
namespace camera {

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

}  // namespace camera
}  // namespace auriga_trailers
