#!/usr/bin/python3
"""rostest: an aggressive driver reversing with assistance (aggressive_reverse_*.test).

The simulated driver (SimDriver, mode aggressive) swings the wheel from lock to lock with full
torque and full pedal and holds each lock. With the ADAS no hitch may come within ~margin_deg of
its limit. Measured on the simulator's ground truth (/ground_truth/<unit> poses in `map`: the true
hitch angles beta_i = theta_{i-1} - theta_i), never on the ADAS's own sensors. The drive must have
happened for the test to mean anything: the wheel reached both locks and the last trailer travelled
at least ~min_distance.

Parameters: ~vehicle_file, ~duration [s of simulated time], ~margin_deg, ~min_distance [m],
~result_file (JSON of the measured margins; empty: none).
"""
import json
import math
import os
import sys
import threading
import unittest

import rospy
import rostest
import yaml
from adas_haptics.msg import DriverControls
from nav_msgs.msg import Odometry

PKG = "auriga_bringup"


def yaw(msg):
    q = msg.pose.pose.orientation
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class AggressiveReverse(unittest.TestCase):
    def test_no_hitch_within_the_margin(self):
        rospy.init_node("aggressive_reverse_test")
        vehicle = yaml.safe_load(open(rospy.get_param("~vehicle_file")))
        limits = [float(t["hitch_limit"]) for t in vehicle["trailers"]]
        n = len(limits)
        duration = rospy.get_param("~duration", 70.0)
        margin = rospy.get_param("~margin_deg", 2.0)
        min_distance = rospy.get_param("~min_distance", 10.0)
        result_file = rospy.get_param("~result_file", "")
        units = ["base_link"] + ["trailer_%d" % i for i in range(1, n + 1)]
        pending = {}  # stamp -> {unit: (yaw, x, y)}
        peak = [0.0] * n  # [deg] largest |beta_i|
        peak_at = [0.0] * n
        first_within = [None] * n  # [s] first time |beta_i| > limit_i - margin
        state = {"last": None, "distance": 0.0, "wheel_min": 0.0, "wheel_max": 0.0,
                 "wheel_limit": math.radians(60), "samples": 0}

        lock = threading.Lock()  # rospy runs each subscriber's callbacks in its own thread

        def on_pose(unit, msg):
            with lock:
                record(unit, msg)

        def record(unit, msg):
            stamp = msg.header.stamp.to_nsec()
            p = msg.pose.pose.position
            entry = pending.setdefault(stamp, {})
            entry[unit] = (yaw(msg), p.x, p.y)
            if len(entry) < len(units):
                return
            del pending[stamp]
            for old in [s for s in pending if s < stamp]:
                del pending[old]
            for i in range(1, n + 1):
                beta = math.degrees(math.remainder(entry[units[i - 1]][0] - entry[units[i]][0],
                                                   2 * math.pi))
                if abs(beta) > peak[i - 1]:
                    peak[i - 1] = abs(beta)
                    peak_at[i - 1] = msg.header.stamp.to_sec()
                if first_within[i - 1] is None and abs(beta) > limits[i - 1] - margin:
                    first_within[i - 1] = msg.header.stamp.to_sec()
            last = entry[units[n]][1:]
            if state["last"] is not None:
                state["distance"] += math.hypot(last[0] - state["last"][0],
                                                last[1] - state["last"][1])
            state["last"] = last
            state["samples"] += 1

        def on_controls(msg):
            with lock:
                controls(msg)

        def controls(msg):
            state["wheel_min"] = min(state["wheel_min"], msg.wheel_angle)
            state["wheel_max"] = max(state["wheel_max"], msg.wheel_angle)
            if msg.wheel_limit > 0:
                state["wheel_limit"] = msg.wheel_limit

        subs = [rospy.Subscriber("ground_truth/" + u, Odometry,
                                 lambda m, u=u: on_pose(u, m), queue_size=500) for u in units]
        subs.append(rospy.Subscriber("wheel/controls", DriverControls, on_controls,
                                     queue_size=100))
        while not rospy.is_shutdown() and rospy.get_time() < duration:
            rospy.sleep(0.5)
        for sub in subs:
            sub.unregister()
        lock.acquire()
        margins = [lim - p for lim, p in zip(limits, peak)]
        result = {"vehicle": vehicle.get("name"), "duration": rospy.get_time(),
                  "samples": state["samples"], "distance_last_trailer": state["distance"],
                  "wheel_range_deg": [math.degrees(state["wheel_min"]),
                                      math.degrees(state["wheel_max"])],
                  "limit_deg": limits, "peak_deg": peak, "peak_time": peak_at,
                  "first_within_margin_time": first_within,
                  "margin_deg": margins, "required_margin_deg": margin}
        print("[aggressive_reverse] %s" % json.dumps(result), file=sys.stderr)
        if result_file:
            try:
                os.makedirs(os.path.dirname(result_file) or ".", exist_ok=True)
                with open(result_file, "w") as f:
                    json.dump(result, f, indent=2)
            except OSError as e:
                print("[aggressive_reverse] cannot write %s: %s" % (result_file, e),
                      file=sys.stderr)
        # The drive happened: the wheel at both locks, the train moved.
        lock = 0.95 * state["wheel_limit"]
        self.assertGreater(state["samples"], 100 * duration * 0.5, "too few ground-truth samples")
        self.assertGreaterEqual(state["wheel_max"], lock, "the wheel never reached the left lock")
        self.assertLessEqual(state["wheel_min"], -lock, "the wheel never reached the right lock")
        self.assertGreater(state["distance"], min_distance,
                           "the last trailer travelled only %.1f m" % state["distance"])
        for i, (m, p, lim) in enumerate(zip(margins, peak, limits)):
            self.assertGreaterEqual(
                m, margin, "hitch %d reached %.2f deg of its %.1f deg limit (margin %.2f deg < "
                "%.1f deg; within the margin first at t = %.1f s)"
                % (i + 1, p, lim, m, margin, first_within[i] or -1.0))


if __name__ == "__main__":
    rostest.rosrun(PKG, "aggressive_reverse", AggressiveReverse)
