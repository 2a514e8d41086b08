// Shared by test_camera_hitch and bench_camera_hitch: a hitch camera rendered by the simulator's
// own renderer (auriga_trailers camera model, scene, rasterizer) over a vehicle carrying its
// markers, at known hitch angles.
#pragma once

#include <auriga_trailers/camera_renderer.h>
#include <auriga_trailers/kinematics.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "adas_haptics/camera_hitch.h"

namespace camera_hitch_fixture {

namespace cam = auriga_trailers::camera;

/// The hitch camera of hitch `hitch` on its parent: `ahead` [m] ahead of the hitch point, `z` [m]
/// up, looking backwards and `pitch` [rad] down.
inline cam::CameraParams hitchCamera(const auriga_trailers::VehicleConfig& v, int hitch,
                                     double ahead, double z, double pitch) {
  cam::CameraParams p;
  p.width = 640;
  p.height = 480;
  p.hfov = 100.0 * M_PI / 180.0;
  p.near_clip = 0.02;
  p.far_clip = 60.0;
  p.mount.x = -v.hitchOffset(hitch - 1) + ahead;
  p.mount.y = 0.0;
  p.mount.z = z;
  p.mount.yaw = M_PI;
  p.mount.pitch = pitch;
  return p;
}

/// Default mounts: the tractor's rear face (0.35 m ahead of hitch 1, 0.55 m up, 25 deg down), a
/// mast on a trailer (0.30 m ahead of the next hitch, 0.62 m up, 20 deg down).
inline cam::CameraParams defaultCamera(const auriga_trailers::VehicleConfig& v, int hitch) {
  return hitch == 1 ? hitchCamera(v, 1, 0.35, 0.55, 25.0 * M_PI / 180.0)
                    : hitchCamera(v, hitch, 0.30, 0.62, 20.0 * M_PI / 180.0);
}

inline adas_haptics::CameraCalibration calibrationOf(const cam::CameraParams& p) {
  const cam::Intrinsics k = cam::intrinsicsFor(p, 1.0);
  adas_haptics::CameraCalibration c;
  c.width = k.width;
  c.height = k.height;
  c.K = k.K();
  return c;
}

/// A plain scene: grass, a paved strip, a few cones behind the vehicle.
inline cam::Scene plainScene() {
  cam::Scene s;
  cam::GroundZone road;
  road.name = "road";
  road.polygon = {{-30, -2}, {5, -2}, {5, 2}, {-30, 2}};
  s.zones.push_back(road);
  for (int i = 0; i < 6; ++i) {
    cam::Cone c;
    c.x = -3.0 - 2.0 * i;
    c.y = (i % 2 ? 1.6 : -1.6);
    s.cones.push_back(c);
  }
  return s;
}

/// Renders camera `p` on unit `hitch - 1` for the vehicle at hitch angles `beta` (tractor at the
/// origin), with the vehicle's markers.
inline void render(cam::CameraRenderer& r, const cam::Scene& scene,
                   const auriga_trailers::VehicleConfig& v, const std::vector<double>& beta,
                   int hitch, cv::Mat& image, const std::vector<cam::Box>& extra = {}) {
  const auriga_trailers::TrailerChain chain(v);
  std::vector<auriga_trailers::Pose2D> poses(chain.numUnits());
  chain.poses(auriga_trailers::Pose2D{0.0, 0.0, 0.3}, beta.data(), poses.data());
  std::vector<cam::Box> boxes = cam::vehicleBoxes(v, poses, cam::vehicleDecals(v));
  boxes.insert(boxes.end(), extra.begin(), extra.end());
  r.render(scene, boxes, cam::opticalInWorld(poses[hitch - 1], r.params().mount, cam::PtzState{}),
           1.0, image);
}

inline adas_haptics::HitchView viewOf(const auriga_trailers::VehicleConfig& v, int hitch,
                                      const cam::CameraParams& p) {
  return adas_haptics::hitchViews(v, {cam::opticalInUnit(p.mount, cam::PtzState{})}, hitch)[0];
}

}  // namespace camera_hitch_fixture
