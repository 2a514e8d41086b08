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
  const auto boxes = camera::vehicleBoxes(vehicle, poses);
  renderers_[c].render(scene_, boxes, poses[unitOf(c, poses.size())], s, images_[c]);
  if (k) *k = camera::intrinsicsFor(renderers_[c].params(), s.zoom);
  return images_[c];
}

}  // namespace sim
}  // namespace auriga_trailers
