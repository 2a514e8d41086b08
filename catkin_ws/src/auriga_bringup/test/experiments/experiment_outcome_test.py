#!/usr/bin/python3
"""rostest: one lane experiment ends with the expected outcome.

Parameters (private): expected (completed | jackknife | ...), max_wall (s), and for assisted
reverse runs max_tractor_curvature (1/m, from the tractor's ground truth, 0.3 s average).
"""
import math
import sys
import time
import unittest

import rospy
import rosunit
from nav_msgs.msg import Odometry
from std_msgs.msg import String


class ExperimentOutcome(unittest.TestCase):
    def test_outcome(self):
        rospy.init_node("experiment_outcome_test")
        expected = rospy.get_param("~expected")
        max_wall = rospy.get_param("~max_wall", 600.0)
        max_curv = rospy.get_param("~max_tractor_curvature", 0.0)
        outcome = []
        samples = []

        rospy.Subscriber("/experiment/outcome", String, lambda m: outcome.append(m.data))
        rospy.Subscriber("/ground_truth/base_link", Odometry,
                         lambda m: samples.append((m.twist.twist.linear.x, m.twist.twist.angular.z)))
        t0 = time.time()
        while not outcome and time.time() - t0 < max_wall and not rospy.is_shutdown():
            time.sleep(0.2)
        self.assertTrue(outcome, "no outcome within %.0f s of wall time" % max_wall)
        print("outcome: %s (%.0f s wall)" % (outcome[0], time.time() - t0))
        self.assertTrue(outcome[0].startswith(expected + ":"), "expected %s, got '%s'" % (expected, outcome[0]))
        if max_curv > 0:
            n = 30  # 0.3 s of 100 Hz ground truth
            worst = 0.0
            for k in range(0, len(samples) - n):
                v = sum(s[0] for s in samples[k:k + n]) / n
                w = sum(s[1] for s in samples[k:k + n]) / n
                if abs(v) > 0.05:
                    worst = max(worst, abs(w / v))
            print("largest tractor curvature %.3f 1/m" % worst)
            self.assertLess(worst, max_curv)


if __name__ == "__main__":
    rosunit.unitrun("auriga_bringup", "experiment_outcome", ExperimentOutcome, sys.argv)
