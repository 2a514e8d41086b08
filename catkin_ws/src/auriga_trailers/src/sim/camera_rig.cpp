#include "auriga_trailers/sim/camera_rig.h"

#include "auriga_trailers/sim/camera_bridge.h"

namespace auriga_trailers {
namespace sim {

CameraRig::CameraRig(const World& world, const SimParams& params)
    : scene_(sceneFromWorld(world)),
      renderers_{camera::CameraRenderer(rendererParams(params.front_camera)),
                 camera::CameraRenderer(rendererParams(params.rear_camera))} {
  for (int c = 0; c < kCount; ++c) ptz_[c] = renderers_[c].params().ptz_initial;
}

std::string CameraRig::name(int c) { return c == kFront ? "front_camera" : "rear_camera"; }

void CameraRig::setPtz(int c, const camera::PtzState& ptz) {
  camera::validatePtz(ptz, renderers_[c].params().ptz_limits);
  std::lock_guard<std::mutex> lock(mutex_);
  ptz_[c] = ptz;
}

camera::PtzState CameraRig::ptz(int c) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ptz_[c];
}

const cv::Mat& CameraRig::render(int c, const VehicleConfig& vehicle,
                                 const std::vector<Pose2D>& poses, camera::Intrinsics* k) {
  const camera::PtzState s = ptz(c);
  if (decals_.size() != vehicle.numTrailers() + 1) decals_ = camera::vehicleDecals(vehicle);
  const auto boxes = camera::vehicleBoxes(vehicle, poses, decals_);
  renderers_[c].render(scene_, boxes, poses[unitOf(c, poses.size())], s, images_[c]);
  if (k) *k = camera::intrinsicsFor(renderers_[c].params(), s.zoom);
  return images_[c];
}

HitchCameras::HitchCameras(const camera::Scene& scene, const HitchCameraParams& params,
                           const VehicleConfig& vehicle)
    : scene_(scene), decals_(camera::vehicleDecals(vehicle)) {
  for (std::size_t k = 1; k <= vehicle.numTrailers(); ++k)
    renderers_.emplace_back(rendererParams(params, vehicle, k));
  images_.resize(renderers_.size());
}

std::string HitchCameras::name(std::size_t k) { return "hitch_camera_" + std::to_string(k); }

camera::CameraParams HitchCameras::rendererParams(const HitchCameraParams& params,
                                                  const VehicleConfig& vehicle, std::size_t k) {
  const HitchCameraMount& m = params.mount(k);
  camera::CameraParams p;
  p.width = params.width;
  p.height = params.height;
  p.hfov = params.hfov;
  p.near_clip = 0.02;
  p.far_clip = 60.0;
  p.mount.x = -vehicle.hitchOffset(k - 1) + m.ahead;
  p.mount.y = m.y;
  p.mount.z = m.z;
  p.mount.yaw = M_PI;
  p.mount.pitch = m.pitch;
  return p;
}

const cv::Mat& HitchCameras::render(std::size_t k, const VehicleConfig& vehicle,
                                    const std::vector<Pose2D>& poses, camera::Intrinsics* intr) {
  camera::CameraRenderer& r = renderers_.at(k - 1);
  const auto boxes = camera::vehicleBoxes(vehicle, poses, decals_);
  r.render(scene_, boxes, poses[k - 1], camera::PtzState{}, images_[k - 1]);
  if (intr) *intr = camera::intrinsicsFor(r.params(), 1.0);
  return images_[k - 1];
}

}  // namespace sim
}  // namespace auriga_trailers
