// Nodelet auriga_trailers/Simulator: runs sim::Simulation in its own thread at a fixed step, drives
// /clock, and publishes what a real Auriga-alpha's computer would see (docs/architecture.md).
//
// Private parameters:
//   ~vehicle_file (string, required)  vehicle YAML (config/vehicles/*.yaml) the ADAS believes
//   ~plant_vehicle_file (string, optional) the true train's YAML (default: ~vehicle_file), with
//                 the sim file's plant.perturbation on top; as many trailers as ~vehicle_file
//   ~world_file   (string, required)  world YAML (config/worlds/*.yaml)
//   ~sim_file     (string, required)  simulator parameters (config/sim/*.yaml)
//   ~real_time_factor (double, optional) overrides simulation.real_time_factor (0 = fastest)
//   ~seed         (int, optional)     overrides simulation.seed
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
//   ~duration     (double, optional)  overrides simulation.duration [s] (0 = forever)
//   ~wait_for_subscribers (string list, optional) topics of the simulator (e.g. /scan,
//                 /front_camera/image_raw): the first step waits until one node (a recorder that
//                 must not miss the start) subscribes to all of them; at `duration` a standalone
//                 simulator then gives it 1 s of wall time to receive the last messages before it
//                 exits
//   ~stats_file   (string, optional)  when the simulator stops, the number of messages published
//                 per topic is written there as YAML {topic: count} (and logged in any case)
// Subscribes: /cmd_vel (geometry_msgs/Twist: tractor v [m/s], yaw rate [rad/s]; stale after
//   simulation.cmd_timeout of simulated time), /front_camera/ptz_cmd and /rear_camera/ptz_cmd
//   (geometry_msgs/Vector3: x = pan [rad], y = tilt [rad, down positive], z = zoom factor).
// Publishes: /clock, /odom + TF odom->base_link, /hitch_angles, /scan, /ground_truth/<unit>,
//   /ground_truth/path (tractor trail, 1 Hz), /world_markers (latched), static TF world->map, PTZ
//   joint TF, camera images + camera_info.
// Threads: the simulation thread owns the Simulation; ROS callbacks only write the latest command
//   and PTZ requests under mutex_.
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "auriga_trailers/sim/simulation.h"
#include "auriga_trailers/sim_ros/conversions.h"
#include "auriga_trailers/sim_ros/publish_stats.h"

#ifdef AURIGA_WITH_CAMERA
#include <image_transport/image_transport.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "auriga_trailers/camera_renderer.h"
#include "auriga_trailers/sim/camera_bridge.h"
#endif

namespace auriga_trailers {

class SimulatorNodelet : public nodelet::Nodelet {
 public:
  ~SimulatorNodelet() override {
    running_ = false;
    cmd_cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  /// One topic of the lockstep: when it last arrived [s of simulated time]; `ever` once it has
  /// (nothing is waited for before), `lost` after a wait timed out (until it arrives again).
  struct SyncChannel {
    std::string topic;
    double window = 0.0;  ///< [s] how far simulated time may run ahead of its last arrival
    double last = 0.0;
    bool ever = false, lost = false;
    ros::Subscriber
        sub{};  ///< set in onInit (then fixed): cmd_sub_ for [0], its own for the others
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      auto required = [&](const std::string& name) {
        std::string v;
        if (!pnh.getParam(name, v) || v.empty())
          throw ConfigError("parameter '" + pnh.resolveName(name) +
                            "' is required (path of a YAML file)");
        return v;
      };
      // Optional parameters with their type checked: roscpp's getParam()/param() silently keep
      // the default when a parameter has another type (`_real_time_factor:=fast`).
      auto kind = [&](const std::string& name, XmlRpc::XmlRpcValue::Type a,
                      XmlRpc::XmlRpcValue::Type b, const char* what) {
        XmlRpc::XmlRpcValue x;
        if (!pnh.getParam(name, x)) return false;
        if (x.getType() == a || x.getType() == b) return true;
        std::ostringstream shown;
        x.write(shown);
        throw ConfigError("parameter '" + pnh.resolveName(name) + "' = '" + shown.str() +
                          "' is not " + what);
      };
      auto number = [&](const std::string& name, double& v) {
        return kind(name, XmlRpc::XmlRpcValue::TypeDouble, XmlRpc::XmlRpcValue::TypeInt,
                    "a number") &&
               pnh.getParam(name, v);
      };
      auto text = [&](const std::string& name, std::string& v) {
        return kind(name, XmlRpc::XmlRpcValue::TypeString, XmlRpc::XmlRpcValue::TypeString,
                    "a string") &&
               pnh.getParam(name, v);
      };
      const std::string vehicle_file = required("vehicle_file");
      const std::string world_file = required("world_file");
      const std::string sim_file = required("sim_file");
      const VehicleConfig believed = loadVehicleConfig(vehicle_file);
      std::string plant_file = vehicle_file;
      text("plant_vehicle_file", plant_file);
      const VehicleConfig vehicle =
          plant_file == vehicle_file ? believed : loadVehicleConfig(plant_file);
      sim::World world = sim::loadWorld(world_file);
      std::string start = "world";
      text("start", start);
      world.start = sim::namedStart(world, vehicle, start);
      sim::SimParams params = sim::loadSimParams(sim_file, vehicle);
      double rtf;
      if (number("real_time_factor", rtf)) params.simulation.real_time_factor = rtf;
      double duration;
      if (number("duration", duration)) params.simulation.duration = duration;
      stats_file_.clear();
      text("stats_file", stats_file_);
      if (pnh.hasParam("wait_for_subscribers") &&
          !pnh.getParam("wait_for_subscribers", wait_names_))
        throw ConfigError("parameter '" + pnh.resolveName("wait_for_subscribers") +
                          "' must be a list of topic names");
      cmd_sync_ = 0.0;
      cmd_sync_timeout_ = 0.5;
      number("cmd_sync", cmd_sync_);
      number("cmd_sync_timeout", cmd_sync_timeout_);
      if (!(cmd_sync_ >= 0 && cmd_sync_ <= 1) ||
          !(cmd_sync_timeout_ > 0 && cmd_sync_timeout_ <= 10))
        throw ConfigError("parameters '~cmd_sync' = " + std::to_string(cmd_sync_) +
                          " (allowed [0, 1] s) / '~cmd_sync_timeout' = " +
                          std::to_string(cmd_sync_timeout_) + " (allowed (0, 10] s)");
      start_timeout_ = 60.0;
      number("start_timeout", start_timeout_);
      if (!(start_timeout_ >= 0 && start_timeout_ <= 600))
        throw ConfigError("parameter '" + pnh.resolveName("start_timeout") + "' = " +
                          std::to_string(start_timeout_) + " is invalid: allowed [0, 600] s");
      double outputs_window = 0.3;
      number("sync_outputs_window", outputs_window);
      if (!(outputs_window > 0 && outputs_window <= 5))
        throw ConfigError("parameter '" + pnh.resolveName("sync_outputs_window") + "' = " +
                          std::to_string(outputs_window) + " is invalid: allowed (0, 5] s");
      sync_.assign(1, SyncChannel{nh.resolveName("cmd_vel"), cmd_sync_});
      for (const auto& [param, window] : {std::pair<const char*, double>{"sync_topics", cmd_sync_},
                                          {"sync_outputs", outputs_window}}) {
        std::vector<std::string> names;
        if (pnh.hasParam(param) && !pnh.getParam(param, names))
          throw ConfigError("parameter '" + pnh.resolveName(param) +
                            "' must be a list of topic names");
        for (const auto& name : names) {
          const std::string topic = nh.resolveName(name);
          if (std::any_of(sync_.begin(), sync_.end(),
                          [&](const SyncChannel& c) { return c.topic == topic; }))
            throw ConfigError("parameter '" + pnh.resolveName(param) + "' names '" + topic +
                              "' twice (cmd_vel is always waited for)");
          sync_.push_back(SyncChannel{topic, window});
        }
      }
      int seed;
      if (kind("seed", XmlRpc::XmlRpcValue::TypeInt, XmlRpc::XmlRpcValue::TypeInt, "an integer") &&
          pnh.getParam("seed", seed)) {
        if (seed < 0)
          throw ConfigError("parameter '" + pnh.resolveName("seed") +
                            "' = " + std::to_string(seed) + " is invalid: allowed >= 0");
        params.simulation.seed = static_cast<std::uint64_t>(seed);
      }
      sim::validateSimParams(params, vehicle, "simulator parameters (" + sim_file + " + ROS)");
      sim_ = std::make_unique<sim::Simulation>(believed, vehicle, world, params);
#ifdef AURIGA_WITH_CAMERA
      scene_ = sim::sceneFromWorld(world);
      for (int c = 0; c < 2; ++c) {
        const auto& cp = c == 0 ? params.front_camera : params.rear_camera;
        cams_[c].renderer = std::make_unique<camera::CameraRenderer>(sim::rendererParams(cp));
        cams_[c].ptz = {cp.pan, cp.tilt, cp.zoom};
      }
#endif
      NODELET_INFO_STREAM("simulator: vehicle '"
                          << vehicle.name << "' (" << plant_file << ", ADAS believes "
                          << vehicle_file << "), world '" << world.name << "' (" << world_file
                          << "), parameters " << sim_file << "; step " << params.simulation.step
                          << " s, real-time factor " << params.simulation.real_time_factor
                          << ", seed " << params.simulation.seed
                          << "; plant perturbation: " << sim::describe(sim_->perturbation()));
    } catch (const std::exception& e) {
      NODELET_FATAL_STREAM("simulator refused to start: " << e.what());
      throw;  // the loader reports the failure; nothing was advertised
    }

    const auto& p = sim_->params();
    // Sensor queues hold about 2 s at the highest rates of config/sim (laser 75 Hz, cameras 12 Hz,
    // 100 Hz streams): a subscriber stalled for less (a recorder on a loaded machine) loses nothing
    // (with 20 scans and 2 frames, a 0.15 s stall of the recorder lost 10 scans and a frame each).
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("clock", 10);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 100);
    hitch_pub_ = nh.advertise<sensor_msgs::JointState>("hitch_angles", 200);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 150);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("ground_truth/path", 1, true);
    tf_pub_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 200);  // as tf2_ros::TransformBroadcaster
    path_.header.frame_id = "map";
    for (std::size_t u = 0; u <= sim_->vehicle().numTrailers(); ++u)
      gt_pubs_.push_back(
          nh.advertise<nav_msgs::Odometry>("ground_truth/" + sim_ros::unitFrame(u), 200));
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &SimulatorNodelet::onCmd, this,
                            ros::TransportHints().tcpNoDelay());
    sync_[0].sub = cmd_sub_;
    if (cmd_sync_ > 0) {
      for (std::size_t i = 1; i < sync_.size(); ++i)
        sync_[i].sub = nh.subscribe<topic_tools::ShapeShifter>(
            sync_[i].topic, 10,
            [this, i](const topic_tools::ShapeShifter::ConstPtr&) {
              std::lock_guard<std::mutex> lock(mutex_);
              arrived(i);
            },
            ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
      std::ostringstream names;
      for (const auto& c : sync_)
        names << (&c == &sync_.front() ? "" : ", ") << c.topic << " (" << c.window << " s)";
      NODELET_INFO("simulator: lockstep within %s; waits up to %.1f s of wall time",
                   names.str().c_str(), cmd_sync_timeout_);
    }
#ifdef AURIGA_WITH_CAMERA
    image_transport::ImageTransport it(nh);
    const char* names[2] = {"front_camera", "rear_camera"};
    for (int c = 0; c < 2; ++c) {
      cams_[c].pub = it.advertiseCamera(std::string(names[c]) + "/image_raw", 24);
      ptz_subs_[c] = nh.subscribe<geometry_msgs::Vector3>(
          std::string(names[c]) + "/ptz_cmd", 5,
          [this, c](const geometry_msgs::Vector3::ConstPtr& m) { onPtz(c, *m); });
    }
#endif
    // ~wait_for_subscribers: each name must be one of the topics above.
    std::set<std::string> published;
    for (const ros::Publisher* pub :
         {&clock_pub_, &odom_pub_, &hitch_pub_, &scan_pub_, &markers_pub_, &path_pub_, &tf_pub_})
      published.insert(pub->getTopic());
    for (const auto& pub : gt_pubs_) published.insert(pub.getTopic());
#ifdef AURIGA_WITH_CAMERA
    for (const auto& cam : cams_) published.insert({cam.pub.getTopic(), cam.pub.getInfoTopic()});
#endif
    for (const auto& name : wait_names_) {
      if (!published.count(nh.resolveName(name))) {
        NODELET_FATAL_STREAM("simulator refused to start: '"
                             << name << "' in parameter '"
                             << pnh.resolveName("wait_for_subscribers")
                             << "' is not a topic the simulator publishes");
        throw ConfigError("unknown topic '" + name + "' in ~wait_for_subscribers");
      }
      wait_for_.insert(nh.resolveName(name));
    }
    publish(markers_pub_, sim_ros::worldMarkers(sim_->world()));
    // world -> map: the tractor's start pose (the paper's global frame starts at the robot).
    static_tf_.sendTransform(
        sim_ros::planarTransform(sim_->world().start, "world", "map", ros::Time(0)));
    stats_.add(nh.resolveName("/tf_static"));
    (void)p;
    running_ = true;
    thread_ = std::thread(&SimulatorNodelet::run, this);
  }

  void onCmd(const geometry_msgs::Twist::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Twist2D c{m->linear.x, m->angular.z};
    if (!std::isfinite(c.v) || !std::isfinite(c.w)) {
      NODELET_WARN_THROTTLE(1.0, "simulator: non-finite /cmd_vel (%g, %g) refused", c.v, c.w);
      return;
    }
    pending_cmd_ = c;
    has_cmd_ = true;
    arrived(0);  // its arrival time is the command's stamp
  }

  /// A message of lockstep channel i arrived (mutex_ held).
  void arrived(std::size_t i) {
    SyncChannel& c = sync_[i];
    c.last = sim_time_.load();
    c.ever = true;
    if (c.lost) {
      c.lost = false;
      NODELET_INFO("simulator: lockstep: %s is back, waited for again", c.topic.c_str());
    }
    cmd_cv_.notify_all();
  }

  /// Whether simulated time `t` is more than its window ahead of a channel that is waited for: one
  /// that has arrived once and is not lost (mutex_ held).
  bool aheadOf(const SyncChannel& c, double t) const {
    return c.ever && !c.lost && t - c.last > c.window;
  }

#ifdef AURIGA_WITH_CAMERA
  void onPtz(int c, const geometry_msgs::Vector3& m) {
    const camera::PtzState s{m.x, m.y, m.z};
    try {
      camera::validatePtz(s, cams_[c].renderer->params().ptz_limits);
    } catch (const std::exception& e) {
      NODELET_WARN_STREAM("simulator: PTZ command refused: " << e.what());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    cams_[c].ptz = s;
  }
#endif

  /// Messages are published through here (and publishTf, renderCamera) to be counted.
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

  /// Topic -> nodes connected to it as subscribers, from this process's own slave API
  /// (getBusInfo, as rosnode info asks it: roscpp has no public call for it).
  static std::map<std::string, std::set<std::string>> subscriberNodes() {
    std::map<std::string, std::set<std::string>> nodes;
    std::string host;
    std::uint32_t port = 0;
    if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port))
      return nodes;
    XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
    XmlRpc::XmlRpcValue args, result;
    args[0] = ros::this_node::getName();
    if (!client.execute("getBusInfo", args, result) || result.getType() != result.TypeArray ||
        result.size() < 3 || result[2].getType() != result.TypeArray)
      return nodes;
    XmlRpc::XmlRpcValue& info = result[2];
    for (int i = 0; i < info.size(); ++i) {
      XmlRpc::XmlRpcValue& c = info[i];  // [id, caller id, direction, transport, topic, ...]
      if (c.getType() == c.TypeArray && c.size() >= 5 && c[1].getType() == c.TypeString &&
          c[2].getType() == c.TypeString && c[4].getType() == c.TypeString &&
          static_cast<std::string>(c[2]) == "o")
        nodes[static_cast<std::string>(c[4])].insert(static_cast<std::string>(c[1]));
    }
    return nodes;
  }

  /// ~wait_for_subscribers: blocks until one node subscribes to every listed topic (a recorder:
  /// another subscriber of some of them, e.g. robot_state_publisher of /hitch_angles, does not
  /// count), or ROS shuts down.
  void waitForSubscribers() {
    auto last_log = std::chrono::steady_clock::now();
    while (!wait_for_.empty() && running_ && ros::ok()) {
      const auto nodes = subscriberNodes();
      const std::set<std::string> none;
      auto of = [&](const std::string& topic) -> const std::set<std::string>& {
        const auto it = nodes.find(topic);
        return it == nodes.end() ? none : it->second;
      };
      std::set<std::string> common = of(*wait_for_.begin());  // subscribed to all of them
      for (const auto& topic : wait_for_) {
        std::set<std::string> both;
        const auto& n = of(topic);
        std::set_intersection(common.begin(), common.end(), n.begin(), n.end(),
                              std::inserter(both, both.end()));
        common.swap(both);
      }
      if (!common.empty()) {
        NODELET_INFO_STREAM("simulator: " << *common.begin() << " subscribes to the "
                                          << wait_for_.size() << " topics waited for, starting");
        return;
      }
      if (std::chrono::steady_clock::now() - last_log > std::chrono::seconds(5)) {
        std::string missing;
        for (const auto& topic : wait_for_)
          missing += (missing.empty() ? "" : ", ") + topic + " (" +
                     std::to_string(of(topic).size()) + " subscribers)";
        NODELET_INFO_STREAM("simulator: waiting for one node to subscribe to " << missing);
        last_log = std::chrono::steady_clock::now();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  /// Lockstep: before the first step, every topic of it has a publisher (its node is loaded), or
  /// start_timeout_ has passed (then it says which are missing and starts all the same).
  void waitForPublishers() {
    if (!(cmd_sync_ > 0)) return;
    const auto t0 = std::chrono::steady_clock::now();
    auto last_log = t0;
    while (running_ && ros::ok()) {
      std::string missing;  // topic and sub are not written after onInit: read without mutex_
      for (const auto& c : sync_)
        if (c.sub.getNumPublishers() == 0) missing += (missing.empty() ? "" : ", ") + c.topic;
      if (missing.empty()) {
        NODELET_INFO("simulator: every topic of the lockstep has a publisher, starting");
        return;
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - t0 > std::chrono::duration<double>(start_timeout_)) {
        NODELET_WARN(
            "simulator: no publisher of %s after %.0f s of wall time: starting without "
            "them (the lockstep waits for each once it has arrived)",
            missing.c_str(), start_timeout_);
        return;
      }
      if (now - last_log > std::chrono::seconds(5)) {
        NODELET_INFO("simulator: waiting for a publisher of %s (lockstep)", missing.c_str());
        last_log = now;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  /// Logs the published counts and writes ~stats_file.
  void reportStats() {
    NODELET_INFO_STREAM("simulator: published " << stats_.summary());
    if (stats_file_.empty()) return;
    try {
      stats_.writeYaml(stats_file_);
    } catch (const std::exception& e) {
      NODELET_ERROR_STREAM("simulator: " << e.what());
    }
  }

  void run() {
    const auto& p = sim_->params();
    const double rtf = p.simulation.real_time_factor;
    waitForSubscribers();
    waitForPublishers();
    auto wall0 = std::chrono::steady_clock::now();
    const std::size_t n_units = sim_->vehicle().numTrailers() + 1;
    std::vector<Pose2D> map_poses(n_units);
    while (running_ && ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (has_cmd_) {
          sim_->setCommand(pending_cmd_, sync_[0].last);
          has_cmd_ = false;
        }
      }
      const sim::StepEvents& e = sim_->step();
      const double t = sim_->time();
      sim_time_.store(t);
      const ros::Time stamp(t);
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
        for (std::size_t u = 0; u < n_units; ++u) {
          const Pose2D pm = sim_ros::worldToMap(sim_->world().start, poses[u]);
          publish(gt_pubs_[u], sim_ros::toGroundTruth(pm, twists[u], u, stamp));
          if (u == 0) appendPath(pm, stamp);
        }
      }
#ifdef AURIGA_WITH_CAMERA
      if (e.front_camera) renderCamera(0, stamp);
      if (e.rear_camera) renderCamera(1, stamp);
#endif
      if (p.simulation.duration > 0 && t >= p.simulation.duration) {
        // Standalone (simulator_node passes --standalone): the process ends, and a launch with
        // required="true" with it. In a shared manager the other nodelets keep running (and a
        // shutdown requested from here crashed the manager): the simulator only stops stepping,
        // so /clock stops too.
        const auto& argv = getMyArgv();
        const bool standalone = std::find(argv.begin(), argv.end(), "--standalone") != argv.end();
        NODELET_INFO("simulator: simulated %.3f s (duration reached), %llu hitch-stop contacts; %s",
                     t, static_cast<unsigned long long>(sim_->plant().hitchContacts()),
                     standalone ? "shutting down" : "stopped stepping");
        if (standalone && !wait_for_.empty()) {
          // The last messages may still be in the publishers' queues: give them time to leave.
          std::this_thread::sleep_for(std::chrono::seconds(1));
        }
        reportStats();
        stopped_ = true;
        if (standalone) ros::requestShutdown();
        break;
      }
      if (cmd_sync_ > 0) {
        // Lockstep: wait (wall time, bounded) for the controller to catch up with the clock.
        std::unique_lock<std::mutex> lock(mutex_);
        auto behind = [&] {
          return std::any_of(sync_.begin(), sync_.end(),
                             [&](const SyncChannel& c) { return aheadOf(c, t); });
        };
        if (behind() && !cmd_cv_.wait_for(lock, std::chrono::duration<double>(cmd_sync_timeout_),
                                          [&] { return !running_ || !behind(); })) {
          for (auto& c : sync_) {
            if (!aheadOf(c, t)) continue;
            c.lost = true;
            NODELET_WARN(
                "simulator: lockstep: nothing on %s for %.1f s of wall time (%.3f s of "
                "simulated time): simulating on without waiting for it until it is back",
                c.topic.c_str(), cmd_sync_timeout_, t - c.last);
          }
        }
      }
      if (rtf > 0) {
        const auto target = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(t / rtf));
        const auto now = std::chrono::steady_clock::now();
        if (now - target > std::chrono::milliseconds(100)) {
          // Fell behind (a loaded machine): go on from here rather than catch up in a burst
          // that would starve the nodes that run on /clock.
          wall0 = now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(t / rtf));
        } else {
          std::this_thread::sleep_until(target);
        }
      }
    }
    if (!stopped_) reportStats();  // ROS shut down or the nodelet unloaded before `duration`
  }

  /// Trail of the tractor's true axle midpoint in `map` (RViz), a pose every 0.1 s, published
  /// every second, the last 6000 poses (10 min).
  void appendPath(const Pose2D& p, const ros::Time& stamp) {
    if (!path_.poses.empty() && (stamp - path_.poses.back().header.stamp).toSec() < 0.1) return;
    geometry_msgs::PoseStamped ps;
    ps.header.stamp = stamp;
    ps.header.frame_id = "map";
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    ps.pose.orientation.z = std::sin(0.5 * p.theta);
    ps.pose.orientation.w = std::cos(0.5 * p.theta);
    path_.poses.push_back(ps);
    if (path_.poses.size() > 6000) path_.poses.erase(path_.poses.begin());
    if (path_.poses.size() % 10 == 1) {
      path_.header.stamp = stamp;
      publish(path_pub_, path_);
    }
  }

  void publishPtzTf(const ros::Time& stamp) {
#ifdef AURIGA_WITH_CAMERA
    const char* names[2] = {"front_camera", "rear_camera"};
    std::vector<geometry_msgs::TransformStamped> ts;
    for (int c = 0; c < 2; ++c) {
      camera::PtzState s;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        s = cams_[c].ptz;
      }
      const std::string n = names[c];
      ts.push_back(sim_ros::jointTransform(s.pan, true, n + "_mount", n + "_pan_link", stamp));
      ts.push_back(sim_ros::jointTransform(s.tilt, false, n + "_pan_link", n + "_link", stamp));
    }
    publishTf(ts);
#else
    const auto& p = sim_->params();
    std::vector<geometry_msgs::TransformStamped> ts;
    for (const auto* cam : {&p.front_camera, &p.rear_camera}) {
      const std::string n = cam == &p.front_camera ? "front_camera" : "rear_camera";
      ts.push_back(sim_ros::jointTransform(cam->pan, true, n + "_mount", n + "_pan_link", stamp));
      ts.push_back(sim_ros::jointTransform(cam->tilt, false, n + "_pan_link", n + "_link", stamp));
    }
    publishTf(ts);
#endif
  }

#ifdef AURIGA_WITH_CAMERA
  void renderCamera(int c, const ros::Time& stamp) {
    auto& cam = cams_[c];
    if (cam.pub.getNumSubscribers() == 0) return;  // render only for someone
    camera::PtzState ptz;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ptz = cam.ptz;
    }
    const auto& poses = sim_->plant().poses();
    const auto boxes = camera::vehicleBoxes(sim_->vehicle(), poses);
    const std::size_t unit = c == 0 ? 0 : poses.size() - 1;
    cam.renderer->render(scene_, boxes, poses[unit], ptz, cam.image);
    const std::string optical = c == 0 ? "front_camera_optical" : "rear_camera_optical";
    auto img = boost::make_shared<sensor_msgs::Image>();
    img->header.stamp = stamp;
    img->header.frame_id = optical;
    img->height = static_cast<std::uint32_t>(cam.image.rows);
    img->width = static_cast<std::uint32_t>(cam.image.cols);
    img->encoding = "bgr8";
    img->is_bigendian = 0;
    img->step = static_cast<std::uint32_t>(cam.image.cols * 3);
    img->data.resize(img->step * img->height);
    for (int r = 0; r < cam.image.rows; ++r)
      std::memcpy(&img->data[r * img->step], cam.image.ptr(r), img->step);
    auto info = boost::make_shared<sensor_msgs::CameraInfo>();
    info->header = img->header;
    info->width = img->width;
    info->height = img->height;
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    const auto k = camera::intrinsicsFor(cam.renderer->params(), ptz.zoom);
    const auto K = k.K();
    const auto P = k.P();
    for (int i = 0; i < 9; ++i) info->K[i] = K[i];
    for (int i = 0; i < 12; ++i) info->P[i] = P[i];
    info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    cam.pub.publish(img, info);
    stats_.add(cam.pub.getTopic());
    stats_.add(cam.pub.getInfoTopic());
  }

  struct Camera {
    std::unique_ptr<camera::CameraRenderer> renderer;
    camera::PtzState ptz;  // guarded by mutex_
    image_transport::CameraPublisher pub;
    cv::Mat image;
  };
  camera::Scene scene_;
  Camera cams_[2];
  ros::Subscriber ptz_subs_[2];
#endif

  std::unique_ptr<sim::Simulation> sim_;
  ros::Publisher clock_pub_, odom_pub_, hitch_pub_, scan_pub_, markers_pub_, path_pub_;
  nav_msgs::Path path_;
  std::vector<ros::Publisher> gt_pubs_;
  ros::Subscriber cmd_sub_;
  ros::Publisher tf_pub_;  // /tf, counted (tf2_ros::TransformBroadcaster does not say)
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::mutex mutex_;
  Twist2D pending_cmd_;
  bool has_cmd_ = false;
  std::vector<SyncChannel> sync_;  // [0] is /cmd_vel; guarded by mutex_ (but topic, window, sub)
  std::condition_variable cmd_cv_;
  double cmd_sync_ = 0.0, cmd_sync_timeout_ = 0.5, start_timeout_ = 60.0;
  std::atomic<double> sim_time_{0.0};
  std::atomic<bool> running_{false};
  std::vector<std::string> wait_names_;
  std::set<std::string> wait_for_;  // resolved names
  std::string stats_file_;
  sim_ros::PublishStats stats_;  // written by the simulation thread only (and before it starts)
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace auriga_trailers

PLUGINLIB_EXPORT_CLASS(auriga_trailers::SimulatorNodelet, nodelet::Nodelet)
