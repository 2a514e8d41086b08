// Cost of one composed dashboard frame (camera image scaled into the panel, gauges, texts,
// predicted path through the camera model), at the shipped size and at 640x480.
#include <auriga_trailers/camera_renderer.h>
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "adas_haptics/dashboard.h"

namespace db = adas_haptics::dashboard;
namespace cam = auriga_trailers::camera;

namespace {
constexpr double kDeg = M_PI / 180.0;

db::DashboardInput input() {
  db::DashboardInput in;
  auto& s = in.state;
  s.valid = true;
  s.direction = -1;
  s.leading_unit = "sprayer";
  s.g_m = 0.4;
  s.g_s = 0.2;
  s.v_s = 0.25;
  s.wheel_angle = 30 * kDeg;
  s.wheel_limit = 60 * kDeg;
  s.hitch_angles = {10 * kDeg, -40 * kDeg};
  s.hitch_limits = {50 * kDeg, 50 * kDeg};
  s.hitch_margins = {40 * kDeg, 10 * kDeg};
  cam::CameraParams cp;
  cp.mount.x = 0.3;
  cp.mount.z = 2.4;
  cp.mount.yaw = M_PI;
  cp.ptz_initial.tilt = 40 * kDeg;
  cp.hfov = 70 * kDeg;
  cv::Mat img(cp.height, cp.width, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));  // a busy image, like a camera's
  for (auto* c : {&in.front, &in.rear}) {
    c->image = img;
    c->age = 0.05;
    c->have_geometry = true;
    c->k = cam::intrinsicsFor(cp, 1.0);
    c->optical_in_unit = cam::opticalInUnit(cp.mount, cp.ptz_initial);
  }
  in.rear.on_leading_unit = true;
  return in;
}

void run(benchmark::State& st, db::DashboardParams p, bool stopped) {
  db::DashboardComposer c(p);
  db::DashboardInput in = input();
  in.state.stopped = stopped;
  in.state.stop_reason = 5;
  in.state.stop_detail = "hitch_2 at its limit";
  for (auto _ : st) benchmark::DoNotOptimize(c.compose(in).data);
  st.counters["path_pieces"] = c.lastStats().path_pieces;
}

void BM_Compose960x540Rear(benchmark::State& st) { run(st, db::DashboardParams{}, false); }
void BM_Compose960x540RearStopped(benchmark::State& st) { run(st, db::DashboardParams{}, true); }
void BM_Compose960x540Both(benchmark::State& st) {
  db::DashboardParams p;
  p.view = db::View::kBoth;
  run(st, p, false);
}
void BM_Compose640x480Rear(benchmark::State& st) {
  db::DashboardParams p;
  p.width = 640;
  p.height = 480;
  run(st, p, false);
}
void BM_Compose1920x1080Rear(benchmark::State& st) {
  db::DashboardParams p;
  p.width = 1920;
  p.height = 1080;
  run(st, p, false);
}
}  // namespace

BENCHMARK(BM_Compose960x540Rear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compose960x540RearStopped)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compose960x540Both)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compose640x480Rear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Compose1920x1080Rear)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
