#!/usr/bin/python3
"""rostest: a sensor fault injected by the simulator (test/faults/*.yaml) while the vehicle backs
up; measures what the ADAS does, against the ground truth.

Parameters: ~fault (name), ~fault_time [s], ~fault_duration [s] (-1: the fault stays),
~observe [s after the fault], ~expect_reason (AdasState stop reason, -1 = the ADAS must keep
driving), ~max_time_to_stop [s], ~max_distance [m] (0.3) after the fault. The simulated driver
releases the pedal when the dashboard asks for it (WAITING_PEDAL_RELEASE), so after a transient fault the vehicle moves again, never before.
Prints: time to the stop (reason reported), time to zero command, time to standstill, distance
travelled after the fault, largest true hitch angle reached against its limit.
"""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry

from adas_haptics.msg import AdasState

PKG = "auriga_bringup"
DEG = 180.0 / math.pi


def yaw(m):
    q = m.pose.pose.orientation
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class SensorFault(unittest.TestCase):
    def setUp(self):
        self.states = []  # (t, reason, stopped, cmd_v, cmd_w, detail, limits)
        self.truth = {}  # unit -> [(t, x, y, yaw, v)]
        rospy.Subscriber("adas/state", AdasState, self.on_state, queue_size=200)
        for unit in ("base_link", "trailer_1", "trailer_2"):
            self.truth[unit] = []
            rospy.Subscriber("ground_truth/" + unit, Odometry, self.on_truth, unit, queue_size=200)

    def on_state(self, m):
        self.states.append((m.header.stamp.to_sec(), m.stop_reason, m.stopped, m.cmd_v, m.cmd_w,
                            m.stop_detail, list(m.hitch_limits)))

    def on_truth(self, m, unit):
        self.truth[unit].append((m.header.stamp.to_sec(), m.pose.pose.position.x,
                                 m.pose.pose.position.y, yaw(m), m.twist.twist.linear.x))

    def true_hitches(self, t0, t1):
        """Largest |beta_i| of the ground truth in [t0, t1], per hitch."""
        units = ["base_link", "trailer_1", "trailer_2"]
        series = [{round(s[0], 3): s[3] for s in self.truth[u] if t0 <= s[0] <= t1} for u in units]
        common = set(series[0]).intersection(*series[1:])
        peaks = [0.0, 0.0]
        for t in common:
            for i in range(2):
                b = math.atan2(math.sin(series[i][t] - series[i + 1][t]),
                               math.cos(series[i][t] - series[i + 1][t]))
                peaks[i] = max(peaks[i], abs(b))
        return peaks

    def test_fault(self):
        name = rospy.get_param("~fault")
        t_fault = rospy.get_param("~fault_time")
        observe = rospy.get_param("~observe")
        expect = rospy.get_param("~expect_reason")
        max_stop = rospy.get_param("~max_time_to_stop")
        duration = rospy.get_param("~fault_duration", -1.0)
        deadline = rospy.Time.now() + rospy.Duration(90.0)  # simulated time
        while not rospy.is_shutdown() and (not self.states or self.states[-1][0] < t_fault + observe):
            rospy.sleep(0.1)
            self.assertLess(rospy.Time.now(), deadline, "simulation did not reach the fault")
        tractor = self.truth["base_link"]
        before = [s for s in tractor if t_fault - 0.5 <= s[0] <= t_fault]
        early = next((s for s in self.states if s[2] and s[1] != AdasState.NO_DIRECTION and
                      s[0] < t_fault), None)
        self.assertTrue(before and abs(before[-1][4]) > 0.1,
                        "%s: the vehicle was not moving when the fault came (%d ground-truth "
                        "samples in the 0.5 s before it, last %s; first stop before it: %s; last "
                        "state before it: %s)" % (name, len(before), before[-1:], early,
                                                  [s for s in self.states if s[0] < t_fault][-1:]))
        after = [s for s in self.states if s[0] >= t_fault]
        limits = after[0][6]
        peaks = self.true_hitches(t_fault, t_fault + observe)
        if expect < 0:
            stops = [s for s in after if s[2]]
            self.assertEqual(stops, [], "%s: the ADAS stopped: %s" % (name, stops[:1]))
            print("\n%s: no stop (as expected); largest hitch %.1f / %.1f deg, %.1f / %.1f deg" % (
                name, peaks[0] * DEG, limits[0] * DEG, peaks[1] * DEG, limits[1] * DEG))
            return
        stop = next((s for s in after if s[2] and s[1] == expect), None)
        other = next((s for s in after if s[2]), None)
        self.assertIsNotNone(stop, "%s: no stop with reason %d (first stop: %s)" % (name, expect, other))
        self.assertEqual(other[1], expect, "%s: first stop reason %d: %s" % (name, other[1], other[5]))
        t_zero = next(s[0] for s in after if s[0] >= stop[0] and s[3] == 0 and s[4] == 0)
        seg = [s for s in tractor if s[0] >= t_fault]
        still = next((s[0] for s in seg if s[0] >= t_zero and abs(s[4]) < 0.01), float("nan"))
        dist = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(seg, seg[1:]) if b[0] <= still)
        print("\n%s: stop '%s' after %.3f s, zero command after %.3f s, standstill after %.3f s, "
              "%.3f m travelled after the fault; largest hitch %.1f / %.1f deg, %.1f / %.1f deg" % (
                  name, stop[5], stop[0] - t_fault, t_zero - t_fault, still - t_fault, dist,
                  peaks[0] * DEG, limits[0] * DEG, peaks[1] * DEG, limits[1] * DEG))
        self.assertLessEqual(stop[0] - t_fault, max_stop, "%s: stop too late" % name)
        self.assertLessEqual(t_zero - stop[0], 0.011, "%s: command not zero at the stop" % name)
        self.assertFalse(math.isnan(still), "%s: the vehicle did not come to a standstill" % name)
        self.assertLessEqual(dist, rospy.get_param("~max_distance", 0.3),
                             "%s: travelled too far after the fault" % name)
        for i in range(2):
            self.assertLess(peaks[i], limits[i], "%s: hitch_%d reached its limit" % (name, i + 1))
        late = [s for s in after if s[0] > stop[0]]
        moving = [s for s in late if s[3] != 0 or s[4] != 0]
        if duration < 0:  # the fault stays: so does the stop, whatever the driver does
            self.assertEqual(moving, [], "%s: moved again: %s" % (name, moving[:1]))
            self.assertTrue(all(s[1] == expect for s in late),
                            "%s: the stop reason changed while the fault stays" % name)
            return
        # transient: no motion before the sensor is back, then only after a pedal release
        self.assertTrue(moving, "%s: never moved again after the sensor came back" % name)
        t_back = t_fault + duration
        self.assertGreaterEqual(moving[0][0], t_back, "%s: moved during the fault" % name)
        waited = [s for s in late if s[0] < moving[0][0] and s[1] == AdasState.WAITING_PEDAL_RELEASE]
        self.assertTrue(waited, "%s: moved again without a pedal release" % name)
        print("%s: sensor back at %.3f s, moving again %.3f s later (after the pedal release)" % (
            name, duration, moving[0][0] - t_back))


if __name__ == "__main__":
    rospy.init_node("test_sensor_faults")
    rostest.rosrun(PKG, "sensor_faults", SensorFault)
