// Nodelet adas_haptics/LatencyProbe (benchmark only): plays the wheel and the hitch sensors for an
// AdasTransform and measures how long a change of the wheel's reading takes to show on /cmd_vel.
// Publishes wheel/controls and hitch_angles every 7.3 ms (wall time), steps the pedal between two
// values every ~period, and times each step from its publication to the first /cmd_vel that
// carries it. After ~samples steps it prints median and p99 [ms] (and writes them to ~out_file)
// and shuts down. The ADAS's own 10 ms cycle is part of what is measured.
#include <adas_haptics/DriverControls.h>
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <vector>

namespace adas_haptics {

class LatencyProbeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param("samples", samples_, 300);
    pnh.param("period", period_, 0.1);
    pnh.param<std::string>("out_file", out_file_, "");
    pnh.param<std::string>("label", label_, "");
    controls_pub_ = nh.advertise<DriverControls>("wheel/controls", 10);
    hitch_pub_ = nh.advertise<sensor_msgs::JointState>("hitch_angles", 10);
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &LatencyProbeNodelet::onCmd, this,
                            ros::TransportHints().tcpNoDelay());
    start_ = ros::WallTime::now();
    // 7.3 ms: not a divisor of the ADAS cycle, so that steps fall at every phase of it.
    timer_ = nh.createWallTimer(ros::WallDuration(0.0073), &LatencyProbeNodelet::onTimer, this);
  }

  void onTimer(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::WallTime now = ros::WallTime::now();
    const double t = (now - start_).toSec();
    // 1 s pedal up (the ADAS needs it released), then steps between 0.3 and 0.6.
    double pedal = 0.0;
    if (t > 1.0) {
      const int step = static_cast<int>((t - 1.0) / period_);
      pedal = step % 2 ? 0.6 : 0.3;
      if (step != step_ && t > 2.0 && !waiting_) {
        waiting_ = true;
        sent_ = now;
        expect_v_ = pedal * 0.5;  // max_speed of config/adas/adas.yaml
      }
      step_ = step;
    }
    DriverControls c;
    c.header.stamp = ros::Time::now();
    c.wheel_limit = 60.0 * M_PI / 180.0;
    c.pedal = pedal;
    c.lever = 1;
    controls_pub_.publish(c);
    sensor_msgs::JointState j;
    j.header.stamp = c.header.stamp;
    j.name = {"hitch_1", "hitch_2"};
    j.position = {0.0, 0.0};
    hitch_pub_.publish(j);
  }

  void onCmd(const geometry_msgs::Twist::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!waiting_ || std::abs(m->linear.x - expect_v_) > 1e-6) return;
    waiting_ = false;
    lat_.push_back((ros::WallTime::now() - sent_).toSec() * 1e3);
    if (static_cast<int>(lat_.size()) < samples_) return;
    std::vector<double> v = lat_;
    std::sort(v.begin(), v.end());
    const double med = v[v.size() / 2], p99 = v[static_cast<std::size_t>(0.99 * (v.size() - 1))];
    NODELET_INFO("latency %s: %zu samples, median %.3f ms, p99 %.3f ms", label_.c_str(), v.size(),
                 med, p99);
    if (!out_file_.empty())
      std::ofstream(out_file_) << med << " " << p99 << " " << v.size() << "\n";
    timer_.stop();
    ros::requestShutdown();
  }

  int samples_ = 300, step_ = -1;
  double period_ = 0.1, expect_v_ = 0.0;
  bool waiting_ = false;
  std::string out_file_, label_;
  ros::WallTime start_, sent_;
  std::vector<double> lat_;
  ros::Publisher controls_pub_, hitch_pub_;
  ros::Subscriber cmd_sub_;
  ros::WallTimer timer_;
  std::mutex mutex_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::LatencyProbeNodelet, nodelet::Nodelet)
