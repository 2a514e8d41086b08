// Driver's dashboard (paper section 2.1, Figures 2 and 5), ROS-free: composes the camera of the
// current direction (rear in reverse, front forward; both side by side for tele-operation) with
// overlays drawn offscreen with OpenCV:
//   - top-left: direction and leading unit, assistance on/off;
//   - bottom strip: wheel angle against its bound, g_s against g_m, every hitch angle against its
//     limit, each bar in the colour of its level (green / amber / red, see Level); a wheel held at
//     or past its bound (a force-feedback bound the driver leans on: not a fault) gets an
//     "AT BOUND" badge over its gauge and a marker on the bound it is pushed against; while the
//     safety envelope steers, an "ENVELOPE" badge over the curvature gauge with the wheel's
//     request, and ticks at the admissible interval [g_lower, g_upper];
//   - a red banner with the reason of a safety stop;
//   - top-right: a badge with the source of the hitch angles (hitchBadge): "HITCH: DRAW-WIRE"
//     green, "HITCH: CAMERA (DEGRADED)" or "HITCH: DRAW-WIRE (DEGRADED)" amber while one source
//     is set aside at reduced speed, "HITCH: NONE" red while stopped for a hitch-sensing fault;
//   - the predicted path of the leading unit for the current set-point, projected into the image
//     of the camera carried by the leading unit (ground plane z = 0 of that unit's frame), through
//     the same camera model as the simulator's renderer (auriga_trailers::camera);
//   - a "NO SIGNAL" panel when a camera's frames are missing or older than camera_timeout.
// SI units and radians inside; degrees only in the YAML (config/adas/dashboard.yaml).
#pragma once

#include <auriga_trailers/camera_renderer.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace adas_haptics {
namespace dashboard {

/// Which camera(s) the dashboard shows.
enum class View {
  kAuto,   ///< the camera of the current direction: rear in reverse, front otherwise
  kFront,  ///< always the front camera
  kRear,   ///< always the rear camera
  kBoth,   ///< front (left) and rear (right) side by side, tele-operation (Figure 5)
};
const char* toString(View v);
/// "auto", "front", "rear" or "both"; throws auriga_trailers::ConfigError naming `source`.
View parseView(const std::string& name, const std::string& source);

struct DashboardParams {
  double rate = 10.0;           ///< [Hz] composed images per second, [1, 60]
  int width = 960;              ///< [px] output image, [160, 3840]
  int height = 540;             ///< [px] output image, [120, 2160]
  View view = View::kAuto;      ///< which camera(s)
  double camera_timeout = 0.5;  ///< [s] a frame older than this counts as missing, (0, 10]
  double state_timeout = 0.5;   ///< [s] AdasState older than this: gauges marked stale, (0, 10]
  double hitch_warn_margin = 0.2617993877991494;     ///< [rad] margin below it: amber (15 deg)
  double hitch_danger_margin = 0.08726646259971647;  ///< [rad] margin below it: red (5 deg)
  double wheel_warn_fraction = 0.8;     ///< |theta|/theta_m at or above it: amber, (0, 1]
  double wheel_danger_fraction = 0.97;  ///< |theta|/theta_m at or above it: red, [warn, 1]
  double path_length = 5.0;             ///< [m] of predicted path drawn, (0, 50]
  double path_step = 0.1;               ///< [m] between path points, (0, path_length / 2]
  double path_width = 0.12;             ///< [m] width of the painted strip, (0, 2]
};

/// Throws auriga_trailers::ConfigError naming the field, its value and the allowed range.
void validate(const DashboardParams& p, const std::string& source = "dashboard params");
/// Reads a `dashboard:` YAML mapping (config/adas/dashboard.yaml; margins in degrees there).
/// Unknown keys are refused.
DashboardParams parseDashboardParams(const std::string& yaml_text,
                                     const std::string& source = "<yaml>");
DashboardParams loadDashboardParams(const std::string& path);

/// Warning level of a gauge.
enum class Level { kOk, kWarn, kDanger };
const char* toString(Level l);
/// Hitch gauge: kDanger when margin < hitch_danger_margin, kWarn when margin < hitch_warn_margin,
/// kOk otherwise (margin = limit - |beta| [rad]; non-finite counts as kDanger).
Level hitchLevel(double margin, const DashboardParams& p);
/// Wheel gauge: kDanger when |theta| >= wheel_danger_fraction theta_m, kWarn when
/// |theta| >= wheel_warn_fraction theta_m, kOk otherwise (non-finite or theta_m <= 0: kDanger).
Level wheelLevel(double angle, double limit, const DashboardParams& p);
/// Documented colours (BGR): kOk green (60, 200, 60), kWarn amber (0, 190, 255), kDanger red
/// (40, 40, 240).
cv::Scalar colourOf(Level l);
/// Colour of the predicted path (BGR (255, 230, 0): cyan), documented for tests.
cv::Scalar pathColour();

/// Predicted path of the leading unit for a constant curvature set-point `g_s` [1/m] (driver's
/// frame: + = the driver's left), in the leading unit's own REP-103 frame on the ground, from its
/// axle midpoint, `length` [m] long with points every `step` [m]. Forward (direction >= 0) it goes
/// along +x with curvature g_s; in reverse (direction < 0) the driver faces backwards, so it goes
/// along -x and, seen in the unit's frame, turns the other way (vehicle-frame curvature -g_s).
/// Empty if an argument is not finite or step/length <= 0.
std::vector<Eigen::Vector2d> predictedPath(double g_s, int direction, double length, double step);

/// What the dashboard knows of the ADAS (mirrors AdasState.msg).
struct StateView {
  bool valid = false;  ///< false: never received
  double age = 0.0;    ///< [s] since it was received
  int direction = 0;   ///< +1 forward, -1 reverse, 0 none
  std::string leading_unit;
  bool assist = true;
  double g_m = 0.0, g_s = 0.0, v_s = 0.0;       ///< [1/m], [1/m], [m/s]
  double wheel_angle = 0.0, wheel_limit = 1.0;  ///< [rad]
  bool wheel_at_limit = false;  ///< the ADAS holds g_s at +-g_m: the wheel is at/past its bound
  /// The safety envelope sets g_s (the wheel asks g_request) or limits v_s; [g_lower, g_upper]:
  /// the set-points it admits now [1/m]; envelope_safe false: recovering, speed limited.
  bool envelope_active = false, envelope_safe = true;
  double g_request = 0.0, g_lower = 0.0, g_upper = 0.0;
  double pedal = 0.0;                                             ///< [0..1]
  std::vector<double> hitch_angles, hitch_limits, hitch_margins;  ///< [rad]
  std::string hitch_source;     ///< "draw_wire", "camera", "none" (AdasState); empty: not stated
  bool hitch_degraded = false;  ///< one hitch source set aside, reduced speed
  bool stopped = false;
  int stop_reason = 0;  ///< AdasState.msg constants (adas_haptics::StopReason)
  std::string stop_detail;
};

/// The hitch-source badge's text and level: "HITCH: DRAW-WIRE" (kOk), "HITCH: CAMERA" (kWarn:
/// the camera stands in for a draw-wire sensor), " (DEGRADED)" appended while degraded (kWarn),
/// "HITCH: NONE" (kDanger); an unknown source is shown as it is, in upper case (kDanger). Empty
/// text when the state does not say (no state, or an empty hitch_source).
struct HitchBadge {
  std::string text;
  Level level = Level::kOk;
};
HitchBadge hitchBadge(const StateView& s);

/// One camera as the dashboard received it.
struct CameraView {
  std::string name = "camera";            ///< shown on the panel, e.g. "rear camera"
  cv::Mat image;                          ///< BGR CV_8UC3, empty: never received
  double age = -1.0;                      ///< [s] since the last frame (< 0: never)
  bool have_geometry = false;             ///< intrinsics and pose below are valid
  auriga_trailers::camera::Intrinsics k;  ///< of `image` (camera_info)
  Eigen::Isometry3d optical_in_unit = Eigen::Isometry3d::Identity();  ///< optical frame in the
                                                                      ///< frame of its unit (TF)
  bool on_leading_unit = false;  ///< the predicted path is drawn into this camera only
};

struct DashboardInput {
  StateView state;
  CameraView front, rear;
};

/// What the last compose() did (for tests, logs and the benchmark).
struct ComposeStats {
  int panels = 0;                     ///< camera panels drawn (1 or 2)
  int missing = 0;                    ///< of them, showing NO SIGNAL
  int path_pieces = 0;                ///< pieces of predicted path drawn
  bool stop_banner = false;           ///< the safety-stop banner is shown
  bool wheel_at_bound = false;        ///< the AT BOUND badge is shown over the wheel gauge
  cv::Rect wheel_badge;               ///< where it went
  bool envelope_badge = false;        ///< the ENVELOPE badge is shown over the curvature gauge
  cv::Rect curvature_badge;           ///< where it went
  std::string hitch_badge;            ///< the hitch-source badge's text (empty: not shown)
  cv::Rect hitch_badge_rect;          ///< where it went
  Level wheel = Level::kOk;           ///< wheel gauge level
  std::vector<Level> hitches;         ///< hitch gauge levels
  std::vector<cv::Rect> panel_rects;  ///< where each camera image went
};

/// Composes the dashboard image. Allocation-free once warm except for the overlay texts.
/// Not thread-safe: one composer per thread.
class DashboardComposer {
 public:
  /// Throws auriga_trailers::ConfigError on invalid params.
  explicit DashboardComposer(const DashboardParams& params);
  const DashboardParams& params() const { return params_; }
  /// The cameras shown for a direction under params().view: 1 = front, 2 = rear, 3 = both
  /// (bit 0 front, bit 1 rear).
  int camerasFor(int direction) const;
  /// Composes the image (params().height x params().width, BGR CV_8UC3). Never throws on bad
  /// input data: non-finite values are shown as such, missing images as NO SIGNAL.
  const cv::Mat& compose(const DashboardInput& in);
  const ComposeStats& lastStats() const { return stats_; }
  /// Bottom strip of gauges (rows from here down): the camera panels end above it.
  int stripTop() const;

 private:
  void drawPanel(const CameraView& cam, const StateView& s, const cv::Rect& rect);
  void drawStrip(const StateView& s);
  void drawHeader(const StateView& s);
  DashboardParams params_;
  cv::Mat canvas_, scaled_;
  ComposeStats stats_;
  std::vector<Eigen::Vector2d> path_;
};

}  // namespace dashboard
}  // namespace adas_haptics
