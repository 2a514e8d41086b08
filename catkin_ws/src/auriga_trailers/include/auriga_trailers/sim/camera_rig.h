// The simulated vehicle's two PTZ cameras (front on the tractor, rear on the last trailer) over
// the world's scene, ROS-free: their renderers, PTZ states and images. The stepping thread
// renders; PTZ commands may come from another thread (setPtz, ptz are synchronised).
#pragma once

#include <array>
#include <mutex>
#include <string>
#include <vector>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"

namespace auriga_trailers {
namespace sim {

class CameraRig {
 public:
  enum Which { kFront = 0, kRear = 1 };
  static constexpr int kCount = 2;

  /// Throws camera::CameraError when the world or the camera parameters do not make a valid
  /// scene or camera.
  CameraRig(const World& world, const SimParams& params);

  /// "front_camera", "rear_camera": the prefix of its topics and frames.
  static std::string name(int c);
  /// The unit carrying camera c among `units` units: 0 (tractor) or the last trailer.
  static std::size_t unitOf(int c, std::size_t units) { return c == kFront ? 0 : units - 1; }

  const camera::CameraParams& params(int c) const { return renderers_[c].params(); }
  const camera::Scene& scene() const { return scene_; }

  /// Sets camera c's pan, tilt and zoom. Throws camera::CameraError outside its limits (the state
  /// is then unchanged).
  void setPtz(int c, const camera::PtzState& ptz);
  camera::PtzState ptz(int c) const;

  /// Renders camera c for the vehicle's unit poses (world frame), with the PTZ state of now. The
  /// image stays valid until camera c is rendered again. `intrinsics` (optional) receives those
  /// of the zoom used.
  const cv::Mat& render(int c, const VehicleConfig& vehicle, const std::vector<Pose2D>& poses,
                        camera::Intrinsics* intrinsics = nullptr);

 private:
  camera::Scene scene_;
  std::vector<std::shared_ptr<const camera::Decal>> decals_;  // the vehicle's markers, on demand
  std::array<camera::CameraRenderer, kCount> renderers_;
  std::array<cv::Mat, kCount> images_;
  mutable std::mutex mutex_;  // guards ptz_
  std::array<camera::PtzState, kCount> ptz_;
};

/// The fixed hitch cameras (sim_params.h HitchCameraParams): camera k = 1..N on unit k-1 looking at
/// trailer k's front. ROS-free; rendered by the stepping thread only.
class HitchCameras {
 public:
  /// Throws camera::CameraError on invalid camera parameters.
  HitchCameras(const camera::Scene& scene, const HitchCameraParams& params,
               const VehicleConfig& vehicle);

  std::size_t count() const { return renderers_.size(); }
  /// "hitch_camera_k" (k = 1..count()): the prefix of its topics and frames.
  static std::string name(std::size_t k);
  /// The renderer's parameters of camera k: mount in the frame of unit k-1.
  static camera::CameraParams rendererParams(const HitchCameraParams& params,
                                             const VehicleConfig& vehicle, std::size_t k);
  const camera::CameraParams& params(std::size_t k) const { return renderers_[k - 1].params(); }

  /// Renders camera k for the unit poses (world frame); valid until camera k renders again.
  const cv::Mat& render(std::size_t k, const VehicleConfig& vehicle,
                        const std::vector<Pose2D>& poses, camera::Intrinsics* intrinsics = nullptr);

 private:
  const camera::Scene& scene_;
  std::vector<camera::CameraRenderer> renderers_;
  std::vector<cv::Mat> images_;
  std::vector<std::shared_ptr<const camera::Decal>> decals_;
};

}  // namespace sim
}  // namespace auriga_trailers
