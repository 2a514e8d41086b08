#!/usr/bin/python3
"""analyze_bag on the committed fixture bag, with and without its ground truth."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rosunit

HERE = os.path.dirname(os.path.realpath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "analyze_bag")
FIXTURE = os.path.realpath(os.path.join(HERE, "fixtures", "off_on_reverse_30s.bag"))
PNGS = ["paths.png", "hitch_angles.png", "driver_commands.png", "tractor_motion.png", "panels.png"]


def analyse(bag, out):
    r = subprocess.run([SCRIPT, bag, "--out", out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError("analyze_bag failed: " + r.stderr)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


class AnalyzeBag(unittest.TestCase):
    def test_simulated_bag(self):
        with tempfile.TemporaryDirectory() as out:
            s = analyse(FIXTURE, out)
            for p in PNGS + ["report.md"]:
                self.assertGreater(os.path.getsize(os.path.join(out, p)), 1000 if p.endswith(".png") else 100, p)
            self.assertAlmostEqual(s["duration"], 30.0, delta=1.5)
            self.assertGreater(s["distance"], 3.0)
            for h, limit in (("hitch_1", 68.0), ("hitch_2", 43.6)):
                self.assertAlmostEqual(s["hitches"][h]["limit_deg"], limit, places=3)
                self.assertGreater(s["hitches"][h]["min_margin_deg"], 0.0)
                self.assertAlmostEqual(s["hitches"][h]["max_abs_deg"] + s["hitches"][h]["min_margin_deg"], limit, places=2)
            self.assertIn("ground truth", s["tractor_curvature_source"])
            self.assertLess(s["max_tractor_curvature"], 0.8)
            self.assertEqual(s["path_source"], "recorded_pose + TF")
            e = s["recorded_pose_error"]
            self.assertLess(e["rmse_m"], 0.1)
            self.assertGreater(e["samples"], 90)  # a pose every 270 ms for 30 s
            self.assertAlmostEqual(s["recorded_period"], 0.27, delta=0.01)
            self.assertEqual(s["lane_departures"], 0)

    def test_bag_without_ground_truth(self):
        with tempfile.TemporaryDirectory() as out:
            stripped = os.path.join(out, "real.bag")
            with rosbag.Bag(FIXTURE) as src, rosbag.Bag(stripped, "w") as dst:
                for topic, m, t in src.read_messages(raw=True):
                    if not topic.startswith("/ground_truth"):
                        dst.write(topic, m, t, raw=True)
            s = analyse(stripped, out)
            self.assertNotIn("recorded_pose_error", s)  # absent, not zero
            self.assertEqual(s["tractor_curvature_source"].split()[0], "odometry")
            self.assertIn("hitch_1", s["hitches"])
            self.assertIn("no ground truth", open(os.path.join(out, "report.md")).read())

    def test_missing_bag_is_a_clear_error(self):
        r = subprocess.run([SCRIPT, "/nonexistent/run.bag"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("/nonexistent/run.bag", r.stderr)


if __name__ == "__main__":
    rosunit.unitrun("auriga_bringup", "analyze_bag", AnalyzeBag, sys.argv)
