#!/usr/bin/python3
"""laser_odom_node with bad private parameters exits non-zero with a message naming them, given
one by one (_key:=value) or as the YAML file the launch file loads into the node's namespace
(config/laser_odom.yaml with one field mutated, `rosparam load` as laser_odom.launch does)."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rostest

CONFIG = os.path.join(rospkg.RosPack().get_path('auriga_bringup'), 'config', 'laser_odom.yaml')
# (tag, line-anchored pattern in config/laser_odom.yaml, replacement, string the message names)
YAML_CASES = [
    ('threshold_negative', r'^icp_threshold_dist: 0.5', 'icp_threshold_dist: -0.5',
     "'~icp_threshold_dist' = -0.5 is out of range"),
    ('algorithm_unknown', r'^icp_algorithm: classic', 'icp_algorithm: gicp', "'icp_algorithm'"),
    ('iterations_not_integer', r'^icp_max_iterations: 40', 'icp_max_iterations: 40.5',
     "~icp_max_iterations = '40.5' is not an integer"),
    ('goodness_above_one', r'^min_goodness: 0.3', 'min_goodness: 1.3', "'~min_goodness' = 1.3"),
    ('record_period_text', r'^record_period: 0.27', 'record_period: often',
     "~record_period = 'often' is not a number"),
    ('misspelt_key', r'^keyframe_trans:', 'keyframe_tarns:', "'keyframe_tarns' is unknown"),
]

CASES = [
    (['_icp_threshold_dist:=-1.0'], "'~icp_threshold_dist' = -1 is out of range"),
    (['_icp_algorithm:=gicp'], "'icp_algorithm'"),
    (['_keyframe_treshold:=0.3'], "'keyframe_treshold' is unknown"),
    (['_icp_max_iterations:=2.5'], "~icp_max_iterations = '2.5' is not an integer"),
    (['_map_frame:=/map'], "'map_frame'"),
]


class BadParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='laser_odom_bad_yaml_')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def mutated(self, tag, pattern, repl):
        with open(CONFIG) as f:
            text, n = re.subn(pattern, repl, f.read(), count=1, flags=re.M)
        self.assertEqual(n, 1, 'pattern %r not in %s' % (pattern, CONFIG))
        path = os.path.join(self.tmp, tag + '.yaml')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def run_with_yaml(self, path, name, timeout):
        """`rosparam load` into the node's namespace (as laser_odom.launch), then the node."""
        subprocess.run(['rosparam', 'load', path, '/' + name], check=True, timeout=20)
        return subprocess.run(['rosrun', 'laser_odom', 'laser_odom_node', '__name:=' + name],
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=timeout)

    def test_bad_yaml_refused(self):
        for i, (tag, pattern, repl, needle) in enumerate(YAML_CASES):
            with self.subTest(tag):
                p = self.run_with_yaml(self.mutated(tag, pattern, repl),
                                       'laser_odom_bad_yaml_%d' % i, timeout=30)
                out = p.stdout.decode(errors='replace')
                self.assertGreater(p.returncode, 0, 'accepted %s:\n%s' % (tag, out))
                self.assertIn(needle, out, 'message for %s does not name it:\n%s' % (tag, out))

    def test_bad_yaml_through_launch_file(self):
        """laser_odom.launch params:=BAD standalone:=true: the required node dies with exit code 1
        naming the field (roslaunch itself exits 0 when a required node dies)."""
        path = self.mutated('launch', r'^icp_threshold_dist: 0.5', 'icp_threshold_dist: -0.5')
        subprocess.run(['rosparam', 'delete', '/laser_odom'], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=20)  # nothing left from elsewhere
        p = subprocess.run(['roslaunch', 'auriga_bringup', 'laser_odom.launch', 'params:=' + path,
                            'standalone:=true'], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=30)
        out = p.stdout.decode(errors='replace')
        self.assertIn("'~icp_threshold_dist' = -0.5 is out of range", out)
        self.assertRegex(out, r'REQUIRED process \[laser_odom-\d+\] has died', out)
        self.assertRegex(out, r'exit code [1-9]', out)

    def test_shipped_yaml_starts(self):
        try:
            p = self.run_with_yaml(CONFIG, 'laser_odom_good_yaml', timeout=4)
            self.fail('node exited with %d on the shipped YAML:\n%s'
                      % (p.returncode, p.stdout.decode(errors='replace')))
        except subprocess.TimeoutExpired:
            pass  # still running after 4 s: it accepted its parameters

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
    rostest.rosrun('auriga_bringup', 'bad_params', BadParams)
