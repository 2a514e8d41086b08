// The CameraHitch nodelet's health on /diagnostics (diagnostic_updater), one status per hitch
// camera: written from what the nodelet saw by a pure function (tested without a roscore).
#pragma once

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include <cstdint>
#include <string>

namespace adas_haptics {

/// What the CameraHitch nodelet knows of one hitch camera. Times in the node's clock (simulated
/// time under /use_sim_time), so that ages compare with the images' stamps.
struct CameraHitchHealth {
  int hitch = 0;
  std::string topic;           ///< the image topic
  bool mount_known = false;    ///< the optical frame was found in TF (else no reading is tried)
  double last_arrival = -1.0;  ///< [s] when the last image arrived (-1: never)
  double last_stamp = -1.0;    ///< [s] that image's stamp
  bool last_valid = false;     ///< the last image gave a reading
  std::string last_reason;     ///< why it did not (the estimator's reason: no marker, occluded,
                               ///< too small, residual too large, covered lens...)
  double angle = 0.0;          ///< [rad] the last reading
  double confidence = 0.0;     ///< [0, 1] of the last reading
  std::uint64_t frames = 0, readings = 0;  ///< images received, of them with a reading
};

/// STALE: no image yet, the last one older than `frame_timeout` [s] at `now` [s], or it arrived
/// later than `frame_timeout` after its stamp (late frames: the ADAS gets no cross-check then);
/// WARN: no mount in TF yet, or the last image gave no reading (the reason), or its confidence is
/// below `min_confidence` (the ADAS does not use it); OK otherwise. Values: angle [deg],
/// confidence, frame age and latency [s], frames and readings.
void fillStatus(const CameraHitchHealth& h, double now, double frame_timeout, double min_confidence,
                diagnostic_updater::DiagnosticStatusWrapper& st);

}  // namespace adas_haptics
