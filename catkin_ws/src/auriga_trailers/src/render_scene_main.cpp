// render_scene: renders a world file (config/worlds/*.yaml) with a vehicle from a vehicle YAML at
// the world's start, as the simulator's cameras see it (the rear PTZ camera on the last trailer,
// the front camera on the tractor), and an overview camera above the world. No ROS needed.
//
//   render_scene --world FILE --vehicle FILE [options] REAR.png [FRONT.png [OVERVIEW.png]]
//     --world FILE     world YAML (the shipped ones: $(rospack find auriga_bringup)/config/worlds)
//     --vehicle FILE   vehicle YAML (config/vehicles)
//     --sim FILE       simulator parameters for the cameras' mounts (config/sim); default: the
//                      simulator's default mounts for the vehicle
//     --start world|lane_end   where the tractor stands (default world: the file's start)
//     --pan DEG --tilt DEG --zoom Z   PTZ state of the rear camera (default: its initial state)
//     --hitch DEG,DEG,...             hitch angles beta_1..beta_N (default 0 each)
//     --overlay                       draw the first lane's centre line over the rear image, as a
//                                     dashboard draws a predicted path (drawGroundPolyline)
#include <auriga_common/units.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/kinematics.h"
#include "auriga_trailers/sim/camera_bridge.h"
#include "auriga_trailers/sim/sim_params.h"
#include "auriga_trailers/sim/world.h"
#include "auriga_trailers/vehicle_config.h"

namespace at = auriga_trailers;
namespace cam = auriga_trailers::camera;
using auriga_common::kDeg;
using auriga_trailers::Pose2D;

namespace {

int usage(const std::string& why) {
  std::cerr << "render_scene: " << why << "\n"
            << "usage: render_scene --world FILE.yaml --vehicle FILE.yaml [--sim FILE.yaml]\n"
            << "                    [--start world|lane_end] [--pan DEG] [--tilt DEG] [--zoom Z]\n"
            << "                    [--hitch DEG,DEG,...] [--overlay] REAR.png [FRONT.png "
               "[OVERVIEW.png]]\n"
            << "e.g.  C=$(rospack find auriga_bringup)/config; rosrun auriga_trailers "
               "render_scene \\\n"
            << "        --world $C/worlds/lane.yaml --vehicle $C/vehicles/auriga_off_on.yaml "
               "rear.png\n";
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

/// A wide camera high above the world's south-west corner, looking over all of it.
cam::CameraParams overviewCamera(const at::sim::World& w, Pose2D& pose) {
  double x0 = w.start.x, y0 = w.start.y, x1 = x0, y1 = y0;
  auto extend = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const auto& c : w.cones) extend(c.p.x, c.p.y);
  for (const auto& wl : w.walls) extend(wl.a.x, wl.a.y), extend(wl.b.x, wl.b.y);
  for (const auto& t : w.trees) extend(t.p.x, t.p.y);
  cam::CameraParams p;
  p.hfov = 75.0 * kDeg;
  p.far_clip = 300.0;
  p.mount = {0.0, 0.0, 22.0, 0.0, 38.0 * kDeg};
  pose = {x0 - 2.0, y0 - 10.0, std::atan2(y1 - y0 + 10.0, x1 - x0 + 2.0)};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_file, vehicle_file, sim_file, start = "world";
  std::optional<double> pan, tilt, zoom;
  std::vector<double> hitch_deg;
  bool overlay = false;
  std::vector<std::string> outputs;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--world") {
        world_file = value();
      } else if (a == "--vehicle") {
        vehicle_file = value();
      } else if (a == "--sim") {
        sim_file = value();
      } else if (a == "--start") {
        start = value();
      } else if (a == "--pan") {
        pan = number(a, value()) * kDeg;
      } else if (a == "--tilt") {
        tilt = number(a, value()) * kDeg;
      } else if (a == "--zoom") {
        zoom = number(a, value());
      } else if (a == "--overlay") {
        overlay = true;
      } else if (a == "--hitch") {
        std::stringstream ss(value());
        std::string item;
        while (std::getline(ss, item, ',')) hitch_deg.push_back(number("--hitch", item));
      } else if (a == "-h" || a == "--help") {
        usage("renders a world file to PNG files");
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
  if (world_file.empty() || vehicle_file.empty())
    return usage("--world and --vehicle are required");
  if (outputs.empty() || outputs.size() > 3) return usage("give 1 to 3 output PNG files");

  try {
    const at::VehicleConfig vehicle = at::loadVehicleConfig(vehicle_file);
    at::sim::World world = at::sim::loadWorld(world_file);
    world.start = at::sim::namedStart(world, vehicle, start);
    at::sim::SimParams params;
    if (sim_file.empty())
      at::sim::defaultCameraMounts(vehicle, params);
    else
      params = at::sim::loadSimParams(sim_file, vehicle);
    const std::size_t n = vehicle.numTrailers();
    if (hitch_deg.empty()) hitch_deg.assign(n, 0.0);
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

    const cam::Scene scene = at::sim::sceneFromWorld(world);
    const at::TrailerChain chain(vehicle);
    std::vector<Pose2D> units(n + 1);
    chain.poses(world.start, beta.data(), units.data());
    const std::vector<cam::Box> bodies = cam::vehicleBoxes(vehicle, units);

    const cam::CameraParams rear = at::sim::rendererParams(params.rear_camera);
    cam::PtzState rear_ptz = rear.ptz_initial;
    if (pan) rear_ptz.pan = *pan;
    if (tilt) rear_ptz.tilt = *tilt;
    if (zoom) rear_ptz.zoom = *zoom;
    cam::validatePtz(rear_ptz, rear.ptz_limits);
    const cam::CameraParams front = at::sim::rendererParams(params.front_camera);
    Pose2D overview_pose;
    const cam::CameraParams overview = overviewCamera(world, overview_pose);

    struct Job {
      cam::CameraParams params;
      Pose2D pose;
      cam::PtzState ptz;
    };
    const Job jobs[3] = {{rear, units[n], rear_ptz},
                         {front, units[0], front.ptz_initial},
                         {overview, overview_pose, {}}};
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      cam::CameraRenderer renderer(jobs[j].params);
      cv::Mat image;
      const auto t0 = std::chrono::steady_clock::now();
      renderer.render(scene, bodies, jobs[j].pose, jobs[j].ptz, image);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const cam::Intrinsics k = cam::intrinsicsFor(jobs[j].params, jobs[j].ptz.zoom);
      if (overlay && j == 0 && !world.lanes.empty()) {
        std::vector<Eigen::Vector2d> line;
        for (const auto& q : world.lanes[0].centre_line) line.emplace_back(q.x, q.y);
        cam::drawGroundPolyline(
            image, k, cam::opticalInWorld(jobs[j].pose, jobs[j].params.mount, jobs[j].ptz), line,
            0.08, {250, 220, 40});
      }
      if (!save(outputs[j], image)) return 1;
      const auto& st = renderer.lastStats();
      std::cout << outputs[j] << ": " << image.cols << "x" << image.rows << ", fx " << k.fx
                << " px, hfov " << k.hfov() / kDeg << " deg, " << st.polygons_drawn << " polygons, "
                << st.faces_culled << " back faces, " << st.objects_outside
                << " objects outside the view, first frame " << ms << " ms\n";
    }
  } catch (const at::ConfigError& e) {
    std::cerr << "render_scene: " << e.what() << "\n";
    return 1;
  } catch (const cam::CameraError& e) {
    std::cerr << "render_scene: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
