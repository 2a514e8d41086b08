// Nodelet auriga_trailers/Simulator: runs sim::Simulation in its own thread at a fixed step, drives
// /clock, and publishes what a real Auriga-alpha's computer would see (docs/architecture.md).
// Only wiring here: parameters are read by sim_ros/simulator_params.h, the lockstep is
// sim/lockstep.h, pacing sim/pacing.h, the cameras sim/camera_rig.h, messages
// sim_ros/conversions.h, health sim_ros/simulator_diagnostics.h.
//
// Private parameters:
//   ~vehicle_file (string, required)  vehicle YAML (config/vehicles/*.yaml) the ADAS believes
//   ~plant_vehicle_file (string, optional) the true train's YAML (default: ~vehicle_file), with
//                 the sim file's plant.perturbation on top; as many trailers as ~vehicle_file
//   ~world_file   (string, required)  world YAML (config/worlds/*.yaml)
//   ~sim_file     (string, required)  simulator parameters (config/sim/*.yaml)
//   ~real_time_factor (double, optional) overrides simulation.real_time_factor (0 = fastest)
//   ~seed         (int, optional)     overrides simulation.seed
//   ~duration     (double, optional)  overrides simulation.duration [s] (0 = forever)
//   ~start        (string, optional)  "world" (the world file's start, default) or "lane_end"
//                 (sim::laneEndStart: to drive the lane back forwards); it becomes `map`
//   ~cmd_sync     (double, optional)  [s] lockstep with the controller: simulated time does not run
//                 more than this ahead of the last /cmd_vel received (0 = off, the default), so a
//                 controller slowed by a loaded machine is waited for instead of seeing stale data
//   ~sync_topics  (string list, optional) more topics of the control loop that the lockstep waits
//                 for in the same way, by arrival (any type; e.g. wheel/controls and
//                 wheel/driver_input, so that a starved wheel or driver is not a stale-wheel stop)
//   ~sync_outputs (string list, optional) outputs of consumers that lag the sensors by design (e.g.
//                 laser_odom/odom, which waits for the odometry after each scan), waited for the
//                 same way within ~sync_outputs_window [s] (default 0.3), so that they do not fall
//                 behind a faster-than-real-time run on a loaded machine
//   ~start_timeout (double, optional) [s of wall time] with the lockstep on, the first step waits
//                 up to this long (default 60) until /cmd_vel and every topic above has a
//                 publisher, so that a run does not start before the nodes of its loop are loaded
//   ~cmd_sync_timeout (double, optional) [s of wall time] longest wait (default 0.5); past it the
//                 simulation goes on without waiting for that topic until it arrives again, so a
//                 real loss of commands is simulated as such
//   ~wait_for_subscribers (string list, optional) topics of the simulator (e.g. /scan,
//                 /front_camera/image_raw): the first step waits until one node (a recorder that
//                 must not miss the start) subscribes to all of them; at `duration` a standalone
//                 simulator then gives it 1 s of wall time to receive the last messages before it
//                 exits
//   ~stats_file   (string, optional)  when the simulator stops, the number of messages published
//                 per topic is written there as YAML {topic: count} (and logged in any case)
//   ~diagnostic_period (double, optional) [s] of /diagnostics (diagnostic_updater, default 1)
// Subscribes: /cmd_vel (geometry_msgs/Twist: tractor v [m/s], yaw rate [rad/s]; stale after
//   simulation.cmd_timeout of simulated time), /front_camera/ptz_cmd and /rear_camera/ptz_cmd
//   (geometry_msgs/Vector3: x = pan [rad], y = tilt [rad, down positive], z = zoom factor), the
//   lockstep's other topics (any type).
// Publishes: /clock, /odom + TF odom->base_link, /hitch_angles, /scan, /ground_truth/<unit>,
//   /ground_truth/path (tractor trail, 1 Hz), /world_markers (latched), static TF world->map, PTZ
//   joint TF, camera images + camera_info (front_camera, rear_camera, and hitch_camera_1..N:
//   /hitch_camera_k/image_raw bgr8 + camera_info at hitch_cameras.rate, frame
//   hitch_camera_k_optical from the URDF, each rendered only while subscribed), /diagnostics
//   (status "<node>: simulator", once a second of wall time).
// Threads: the simulation thread owns the Simulation and the publishers of its outputs; ROS
//   callbacks only record arrivals (SharedLockstep), the latest command (mutex_) and PTZ
//   requests (CameraRig); the diagnostics timer reads the health snapshot (SimulatorDiagnostics)
//   and the publishers' subscriber counts.
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <image_transport/image_transport.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "auriga_trailers/sim/camera_rig.h"
#include "auriga_trailers/sim/lockstep.h"
#include "auriga_trailers/sim/pacing.h"
#include "auriga_trailers/sim/simulation.h"
#include "auriga_trailers/sim_ros/conversions.h"
#include "auriga_trailers/sim_ros/publish_stats.h"
#include "auriga_trailers/sim_ros/ros_graph.h"
#include "auriga_trailers/sim_ros/simulator_diagnostics.h"
#include "auriga_trailers/sim_ros/simulator_params.h"

namespace auriga_trailers {

namespace {

std::chrono::steady_clock::time_point steadyAt(double seconds) {
  return std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(seconds)));
}

}  // namespace

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    running_ = false;
    if (lockstep_) lockstep_->stop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      params_ = sim_ros::readSimulatorRosParams(nh, pnh);
      sim_ros::SimulatorSetup setup = sim_ros::loadSimulatorSetup(params_);
      sim_ = std::make_unique<sim::Simulation>(setup.believed, setup.vehicle, setup.world,
                                               setup.params);
      cameras_ = std::make_unique<sim::CameraRig>(setup.world, setup.params);
      if (setup.params.hitch_cameras.enabled)
        hitch_cams_ = std::make_unique<sim::HitchCameras>(
            cameras_->scene(), setup.params.hitch_cameras, sim_->vehicle());
      const auto& q = setup.params.simulation;
      NODELET_INFO_STREAM("simulator: vehicle '"
                          << setup.vehicle.name << "' ("
                          << (params_.plant_vehicle_file.empty() ? params_.vehicle_file
                                                                 : params_.plant_vehicle_file)
                          << ", ADAS believes " << params_.vehicle_file << "), world '"
                          << setup.world.name << "' (" << params_.world_file << "), parameters "
                          << params_.sim_file << "; step " << q.step << " s, real-time factor "
                          << q.real_time_factor << ", seed " << q.seed
                          << "; plant perturbation: " << sim::describe(sim_->perturbation()));
    } catch (const std::exception& e) {
      NODELET_FATAL_STREAM("simulator refused to start: " << e.what());
      throw;  // the loader reports the failure; nothing was advertised
    }
    advertise(nh);
    subscribe(nh);
    checkWaitForSubscribers(pnh);
    publish(markers_pub_, sim_ros::worldMarkers(sim_->world()));
    // world -> map: the tractor's start pose (the paper's global frame starts at the robot).
    static_tf_.sendTransform(
        sim_ros::planarTransform(sim_->world().start, "world", "map", ros::Time(0)));
    stats_.add(nh.resolveName("/tf_static"));

    diagnostics_ = std::make_unique<sim_ros::SimulatorDiagnostics>(
        nh, pnh, getName(), sim_->vehicle().name,
        [this](sim_ros::SimulatorHealth& h) { countSubscribers(h); });
    running_ = true;
    thread_ = std::thread(&SimulatorNodelet::run, this);
  }

  // --- wiring ------------------------------------------------------------------------------------

  void advertise(ros::NodeHandle& nh) {
    // Sensor queues hold about 2 s at the highest rates of config/sim (laser 75 Hz, cameras 12 Hz,
    // 100 Hz streams), so that a subscriber stalled for less (a recorder on a loaded machine)
    // loses nothing.
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("clock", 10);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 100);
    hitch_pub_ = nh.advertise<sensor_msgs::JointState>("hitch_angles", 200);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 150);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("ground_truth/path", 1, true);
    tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 200);  // as tf2_ros::TransformBroadcaster
    for (std::size_t u = 0; u <= sim_->vehicle().numTrailers(); ++u)
      gt_pubs_.push_back(
          nh.advertise<nav_msgs::Odometry>("ground_truth/" + sim_ros::unitFrame(u), 200));
    image_transport::ImageTransport it(nh);
    for (int c = 0; c < sim::CameraRig::kCount; ++c)
      camera_pubs_[c] = it.advertiseCamera(sim::CameraRig::name(c) + "/image_raw", 24);
    for (std::size_t k = 1; hitch_cams_ && k <= hitch_cams_->count(); ++k)
      hitch_cam_pubs_.push_back(it.advertiseCamera(sim::HitchCameras::name(k) + "/image_raw", 30));
  }

  void subscribe(ros::NodeHandle& nh) {
    if (params_.cmd_sync > 0) {
      sim::Lockstep ls(params_.cmd_sync_timeout, params_.start_timeout);
      ls.addChannel(params_.cmd_topic, params_.cmd_sync);
      for (const auto& topic : params_.sync_topics) ls.addChannel(topic, params_.cmd_sync);
      for (const auto& topic : params_.sync_outputs)
        ls.addChannel(topic, params_.sync_outputs_window);
      std::ostringstream names;
      for (const auto& c : ls.channels()) {
        names << (sync_topics_.empty() ? "" : ", ") << c.topic << " (" << c.window << " s)";
        sync_topics_.push_back(c.topic);
      }
      NODELET_INFO("simulator: lockstep within %s; waits up to %.1f s of wall time",
                   names.str().c_str(), params_.cmd_sync_timeout);
      lockstep_ = std::make_unique<sim::SharedLockstep>(std::move(ls));
    }
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimulatorNodelet::onCmd, this,
                            ros::TransportHints().tcpNoDelay());
    for (int c = 0; c < sim::CameraRig::kCount; ++c)
      ptz_subs_[c] = nh.subscribe<geometry_msgs::Vector3>(
          sim::CameraRig::name(c) + "/ptz_cmd", 5,
          [this, c](const geometry_msgs::Vector3::ConstPtr& m) { onPtz(c, *m); });
    if (!lockstep_) return;
    sync_subs_.push_back(cmd_sub_);
    for (std::size_t i = 1; i < sync_topics_.size(); ++i)
      sync_subs_.push_back(nh.subscribe<topic_tools::ShapeShifter>(
          sync_topics_[i], 10,
          [this, i](const topic_tools::ShapeShifter::ConstPtr&) { arrived(i); },
          ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }

  /// ~wait_for_subscribers: each name must be one of the topics the simulator publishes.
  void checkWaitForSubscribers(ros::NodeHandle& pnh) {
    std::set<std::string> published;
    for (const ros::Publisher* pub :
         {&clock_pub_, &odom_pub_, &hitch_pub_, &scan_pub_, &markers_pub_, &path_pub_, &tf_pub_})
      published.insert(pub->getTopic());
    for (const auto& pub : gt_pubs_) published.insert(pub.getTopic());
    for (const auto& pub : camera_pubs_) published.insert({pub.getTopic(), pub.getInfoTopic()});
    for (const auto& pub : hitch_cam_pubs_) published.insert({pub.getTopic(), pub.getInfoTopic()});
    for (const auto& topic : params_.wait_for_subscribers) {
      if (!published.count(topic)) {
        NODELET_FATAL_STREAM("simulator refused to start: '"
                             << topic << "' in parameter '"
                             << pnh.resolveName("wait_for_subscribers")
                             << "' is not a topic the simulator publishes");
        throw ConfigError("unknown topic '" + topic + "' in ~wait_for_subscribers");
      }
      wait_for_.insert(topic);
    }
  }

  // --- callbacks ---------------------------------------------------------------------------------

  void onCmd(const geometry_msgs::Twist::ConstPtr& m) {
    const Twist2D c{m->linear.x, m->angular.z};
    if (!std::isfinite(c.v) || !std::isfinite(c.w)) {
      NODELET_WARN_THROTTLE(1.0, "simulator: non-finite /cmd_vel (%g, %g) refused", c.v, c.w);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_cmd_ = c;
      pending_stamp_ = sim_time_.load();  // the command's stamp: the simulated time it arrived
      has_cmd_ = true;
    }
    arrived(0);
  }

  /// A message of lockstep channel i (0: /cmd_vel) arrived.
  void arrived(std::size_t i) {
    if (!lockstep_) return;
    if (lockstep_->arrived(i, sim_time_.load()))
      NODELET_INFO("simulator: lockstep: %s is back, waited for again", sync_topics_[i].c_str());
  }

  void onPtz(int c, const geometry_msgs::Vector3& m) {
    try {
      cameras_->setPtz(c, {m.x, m.y, m.z});
    } catch (const std::exception& e) {
      NODELET_WARN_STREAM("simulator: PTZ command refused: " << e.what());
    }
  }

  // --- the stepping thread ---------------------------------------------------------------------

  void run() {
    const auto& p = sim_->params();
    auto keep_going = [this] { return running_ && ros::ok(); };
    setPhase("waiting for subscribers");
    sim_ros::waitForOneSubscriber(wait_for_, keep_going);
    if (lockstep_) {
      setPhase("waiting for publishers");
      sim_ros::waitForPublishers(lockstep_->snapshot(), sync_subs_, keep_going);
    }
    setPhase("running");
    sim::Pacer pacer(p.simulation.real_time_factor);
    pacer.start(sim_->time(), sim::SharedLockstep::wallNow());
    while (running_ && ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (has_cmd_) {
          sim_->setCommand(pending_cmd_, pending_stamp_);
          has_cmd_ = false;
        }
      }
      const sim::StepEvents& e = sim_->step();
      const double t = sim_->time();
      sim_time_.store(t);
      publishDue(e, ros::Time(t));
      if (p.simulation.duration > 0 && t >= p.simulation.duration) {
        stopAtDuration(t);
        break;
      }
      if (lockstep_) {
        const auto released = lockstep_->waitAt(t);
        if (!released.empty()) {
          const sim::Lockstep ls = lockstep_->snapshot();
          for (std::size_t i : released)
            NODELET_WARN(
                "simulator: lockstep: nothing on %s for %.1f s of wall time (%.3f s of simulated "
                "time): simulating on without waiting for it until it is back",
                sync_topics_[i].c_str(), params_.cmd_sync_timeout, t - ls.channels()[i].last);
        }
      }
      if (const auto until = pacer.sleepUntil(t, sim::SharedLockstep::wallNow()))
        std::this_thread::sleep_until(steadyAt(*until));
      if (health_schedule_.due(t)) updateHealth(&pacer);
    }
    if (!stopped_) reportStats();  // ROS shut down or the nodelet unloaded before `duration`
  }

  void publishDue(const sim::StepEvents& e, const ros::Time& stamp) {
    const auto& p = sim_->params();
    if (e.clock) {
      rosgraph_msgs::Clock c;
      c.clock = stamp;
      publish(clock_pub_, c);
    }
    if (e.odom) {
      publish(odom_pub_, sim_ros::toOdometry(sim_->odometry(), p.odometry, stamp));
      publishTf({sim_ros::odomTransform(sim_->odometry(), stamp)});
      publishPtzTf(stamp);
    }
    if (e.hitch) publish(hitch_pub_, sim_ros::toHitchAngles(sim_->hitchAngles(), stamp));
    if (e.scan)
      publish(scan_pub_, sim_ros::toScan(sim_->scan(), sim_->laser().fan(), p.laser, stamp));
    if (e.ground_truth) {
      const auto& poses = sim_->plant().poses();
      const auto& twists = sim_->plant().twists();
      for (std::size_t u = 0; u < poses.size(); ++u) {
        const Pose2D pm = sim::toMap(sim_->world(), poses[u]);
        publish(gt_pubs_[u], sim_ros::toGroundTruth(pm, twists[u], u, stamp));
        if (u == 0 && path_.add(pm, stamp)) publish(path_pub_, path_.path());
      }
    }
    if (e.front_camera) publishCamera(sim::CameraRig::kFront, stamp);
    if (e.rear_camera) publishCamera(sim::CameraRig::kRear, stamp);
    if (e.hitch_cameras)
      for (std::size_t k = 1; k <= hitch_cam_pubs_.size(); ++k) publishHitchCamera(k, stamp);
  }

  /// `duration` reached. Standalone (simulator_node passes --standalone): the process ends, and a
  /// launch with required="true" with it. In a shared manager the other nodelets keep running (a
  /// shutdown requested from here would end the manager): the simulator only stops stepping, so
  /// /clock stops too.
  void stopAtDuration(double t) {
    const auto& argv = getMyArgv();
    const bool standalone = std::find(argv.begin(), argv.end(), "--standalone") != argv.end();
    NODELET_INFO("simulator: simulated %.3f s (duration reached), %llu hitch-stop contacts; %s", t,
                 static_cast<unsigned long long>(sim_->plant().hitchContacts()),
                 standalone ? "shutting down" : "stopped stepping");
    // The last messages may still be in the publishers' queues: give a recorder time to take them.
    if (standalone && !wait_for_.empty()) std::this_thread::sleep_for(std::chrono::seconds(1));
    reportStats();
    stopped_ = true;
    setPhase("stopped");
    if (standalone) ros::requestShutdown();
  }

  // --- outputs -----------------------------------------------------------------------------------

  void publishPtzTf(const ros::Time& stamp) {
    std::vector<geometry_msgs::TransformStamped> ts;
    for (int c = 0; c < sim::CameraRig::kCount; ++c) {
      const camera::PtzState s = cameras_->ptz(c);
      const std::string n = sim::CameraRig::name(c);
      ts.push_back(sim_ros::jointTransform(s.pan, true, n + "_mount", n + "_pan_link", stamp));
      ts.push_back(sim_ros::jointTransform(s.tilt, false, n + "_pan_link", n + "_link", stamp));
    }
    publishTf(ts);
  }

  /// Renders camera c only for someone watching.
  void publishCamera(int c, const ros::Time& stamp) {
    auto& pub = camera_pubs_[c];
    if (pub.getNumSubscribers() == 0) {
      ++frames_unwatched_;
      return;
    }
    camera::Intrinsics k;
    const cv::Mat& image = cameras_->render(c, sim_->vehicle(), sim_->plant().poses(), &k);
    const auto img = sim_ros::toImage(image, stamp, sim::CameraRig::name(c) + "_optical");
    pub.publish(img, sim_ros::toCameraInfo(k, img->header));
    ++frames_rendered_;
    stats_.add(pub.getTopic());
    stats_.add(pub.getInfoTopic());
  }

  /// Renders hitch camera k only for someone watching.
  void publishHitchCamera(std::size_t k, const ros::Time& stamp) {
    auto& pub = hitch_cam_pubs_[k - 1];
    if (pub.getNumSubscribers() == 0) {
      ++frames_unwatched_;
      return;
    }
    camera::Intrinsics intr;
    const cv::Mat& image = hitch_cams_->render(k, sim_->vehicle(), sim_->plant().poses(), &intr);
    const auto img = sim_ros::toImage(image, stamp, sim::HitchCameras::name(k) + "_optical");
    pub.publish(img, sim_ros::toCameraInfo(intr, img->header));
    ++frames_rendered_;
    stats_.add(pub.getTopic());
    stats_.add(pub.getInfoTopic());
  }

  /// Messages are published through here (and publishTf, publishCamera) to be counted.
  template <class M>
  void publish(ros::Publisher& pub, const M& m) {
    pub.publish(m);
    stats_.add(pub.getTopic());
  }

  void publishTf(const std::vector<geometry_msgs::TransformStamped>& ts) {
    tf2_msgs::TFMessage m;
    m.transforms = ts;
    publish(tf_pub_, m);
  }

  /// Logs the published counts and writes ~stats_file.
  void reportStats() {
    NODELET_INFO_STREAM("simulator: published " << stats_.summary());
    updateHealth(nullptr);
    if (params_.stats_file.empty()) return;
    try {
      stats_.writeYaml(params_.stats_file);
    } catch (const std::exception& e) {
      NODELET_ERROR_STREAM("simulator: " << e.what());
    }
  }

  // --- diagnostics -------------------------------------------------------------------------------

  void setPhase(const std::string& phase) {
    diagnostics_->update([&](sim_ros::SimulatorHealth& h) { h.phase = phase; });
  }

  /// Copies what the stepping thread knows into the snapshot of /diagnostics.
  void updateHealth(const sim::Pacer* pacer) {
    const double t = sim_->time();
    const auto lockstep = lockstep_ ? lockstep_->snapshot() : sim::Lockstep(0.0, 0.0);
    auto faults = sim::activeFaults(sim_->params().faults, t);
    diagnostics_->update([&](sim_ros::SimulatorHealth& h) {
      h.sim_time = t;
      h.target_rtf = sim_->params().simulation.real_time_factor;
      h.steps = sim_->stepCount();
      if (pacer) h.pacing_resets = pacer->lagResets();
      h.lockstep_on = lockstep_ != nullptr;
      h.lockstep = lockstep;
      h.published = stats_.counts();
      h.frames_rendered = frames_rendered_;
      h.frames_unwatched = frames_unwatched_;
      h.faults = std::move(faults);
    });
  }

  /// Subscribers of the outputs now (the diagnostics timer's thread).
  void countSubscribers(sim_ros::SimulatorHealth& h) const {
    for (const auto* pub : {&clock_pub_, &odom_pub_, &hitch_pub_, &scan_pub_, &tf_pub_})
      h.subscribers[pub->getTopic()] = pub->getNumSubscribers();
    for (const auto& pub : gt_pubs_) h.subscribers[pub.getTopic()] = pub.getNumSubscribers();
    for (const auto& pub : camera_pubs_) h.subscribers[pub.getTopic()] = pub.getNumSubscribers();
    for (const auto& pub : hitch_cam_pubs_) h.subscribers[pub.getTopic()] = pub.getNumSubscribers();
  }

  sim_ros::SimulatorRosParams params_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<sim::CameraRig> cameras_;
  std::unique_ptr<sim::HitchCameras> hitch_cams_;  // null when hitch_cameras.enabled is false
  std::unique_ptr<sim::SharedLockstep> lockstep_;  // null when ~cmd_sync is 0
  ros::Publisher clock_pub_, odom_pub_, hitch_pub_, scan_pub_, markers_pub_, path_pub_;
  ros::Publisher tf_pub_;  // /tf, counted (tf2_ros::TransformBroadcaster does not say)
  std::vector<ros::Publisher> gt_pubs_;
  image_transport::CameraPublisher camera_pubs_[sim::CameraRig::kCount];
  std::vector<image_transport::CameraPublisher> hitch_cam_pubs_;  // hitch_camera_1.. N
  tf2_ros::StaticTransformBroadcaster static_tf_;
  sim_ros::PathTrail path_;
  ros::Subscriber cmd_sub_, ptz_subs_[sim::CameraRig::kCount];
  std::vector<ros::Subscriber> sync_subs_;  // lockstep channels in order ([0] = cmd_sub_)
  std::vector<std::string> sync_topics_;    // their topics (fixed after onInit)
  std::set<std::string> wait_for_;          // resolved names
  std::mutex mutex_;                        // guards the pending command
  Twist2D pending_cmd_;
  double pending_stamp_ = 0.0;
  bool has_cmd_ = false;
  std::atomic<double> sim_time_{0.0};
  std::atomic<bool> running_{false};
  sim_ros::PublishStats stats_;  // written by the simulation thread only (and before it starts)
  std::uint64_t frames_rendered_ = 0, frames_unwatched_ = 0;  // simulation thread
  sim::Schedule health_schedule_{0.1};  // [s] of simulated time between health snapshots
  bool stopped_ = false;
  std::thread thread_;
  std::unique_ptr<sim_ros::SimulatorDiagnostics> diagnostics_;
};

}  // namespace auriga_trailers

PLUGINLIB_EXPORT_CLASS(auriga_trailers::SimulatorNodelet, nodelet::Nodelet)
