// Hitch angles from a camera, ROS-free (OpenCV aruco + Eigen): a camera fixed on a unit (the
// parent of a hitch) sees the ArUco marker printed on the front of the next trailer (the child);
// the marker's four corners, detected to sub-pixel precision, are fitted by the one unknown left
// once the geometry is known, the hitch angle beta_i, through the camera model (calibration K, D
// as in sensor_msgs/CameraInfo).
//
// Geometry (REP-103, kinematics.md): the hitch lies Lh_{i-1} behind the parent's axle midpoint;
// the child's axle midpoint lies L_i behind the hitch along the child's heading, and the child's
// heading is the parent's minus beta_i. So, in the parent's frame,
//   child_in_parent(beta) = Trans(-Lh, 0, 0) * Rz(-beta) * Trans(-L, 0, 0),
// and a marker corner c (marker frame) projects through optical_in_parent^-1 * child_in_parent *
// marker_in_child. The marker frame is ArUco's: x to the right and y up as the printed side is
// seen, z out of it; corners in OpenCV's order (top-left, top-right, bottom-right, bottom-left).
// Ground assumed flat between the two units (pitch and roll between them show up as a larger
// residual, hence a lower confidence, not as a silently wrong angle).
//
// Per hitch the estimator returns a reading with a confidence in [0, 1]:
//   confidence = exp(-(rms / fit_scale_px)^2) / (1 + (sigma / sigma_ref)^2)
// where rms [px] is the corners' reprojection residual after the fit and sigma [rad] the angle's
// standard deviation from the fit (sigma_px / sqrt(J^T J), J = d corners / d beta). No marker,
// a marker smaller than min_side_px, or a residual above max_rms_px give no reading (valid false,
// confidence 0) with the reason, never a guessed angle.
#pragma once

#include <auriga_trailers/vehicle_config.h>

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace adas_haptics {

/// Thrown on invalid parameters or inputs; the message names the field, its value and the range.
class CameraHitchError : public std::invalid_argument {
 public:
  explicit CameraHitchError(const std::string& what) : std::invalid_argument(what) {}
};

/// A camera's calibration, as sensor_msgs/CameraInfo carries it (distortion model plumb_bob or
/// rational_polynomial: D has 0, 4, 5, 8, 12 or 14 coefficients).
struct CameraCalibration {
  int width = 0, height = 0;  ///< [px]
  std::array<double, 9> K{};  ///< row-major camera matrix
  std::vector<double> D;      ///< distortion coefficients (OpenCV order)
};

/// Throws CameraHitchError on a size <= 0, a non-finite or non-positive focal length, a principal
/// point outside the image, or a D of a length OpenCV does not know.
void validateCalibration(const CameraCalibration& calib);

/// One hitch a camera sees: where the camera is on the parent, the hitch's geometry, the marker.
struct HitchView {
  int hitch = 1;                         ///< i: 1..N (hitch i joins unit i-1 and trailer i)
  Eigen::Isometry3d optical_in_parent;   ///< REP-103 optical frame in the parent's body frame
  double parent_hitch_offset = 0.0;      ///< [m] Lh_{i-1}: parent axle midpoint to the hitch
  double length = 1.0;                   ///< [m] L_i: hitch to the child's axle midpoint
  auriga_trailers::MarkerConfig marker;  ///< on the child, in the child's frame (present)
};

/// The views of hitch i = first_hitch.. from a vehicle file, for cameras at the given optical
/// frames (index k: the camera of hitch first_hitch + k, carried by unit first_hitch + k - 1).
/// Throws CameraHitchError when a trailer has no marker.
std::vector<HitchView> hitchViews(const auriga_trailers::VehicleConfig& vehicle,
                                  const std::vector<Eigen::Isometry3d>& optical_in_parent,
                                  int first_hitch = 1);

struct CameraHitchParams {
  double min_side_px = 12.0;  ///< [px] shortest marker side accepted, (2, 1000)
  double max_rms_px = 2.0;    ///< [px] corner residual above which the fit is refused, (0, 50]
  double fit_scale_px = 2.0;  ///< [px] residual scale of the confidence, (0, 50]
  double sigma_px = 0.3;      ///< [px] assumed corner noise (1 sigma), (0, 10]
  double sigma_ref = 1.0 * M_PI / 180.0;   ///< [rad] angle sigma that halves the confidence, > 0
  double max_angle = 85.0 * M_PI / 180.0;  ///< [rad] the search range is +-max_angle, (0, 90 deg)
  /// [px] a detection is searched around the last one's box this much larger first (0: always the
  /// whole image), falling back to the whole image when nothing is found there.
  double roi_margin_px = 60.0;
};

/// Throws CameraHitchError naming the parameter, its value and the allowed range.
void validateParams(const CameraHitchParams& params);

/// One hitch's measurement from one image.
struct HitchReading {
  int hitch = 0;
  bool valid = false;
  double angle = std::numeric_limits<double>::quiet_NaN();   ///< [rad] beta_i
  double confidence = 0.0;                                   ///< [0, 1]
  double sigma = std::numeric_limits<double>::quiet_NaN();   ///< [rad] 1 sigma of the angle
  double rms_px = std::numeric_limits<double>::quiet_NaN();  ///< [px] corner residual
  double side_px = 0.0;  ///< [px] shortest side of the detected marker (0: none)
  std::string reason;    ///< why there is no reading ("" when valid)
};

/// Fits beta from four corner observations (undistorted pixel coordinates of the camera
/// `k`, OpenCV order). Pure function, exposed for tests and the benchmark.
HitchReading fitHitchAngle(const HitchView& view, const std::array<double, 9>& K,
                           const std::array<Eigen::Vector2d, 4>& corners,
                           const CameraHitchParams& params);

/// Detector and fitter for one camera. Not thread-safe (keeps the detector's state and the last
/// detections' boxes); one per camera.
class CameraHitchEstimator {
 public:
  /// Throws CameraHitchError on invalid params or views (no marker, two views of one id).
  CameraHitchEstimator(const CameraHitchParams& params, std::vector<HitchView> views);
  ~CameraHitchEstimator();
  CameraHitchEstimator(CameraHitchEstimator&&) noexcept;
  CameraHitchEstimator& operator=(CameraHitchEstimator&&) noexcept;

  /// One reading per view, in the views' order. `image`: CV_8UC3 (BGR) or CV_8UC1 of the
  /// calibration's size. Throws CameraHitchError on an image of another size or type, or an
  /// invalid calibration.
  std::vector<HitchReading> estimate(const cv::Mat& image, const CameraCalibration& calib);

  const std::vector<HitchView>& views() const { return views_; }

 private:
  struct Detector;
  CameraHitchParams params_;
  std::vector<HitchView> views_;
  std::unique_ptr<Detector> detector_;
};

}  // namespace adas_haptics
