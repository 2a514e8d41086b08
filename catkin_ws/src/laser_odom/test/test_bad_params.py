#!/usr/bin/python3
"""laser_odom_node with bad private parameters exits non-zero with a message naming them."""
import subprocess
import unittest

import rostest

CASES = [
    (['_icp_threshold_dist:=-1.0'], "'icp_threshold_dist'"),
    (['_icp_algorithm:=gicp'], "'icp_algorithm'"),
    (['_keyframe_treshold:=0.3'], "'keyframe_treshold' is unknown"),
    (['_icp_max_iterations:=2.5'], 'must be an integer'),
    (['_map_frame:=/map'], "'map_frame'"),
]


class BadParams(unittest.TestCase):
    def test_refused(self):
        for i, (args, needle) in enumerate(CASES):
            name = '__name:=laser_odom_bad_%d' % i
            p = subprocess.run(['rosrun', 'laser_odom', 'laser_odom_node', name] + args,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30)
            out = p.stdout.decode(errors='replace')
            self.assertNotEqual(p.returncode, 0, 'accepted %s:\n%s' % (args, out))
            self.assertIn(needle, out, 'message for %s does not name it:\n%s' % (args, out))

    def test_good_parameters_start(self):
        try:
            p = subprocess.run(['rosrun', 'laser_odom', 'laser_odom_node',
                                '__name:=laser_odom_good', '_record_period:=0.5'],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=4)
            self.fail('node exited with %d:\n%s' % (p.returncode, p.stdout.decode(errors='replace')))
        except subprocess.TimeoutExpired:
            pass  # still running after 4 s: it accepted its parameters


if __name__ == '__main__':
    rostest.rosrun('laser_odom', 'bad_params', BadParams)
