// Driver's dashboard composition (see dashboard.h).
#include "adas_haptics/dashboard.h"

#include <auriga_trailers/vehicle_config.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "adas_haptics/adas_core.h"
#include "param_check.h"

namespace adas_haptics {
namespace dashboard {

namespace {
constexpr double kDeg = M_PI / 180.0;
using auriga_trailers::ConfigError;

using detail::check;
using detail::num;

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string fmt(const char* f, double a, double c) {
  char b[96];
  std::snprintf(b, sizeof b, f, a, c);
  return b;
}

const cv::Scalar kBackground(32, 32, 32);
const cv::Scalar kText(235, 235, 235);
const cv::Scalar kDim(150, 150, 150);
const cv::Scalar kNoSignal(60, 45, 45);
}  // namespace

const char* toString(View v) {
  switch (v) {
    case View::kAuto:
      return "auto";
    case View::kFront:
      return "front";
    case View::kRear:
      return "rear";
    case View::kBoth:
      return "both";
  }
  return "?";
}

View parseView(const std::string& v, const std::string& source) {
  if (v == "auto") return View::kAuto;
  if (v == "front") return View::kFront;
  if (v == "rear") return View::kRear;
  if (v == "both") return View::kBoth;
  throw ConfigError(source + " = '" + v + "' is not one of auto, front, rear, both");
}

const char* toString(Level l) {
  switch (l) {
    case Level::kOk:
      return "ok";
    case Level::kWarn:
      return "warn";
    case Level::kDanger:
      return "danger";
  }
  return "?";
}

void validate(const DashboardParams& p, const std::string& src) {
  // The fields as in dashboard.yaml: 'dashboard.<key>'.
  check(std::isfinite(p.rate) && p.rate >= 1 && p.rate <= 60, src, "dashboard.rate", p.rate,
        "[1, 60] Hz");
  check(p.width >= 160 && p.width <= 3840, src, "dashboard.width", p.width, "[160, 3840] px");
  check(p.height >= 120 && p.height <= 2160, src, "dashboard.height", p.height, "[120, 2160] px");
  check(std::isfinite(p.camera_timeout) && p.camera_timeout > 0 && p.camera_timeout <= 10, src,
        "dashboard.camera_timeout", p.camera_timeout, "(0, 10] s");
  check(std::isfinite(p.state_timeout) && p.state_timeout > 0 && p.state_timeout <= 10, src,
        "dashboard.state_timeout", p.state_timeout, "(0, 10] s");
  check(std::isfinite(p.hitch_danger_margin) && p.hitch_danger_margin >= 0 &&
            p.hitch_danger_margin <= 45 * kDeg,
        src, "dashboard.hitch_danger_margin_deg", p.hitch_danger_margin / kDeg, "[0, 45] deg");
  check(std::isfinite(p.hitch_warn_margin) && p.hitch_warn_margin >= p.hitch_danger_margin &&
            p.hitch_warn_margin <= 90 * kDeg,
        src, "dashboard.hitch_warn_margin_deg", p.hitch_warn_margin / kDeg,
        "[hitch_danger_margin_deg, 90] deg");
  check(std::isfinite(p.wheel_warn_fraction) && p.wheel_warn_fraction > 0 &&
            p.wheel_warn_fraction <= 1,
        src, "dashboard.wheel_warn_fraction", p.wheel_warn_fraction, "(0, 1]");
  check(std::isfinite(p.wheel_danger_fraction) &&
            p.wheel_danger_fraction >= p.wheel_warn_fraction && p.wheel_danger_fraction <= 1,
        src, "dashboard.wheel_danger_fraction", p.wheel_danger_fraction,
        "[wheel_warn_fraction, 1]");
  check(std::isfinite(p.path_length) && p.path_length > 0 && p.path_length <= 50, src,
        "dashboard.path_length", p.path_length, "(0, 50] m");
  check(std::isfinite(p.path_step) && p.path_step > 0 && p.path_step <= p.path_length / 2, src,
        "dashboard.path_step", p.path_step, "(0, path_length / 2] m");
  check(std::isfinite(p.path_width) && p.path_width > 0 && p.path_width <= 2, src,
        "dashboard.path_width", p.path_width, "(0, 2] m");
}

DashboardParams parseDashboardParams(const std::string& text, const std::string& src) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(src + ": " + e.what());
  }
  // Beside the section, nothing: a sibling (a misspelt second section) would be ignored.
  if (n.IsMap() && n["dashboard"])
    for (const auto& kv : n)
      if (!kv.first.IsScalar() || kv.first.Scalar() != "dashboard")
        throw ConfigError(src + ": '" + (kv.first.IsScalar() ? kv.first.Scalar() : "?") +
                          "' is not a known key (known here: dashboard)");
  if (n.IsMap() && n["dashboard"]) n = n["dashboard"];
  DashboardParams p;
  if (!n.IsMap()) {
    if (n.IsNull()) return p;
    throw ConfigError(src + ": 'dashboard' is not a mapping");
  }
  for (const auto& kv : n) {
    if (kv.first.IsSequence() || kv.first.IsMap())
      throw ConfigError(src + ": 'dashboard' has a list or a mapping as a key, not a name");
    const std::string k = kv.first.as<std::string>();
    if (k == "view") {
      if (kv.second.IsSequence() || kv.second.IsMap())
        throw ConfigError(src + ": 'dashboard.view' is not one of auto, front, rear, both");
      p.view = parseView(kv.second.as<std::string>(), src + ": 'dashboard.view'");
      continue;
    }
    double v;
    try {
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(src + ": 'dashboard." + k + "' is not a number");
    }
    if (k == "rate")
      p.rate = v;
    else if (k == "width" || k == "height") {
      if (v != std::floor(v)) throw ConfigError(src + ": 'dashboard." + k + "' is not an integer");
      (k == "width" ? p.width : p.height) =
          static_cast<int>(std::max(-1e6, std::min(1e6, v)));  // range checked by validate
    } else if (k == "camera_timeout")
      p.camera_timeout = v;
    else if (k == "state_timeout")
      p.state_timeout = v;
    else if (k == "hitch_warn_margin_deg")
      p.hitch_warn_margin = v * kDeg;
    else if (k == "hitch_danger_margin_deg")
      p.hitch_danger_margin = v * kDeg;
    else if (k == "wheel_warn_fraction")
      p.wheel_warn_fraction = v;
    else if (k == "wheel_danger_fraction")
      p.wheel_danger_fraction = v;
    else if (k == "path_length")
      p.path_length = v;
    else if (k == "path_step")
      p.path_step = v;
    else if (k == "path_width")
      p.path_width = v;
    else
      throw ConfigError(src + ": 'dashboard." + k +
                        "' is not a known key (rate, width, height, view, camera_timeout, "
                        "state_timeout, hitch_warn_margin_deg, hitch_danger_margin_deg, "
                        "wheel_warn_fraction, wheel_danger_fraction, path_length, path_step, "
                        "path_width)");
  }
  validate(p, src);
  return p;
}

DashboardParams loadDashboardParams(const std::string& path) {
  return parseDashboardParams(detail::readFile(path, "dashboard parameter"), path);
}

Level hitchLevel(double margin, const DashboardParams& p) {
  if (!std::isfinite(margin) || margin < p.hitch_danger_margin) return Level::kDanger;
  if (margin < p.hitch_warn_margin) return Level::kWarn;
  return Level::kOk;
}

Level wheelLevel(double angle, double limit, const DashboardParams& p) {
  if (!std::isfinite(angle) || !std::isfinite(limit) || limit <= 0) return Level::kDanger;
  const double f = std::abs(angle) / limit;
  if (f >= p.wheel_danger_fraction) return Level::kDanger;
  if (f >= p.wheel_warn_fraction) return Level::kWarn;
  return Level::kOk;
}

cv::Scalar colourOf(Level l) {
  switch (l) {
    case Level::kOk:
      return cv::Scalar(60, 200, 60);
    case Level::kWarn:
      return cv::Scalar(0, 190, 255);
    case Level::kDanger:
      return cv::Scalar(40, 40, 240);
  }
  return cv::Scalar(255, 0, 255);
}

cv::Scalar pathColour() { return cv::Scalar(255, 230, 0); }

std::vector<Eigen::Vector2d> predictedPath(double g_s, int direction, double length, double step) {
  std::vector<Eigen::Vector2d> pts;
  if (!std::isfinite(g_s) || !std::isfinite(length) || !std::isfinite(step) || length <= 0 ||
      step <= 0)
    return pts;
  const int n = static_cast<int>(std::ceil(length / step - 1e-9));
  pts.reserve(n + 1);
  const double sign = direction < 0 ? -1.0 : 1.0;  // reverse: the driver's frame is turned by pi
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(length, i * step);
    double x, y;  // in the driver's frame: x ahead of the driver, y to the driver's left
    if (std::abs(g_s * s) < 1e-9) {
      x = s;
      y = 0.5 * g_s * s * s;
    } else {
      x = std::sin(g_s * s) / g_s;
      y = (1.0 - std::cos(g_s * s)) / g_s;
    }
    pts.emplace_back(sign * x, sign * y);
  }
  return pts;
}

DashboardComposer::DashboardComposer(const DashboardParams& params) : params_(params) {
  validate(params_);
  canvas_.create(params_.height, params_.width, CV_8UC3);
}

int DashboardComposer::camerasFor(int direction) const {
  switch (params_.view) {
    case View::kFront:
      return 1;
    case View::kRear:
      return 2;
    case View::kBoth:
      return 3;
    case View::kAuto:
      break;
  }
  return direction < 0 ? 2 : 1;
}

int DashboardComposer::stripTop() const {
  return params_.height - std::max(60, static_cast<int>(std::lround(0.22 * params_.height)));
}

const cv::Mat& DashboardComposer::compose(const DashboardInput& in) {
  stats_ = ComposeStats{};
  canvas_.setTo(kBackground);
  const int cams = camerasFor(in.state.valid ? in.state.direction : 0);
  const cv::Rect area(0, 0, params_.width, stripTop());
  if (cams == 3) {
    const int half = area.width / 2;
    drawPanel(in.front, in.state, cv::Rect(0, 0, half - 1, area.height));
    drawPanel(in.rear, in.state, cv::Rect(half + 1, 0, area.width - half - 1, area.height));
  } else {
    drawPanel(cams == 2 ? in.rear : in.front, in.state, area);
  }
  drawHeader(in.state);
  drawStrip(in.state);
  return canvas_;
}

void DashboardComposer::drawPanel(const CameraView& cam, const StateView& s, const cv::Rect& rect) {
  ++stats_.panels;
  const double fs = params_.height / 540.0;  // font scale
  const bool missing = cam.image.empty() || cam.age < 0 || cam.age > params_.camera_timeout ||
                       cam.image.type() != CV_8UC3;
  if (missing) {
    ++stats_.missing;
    canvas_(rect).setTo(kNoSignal);
    stats_.panel_rects.push_back(rect);
    const std::string why =
        cam.image.empty() || cam.age < 0
            ? std::string("never received")
            : (cam.image.type() != CV_8UC3 ? std::string("not a BGR image")
                                           : fmt("last frame %.1f s ago", cam.age));
    const cv::Point c(rect.x + rect.width / 2, rect.y + rect.height / 2);
    int base = 0;
    const std::string title = cam.name + ": NO SIGNAL";
    cv::Size ts = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, 0.9 * fs, 2, &base);
    cv::putText(canvas_, title, cv::Point(c.x - ts.width / 2, c.y), cv::FONT_HERSHEY_SIMPLEX,
                0.9 * fs, colourOf(Level::kDanger), 2, cv::LINE_AA);
    ts = cv::getTextSize(why, cv::FONT_HERSHEY_SIMPLEX, 0.6 * fs, 1, &base);
    cv::putText(canvas_, why, cv::Point(c.x - ts.width / 2, c.y + static_cast<int>(32 * fs)),
                cv::FONT_HERSHEY_SIMPLEX, 0.6 * fs, kText, 1, cv::LINE_AA);
    return;
  }
  // Letterbox: keep the aspect ratio, centred in the panel.
  const double sc = std::min(static_cast<double>(rect.width) / cam.image.cols,
                             static_cast<double>(rect.height) / cam.image.rows);
  const int w = std::max(1, static_cast<int>(std::lround(cam.image.cols * sc)));
  const int h = std::max(1, static_cast<int>(std::lround(cam.image.rows * sc)));
  const cv::Rect dst_rect(rect.x + (rect.width - w) / 2, rect.y + (rect.height - h) / 2, w, h);
  stats_.panel_rects.push_back(dst_rect);
  cv::Mat dst = canvas_(dst_rect);
  if (w == cam.image.cols && h == cam.image.rows)
    cam.image.copyTo(dst);
  else
    cv::resize(cam.image, dst, dst.size(), 0, 0, cv::INTER_LINEAR);

  if (cam.on_leading_unit && cam.have_geometry && s.valid && s.direction != 0 &&
      cam.k.width == cam.image.cols && cam.k.height == cam.image.rows) {
    // Same pinhole model, scaled to the panel (pixel centres at integer coordinates).
    auriga_trailers::camera::Intrinsics k = cam.k;
    const double sx = static_cast<double>(w) / cam.image.cols;
    const double sy = static_cast<double>(h) / cam.image.rows;
    k.width = w;
    k.height = h;
    k.fx *= sx;
    k.fy *= sy;
    k.cx = (k.cx + 0.5) * sx - 0.5;
    k.cy = (k.cy + 0.5) * sy - 0.5;
    path_ = predictedPath(s.g_s, s.direction, params_.path_length, params_.path_step);
    const cv::Scalar c = pathColour();
    const auriga_trailers::camera::Rgb rgb{static_cast<std::uint8_t>(c[2]),
                                           static_cast<std::uint8_t>(c[1]),
                                           static_cast<std::uint8_t>(c[0])};
    try {
      stats_.path_pieces = auriga_trailers::camera::drawGroundPolyline(
          dst, k, cam.optical_in_unit, path_, params_.path_width, rgb);
    } catch (const std::exception&) {
      stats_.path_pieces = 0;  // a degenerate camera pose: no path rather than a crash
    }
  }
  cv::putText(canvas_, cam.name, cv::Point(dst_rect.x + 8, dst_rect.y + dst_rect.height - 10),
              cv::FONT_HERSHEY_SIMPLEX, 0.55 * fs, kText, 1, cv::LINE_AA);
}

HitchBadge hitchBadge(const StateView& s) {
  HitchBadge b;
  if (!s.valid || s.hitch_source.empty()) return b;
  if (s.hitch_source == "draw_wire") {
    b.text = "HITCH: DRAW-WIRE";
  } else if (s.hitch_source == "camera") {
    b.text = "HITCH: CAMERA";
    b.level = Level::kWarn;
  } else {
    std::string up = s.hitch_source;
    for (char& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    b.text = "HITCH: " + up;
    b.level = Level::kDanger;
    return b;
  }
  if (s.hitch_degraded) {
    b.text += " (DEGRADED)";
    b.level = Level::kWarn;
  }
  return b;
}

void DashboardComposer::drawHeader(const StateView& s) {
  const double fs = params_.height / 540.0;
  std::string dir = "NO STATE";
  if (s.valid) {
    dir = s.direction > 0 ? "FORWARD" : (s.direction < 0 ? "REVERSE" : "NEUTRAL");
    if (!s.leading_unit.empty()) dir += "  leading: " + s.leading_unit;
    dir += s.assist ? "  [assist]" : "  [unaided]";
    if (s.age > params_.state_timeout) dir += fmt("  (state %.1f s old)", s.age);
  }
  const cv::Point org(10, static_cast<int>(30 * fs));
  int base = 0;
  const cv::Size ts = cv::getTextSize(dir, cv::FONT_HERSHEY_SIMPLEX, 0.75 * fs, 2, &base);
  cv::rectangle(canvas_, cv::Rect(org.x - 6, org.y - ts.height - 6, ts.width + 12, ts.height + 14),
                kBackground, cv::FILLED);
  cv::putText(canvas_, dir, org, cv::FONT_HERSHEY_SIMPLEX, 0.75 * fs,
              s.valid && s.age <= params_.state_timeout ? kText : colourOf(Level::kWarn), 2,
              cv::LINE_AA);
  const HitchBadge hb = hitchBadge(s);
  stats_.hitch_badge = hb.text;
  stats_.hitch_badge_rect = cv::Rect();
  if (!hb.text.empty()) {
    const cv::Size hs = cv::getTextSize(hb.text, cv::FONT_HERSHEY_SIMPLEX, 0.6 * fs, 2, &base);
    const cv::Rect r(std::max(0, params_.width - hs.width - 22), org.y - hs.height - 6,
                     std::min(params_.width, hs.width + 12), hs.height + 14);
    stats_.hitch_badge_rect = r;
    cv::rectangle(canvas_, r, colourOf(hb.level), cv::FILLED);
    cv::putText(canvas_, hb.text, cv::Point(r.x + 6, org.y), cv::FONT_HERSHEY_SIMPLEX, 0.6 * fs,
                hb.level == Level::kWarn ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255), 2,
                cv::LINE_AA);
  }
  if (s.valid && s.stopped) {
    stats_.stop_banner = true;
    std::string text = std::string("STOP: ") +
                       toString(static_cast<StopReason>(static_cast<std::uint8_t>(s.stop_reason)));
    if (!s.stop_detail.empty()) text += " (" + s.stop_detail + ")";
    const cv::Size bs = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.8 * fs, 2, &base);
    const int y = static_cast<int>(70 * fs);
    const cv::Rect banner(0, y - bs.height - 10, params_.width, bs.height + 20);
    cv::rectangle(canvas_, banner, colourOf(Level::kDanger), cv::FILLED);
    cv::putText(canvas_, text, cv::Point(std::max(4, (params_.width - bs.width) / 2), y),
                cv::FONT_HERSHEY_SIMPLEX, 0.8 * fs, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
}

namespace {
/// Centred bar: value in [-bound, bound], positive drawn to the left (the driver's left).
void centredBar(cv::Mat& img, const cv::Rect& r, double value, double bound, cv::Scalar colour) {
  cv::rectangle(img, r, kDim, 1);
  const int cx = r.x + r.width / 2;
  cv::line(img, cv::Point(cx, r.y), cv::Point(cx, r.y + r.height - 1), kDim, 1);
  if (!std::isfinite(value) || !std::isfinite(bound) || bound <= 0) return;
  const double f = std::max(-1.0, std::min(1.0, value / bound));  // drawing only: the number is
  const int px = static_cast<int>(std::lround(-f * (r.width / 2 - 1)));  // printed unclamped
  const int x0 = std::min(cx, cx + px), x1 = std::max(cx, cx + px);
  cv::rectangle(img, cv::Rect(x0, r.y + 1, std::max(1, x1 - x0), r.height - 2), colour, cv::FILLED);
}
/// Filling bar: value in [0, bound].
void fillBar(cv::Mat& img, const cv::Rect& r, double value, double bound, cv::Scalar colour) {
  cv::rectangle(img, r, kDim, 1);
  if (!std::isfinite(value) || !std::isfinite(bound) || bound <= 0) return;
  const double f = std::max(0.0, std::min(1.0, value / bound));
  const int w = static_cast<int>(std::lround(f * (r.width - 2)));
  if (w > 0) cv::rectangle(img, cv::Rect(r.x + 1, r.y + 1, w, r.height - 2), colour, cv::FILLED);
}
}  // namespace

void DashboardComposer::drawStrip(const StateView& s) {
  const double fs = params_.height / 540.0;
  const int top = stripTop();
  const int H = params_.height - top, W = params_.width;
  canvas_(cv::Rect(0, top, W, H)).setTo(kBackground);
  const int cols = 2 + static_cast<int>(std::max<std::size_t>(1, s.hitch_angles.size()));
  const int cw = W / cols;
  const int bar_h = std::max(8, H / 4);
  const int label_y = top + static_cast<int>(0.33 * H);
  const int bar_y = top + static_cast<int>(0.45 * H);
  const int sub_y = bar_y + bar_h + static_cast<int>(0.28 * H);
  auto label = [&](int col, const std::string& t, int y, cv::Scalar c) {
    cv::putText(canvas_, t, cv::Point(col * cw + 8, y), cv::FONT_HERSHEY_SIMPLEX, 0.5 * fs, c, 1,
                cv::LINE_AA);
  };
  auto bar = [&](int col) { return cv::Rect(col * cw + 8, bar_y, cw - 16, bar_h); };
  if (!s.valid) {
    label(0, "no ADAS state", label_y, colourOf(Level::kWarn));
    stats_.wheel = Level::kDanger;
    return;
  }
  // Wheel against its bound.
  stats_.wheel = wheelLevel(s.wheel_angle, s.wheel_limit, params_);
  label(0, fmt("wheel %.1f / %.0f deg", s.wheel_angle / kDeg, s.wheel_limit / kDeg), label_y,
        kText);
  centredBar(canvas_, bar(0), s.wheel_angle, s.wheel_limit, colourOf(stats_.wheel));
  if (s.wheel_at_limit) {
    // Held at (or leant past) the bound: the set-point stays at g_m, which the driver must see.
    stats_.wheel_at_bound = true;
    const cv::Rect b = bar(0);
    const int side = s.wheel_angle > 0 ? b.x : b.x + b.width - 4;  // + = left, drawn to the left
    cv::rectangle(canvas_, cv::Rect(side, b.y - 4, 4, b.height + 8), colourOf(Level::kDanger),
                  cv::FILLED);
    const std::string text = "AT BOUND: g_s held at g_m";
    int base = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.45 * fs, 1, &base);
    const int h = ts.height + 8;
    stats_.wheel_badge = cv::Rect(b.x, std::max(top + 1, label_y - ts.height - h - 4),
                                  std::min(b.width, ts.width + 10), h);
    cv::rectangle(canvas_, stats_.wheel_badge, colourOf(Level::kDanger), cv::FILLED);
    cv::putText(canvas_, text,
                cv::Point(stats_.wheel_badge.x + 5, stats_.wheel_badge.y + ts.height + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.45 * fs, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  label(0, fmt("pedal %.2f  v_s %.2f m/s", s.pedal, s.v_s), sub_y, kDim);
  // Curvature set-point against the limit in force.
  const Level gl = std::isfinite(s.g_s) && std::isfinite(s.g_m) && s.g_m > 0
                       ? wheelLevel(s.g_s, s.g_m, params_)
                       : Level::kDanger;
  label(1, fmt("g_s %.3f / g_m %.3f 1/m", s.g_s, s.g_m), label_y, kText);
  centredBar(canvas_, bar(1), s.g_s, s.g_m, colourOf(gl));
  if (s.envelope_active && std::isfinite(s.g_m) && s.g_m > 0) {
    // The envelope, not the driver, sets the curvature: its admissible interval as ticks on the
    // gauge (+ = left), and a badge with what the wheel asks.
    const cv::Rect b = bar(1);
    const cv::Scalar colour = colourOf(s.envelope_safe ? Level::kWarn : Level::kDanger);
    for (double g : {s.g_lower, s.g_upper}) {
      if (!std::isfinite(g)) continue;
      const double f = std::max(-1.0, std::min(1.0, g / s.g_m));
      const int x = b.x + b.width / 2 + static_cast<int>(std::lround(-f * (b.width / 2 - 1)));
      cv::rectangle(canvas_, cv::Rect(x - 1, b.y - 4, 3, b.height + 8), colour, cv::FILLED);
    }
    const std::string text = s.envelope_safe ? fmt("ENVELOPE: wheel asks %.3f", s.g_request)
                                             : std::string("ENVELOPE: recovering, slow");
    int base = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.45 * fs, 1, &base);
    const int h = ts.height + 8;
    stats_.envelope_badge = true;
    stats_.curvature_badge = cv::Rect(b.x, std::max(top + 1, label_y - ts.height - h - 4),
                                      std::min(b.width, ts.width + 10), h);
    cv::rectangle(canvas_, stats_.curvature_badge, colour, cv::FILLED);
    cv::putText(canvas_, text,
                cv::Point(stats_.curvature_badge.x + 5, stats_.curvature_badge.y + ts.height + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.45 * fs, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  label(1,
        std::isfinite(s.g_s) && std::abs(s.g_s) > 1e-6 ? fmt("radius %.2f m", 1.0 / s.g_s)
                                                       : std::string("straight"),
        sub_y, kDim);
  // Every hitch against its limit.
  for (std::size_t i = 0; i < s.hitch_angles.size(); ++i) {
    const double beta = s.hitch_angles[i];
    const double lim = i < s.hitch_limits.size() ? s.hitch_limits[i] : NAN;
    const double margin = i < s.hitch_margins.size() ? s.hitch_margins[i] : lim - std::abs(beta);
    const Level l = hitchLevel(margin, params_);
    stats_.hitches.push_back(l);
    const int col = 2 + static_cast<int>(i);
    label(col, "hitch " + std::to_string(i + 1) + fmt(": %.1f / %.0f deg", beta / kDeg, lim / kDeg),
          label_y, kText);
    fillBar(canvas_, bar(col), std::abs(beta), lim, colourOf(l));
    label(col, fmt("margin %.1f deg", margin / kDeg) + " (" + toString(l) + ")", sub_y,
          colourOf(l));
  }
  if (s.hitch_angles.empty()) label(2, "no hitch angles", label_y, kDim);
}

}  // namespace dashboard
}  // namespace adas_haptics
