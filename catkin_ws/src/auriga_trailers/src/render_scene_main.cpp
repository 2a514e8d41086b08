// render_scene: renders the example lane (exampleLaneScene) with a vehicle from a vehicle YAML
// reversing along the lane (5 m in, the last trailer leading), as seen by the overhead rear camera
// on the last trailer, the front camera on the tractor and an overview camera. No ROS needed.
//
//   render_scene [options] REAR.png [FRONT.png [OVERVIEW.png]]
//     --vehicle FILE   vehicle YAML (default config/vehicles/auriga_off_on.yaml)
//     --pan DEG --tilt DEG --zoom Z   PTZ state of the rear camera (default 0, 0, 1)
//     --hitch DEG,DEG,...             hitch angles beta_1..beta_N (default 6,-10)
//     --spacing M                     cone spacing along the lane (default 3)
//     --overlay                       draw the lane's centre line over the rear image, as a
//                                     dashboard would draw a predicted path (drawGroundPolyline)
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/vehicle_config.h"

namespace cam = auriga_trailers::camera;
using auriga_trailers::Pose2D;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

int usage(const std::string& why) {
  std::cerr << "render_scene: " << why << "\n"
            << "usage: render_scene [--vehicle FILE.yaml] [--pan DEG] [--tilt DEG] [--zoom Z]\n"
            << "                    [--hitch DEG,DEG,...] [--spacing M] [--overlay] REAR.png "
               "[FRONT.png [OVERVIEW.png]]\n";
  return 2;
}

double number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(flag + " '" + text + "' is not a finite number");
  return v;
}

bool save(const std::string& path, const cv::Mat& image) {
  try {
    if (cv::imwrite(path, image)) return true;
  } catch (const cv::Exception& e) {
    std::cerr << "render_scene: " << e.what() << "\n";
  }
  std::cerr << "render_scene: cannot write '" << path << "' (is the directory there and does "
            << "the name end in .png?)\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string vehicle_file = std::string(CONFIG_DIR) + "/vehicles/auriga_off_on.yaml";
  cam::PtzState ptz;
  std::vector<double> hitch_deg{6.0, -10.0};
  double spacing = 3.0;
  bool overlay = false;
  std::vector<std::string> outputs;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--vehicle") {
        vehicle_file = value();
      } else if (a == "--pan") {
        ptz.pan = number(a, value()) * kDeg;
      } else if (a == "--tilt") {
        ptz.tilt = number(a, value()) * kDeg;
      } else if (a == "--zoom") {
        ptz.zoom = number(a, value());
      } else if (a == "--spacing") {
        spacing = number(a, value());
      } else if (a == "--overlay") {
        overlay = true;
      } else if (a == "--hitch") {
        hitch_deg.clear();
        std::stringstream ss(value());
        std::string item;
        while (std::getline(ss, item, ',')) hitch_deg.push_back(number("--hitch", item));
      } else if (a == "-h" || a == "--help") {
        usage("renders the example lane to PNG files");
        return 0;
      } else if (!a.empty() && a[0] == '-') {
        return usage("unknown option " + a);
      } else {
        outputs.push_back(a);
      }
    }
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  if (outputs.empty() || outputs.size() > 3) return usage("give 1 to 3 output PNG files");

  try {
    const auriga_trailers::VehicleConfig vehicle = auriga_trailers::loadVehicleConfig(vehicle_file);
    const std::size_t n = vehicle.numTrailers();
    if (hitch_deg.size() != n) {
      return usage("--hitch has " + std::to_string(hitch_deg.size()) + " angles, the vehicle " +
                   vehicle.name + " has " + std::to_string(n) + " hitches");
    }
    std::vector<double> beta;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(hitch_deg[i] * kDeg) > vehicle.trailers[i].hitch_limit) {
        return usage("--hitch: beta_" + std::to_string(i + 1) + " = " +
                     std::to_string(hitch_deg[i]) + " deg exceeds the hitch limit " +
                     std::to_string(vehicle.trailers[i].hitch_limit / kDeg) + " deg");
      }
      beta.push_back(hitch_deg[i] * kDeg);
    }

    const cam::Scene scene = cam::exampleLaneScene(spacing);
    cam::validateScene(scene);

    // Reversing along the lane (the paper's reverse runs): the tractor 5 m into the lane facing
    // its start (heading pi), the trailers behind it, the last one leading towards the first turn.
    const auriga_trailers::TrailerChain chain(vehicle);
    std::vector<Pose2D> units(n + 1);
    chain.poses({5.0, 0.0, 3.14159265358979323846}, beta.data(), units.data());
    const std::vector<cam::Box> bodies = cam::vehicleBoxes(vehicle, units);

    // Rear camera: wide (75 deg) on a 1.5 m mast at the front of the last trailer's box, looking
    // back and 28 deg down, so that the rear of the trailer is in view (the paper's overhead
    // mounting) and the lane is seen up to about 45 m.
    cam::CameraParams rear;
    rear.hfov = 75.0 * kDeg;
    rear.mount = {vehicle.trailers.back().body.front - 0.05, 0.0, 1.5, 3.14159265358979323846,
                  28.0 * kDeg};
    cam::validatePtz(ptz, rear.ptz_limits);
    rear.ptz_initial = ptz;
    // Front camera: on the tractor's front top, slightly down.
    cam::CameraParams front;
    front.mount = {vehicle.tractor.body.front - 0.1, 0.0, vehicle.tractor.body.height + 0.1, 0.0,
                   8.0 * kDeg};
    // Overview: a wide camera high above the start, looking over the whole course.
    cam::CameraParams overview;
    overview.hfov = 75.0 * kDeg;
    overview.far_clip = 300.0;
    overview.mount = {0.0, 0.0, 22.0, 0.0, 38.0 * kDeg};
    const Pose2D overview_pose{-14.0, -16.0, std::atan2(28.0, 36.0)};

    struct Job {
      cam::CameraParams params;
      Pose2D pose;
      cam::PtzState ptz;
    };
    const Job jobs[3] = {
        {rear, units[n], ptz}, {front, units[0], {}}, {overview, overview_pose, {}}};
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      cam::CameraRenderer renderer(jobs[j].params);
      cv::Mat image;
      const auto t0 = std::chrono::steady_clock::now();
      renderer.render(scene, bodies, jobs[j].pose, jobs[j].ptz, image);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const cam::Intrinsics k = cam::intrinsicsFor(jobs[j].params, jobs[j].ptz.zoom);
      if (overlay && j == 0) {
        cam::drawGroundPolyline(
            image, k, cam::opticalInWorld(jobs[j].pose, jobs[j].params.mount, jobs[j].ptz),
            cam::exampleLaneCentreLine(), 0.08, {250, 220, 40});
      }
      if (!save(outputs[j], image)) return 1;
      const auto& st = renderer.lastStats();
      std::cout << outputs[j] << ": " << image.cols << "x" << image.rows << ", fx " << k.fx
                << " px, hfov " << k.hfov() / kDeg << " deg, " << st.polygons_drawn << " polygons, "
                << st.faces_culled << " back faces, " << st.objects_outside
                << " objects outside the view, first frame " << ms << " ms\n";
    }
  } catch (const auriga_trailers::ConfigError& e) {
    std::cerr << "render_scene: " << e.what() << "\n";
    return 1;
  } catch (const cam::CameraError& e) {
    std::cerr << "render_scene: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
