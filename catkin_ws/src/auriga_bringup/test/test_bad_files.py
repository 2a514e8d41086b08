#!/usr/bin/python3
"""rostest: the simulator refuses a bad world, vehicle or simulator (sim_file) file, or a bad private
parameter, with a clear message naming the file and the field, and exits non-zero (it does not
start half-configured). The sim_file cases mutate the shipped config/sim/default.yaml."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rostest

PKG = "auriga_trailers"


class BadFiles(unittest.TestCase):
    runs = 0

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="sim_bad_files_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_sim(self, vehicle, world, sim=None, params=(), timeout=30, lists=None):
        """Runs simulator_node; `params` as _name:=value arguments, `lists` ({name: YAML}) set on
        the master first (roscpp's _name:=value arguments cannot be lists)."""
        here = os.path.dirname(os.path.abspath(__file__))
        config = os.path.join(rospkg.RosPack().get_path("auriga_bringup"), "config")
        BadFiles.runs += 1  # a name per run: private parameters stay on the master
        node = "bad_sim_%d_%d" % (os.getpid(), self.runs)
        name = "__name:=" + node
        for key, value in (lists or {}).items():
            subprocess.run(["rosparam", "set", "/%s/%s" % (node, key), value], check=True)
        args = ["rosrun", PKG, "simulator_node", name,
                "_vehicle_file:=" + (vehicle if os.path.isabs(vehicle) else os.path.join(here, vehicle)),
                "_world_file:=" + (world if os.path.isabs(world) else os.path.join(here, world)),
                "_sim_file:=" + (sim or os.path.join(config, "sim", "default.yaml"))] + list(params)
        p = subprocess.run(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=timeout, universal_newlines=True)
        return p.returncode, p.stdout

    def bad_sim_file(self, tag, pattern, repl):
        """config/sim/default.yaml with the first match of `pattern` (line-anchored) replaced."""
        with open(self.config("sim", "default.yaml")) as f:
            text, n = re.subn(pattern, repl, f.read(), count=1, flags=re.M)
        self.assertEqual(n, 1, "pattern %r not in default.yaml" % pattern)
        path = os.path.join(self.tmp, tag + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        return path

    def assert_refused(self, rc, out, *needles):
        self.assertGreater(rc, 0, "not a clean refusal (exit %d):\n%s" % (rc, out))
        for n in needles:
            self.assertIn(n, out, "the message does not name %r:\n%s" % (n, out))

    def sim_refused(self, tag, pattern, repl, *needles):
        path = self.bad_sim_file(tag, pattern, repl)
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                               self.config("worlds", "lane.yaml"), sim=path)
        self.assert_refused(rc, out, path, *needles)

    def config(self, *parts):
        return os.path.join(rospkg.RosPack().get_path("auriga_bringup"), "config", *parts)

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

    # --- sim_file (config/sim/default.yaml mutated) ---
    def test_sim_laser_rate_negative(self):
        self.sim_refused("laser_rate", r"^  rate: 37.5", "  rate: -37.5", "'laser.rate' = -37.5")

    def test_sim_laser_resolution_unsupported(self):
        self.sim_refused("laser_resolution", r"^  resolution: 0.5 ", "  resolution: 0.7 ",
                         "'laser.resolution' = 0.7")

    def test_sim_step_not_a_number(self):
        self.sim_refused("step_text", r"^  step: 0.001", "  step: fast", "'simulation.step'",
                         "not a number")

    def test_sim_dropout_probability_above_one(self):
        self.sim_refused("dropout", r"scan: 0.0, cameras", "scan: 1.5, cameras",
                         "'faults.dropout.scan' = 1.5")

    def test_sim_hitch_sensor_period_zero(self):
        self.sim_refused("hitch_period", r"^  period: 0.01 ", "  period: 0 ",
                         "'hitch_sensors.period'")

    def test_sim_camera_rate_negative(self):
        self.sim_refused("camera_rate", r"^  rate: 12.0", "  rate: -12.0", "'front_camera.rate'")

    def test_sim_misspelt_key(self):
        self.sim_refused("misspelt", r"^  tick_distance:", "  tick_distanse:",
                         "'odometry.tick_distanse'", "not a known key")

    def test_sim_misspelt_section(self):
        self.sim_refused("misspelt_section", r"^rear_camera:", "rear_camrea:", "'rear_camrea'",
                         "not a known key")

    def test_sim_missing_file(self):
        path = os.path.join(self.tmp, "does_not_exist", "sim.yaml")
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                               self.config("worlds", "lane.yaml"), sim=path)
        self.assert_refused(rc, out, path, "cannot open")

    def test_good_files_start(self):
        """The shipped files and the launch file's kind of parameters: still running after 4 s."""
        try:
            rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                                   self.config("worlds", "lane.yaml"),
                                   params=["_real_time_factor:=1", "_seed:=3", "_cmd_sync:=0.03",
                                           "_cmd_sync_timeout:=3.0", "_start:=world",
                                           "_duration:=0", "_stats_file:="],
                                   lists={"sync_topics": "[wheel/controls, wheel/driver_input]"},
                                   timeout=4)
            self.fail("the simulator exited (%d) with good files:\n%s" % (rc, out))
        except subprocess.TimeoutExpired:
            pass

    # --- plant mismatch: the true train (~plant_vehicle_file) and plant.perturbation ---
    def test_plant_with_another_number_of_hitches_is_refused(self):
        with open(self.config("vehicles", "auriga_off_off.yaml")) as f:
            text = f.read()
        # the sprayer dropped: a one-trailer plant under a two-trailer ADAS
        one = re.sub(r"  - name: sprayer\n(    .*\n)+", "", text, count=1)
        self.assertNotEqual(one, text)
        path = os.path.join(self.tmp, "one_trailer.yaml")
        with open(path, "w") as f:
            f.write(one.replace("name: auriga_off_off", "name: one_trailer"))
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                               self.config("worlds", "lane.yaml"),
                               params=["_plant_vehicle_file:=" + path])
        self.assert_refused(rc, out, "'one_trailer' has 1 trailers",
                            "believed vehicle 'auriga_off_on' has 2")

    def test_plant_vehicle_file_missing_is_refused(self):
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                               self.config("worlds", "lane.yaml"),
                               params=["_plant_vehicle_file:=/nonexistent/plant.yaml"])
        self.assert_refused(rc, out, "/nonexistent/plant.yaml", "cannot open")

    def test_sim_perturbation_out_of_range(self):
        self.sim_refused("length_scale", r"^    length_scale: 1.0 ", "    length_scale: 2.5 ",
                         "'plant.perturbation.length_scale' = 2.5", "[0.5, 2]")

    def test_sim_perturbation_leaves_an_invalid_train(self):
        self.sim_refused("length_offset", r"^    length_offset: 0.0 ", "    length_offset: -0.7 ",
                         "'plant.perturbation.length_offset'", "trailer 2")

    def test_sim_perturbation_range_inverted(self):
        self.sim_refused("bias", r"^    hitch_sensor_bias_deg: 0.0 ",
                         "    hitch_sensor_bias_deg: {min: 1.0, max: -1.0} ",
                         "'plant.perturbation.hitch_sensor_bias_deg'", "min must not exceed max")

    # --- private parameters (override the file) ---
    def param_refused(self, param, *needles, lists=None):
        rc, out = self.run_sim(self.config("vehicles", "auriga_off_on.yaml"),
                               self.config("worlds", "lane.yaml"), params=[param] if param else [],
                               timeout=15, lists=lists)
        self.assert_refused(rc, out, *needles)

    def test_param_real_time_factor_negative(self):
        self.param_refused("_real_time_factor:=-1", "'simulation.real_time_factor' = -1")

    def test_param_real_time_factor_not_a_number(self):
        self.param_refused("_real_time_factor:=fast", "real_time_factor", "not a number")

    def test_param_seed_not_an_integer(self):
        self.param_refused("_seed:=abc", "seed", "not an integer")

    def test_param_duration_negative(self):
        self.param_refused("_duration:=-5", "'simulation.duration' = -5")

    def test_param_start_unknown(self):
        self.param_refused("_start:=nowhere", "'nowhere'")

    def test_param_cmd_sync_negative(self):
        self.param_refused("_cmd_sync:=-0.03", "'~cmd_sync'")

    def test_param_sync_topics_not_a_list(self):
        self.param_refused("_sync_topics:=wheel/controls", "sync_topics", "must be a list")

    def test_param_sync_topics_cmd_vel_twice(self):
        self.param_refused(None, "sync_topics", "'/cmd_vel' twice",
                           lists={"sync_topics": "[wheel/controls, cmd_vel]"})


if __name__ == "__main__":
    rostest.rosrun(PKG, "simulator_bad_files", BadFiles)
