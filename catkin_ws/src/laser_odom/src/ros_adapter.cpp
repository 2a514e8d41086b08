#include "laser_odom/ros_adapter.h"

#include <auriga_common/ros_params.h>
#include <mrpt/ros1bridge/laser_scan.h>
#include <mrpt/ros1bridge/pose.h>
#include <ros/console.h>
#include <ros/param.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace laser_odom {
namespace {
/// [s] the constant-velocity prior (ICP_ONLY) is the mean motion of the outputs of this window
constexpr double kVelocityWindow = 0.25;
/// accepted scan stamps kept for the laser's silence (ODOM_ONLY)
constexpr size_t kScanStampsKept = 256;
/// intervals after which a sensor's rate counts as known (receiptTimeout)
constexpr size_t kKnownRate = 5;

std::string seconds(double s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << s;
  return os.str();
}
}  // namespace

const std::vector<auriga_common::FieldSpec<AdapterParams>>& adapterSpecs() {
  using A = AdapterParams;
  using auriga_common::Range;
  static const std::vector<auriga_common::FieldSpec<A>> specs = {
      {"transform_tolerance",
       {"s", Range::closed(0.0, 10.0)},
       &A::transform_tolerance,
       "map->odom is stamped scan time + this"},
      {"odom_buffer_duration",
       {"s", Range::closed(0.1, 600.0)},
       &A::odom_buffer_duration,
       "odometry history kept"},
      {"max_scan_wait",
       {"s", Range::closed(0.0, 10.0)},
       &A::max_scan_wait,
       "a scan waits at most this for odometry"},
      {"scan_timeout",
       {"s", Range::closed(0.02, 10.0)},
       &A::scan_timeout,
       "no scan for longer: ODOM_ONLY"},
      {"odom_timeout",
       {"s", Range::closed(0.02, 10.0)},
       &A::odom_timeout,
       "no odometry for longer: ICP_ONLY"},
      {"outage_periods",
       {"", Range::closed(1.0, 100.0)},
       &A::outage_periods,
       "a sensor's timeout in its typical intervals"},
  };
  return specs;
}

std::vector<std::string> validate(const AdapterParams& p) {
  std::vector<std::string> e;
  auto frame = [&](const char* key, const std::string& v) {
    if (v.empty() || v.find(' ') != std::string::npos || v[0] == '/')
      e.push_back(std::string("laser_odom parameter '") + key + "' = '" + v +
                  "' is not a valid frame id (non-empty, no spaces, no leading '/')");
  };
  frame("map_frame", p.map_frame);
  frame("odom_frame", p.odom_frame);
  frame("base_frame", p.base_frame);
  for (const auto& s : adapterSpecs())
    for (const auto& problem : auriga_common::fieldProblems(p, {s}))
      e.push_back("laser_odom parameter " + problem + " (" + s.doc + ")");
  if (p.map_frame == p.odom_frame || p.odom_frame == p.base_frame || p.map_frame == p.base_frame)
    e.push_back("laser_odom parameters 'map_frame', 'odom_frame', 'base_frame' must differ");
  return e;
}

namespace {
void validateOrThrow(const AdapterParams& p) {
  const auto errors = validate(p);
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  throw ParamError(msg);
}
}  // namespace

AdapterParams readAdapterParams(auriga_common::YamlSection& section) {
  AdapterParams a;
  a.map_frame = section.text("map_frame", a.map_frame);
  a.odom_frame = section.text("odom_frame", a.odom_frame);
  a.base_frame = section.text("base_frame", a.base_frame);
  a.publish_tf = section.flag("publish_tf", a.publish_tf);
  auriga_common::readFields(section, a, adapterSpecs());
  try {
    validateOrThrow(a);
  } catch (const ParamError& e) {
    throw ParamError(section.source() + ": " + e.what());
  }
  return a;
}

void loadParamsYaml(const std::string& path, IcpOdometryParams& core, AdapterParams& adapter) {
  auriga_common::YamlSection top(auriga_common::loadYamlFile(path, "laser_odom parameters"), "",
                                 path);
  core = readParams(top);
  adapter = readAdapterParams(top);
  top.rejectUnknown();
}

void loadParamsFromRos(const ros::NodeHandle& pnh, IcpOdometryParams& core,
                       AdapterParams& adapter) {
  namespace pp = auriga_common::ros_params;
  // every key of the private namespace must be one of the two tables' or the string parameters
  // diagnostic_period: read by diagnostic_updater (the nodelet's /diagnostics)
  std::set<std::string> known{"icp_algorithm", "vehicle_file", "diagnostic_period"};
  for (const auto& s : paramSpecs()) known.insert(s.key);
  for (const auto& k : adapterKeys()) known.insert(k);
  const std::string ns = pnh.getNamespace() + "/";
  std::vector<std::string> names;
  ros::param::getParamNames(names);
  for (const auto& n : names) {
    if (n.compare(0, ns.size(), ns) != 0) continue;
    const std::string k = n.substr(ns.size());
    if (k.find('/') == std::string::npos && !known.count(k))
      throw ParamError("laser_odom parameter '" + k +
                       "' is unknown (misspelt?); see config/laser_odom.yaml for the keys");
  }
  core = IcpOdometryParams();
  pp::readFields(pnh, core, paramSpecs());
  pp::get(pnh, "icp_algorithm", core.icp_algorithm);
  pp::get(pnh, "vehicle_file", core.vehicle_file);
  completeParams(core);
  adapter = AdapterParams();
  pp::get(pnh, "map_frame", adapter.map_frame);
  pp::get(pnh, "odom_frame", adapter.odom_frame);
  pp::get(pnh, "base_frame", adapter.base_frame);
  pp::get(pnh, "publish_tf", adapter.publish_tf);
  pp::readFields(pnh, adapter, adapterSpecs());
  validateOrThrow(adapter);
}

std::string convertScan(const sensor_msgs::LaserScan& msg,
                        const mrpt::poses::CPose3D& laser_in_base,
                        mrpt::obs::CObservation2DRangeScan& out) {
  const size_t n = msg.ranges.size();
  if (n < 2) return "scan has " + std::to_string(n) + " ranges (at least 2 needed)";
  if (!std::isfinite(msg.angle_min) || !std::isfinite(msg.angle_increment) ||
      msg.angle_increment == 0.0f)
    return "scan has a non-finite angle_min or a zero/non-finite angle_increment";
  if (!std::isfinite(msg.range_max) || !(msg.range_max > msg.range_min) || msg.range_min < 0.0f)
    return "scan has an invalid [range_min, range_max]";
  const double span = static_cast<double>(msg.angle_increment) * static_cast<double>(n - 1);
  if (std::abs(span) > 2.0 * M_PI + 1e-3) return "scan spans more than 360 deg";
  // Re-centre the scan about the laser's x axis (fromROS assumes [-fov/2, fov/2]) and make it
  // counter-clockwise; the centre offset goes into the sensor pose.
  sensor_msgs::LaserScan m = msg;
  double centre = msg.angle_min + 0.5 * span;
  if (msg.angle_increment < 0.0f) std::reverse(m.ranges.begin(), m.ranges.end());
  m.angle_increment = static_cast<float>(std::abs(span) / static_cast<double>(n - 1));
  m.angle_min = static_cast<float>(-0.5 * std::abs(span));
  m.angle_max = -m.angle_min;
  const mrpt::poses::CPose3D shift(0, 0, 0, centre, 0, 0);
  if (!mrpt::ros1bridge::fromROS(m, laser_in_base + shift, out)) return "fromROS failed";
  if (out.getScanSize() != n) return "fromROS returned a scan of another size";
  // fromROS maps MRPT index i to ROS index floor(i * step / step): guard against the float
  // rounding that could turn i into i - 1 by re-copying the ranges in order.
  for (size_t i = 0; i < n; ++i) {
    const float r = m.ranges[i];
    out.setScanRange(i, r);
    out.setScanRangeValidity(i, std::isfinite(r) && r >= m.range_min && r < m.range_max);
  }
  return "";
}

mrpt::poses::CPose3D toCPose3D(const geometry_msgs::Transform& t) {
  geometry_msgs::Pose p;
  p.position.x = t.translation.x;
  p.position.y = t.translation.y;
  p.position.z = t.translation.z;
  p.orientation = t.rotation;
  return mrpt::ros1bridge::fromROS(p);
}

LaserOdomRos::LaserOdomRos(const IcpOdometryParams& core, const AdapterParams& adapter)
    : core_params_(core),
      params_(adapter),
      core_(core),
      odom_(adapter.odom_buffer_duration),
      recorder_(core.record_period),
      velocity_(core, kVelocityWindow) {
  const auto errors = validate(adapter);
  if (!errors.empty()) throw ParamError(errors.front());
}

std::string LaserOdomRos::addOdom(const nav_msgs::Odometry& msg, std::optional<double> receipt) {
  ++odom_received_;
  std::string refused = acceptOdom(msg, receipt);
  if (!refused.empty()) ++odom_refused_;
  return refused;
}

std::string LaserOdomRos::addScan(const sensor_msgs::LaserScan& msg,
                                  const mrpt::poses::CPose3D& laser_in_base,
                                  std::optional<double> receipt) {
  ++scans_received_;
  std::string refused = acceptScan(msg, laser_in_base, receipt);
  if (!refused.empty()) ++scans_refused_;
  return refused;
}

LaserOdomHealth LaserOdomRos::health() const {
  LaserOdomHealth h;
  if (!output_status_.empty()) h.status = output_status_;
  h.degraded = output_warn_;
  h.mode = mode_ == SensorMode::kOdomOnly  ? "ODOM_ONLY"
           : mode_ == SensorMode::kIcpOnly ? "ICP_ONLY"
                                           : "NORMAL";
  h.scans = scans_received_;
  h.scans_refused = scans_refused_;
  h.odom = odom_received_;
  h.odom_refused = odom_refused_;
  h.dropped = dropped_;
  h.stamp_glitches = stamp_glitches_;
  const bool known = now_ > -1e299;
  h.now = known ? now_ : LaserOdomHealth::kUnknown;
  if (known && scan_receipt_ > -1e299) h.since_scan = now_ - scan_receipt_;
  if (known && odom_receipt_ > -1e299) h.since_odom = now_ - odom_receipt_;
  h.scan_interval = scan_period_.typical();
  h.odom_interval = odom_period_.typical();
  h.scan_timeout = scanTimeout();
  h.odom_timeout = odomTimeout();
  h.last_icp = last_icp_;
  h.last_icp_wall = last_icp_wall_;
  if (core_.initialised()) {
    h.points = core_.last().points;
    h.correspondences = core_.last().correspondences;
    h.goodness = core_.last().goodness;
  }
  return h;
}

Estimate LaserOdomRos::match(const Pending& s, const Pose2D& odom,
                             const std::optional<MotionPrior>& prior) {
  const auto start = std::chrono::steady_clock::now();
  Estimate e = core_.process(s.stamp, s.obs, odom, prior);
  last_icp_wall_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  last_icp_ = s.stamp;
  return e;
}

std::string LaserOdomRos::acceptOdom(const nav_msgs::Odometry& msg, std::optional<double> receipt) {
  const double t = msg.header.stamp.toSec();
  if (receipt && std::isfinite(*receipt)) {  // any message shows that odometry is arriving
    odom_receipt_ = std::max(odom_receipt_, *receipt);
    now_ = std::max(now_, *receipt);
  }
  use_receipts_ = use_receipts_ || receipt.has_value();
  const auto& q = msg.pose.pose.orientation;
  const double qn = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!std::isfinite(qn) || std::abs(qn - 1.0) > 1e-3) return "odometry has a non-unit orientation";
  const Pose2D p = fromPoseMsg(msg.pose.pose);
  if (!std::isfinite(t) || !toVector(p).allFinite())
    return "odometry has a non-finite stamp or pose";
  if (odom_held_) {
    if (t > odom_held_->first) {
      confirmHeldOdom();  // the stream goes on after it
    } else if (t > odom_.newest()) {
      // stamped between the held pose and the one before it: the held stamp was a glitch
      ++stamp_glitches_;
      glitch_note_ = "odometry stamped t=" + seconds(odom_held_->first) +
                     " s dropped: later odometry is stamped before it (a clock's glitch)";
      odom_held_.reset();
    } else {
      return "odometry at t=" + std::to_string(t) +
             " s is not newer than t=" + std::to_string(odom_.newest()) + " s";
    }
  }
  if (!odom_.empty() && !(t > odom_.newest()))
    return "odometry at t=" + std::to_string(t) +
           " s is not newer than t=" + std::to_string(odom_.newest()) + " s";
  if (aheadOfBoth(t, odom_.empty() ? std::nullopt : std::optional<double>(odom_.newest()),
                  newestScanStamp(), odomTimeout())) {
    odom_held_ = std::make_pair(t, p);  // until a later message confirms or contradicts it
    return "";
  }
  addConfirmedOdom(t, p);
  return "";
}

void LaserOdomRos::addConfirmedOdom(double t, const Pose2D& p) {
  if (!use_receipts_) {  // without receipt times, a message's stamp stands for its receipt
    odom_receipt_ = std::max(odom_receipt_, t);
    now_ = std::max(now_, t);
  }
  const bool had = !odom_.empty();
  const double newest = odom_.newest();
  const double timeout = odomTimeout();
  if (!odom_.add(t, p)) return;
  odom_period_.add(t);
  if (had && t - newest > timeout) odom_gap_ = t - newest;
  // waiting scans stamped far ahead are confirmed by odometry of their time
  const double scan_timeout = scanTimeout();
  for (auto& s : scans_)
    if (!s.confirmed && s.stamp <= t + scan_timeout) confirmScan(s);
}

void LaserOdomRos::confirmHeldOdom() {
  if (!odom_held_) return;
  const auto held = *odom_held_;
  odom_held_.reset();
  addConfirmedOdom(held.first, held.second);
}

void LaserOdomRos::confirmScan(Pending& s) {
  s.confirmed = true;
  if (!use_receipts_) {
    scan_receipt_ = std::max(scan_receipt_, s.stamp);
    now_ = std::max(now_, s.stamp);
  }
  scan_stamps_.insert(std::upper_bound(scan_stamps_.begin(), scan_stamps_.end(), s.stamp), s.stamp);
  while (scan_stamps_.size() > kScanStampsKept) scan_stamps_.pop_front();
  scan_period_.add(s.stamp);  // (a late scan, older than the newest, adds no interval)
}

bool LaserOdomRos::aheadOfBoth(double t, std::optional<double> own_previous,
                               std::optional<double> other_newest, double timeout) const {
  return own_previous && t - *own_previous > timeout &&
         (!other_newest || t - *other_newest > timeout);
}

std::optional<double> LaserOdomRos::newestScanStamp() const {
  if (scan_stamps_.empty()) return std::nullopt;
  return scan_stamps_.back();
}

double LaserOdomRos::receiptTimeout(const SensorPeriod& period, double configured) const {
  // until the sensor has shown its rate, the whole configured timeout; then half of it (so that
  // the transport's lag of the last message before an outage does not hold up its detection),
  // or more for a sensor whose own rate needs more
  if (period.intervals() < kKnownRate) return period.timeout(configured, params_.outage_periods);
  return period.timeout(0.5 * configured, params_.outage_periods);
}

double LaserOdomRos::scanTimeout() const {
  return scan_period_.timeout(params_.scan_timeout, params_.outage_periods);
}

double LaserOdomRos::odomTimeout() const {
  return odom_period_.timeout(params_.odom_timeout, params_.outage_periods);
}

double LaserOdomRos::newestQueued() const {
  for (auto it = scans_.rbegin(); it != scans_.rend(); ++it)
    if (it->confirmed) return it->stamp;
  return scans_.empty() ? -1e300 : scans_.front().stamp;
}

double LaserOdomRos::newestScanAtOrBefore(double t) const {
  const auto it = std::upper_bound(scan_stamps_.begin(), scan_stamps_.end(), t);
  return it == scan_stamps_.begin() ? -1e300 : *std::prev(it);
}

std::string LaserOdomRos::acceptScan(const sensor_msgs::LaserScan& msg,
                                     const mrpt::poses::CPose3D& laser_in_base,
                                     std::optional<double> receipt) {
  Pending p;
  p.stamp = msg.header.stamp.toSec();
  if (receipt && std::isfinite(*receipt)) {  // any message shows that the laser is arriving
    scan_receipt_ = std::max(scan_receipt_, *receipt);
    now_ = std::max(now_, *receipt);
  }
  use_receipts_ = use_receipts_ || receipt.has_value();
  if (!std::isfinite(p.stamp)) return "scan has a non-finite stamp";
  if (core_.initialised() && p.stamp <= core_.last().stamp)
    return "scan at t=" + std::to_string(p.stamp) +
           " s is not newer than the last processed one (t=" + std::to_string(core_.last().stamp) +
           " s)";
  for (const auto& q : scans_)
    if (q.stamp == p.stamp)
      return "scan at t=" + std::to_string(p.stamp) + " s repeats a waiting scan's stamp";
  const std::string err = convertScan(msg, laser_in_base, p.obs);
  if (!err.empty()) return err;
  // a held odometry pose is confirmed by a scan of its time
  if (odom_held_ && p.stamp >= odom_held_->first - odomTimeout()) confirmHeldOdom();
  // waiting scans stamped far ahead: confirmed by a later scan stamped after them, dropped as a
  // clock's glitch when a later scan is stamped before them
  for (auto it = scans_.begin(); it != scans_.end();) {
    if (it->confirmed) {
      ++it;
    } else if (p.stamp > it->stamp) {
      confirmScan(*it);
      ++it;
    } else {
      ++stamp_glitches_;
      glitch_note_ = "scan stamped t=" + seconds(it->stamp) +
                     " s dropped: a later scan is stamped before it (a clock's glitch)";
      it = scans_.erase(it);
    }
  }
  const std::optional<double> odom_newest =
      odom_.empty() ? std::nullopt : std::optional<double>(odom_.newest());
  const bool confirmed = !aheadOfBoth(p.stamp, newestScanStamp(), odom_newest, scanTimeout());
  // in time order: a late scan takes its place before the newer waiting ones
  const auto pos = std::upper_bound(scans_.begin(), scans_.end(), p.stamp,
                                    [](double t, const Pending& q) { return t < q.stamp; });
  p.confirmed = false;
  const auto it = scans_.insert(pos, std::move(p));
  if (confirmed) confirmScan(*it);
  return "";
}

bool LaserOdomRos::processOne(bool final_flush, std::vector<ScanOutputs>& out) {
  if (scans_.empty()) return false;
  Pending& s = scans_.front();
  if (!s.confirmed && !final_flush) return false;  // far ahead of both sensors: a glitch?
  Pose2D odom;
  double gap = 0.0;
  const bool covered = odom_.at(s.stamp, odom, &gap);
  // Matched without odometry (ICP_ONLY): a scan inside a gap of odometry longer than its
  // timeout (interpolating across it would be a guess; a scan at an odometry pose's own time is
  // in no gap), or a scan newer than odometry silent for longer than its timeout, in stamps and
  // in receipts, once it has waited max_scan_wait for it or once ICP_ONLY has begun. Odometry that
  // is only late (stamped behind the scans but still arriving: a loaded machine, a recorder's
  // burst) is waited for. Scans stamped far ahead of both sensors and not yet confirmed do not
  // count.
  const double newest = newestQueued();
  const bool waited_out = newest - s.stamp > params_.max_scan_wait;
  const double silence = covered ? gap : newest - odom_.newest();
  const double timeout = odomTimeout();
  const bool not_received =
      now_ - odom_receipt_ > receiptTimeout(odom_period_, params_.odom_timeout);
  const bool silent = core_.initialised() && !odom_.empty() && silence > timeout &&
                      (covered || (s.stamp > odom_.newest() && not_received &&
                                   (waited_out || mode_ == SensorMode::kIcpOnly)));
  if (covered && !silent) {
    const double since = core_.initialised() ? s.stamp - core_.last().stamp : 0.0;
    std::optional<MotionPrior> prior;
    if (reanchor_ && odom_ref_)  // scans stopped as odometry came back: odometry from there
      prior = MotionPrior{between(*odom_ref_, odom), 1.0, true};
    else if (reanchor_)  // the core's odometry reference is from before the silence
      prior = MotionPrior{velocity_.increment(since), core_params_.fallback_cov_inflation, false};
    const Estimate e = match(s, odom, prior);
    if (mode_ == SensorMode::kOdomOnly)
      notice_ = "scans back after " + seconds(since) + " s" +
                (e.status == MatchStatus::kFallback ? "" : ": scan matching again");
    else if (mode_ == SensorMode::kIcpOnly)
      notice_ = "odometry back after " + seconds(odom_gap_) + " s: odometry prior again";
    mode_ = SensorMode::kNormal;
    reanchor_ = false;
    odom_ref_.reset();
    scans_.pop_front();
    emit(e, out);
    return true;
  }
  if (silent) {
    Pose2D last_odom;  // the odometry reference: the last pose before the silence
    if (!odom_.before(s.stamp, last_odom)) last_odom = core_.last().odom;
    const MotionPrior prior{velocity_.increment(s.stamp - core_.last().stamp),
                            core_params_.fallback_cov_inflation, false};
    const Estimate e = match(s, last_odom, prior);
    if (mode_ != SensorMode::kIcpOnly) {
      mode_ = SensorMode::kIcpOnly;
      mode_detail_ = "no odometry for " + seconds(silence) + " s (timeout " + seconds(timeout) +
                     " s): scan matching alone (constant-velocity prior)";
    }
    reanchor_ = true;
    odom_ref_.reset();
    scans_.pop_front();
    emit(e, out);
    return true;
  }
  // dropped: older than the odometry history, or waiting while the scans run more than the
  // odometry history ahead (odometry that far behind cannot be waited for)
  const bool too_old = !odom_.empty() && s.stamp < odom_.oldest();
  const bool too_far = newest - s.stamp > params_.odom_buffer_duration;
  if (too_old || too_far || final_flush) {
    ++dropped_;
    scans_.pop_front();
    return true;
  }
  return false;  // wait for odometry
}

std::vector<ScanOutputs> LaserOdomRos::processReady(std::optional<double> now) {
  if (now && std::isfinite(*now)) now_ = std::max(now_, *now);
  std::vector<ScanOutputs> out;
  while (processOne(false, out)) {
  }
  deadReckon(out);
  return out;
}

void LaserOdomRos::deadReckon(std::vector<ScanOutputs>& out) {
  if (!core_.initialised() || odom_.empty()) return;
  if (mode_ != SensorMode::kOdomOnly) {
    // the laser's silence up to the newest odometry (a scan stamped ahead of all odometry says
    // nothing of the laser at that time), and no scan received for that long either (scans that
    // are only late are waited for); no scan at all before it prints as 1e9 s
    const double silence = odom_.newest() - newestScanAtOrBefore(odom_.newest());
    const double timeout = scanTimeout();
    const double not_received = receiptTimeout(scan_period_, params_.scan_timeout);
    if (!(silence > timeout) || !(now_ - scan_receipt_ > not_received)) return;
    mode_ = SensorMode::kOdomOnly;
    mode_detail_ = "no scan for " + seconds(std::min(silence, 1e9)) + " s (timeout " +
                   seconds(timeout) + " s): odometry only";
  }
  const Estimate& anchor = core_.last();
  if (reanchor_ && !odom_ref_) {
    // scans stopped as odometry came back: the last scan's odometry is unknown, the first pose
    // after it stands in for it
    const auto next = odom_.after(anchor.stamp);
    if (next.empty()) return;
    odom_ref_ = next.front().second;
  }
  const Pose2D ref = odom_ref_ ? *odom_ref_ : anchor.odom;
  for (const auto& [t, o] : odom_.after(prev_ ? prev_->stamp : anchor.stamp)) {
    Estimate e;
    e.stamp = t;
    e.odom = o;
    const Pose2D d = between(ref, o);
    e.pose = normalized(compose(anchor.pose, d));
    e.covariance =
        composeCovariance(anchor.pose, anchor.covariance, d, core_.odomIncrementCovariance(d));
    e.status = MatchStatus::kOdomOnly;
    e.detail = mode_detail_;
    out.push_back(makeOutputs(e));
  }
}

void LaserOdomRos::emit(const Estimate& e, std::vector<ScanOutputs>& out) {
  // a scan that arrived after outputs made from odometry alone with later stamps (ODOM_ONLY)
  // updates the core only: the outputs stay in time order
  if (prev_ && e.stamp <= prev_->stamp) return;
  out.push_back(makeOutputs(e));
}

std::vector<ScanOutputs> LaserOdomRos::flush() {
  std::vector<ScanOutputs> out;
  while (processOne(true, out)) {
  }
  return out;
}

ScanOutputs LaserOdomRos::makeOutputs(const Estimate& e) {
  ScanOutputs o;
  o.estimate = e;
  velocity_.add(e.stamp, e.pose);
  const ros::Time stamp(e.stamp);
  o.odom.header.stamp = stamp;
  o.odom.header.frame_id = params_.map_frame;
  o.odom.child_frame_id = params_.base_frame;
  o.odom.pose.pose = toPoseMsg(e.pose);
  auto& c = o.odom.pose.covariance;  // row-major 6x6 of (x, y, z, roll, pitch, yaw)
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c[idx[r] * 6 + idx[k]] = e.covariance(r, k);
  c[2 * 6 + 2] = c[3 * 6 + 3] = c[4 * 6 + 4] = 1e-9;  // planar: z, roll, pitch held at 0
  if (prev_ && e.stamp > prev_->stamp) {
    // twist of base_link from the odometry increment: the laser corrects the pose, and
    // differentiating its sub-millimetre corrections at 75 Hz would only add noise; without
    // odometry (ICP_ONLY), the bounded velocity of the poses (VelocityEstimator)
    Pose2D d = between(prev_->odom, e.odom);  // in the previous base frame
    double dt = e.stamp - prev_->stamp;
    if (!e.odometry_prior || !prev_->odometry_prior) {
      const Velocity& v = velocity_.velocity();
      dt = std::max(dt, core_params_.min_prior_dt);
      d = normalized({v.vx * dt, v.vy * dt, v.w * dt});
    }
    o.odom.twist.twist.linear.x = d.x / dt;
    o.odom.twist.twist.linear.y = d.y / dt;
    o.odom.twist.twist.angular.z = d.theta / dt;
    const Eigen::Matrix3d q = core_.odomIncrementCovariance(d) / (dt * dt);
    auto& tc = o.odom.twist.covariance;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) tc[idx[r] * 6 + idx[k]] = q(r, k);
    tc[2 * 6 + 2] = tc[3 * 6 + 3] = tc[4 * 6 + 4] = 1e-9;
  }
  o.pose.header = o.odom.header;
  o.pose.pose = o.odom.pose;

  const Pose2D map_to_odom = normalized(compose(e.pose, inverse(e.odom)));
  o.map_to_odom.header.stamp = ros::Time(e.stamp + params_.transform_tolerance);
  o.map_to_odom.header.frame_id = params_.map_frame;
  o.map_to_odom.child_frame_id = params_.odom_frame;
  const auto pm = toPoseMsg(map_to_odom);
  o.map_to_odom.transform.translation.x = pm.position.x;
  o.map_to_odom.transform.translation.y = pm.position.y;
  o.map_to_odom.transform.rotation = pm.orientation;

  for (const auto& r : recorder_.add(e.stamp, e.pose)) {
    geometry_msgs::PoseStamped ps;
    ps.header.stamp = ros::Time(r.stamp);
    ps.header.frame_id = params_.map_frame;
    ps.pose = toPoseMsg(r.pose);
    o.recorded.push_back(ps);
  }
  std::string state = toString(e.status);
  o.status = state;
  if (!e.detail.empty()) o.status += ": " + e.detail;
  if (!e.odometry_prior && mode_ == SensorMode::kIcpOnly) {
    o.status = "ICP_ONLY: " + mode_detail_ + (e.status == MatchStatus::kOk ? "" : "; " + o.status);
    if (velocity_.velocity().bounded)
      o.status +=
          "; the poses moved faster than max_speed/max_yaw_rate/max_acceleration allow: "
          "the prior is bounded";
    state = e.status == MatchStatus::kOk ? "ICP_ONLY" : "ICP_ONLY+" + state;
  } else if (!notice_.empty()) {  // the first output after a sensor came back
    o.status = state + ": " + notice_ + (e.detail.empty() ? "" : "; " + e.detail);
    notice_.clear();
  }
  o.warn = state != toString(MatchStatus::kOk) && state != toString(MatchStatus::kInitialised);
  // a change of state (not of the numbers in the detail) is what is reported
  output_status_ = o.status;
  output_warn_ = o.warn;
  o.status_changed = state != last_status_;
  last_status_ = state;
  prev_ = e;
  return o;
}
}  // namespace laser_odom
