#!/usr/bin/python3
"""rostest: the simulator refuses a bad world or vehicle file with a clear message and exits
non-zero (it does not start half-configured)."""
import os
import subprocess
import unittest

import rospkg
import rostest

PKG = "auriga_trailers"


class BadFiles(unittest.TestCase):
    def run_sim(self, vehicle, world):
        here = os.path.dirname(os.path.abspath(__file__))
        config = os.path.join(rospkg.RosPack().get_path(PKG), "..", "..", "..", "config")
        args = ["rosrun", PKG, "simulator_node", "__name:=bad_sim_%d" % os.getpid(),
                "_vehicle_file:=" + (vehicle if os.path.isabs(vehicle) else os.path.join(here, vehicle)),
                "_world_file:=" + (world if os.path.isabs(world) else os.path.join(here, world)),
                "_sim_file:=" + os.path.join(config, "sim", "default.yaml")]
        p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30,
                           universal_newlines=True)
        return p.returncode, p.stdout

    def config(self, *parts):
        return os.path.join(rospkg.RosPack().get_path(PKG), "..", "..", "..", "config", *parts)

    def test_bad_world_is_refused(self):
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"), "bad_world.yaml")
        self.assertNotEqual(rc, 0, out)
        self.assertIn("bad_world.yaml", out)
        self.assertIn("cones[0].hieght", out)
        self.assertIn("not a known key", out)

    def test_bad_vehicle_is_refused(self):
        rc, out = self.run_sim("bad_vehicle.yaml", self.config("worlds", "lane.yaml"))
        self.assertNotEqual(rc, 0, out)
        self.assertIn("bad_vehicle.yaml", out)
        self.assertIn("trailers[0].length", out)

    def test_missing_file_is_refused(self):
        rc, out = self.run_sim("/nonexistent/vehicle.yaml", self.config("worlds", "lane.yaml"))
        self.assertNotEqual(rc, 0, out)
        self.assertIn("cannot open", out)


if __name__ == "__main__":
    rostest.rosrun(PKG, "simulator_bad_files", BadFiles)
