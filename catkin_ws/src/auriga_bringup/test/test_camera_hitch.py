#!/usr/bin/python3
"""Rostest node of camera_hitch.test: /camera_hitch/hitch_angles against the true hitch angles
(from /ground_truth/<unit> headings: beta_i = theta_{i-1} - theta_i) before the fault (RMS, worst,
latency = arrival - image stamp, simulated time), then the draw-wire sensor of hitch 2 stuck at
fault_time: the ADAS must stop with HITCH_DISAGREE (11) within max_time_to_find of the stuck
reading being disagree_deg off the truth.
No-fault mode (fault_time < 0; camera_hitch_lane.test, a lane experiment): the accuracy over
`observe` s of simulated time, and no HITCH_DISAGREE stop at all (no false stop), the hitch angles
from the draw-wire sensors throughout (AdasState.hitch_source)."""
import bisect
import math
import sys
import unittest

import rospy
import rostest
from adas_haptics.msg import AdasState
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import String

HITCH_DISAGREE = 11


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


class CameraHitchTest(unittest.TestCase):
    def test_camera_hitch(self):
        fault_time = rospy.get_param("~fault_time")
        observe = rospy.get_param("~observe")
        units = ["base_link", "trailer_1", "trailer_2"]
        truth = {u: ([], []) for u in units}  # stamps, headings
        camera = []  # (stamp, arrival, name, angle, confidence)
        states = []  # (time, reason, detail, hitch_source)
        wire = []  # (stamp, beta_2) draw-wire

        def gt(u):
            def cb(m):
                truth[u][0].append(m.header.stamp.to_sec())
                truth[u][1].append(yaw(m.pose.pose.orientation))
            return cb

        subs = [rospy.Subscriber("/ground_truth/" + u, Odometry, gt(u), queue_size=500) for u in units]

        def on_cam(m):
            now = rospy.Time.now().to_sec()
            for i, n in enumerate(m.name):
                camera.append((m.header.stamp.to_sec(), now, n, m.position[i], m.effort[i]))

        def on_state(m):
            states.append((m.header.stamp.to_sec(), m.stop_reason, m.stop_detail, m.hitch_source,
                           m.stopped, m.v_s, m.pedal, m.hitch_degraded))

        def on_wire(m):
            if len(m.position) >= 2:
                wire.append((m.header.stamp.to_sec(), m.position[1]))

        subs.append(rospy.Subscriber("/camera_hitch/hitch_angles", JointState, on_cam, queue_size=100))
        subs.append(rospy.Subscriber("/adas/state", AdasState, on_state, queue_size=2000))
        subs.append(rospy.Subscriber("/hitch_angles", JointState, on_wire, queue_size=2000))
        # The lane referee's verdict (latched): a safety stop ends the experiment, so "completed"
        # also says that no stop was given (the test's own /adas/state copy may drop messages).
        diag = {}  # status name -> levels seen (the CameraHitch nodelet's, one per hitch camera)

        def on_diag(m):
            for st in m.status:
                if st.name.endswith(" camera") and "hitch_" in st.name:
                    diag.setdefault(st.name, []).append((ord(st.level) if isinstance(st.level, bytes) else st.level, st.message))

        subs.append(rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=50))
        expected = rospy.get_param("~expected_outcome", "")
        outcome = []
        subs.append(rospy.Subscriber("/experiment/outcome", String, lambda m: outcome.append(m.data)))
        no_fault = fault_time < 0
        end = (0.0 if no_fault else fault_time) + observe
        wall_limit = rospy.Time.now()
        while not rospy.is_shutdown() and (rospy.Time.now().to_sec() < end or not camera or
                                           (expected and not outcome)):
            rospy.sleep(0.1)
        for s in subs:  # a snapshot: the callbacks stop appending
            s.unregister()
        self.assertTrue(camera, "no /camera_hitch/hitch_angles message")

        def heading(u, t):
            s, h = truth[u]
            k = bisect.bisect_left(s, t)
            if k >= len(s) or (k > 0 and abs(s[k - 1] - t) < abs(s[k] - t)):
                k -= 1
            return h[k] if abs(s[k] - t) <= 0.011 else None

        def true_beta(i, t):
            a, b = heading(units[i - 1], t), heading(units[i], t)
            return None if a is None or b is None else wrap(a - b)

        # Accuracy and latency over the whole run (the cameras are not affected by the fault).
        for name in ("hitch_1", "hitch_2"):
            i = int(name[-1])
            errs, lat, frames, valid, seen = [], [], 0, 0, []
            for stamp, arrival, n, angle, conf in camera:
                if n != name or stamp < 1.0:
                    continue
                frames += 1
                if not (conf > 0 and math.isfinite(angle)):
                    continue
                valid += 1
                b = true_beta(i, stamp)
                if b is not None:
                    seen.append(b)
                    errs.append(angle - b)
                    lat.append(arrival - stamp)
            self.assertGreater(frames, 0, name)
            self.assertGreater(len(errs), 0.9 * frames, "%s: %d of %d frames with a reading" % (name, len(errs), frames))
            rms = math.sqrt(sum(e * e for e in errs) / len(errs))
            worst = max(abs(e) for e in errs)
            lat.sort()
            print("[camera_hitch] %s: %d frames, %d readings, RMS %.3f deg, worst %.3f deg, latency "
                  "median %.3f s, max %.3f s (simulated time); true angle %.1f..%.1f deg" % (
                      name, frames, valid, math.degrees(rms), math.degrees(worst),
                      lat[len(lat) // 2], lat[-1], math.degrees(min(seen)), math.degrees(max(seen))))
            self.assertLess(math.degrees(rms), rospy.get_param("~max_rms_deg"), name)
            self.assertLess(math.degrees(worst), rospy.get_param("~max_worst_deg"), name)

        if no_fault:
            disagree = [s for s in states if s[1] == HITCH_DISAGREE]
            stops = {}
            for s in states:
                stops[s[1]] = stops.get(s[1], 0) + 1
            sources = sorted(set(s[3] for s in states))
            print("[camera_hitch] no fault, %.1f s of simulated time: %d states, HITCH_DISAGREE in "
                  "%d (false stops), states by stop reason %s, hitch sources %s" % (
                      states[-1][0] - states[0][0], len(states), len(disagree), stops, sources))
            self.assertGreater(len(states), 50 * observe, "too few /adas/state messages")
            self.assertFalse(disagree, "false HITCH_DISAGREE stop: %s" % (disagree[:1],))
            self.assertEqual(sources, ["draw_wire"], "hitch source other than the draw-wire")
            print("[camera_hitch] /diagnostics: %s" % {
                n: "%d statuses, levels %s, last '%s'" % (len(v), sorted(set(l for l, _ in v)), v[-1][1])
                for n, v in diag.items()})
            for k in (1, 2):
                names = [n for n in diag if n.endswith("hitch_%d camera" % k)]
                self.assertTrue(names, "no /diagnostics status of the hitch_%d camera" % k)
                # after the first second (no image yet: STALE) every status OK
                self.assertEqual(diag[names[0]][-1][0], 0, diag[names[0]][-1])
            if expected:
                print("[camera_hitch] experiment outcome at %.1f s: %s" % (states[-1][0], outcome[0]))
                self.assertTrue(outcome[0].startswith(expected + ":"),
                                "expected %s, got '%s'" % (expected, outcome[0]))
            del subs, wall_limit
            return

        # No HITCH_DISAGREE before the fault; found soon after the stuck reading is off.
        before = [s for s in states if s[0] < fault_time and s[1] == HITCH_DISAGREE]
        self.assertFalse(before, "HITCH_DISAGREE before the fault: %s" % (before[:1],))
        frozen = [w for w in wire if w[0] >= fault_time + 0.05]
        self.assertTrue(frozen, "no draw-wire reading after the fault")
        stuck_value = frozen[0][1]
        exceeded = None
        for t in truth["trailer_2"][0]:
            if t < fault_time:
                continue
            b = true_beta(2, t)
            if b is not None and abs(b - stuck_value) > math.radians(rospy.get_param("~disagree_deg")):
                exceeded = t
                break
        self.assertIsNotNone(exceeded, "the true hitch 2 never left the stuck reading by the threshold")
        factor = rospy.get_param("~degraded_speed_factor", 0.0)
        if factor > 0:
            # adas.hitch_disagree_action camera: the frozen draw-wire is replaced by the camera,
            # the vehicle goes on at factor x the pedal's speed, without a stop.
            switched = [s for s in states if s[0] >= fault_time and s[3] == "camera"]
            self.assertTrue(switched, "never on the camera (last state: %s)" % (states[-1:],))
            t_switch = switched[0][0]
            after = [s for s in states if s[0] >= t_switch]
            stops = [s for s in after if s[4]]
            fastest = max(s[5] / max(s[6] * rospy.get_param("~max_speed"), 1e-9) for s in after)
            on_camera = sum(1 for s in after if s[3] == "camera" and s[7])
            print("[camera_hitch] stuck hitch_2 at %.2f s, %.1f deg off at %.2f s, on the camera at "
                  "%.2f s (%.2f s later): %d of %d states after it on the camera (degraded), %d "
                  "stopped, speed at most %.3f x the pedal's; all stop reasons after the fault %s" % (
                      fault_time, rospy.get_param("~disagree_deg"), exceeded, t_switch,
                      t_switch - exceeded, on_camera, len(after), len(stops), fastest,
                      sorted(set(s[1] for s in states if s[0] >= fault_time))))
            self.assertLess(t_switch - exceeded, rospy.get_param("~max_time_to_find"))
            self.assertFalse(stops, "stopped on the camera: %s" % (stops[:1],))
            self.assertEqual(on_camera, len(after))
            self.assertLessEqual(fastest, factor + 1e-6)
            self.assertGreater(fastest, 0.9 * factor, "not moving on the camera")
            del subs, wall_limit
            return
        found = [s for s in states if s[0] >= fault_time and s[1] == HITCH_DISAGREE]
        self.assertTrue(found, "no HITCH_DISAGREE after the stuck hitch_2 (last state: %s)" % (states[-1:],))
        print("[camera_hitch] stuck hitch_2 at %.2f s, %.1f deg off at %.2f s, HITCH_DISAGREE at "
              "%.2f s (%.2f s later): %s" % (fault_time, rospy.get_param("~disagree_deg"), exceeded,
                                             found[0][0], found[0][0] - exceeded, found[0][2]))
        self.assertLess(found[0][0] - exceeded, rospy.get_param("~max_time_to_find"))
        self.assertIn("hitch_2", found[0][2])
        del subs, wall_limit


if __name__ == "__main__":
    rospy.init_node("camera_hitch_check")
    rostest.rosrun("auriga_bringup", "camera_hitch_check", CameraHitchTest, sys.argv)
