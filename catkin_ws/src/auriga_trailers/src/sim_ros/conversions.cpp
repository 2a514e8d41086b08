#include "auriga_trailers/sim_ros/conversions.h"

#include <auriga_common/ros_geometry.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <cstring>

namespace auriga_trailers {
namespace sim_ros {
namespace {

void setYaw(geometry_msgs::Quaternion& q, double yaw) { q = auriga_common::yawToQuaternion(yaw); }

std_msgs::ColorRGBA rgba(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

}  // namespace

std::string unitFrame(std::size_t unit) {
  return unit == 0 ? std::string("base_link") : "trailer_" + std::to_string(unit);
}

nav_msgs::Odometry toOdometry(const sim::OdometrySensor::Reading& r, const sim::OdometryParams& p,
                              const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = r.pose.x;
  o.pose.pose.position.y = r.pose.y;
  setYaw(o.pose.pose.orientation, r.pose.theta);
  o.twist.twist.linear.x = r.twist.v;
  o.twist.twist.angular.z = r.twist.w;
  // Dead reckoning: the pose uncertainty grows with the distance travelled and the angle turned
  // (1 cm and 0.01 rad at the start); the unobservable axes (z, roll, pitch) are left large.
  const double big = 1e6;
  const double sp = std::hypot(0.01, p.reported_position_drift * r.distance);
  const double sy = std::hypot(0.01, p.reported_heading_drift * r.rotation);
  const double pose_var[6] = {sp * sp, sp * sp, big, big, big, sy * sy};
  const double vv = p.reported_v_std * p.reported_v_std, wv = p.reported_w_std * p.reported_w_std;
  const double twist_var[6] = {vv, 1e-6, big, big, big, wv};
  for (int i = 0; i < 6; ++i) {
    o.pose.covariance[i * 7] = pose_var[i];
    o.twist.covariance[i * 7] = twist_var[i];
  }
  return o;
}

geometry_msgs::TransformStamped odomTransform(const sim::OdometrySensor::Reading& r,
                                              const ros::Time& stamp) {
  return planarTransform(r.pose, "odom", "base_link", stamp);
}

sensor_msgs::JointState toHitchAngles(const std::vector<double>& beta, const ros::Time& stamp) {
  sensor_msgs::JointState j;
  j.header.stamp = stamp;
  for (std::size_t i = 0; i < beta.size(); ++i) {
    j.name.push_back("hitch_" + std::to_string(i + 1));
    j.position.push_back(beta[i]);
  }
  return j;
}

sensor_msgs::LaserScan toScan(const std::vector<float>& ranges, const sim::Fan& fan,
                              const sim::LaserParams& p, const ros::Time& stamp) {
  sensor_msgs::LaserScan s;
  s.header.stamp = stamp;
  s.header.frame_id = "laser";
  s.angle_min = static_cast<float>(fan.angle_min);
  s.angle_increment = static_cast<float>(fan.increment);
  s.angle_max =
      static_cast<float>(fan.angle_min + fan.increment * static_cast<double>(fan.beams - 1));
  s.time_increment = 0.0f;
  s.scan_time = static_cast<float>(1.0 / p.rate);
  s.range_min = static_cast<float>(p.range_min);
  s.range_max = static_cast<float>(p.range_max);
  s.ranges = ranges;
  return s;
}

nav_msgs::Odometry toGroundTruth(const Pose2D& pose, const Twist2D& twist, std::size_t unit,
                                 const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "map";
  o.child_frame_id = unitFrame(unit);
  o.pose.pose.position.x = pose.x;
  o.pose.pose.position.y = pose.y;
  setYaw(o.pose.pose.orientation, pose.theta);
  o.twist.twist.linear.x = twist.v;
  o.twist.twist.angular.z = twist.w;
  return o;
}

geometry_msgs::TransformStamped planarTransform(const Pose2D& p, const std::string& parent,
                                                const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  setYaw(t.transform.rotation, p.theta);
  return t;
}

geometry_msgs::TransformStamped jointTransform(double angle, bool about_z,
                                               const std::string& parent, const std::string& child,
                                               const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  const double s = std::sin(0.5 * angle), c = std::cos(0.5 * angle);
  t.transform.rotation.w = c;
  (about_z ? t.transform.rotation.z : t.transform.rotation.y) = s;
  return t;
}

sensor_msgs::ImagePtr toImage(const cv::Mat& bgr, const ros::Time& stamp,
                              const std::string& frame) {
  auto img = boost::make_shared<sensor_msgs::Image>();
  img->header.stamp = stamp;
  img->header.frame_id = frame;
  img->height = static_cast<std::uint32_t>(bgr.rows);
  img->width = static_cast<std::uint32_t>(bgr.cols);
  img->encoding = "bgr8";
  img->is_bigendian = 0;
  img->step = static_cast<std::uint32_t>(bgr.cols * 3);
  img->data.resize(static_cast<std::size_t>(img->step) * img->height);
  for (int r = 0; r < bgr.rows; ++r)
    std::memcpy(&img->data[static_cast<std::size_t>(r) * img->step], bgr.ptr(r), img->step);
  return img;
}

sensor_msgs::CameraInfoPtr toCameraInfo(const camera::Intrinsics& k,
                                        const std_msgs::Header& header) {
  auto info = boost::make_shared<sensor_msgs::CameraInfo>();
  info->header = header;
  info->width = static_cast<std::uint32_t>(k.width);
  info->height = static_cast<std::uint32_t>(k.height);
  info->distortion_model = "plumb_bob";
  info->D.assign(5, 0.0);
  const auto K = k.K();
  const auto P = k.P();
  for (int i = 0; i < 9; ++i) info->K[i] = K[i];
  for (int i = 0; i < 12; ++i) info->P[i] = P[i];
  info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return info;
}

PathTrail::PathTrail() { path_.header.frame_id = "map"; }

bool PathTrail::add(const Pose2D& p, const ros::Time& stamp) {
  if (!path_.poses.empty() && (stamp - path_.poses.back().header.stamp).toSec() < 0.1) return false;
  geometry_msgs::PoseStamped ps;
  ps.header.stamp = stamp;
  ps.header.frame_id = "map";
  ps.pose = auriga_common::toPoseMsg(p);
  path_.poses.push_back(ps);
  if (path_.poses.size() > 6000) path_.poses.erase(path_.poses.begin());
  if (path_.poses.size() % 10 != 1) return false;
  path_.header.stamp = stamp;
  return true;
}

visualization_msgs::MarkerArray worldMarkers(const sim::World& w) {
  visualization_msgs::MarkerArray a;
  int id = 0;
  auto base = [&](const std::string& ns, int type) {
    visualization_msgs::Marker m;
    m.header.frame_id = "world";
    m.ns = ns;
    m.id = id++;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.frame_locked = false;
    return m;
  };
  for (const auto& c : w.cones) {
    auto m = base("cones", visualization_msgs::Marker::CYLINDER);
    m.pose.position.x = c.p.x;
    m.pose.position.y = c.p.y;
    m.pose.position.z = 0.5 * c.height;
    m.scale.x = m.scale.y = 1.2 * c.radius;  // a cylinder of the cone's mean width
    m.scale.z = c.height;
    m.color = rgba(0.95f, 0.35f, 0.05f);
    a.markers.push_back(m);
  }
  for (const auto& t : w.trees) {
    auto m = base("trees", visualization_msgs::Marker::CYLINDER);
    m.pose.position.x = t.p.x;
    m.pose.position.y = t.p.y;
    m.pose.position.z = 0.5 * t.height;
    m.scale.x = m.scale.y = 2.0 * t.radius;
    m.scale.z = t.height;
    m.color = rgba(0.4f, 0.27f, 0.15f);
    a.markers.push_back(m);
    if (t.crown_radius > 0) {
      auto c = base("tree_crowns", visualization_msgs::Marker::SPHERE);
      c.pose.position.x = t.p.x;
      c.pose.position.y = t.p.y;
      c.pose.position.z = t.height - t.crown_radius;
      c.scale.x = c.scale.y = c.scale.z = 2.0 * t.crown_radius;
      c.color = rgba(0.2f, 0.45f, 0.18f, 0.8f);
      a.markers.push_back(c);
    }
  }
  for (const auto& wl : w.walls) {
    auto m = base("walls", visualization_msgs::Marker::CUBE);
    const double dx = wl.b.x - wl.a.x, dy = wl.b.y - wl.a.y;
    m.pose.position.x = 0.5 * (wl.a.x + wl.b.x);
    m.pose.position.y = 0.5 * (wl.a.y + wl.b.y);
    m.pose.position.z = 0.5 * wl.height;
    setYaw(m.pose.orientation, std::atan2(dy, dx));
    m.scale.x = std::hypot(dx, dy);
    m.scale.y = wl.thickness;
    m.scale.z = wl.height;
    m.color = rgba(0.67f, 0.63f, 0.57f);
    a.markers.push_back(m);
  }
  for (const auto& z : w.zones) {
    auto m = base("zones", visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = 0.1;
    m.color = rgba(0.55f, 0.4f, 0.25f);
    for (std::size_t i = 0; i <= z.polygon.size(); ++i) {
      geometry_msgs::Point p;
      p.x = z.polygon[i % z.polygon.size()].x;
      p.y = z.polygon[i % z.polygon.size()].y;
      p.z = 0.01;
      m.points.push_back(p);
    }
    a.markers.push_back(m);
    auto label = base("zone_labels", visualization_msgs::Marker::TEXT_VIEW_FACING);
    double cx = 0, cy = 0;
    for (const auto& p : z.polygon) {
      cx += p.x / static_cast<double>(z.polygon.size());
      cy += p.y / static_cast<double>(z.polygon.size());
    }
    label.pose.position.x = cx;
    label.pose.position.y = cy;
    label.pose.position.z = 0.5;
    label.scale.z = 0.6;
    label.color = rgba(1, 1, 1);
    label.text = w.terrains[z.terrain].name;
    a.markers.push_back(label);
  }
  for (const auto& l : w.lanes) {
    auto m = base("lane_centre", visualization_msgs::Marker::LINE_STRIP);
    m.scale.x = 0.05;
    m.color = rgba(1, 1, 1, 0.6f);
    for (const auto& q : l.centre_line) {
      geometry_msgs::Point p;
      p.x = q.x;
      p.y = q.y;
      p.z = 0.01;
      m.points.push_back(p);
    }
    a.markers.push_back(m);
  }
  return a;
}

}  // namespace sim_ros
}  // namespace auriga_trailers
