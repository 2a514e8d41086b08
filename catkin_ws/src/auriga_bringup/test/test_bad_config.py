#!/usr/bin/python3
"""rostest: every adas_haptics nodelet that reads a file or parameters refuses a bad one.

Each bad case mutates one field of a SHIPPED file (config/adas/*.yaml, config/adas/devices/*.yaml,
config/vehicles/*.yaml, config/worlds/*.yaml) into a temporary copy, or gives one bad private
parameter, runs the nodelet with `nodelet standalone` and checks that it exits non-zero by itself
(not by a signal: no abort, no segfault) with a message naming the file and the field as written
in the file ('adas.max_speed', 'wheel.limit_deg', ...), or the parameter ('~view'). One
good-configuration case per nodelet is still running after a few seconds. A bad nodelet loaded
into a running manager makes the load client exit non-zero, the manager names the field and
keeps running. scripts/two_computers.sh refuses a bad config/network/link.yaml.
"""
import atexit
import concurrent.futures
import os
import pty
import re
import select
import shutil
import subprocess
import tempfile
import time
import unittest

import rospkg
import rostest

PKG = "auriga_bringup"
BRINGUP = rospkg.RosPack().get_path(PKG)
CONFIG = os.path.join(BRINGUP, "config")
TMP = tempfile.mkdtemp(prefix="adas_bad_config_")
atexit.register(shutil.rmtree, TMP, True)
VEHICLE = os.path.join(CONFIG, "vehicles", "auriga_off_on.yaml")
WORLD = os.path.join(CONFIG, "worlds", "lane.yaml")
GOOD_SECONDS = 4.0  # a good configuration is still running after this long
TIMEOUT = 60  # [s] for a refusal: they take ~0.5 s, but a dozen cold starts on 2 cores take long
os.environ["ROSCONSOLE_STDOUT_LINE_BUFFERED"] = "1"  # INFO lines reach the logs as they happen


def cfg(*parts):
    return os.path.join(CONFIG, *parts)


def mutate(rel, pattern, repl, tag):
    """The shipped file config/<rel> with the first match of `pattern` (a line-anchored regex)
    replaced by `repl`, written to a temporary file named after `tag`; its path."""
    with open(cfg(rel)) as f:
        text = f.read()
    new, n = re.subn(pattern, repl, text, count=1, flags=re.M)
    assert n == 1, "pattern %r not found in %s" % (pattern, rel)
    path = os.path.join(TMP, tag + ".yaml")
    with open(path, "w") as f:
        f.write(new)
    return path


def missing(tag):
    return os.path.join(TMP, "does_not_exist", tag + ".yaml")


def plugin(nodelet):
    """The nodelet's plugin name: the referee is auriga_bringup's, the others adas_haptics'."""
    return ("auriga_bringup/" if nodelet == "ExperimentMonitor" else "adas_haptics/") + nodelet


def run_standalone(nodelet, params, name, timeout=TIMEOUT):
    args = ["rosrun", "nodelet", "nodelet", "standalone", plugin(nodelet),
            "__name:=" + name] + ["_%s:=%s" % kv for kv in params.items()]
    p = subprocess.run(args, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=timeout, universal_newlines=True)
    return p.returncode, p.stdout


AD = "adas/adas.yaml"
WH = "adas/wheel.yaml"
DR = "adas/driver.yaml"
DB = "adas/dashboard.yaml"
KB = "adas/keyboard.yaml"
G29 = "adas/devices/logitech_g29.yaml"
VH = "vehicles/auriga_off_on.yaml"
WO = "worlds/lane.yaml"
NOTTY = "/nonexistent/tty"  # the keyboard driver must check its file before opening the tty


def adas(**kw):
    p = {"vehicle_file": VEHICLE, "adas_file": cfg(AD)}
    p.update(kw)
    return p


def wheel(**kw):
    p = {"wheel_file": cfg(WH), "backend": "sim"}
    p.update(kw)
    return p


def evdev(**kw):
    return wheel(backend="evdev", **kw)


def driver(**kw):
    p = {"driver_file": cfg(DR), "world_file": WORLD, "mode": "sim", "direction": "reverse"}
    p.update(kw)
    return p


def dash(**kw):
    p = {"dashboard_file": cfg(DB)}
    p.update(kw)
    return p


def keyboard(**kw):
    p = {"keyboard_file": cfg(KB), "tty": NOTTY}
    p.update(kw)
    return p


def monitor(**kw):
    p = {"vehicle_file": VEHICLE, "world_file": WORLD, "direction": "reverse"}
    p.update(kw)
    return p


# (case name, nodelet, parameters (a callable: the temp files are written when the case runs),
#  strings the output must contain). A mutated file is named after the case, so the path in the
#  output is that case's file.
def M(rel, pattern, repl):
    return lambda tag: mutate(rel, pattern, repl, tag)


CASES = [
    # --- AdasTransform: adas_file, vehicle_file, ~assist ---
    ("adas_max_speed_negative", "AdasTransform",
     lambda t: adas(adas_file=M(AD, r"^  max_speed: 0.5", "  max_speed: -1")(t)),
     ["'adas.max_speed' = -1", "out of range"]),
    ("adas_wheel_limit_not_a_number", "AdasTransform",
     lambda t: adas(adas_file=M(AD, r"^  wheel_limit_deg: 60.0", "  wheel_limit_deg: sixty")(t)),
     ["'adas.wheel_limit_deg'", "not a number"]),
    ("adas_control_period_zero", "AdasTransform",
     lambda t: adas(adas_file=M(AD, r"^  control_period: 0.01", "  control_period: 0")(t)),
     ["'adas.control_period'"]),
    ("adas_misspelt_key", "AdasTransform",
     lambda t: adas(adas_file=M(AD, r"^  controls_timeout:", "  controls_timout:")(t)),
     ["'adas.controls_timout'", "not a known key"]),
    ("adas_assist_not_bool", "AdasTransform",
     lambda t: adas(adas_file=M(AD, r"^  assist: true", "  assist: maybe")(t)),
     ["'adas.assist'"]),
    ("adas_file_missing", "AdasTransform",
     lambda t: adas(adas_file=missing(t)), ["cannot open"]),
    ("adas_vehicle_length_negative", "AdasTransform",
     lambda t: adas(vehicle_file=M(VH, r"^    length: 1.605", "    length: -1.605")(t)),
     ["trailers[0].length"]),
    ("adas_vehicle_misspelt_key", "AdasTransform",
     lambda t: adas(vehicle_file=M(VH, r"^  max_track_speed:", "  max_trak_speed:")(t)),
     ["tractor.max_trak_speed"]),
    ("adas_vehicle_hitch_limit_nan", "AdasTransform",
     lambda t: adas(vehicle_file=M(VH, r"^    hitch_limit: 43.6", "    hitch_limit: .nan")(t)),
     ["trailers[1].hitch_limit"]),
    ("adas_vehicle_file_missing", "AdasTransform",
     lambda t: adas(vehicle_file=missing(t)), ["cannot open"]),
    ("adas_assist_param_not_bool", "AdasTransform",
     lambda t: adas(assist="maybe"), ["~assist"]),
    # --- HapticWheel: wheel_file, ~backend, evdev ~device_file ---
    ("wheel_limit_zero", "HapticWheel",
     lambda t: wheel(wheel_file=M(WH, r"^  limit_deg: 60.0", "  limit_deg: 0")(t)),
     ["'wheel.limit_deg'"]),
    ("wheel_inertia_negative", "HapticWheel",
     lambda t: wheel(wheel_file=M(WH, r"^  inertia: 2.50e-4", "  inertia: -2.50e-4")(t)),
     ["'wheel.inertia'"]),
    ("wheel_publish_rate_string", "HapticWheel",
     lambda t: wheel(wheel_file=M(WH, r"^  publish_rate: 100.0", "  publish_rate: fast")(t)),
     ["'wheel.publish_rate'", "not a number"]),
    ("wheel_misspelt_key", "HapticWheel",
     lambda t: wheel(wheel_file=M(WH, r"^  damping:", "  dampnig:")(t)),
     ["'wheel.dampnig'"]),
    ("wheel_file_missing", "HapticWheel",
     lambda t: wheel(wheel_file=missing(t)), ["cannot open"]),
    ("wheel_backend_unknown", "HapticWheel",
     lambda t: wheel(backend="usb"), ["~backend", "'usb'"]),
    ("evdev_without_device_file", "HapticWheel",
     lambda t: evdev(), ["~device_file"]),
    ("evdev_ff_mode_unknown", "HapticWheel",
     lambda t: evdev(device_file=M(G29, r"^ff_mode: constant", "ff_mode: rumble")(t)),
     ["'ff_mode'", "rumble"]),
    ("evdev_steering_axis_unknown", "HapticWheel",
     lambda t: evdev(device_file=M(G29, r"^steering_axis: ABS_X", "steering_axis: ABS_NOPE")(t)),
     ["'steering_axis'", "ABS_NOPE"]),
    ("evdev_max_torque_negative", "HapticWheel",
     lambda t: evdev(device_file=M(G29, r"^max_torque: 2.2", "max_torque: -2.2")(t)),
     ["'max_torque'"]),
    ("evdev_misspelt_key", "HapticWheel",
     lambda t: evdev(device_file=M(G29, r"^update_rate:", "update_rat:")(t)),
     ["'update_rat'"]),
    ("evdev_device_file_missing", "HapticWheel",
     lambda t: evdev(device_file=missing(t)), ["cannot open"]),
    # --- SimDriver: driver_file, world_file, ~mode, ~direction, ~rate, ~lane, constant mode ---
    ("driver_max_torque_negative", "SimDriver",
     lambda t: driver(driver_file=M(DR, r"^  max_torque: 0.6", "  max_torque: -0.6")(t)),
     ["'driver.max_torque'"]),
    ("driver_cruise_pedal_above_one", "SimDriver",
     lambda t: driver(driver_file=M(DR, r"^  cruise_pedal: 0.6", "  cruise_pedal: 1.6")(t)),
     ["'driver.cruise_pedal'"]),
    ("driver_misspelt_key", "SimDriver",
     lambda t: driver(driver_file=M(DR, r"^  lookahead:", "  lookahed:")(t)),
     ["'driver.lookahed'"]),
    ("driver_file_missing", "SimDriver",
     lambda t: driver(driver_file=missing(t)), ["cannot open"]),
    ("driver_world_lane_width_negative", "SimDriver",
     lambda t: driver(world_file=M(WO, r"^    width: 3.0", "    width: -3.0")(t)),
     ["lanes[0].width"]),
    ("driver_world_misspelt_key", "SimDriver",  # beside the right one: an unknown key
     lambda t: driver(world_file=M(WO, r"^(    cone_spacing:.*)$", "\\1\n    cone_spacnig: 2.5")(t)),
     ["lanes[0].cone_spacnig", "not a known key"]),
    ("driver_world_renamed_key", "SimDriver",  # instead of the right one: that one is missing
     lambda t: driver(world_file=M(WO, r"^    cone_spacing:", "    cone_spacnig:")(t)),
     ["'lanes[0].cone_spacing' is required"]),
    ("driver_world_file_missing", "SimDriver",
     lambda t: driver(world_file=missing(t)), ["cannot open"]),
    ("driver_mode_unknown", "SimDriver", lambda t: driver(mode="autopilot"), ["'autopilot'"]),
    ("driver_direction_unknown", "SimDriver",
     lambda t: driver(direction="sideways"), ["~direction", "'sideways'"]),
    ("driver_rate_too_low", "SimDriver", lambda t: driver(rate=5.0), ["~rate"]),
    ("driver_lane_absent", "SimDriver", lambda t: driver(lane=7), ["no lane 7"]),
    ("driver_constant_pedal_above_one", "SimDriver",
     lambda t: driver(mode="constant", pedal=1.5), ["~pedal"]),
    ("driver_constant_wheel_beyond_half_turn", "SimDriver",
     lambda t: driver(mode="constant", wheel_deg=270.0), ["~wheel_deg"]),
    ("driver_start_delay_negative", "SimDriver",
     lambda t: driver(start_delay=-1.0), ["~start_delay"]),
    ("driver_rate_not_a_number", "SimDriver", lambda t: driver(rate="fast"), ["~rate"]),
    # --- Dashboard: dashboard_file, ~view ---
    ("dashboard_rate_zero", "Dashboard",
     lambda t: dash(dashboard_file=M(DB, r"^  rate: 10.0", "  rate: 0")(t)),
     ["'dashboard.rate'"]),
    ("dashboard_width_not_integer", "Dashboard",
     lambda t: dash(dashboard_file=M(DB, r"^  width: 960", "  width: 960.5")(t)),
     ["'dashboard.width'"]),
    ("dashboard_view_unknown", "Dashboard",
     lambda t: dash(dashboard_file=M(DB, r"^  view: auto", "  view: sideways")(t)),
     ["'dashboard.view'"]),
    ("dashboard_misspelt_key", "Dashboard",
     lambda t: dash(dashboard_file=M(DB, r"^  path_length:", "  path_lenght:")(t)),
     ["'dashboard.path_lenght'"]),
    ("dashboard_file_missing", "Dashboard",
     lambda t: dash(dashboard_file=missing(t)), ["cannot open"]),
    ("dashboard_view_param_unknown", "Dashboard", lambda t: dash(view="sideways"), ["~view"]),
    # --- KeyboardDriver: keyboard_file (checked before the tty), ~tty, ~wheel_limit_deg ---
    ("keyboard_publish_rate_zero", "KeyboardDriver",
     lambda t: keyboard(keyboard_file=M(KB, r"^  publish_rate: 100.0", "  publish_rate: 0")(t)),
     ["'keyboard.publish_rate'"]),
    ("keyboard_pedal_step_string", "KeyboardDriver",
     lambda t: keyboard(keyboard_file=M(KB, r"^  pedal_step: 0.1", "  pedal_step: tenth")(t)),
     ["'keyboard.pedal_step'"]),
    ("keyboard_misspelt_key", "KeyboardDriver",
     lambda t: keyboard(keyboard_file=M(KB, r"^  steer_step_deg:", "  steer_stp_deg:")(t)),
     ["'keyboard.steer_stp_deg'"]),
    ("keyboard_file_missing", "KeyboardDriver",
     lambda t: keyboard(keyboard_file=missing(t)), ["cannot open"]),
    ("keyboard_wheel_limit_param_too_large", "KeyboardDriver",
     lambda t: keyboard(wheel_limit_deg=400.0), ["~wheel_limit_deg"]),
    ("keyboard_tty_absent", "KeyboardDriver", lambda t: keyboard(), [NOTTY]),
    # --- ExperimentMonitor: vehicle_file, world_file, ~direction, ~lane, ~start, numbers ---
    ("monitor_vehicle_hitch_limit_negative", "ExperimentMonitor",
     lambda t: monitor(vehicle_file=M(VH, r"^    hitch_limit: 68.0", "    hitch_limit: -68.0")(t)),
     ["trailers[0].hitch_limit"]),
    ("monitor_vehicle_file_missing", "ExperimentMonitor",
     lambda t: monitor(vehicle_file=missing(t)), ["cannot open"]),
    ("monitor_world_cone_radius_negative", "ExperimentMonitor",
     lambda t: monitor(world_file=M(WO, r"^    cone: \{radius: 0.15", "    cone: {radius: -0.15")(t)),
     ["lanes[0].cone.radius"]),
    ("monitor_world_renamed_key", "ExperimentMonitor",
     lambda t: monitor(world_file=M(WO, r"^default_terrain:", "default_terrian:")(t)),
     ["'default_terrain' is required"]),
    ("monitor_world_misspelt_section", "ExperimentMonitor",
     lambda t: monitor(world_file=M(WO, r"^trees:", "tress:")(t)),
     ["'tress'", "not a known key"]),
    ("monitor_world_file_missing", "ExperimentMonitor",
     lambda t: monitor(world_file=missing(t)), ["cannot open"]),
    ("monitor_direction_unknown", "ExperimentMonitor",
     lambda t: monitor(direction="sideways"), ["~direction", "'sideways'"]),
    ("monitor_lane_absent", "ExperimentMonitor", lambda t: monitor(lane=3), ["no lane 3"]),
    ("monitor_start_unknown", "ExperimentMonitor",
     lambda t: monitor(start="nowhere"), ["'nowhere'"]),
    ("monitor_max_duration_negative", "ExperimentMonitor",
     lambda t: monitor(max_duration=-5.0), ["~max_duration"]),
    ("monitor_max_duration_not_a_number", "ExperimentMonitor",
     lambda t: monitor(max_duration="long"), ["~max_duration"]),
    ("monitor_lane_tolerance_negative", "ExperimentMonitor",
     lambda t: monitor(lane_tolerance=-1.0), ["~lane_tolerance"]),
    # --- ImageCompressor: ~rate, ~quality, ~scale ---
    ("compressor_rate_zero", "ImageCompressor", lambda t: {"rate": 0.0}, ["~rate = 0 "]),
    ("compressor_quality_above_100", "ImageCompressor",
     lambda t: {"quality": 101}, ["~quality = 101 "]),
    ("compressor_scale_above_one", "ImageCompressor", lambda t: {"scale": 2.0}, ["~scale = 2 "]),
    ("compressor_quality_not_integer", "ImageCompressor",
     lambda t: {"quality": "high"}, ["~quality"]),
]

# One good configuration per nodelet (each in its own namespace, so that they do not talk to each
# other): (label, nodelet, parameters, strings its log must contain).
ABSENT_DEVICE = "/nonexistent/event-joystick"
GOOD = [
    ("adas_transform", "AdasTransform", lambda: adas(), ["ADAS for 'auriga_off_on'"]),
    ("haptic_wheel", "HapticWheel", lambda: wheel(), ["haptic wheel (sim)"]),
    # A valid evdev mapping whose device is not plugged in: by design the wheel keeps running,
    # retries every reconnect_period and names the device (the ADAS sees stale controls and stops).
    ("haptic_wheel_evdev_absent_device", "HapticWheel",
     lambda: evdev(device_file=mutate(G29, r"^device: .*$", "device: " + ABSENT_DEVICE,
                                      "good_evdev_absent_device")),
     ["haptic wheel (evdev)", ABSENT_DEVICE, "retrying"]),
    ("sim_driver", "SimDriver", lambda: driver(), ["driver follows lane 'course'"]),
    ("sim_driver_constant", "SimDriver",
     lambda: driver(mode="constant", wheel_deg=30, pedal=0.5, start_delay=1), ["mode constant"]),
    ("dashboard", "Dashboard", lambda: dash(view="rear"), ["view rear"]),
    ("keyboard_driver", "KeyboardDriver", None,  # on a pseudo-terminal, see setUpClass
     ["keyboard driver: Left/Right", "NEUTRAL"]),
    ("experiment_monitor", "ExperimentMonitor",
     lambda: monitor(max_duration=100, lane_tolerance=0.5, direction="forward", start="lane_end"),
     ["experiment monitor: forward"]),
    ("image_compressor", "ImageCompressor", lambda: {"rate": 2.0, "quality": 80, "scale": 0.5},
     ["quality 80"]),
]


class BadConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The good configurations run while the bad cases are checked; each is judged after
        # GOOD_SECONDS.
        cls.good = {}
        # The nodelet loader looks the plugins up with rospack: crawl once (the cache is cold on
        # a fresh machine) before a dozen loaders start at the same time.
        subprocess.run(["rospack", "plugins", "--attrib=plugin", "nodelet"], check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
        cls.pty_master, pty_slave = pty.openpty()
        cls.pty_slave = pty_slave
        for label, nodelet, params, _ in GOOD:
            p = params() if params else keyboard(tty=os.ttyname(pty_slave))
            args = ["rosrun", "nodelet", "nodelet", "standalone", plugin(nodelet),
                    "__name:=good_" + label, "__ns:=/good_" + label]
            args += ["_%s:=%s" % kv for kv in p.items()]
            log = open(os.path.join(TMP, "good_%s.log" % label), "w+")
            cls.good[label] = (subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=log,
                                                stderr=subprocess.STDOUT), log)
        cls.good_started = time.monotonic()
        # The bad cases run a few at a time; each test waits for its own.
        cls.pool = concurrent.futures.ThreadPoolExecutor(max_workers=3)
        cls.refusals = {}
        for name, nodelet, params, _ in CASES:
            p = params(name)
            cls.refusals[name] = (p, cls.pool.submit(run_standalone, nodelet, p, "bad_" + name))

    @classmethod
    def tearDownClass(cls):
        cls.pool.shutdown(wait=True)
        for proc, log in cls.good.values():
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(10)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
            log.close()
        os.close(cls.pty_master)
        os.close(cls.pty_slave)

    def check_refused(self, name, nodelet, params, needles):
        p, future = self.refusals[name]
        rc, out = future.result()
        self.assertNotEqual(rc, 0, "%s started with %s:\n%s" % (nodelet, p, out))
        self.assertGreater(rc, 0, "%s killed by signal %d (not a clean refusal):\n%s"
                           % (nodelet, -rc, out))
        for bad in ("terminate called", "core dumped", "Segmentation fault", "Aborted"):
            self.assertNotIn(bad, out, "%s did not refuse cleanly:\n%s" % (nodelet, out))
        files = [v for v in p.values() if isinstance(v, str) and v.startswith(TMP)]
        for f in files:  # the mutated or missing file is named
            self.assertIn(f, out, "%s: message does not name %s:\n%s" % (nodelet, f, out))
        for n in needles:
            self.assertIn(n, out, "%s: message does not name %r:\n%s" % (nodelet, n, out))

    def check_good(self, label, needles):
        time.sleep(max(0.0, self.good_started + GOOD_SECONDS - time.monotonic()))
        proc, log = self.good[label]
        log.flush()
        log.seek(0)
        text = log.read()
        if label == "keyboard_driver":  # it writes its help and the controls to the terminal
            end = time.monotonic() + 2.0  # it rewrites its status line 5 times a second
            while time.monotonic() < end and not all(n in text for n in needles):
                if select.select([self.pty_master], [], [], 0.2)[0]:
                    text += os.read(self.pty_master, 65536).decode(errors="replace")
        self.assertIsNone(proc.poll(), "%s exited with %s on a good configuration:\n%s"
                          % (label, proc.returncode, text))
        self.assertNotIn("FATAL", text)
        for n in needles:
            self.assertIn(n, text, "%s: log does not show %r:\n%s" % (label, n, text))

    def test_load_into_manager(self):
        """A bad nodelet loaded into a running manager: the load client exits non-zero, the
        manager names the field and keeps running (a good nodelet loads afterwards)."""
        log = open(os.path.join(TMP, "manager.log"), "w+")
        mgr = subprocess.Popen(["rosrun", "nodelet", "nodelet", "manager", "__name:=bad_mgr"],
                               stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT)
        try:
            deadline = time.monotonic() + TIMEOUT
            while subprocess.run(["rosservice", "list", "/bad_mgr/load_nodelet"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode:
                self.assertIsNone(mgr.poll(), "manager exited")
                self.assertLess(time.monotonic(), deadline, "manager did not come up")
                time.sleep(0.2)
            bad = mutate(AD, r"^  max_speed: 0.5", "  max_speed: -1", "manager_bad_adas")
            p = subprocess.run(["rosrun", "nodelet", "nodelet", "load", "adas_haptics/AdasTransform",
                                "/bad_mgr", "__name:=adas_in_mgr", "_vehicle_file:=" + VEHICLE,
                                "_adas_file:=" + bad], stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=TIMEOUT,
                               universal_newlines=True)
            self.assertGreater(p.returncode, 0, "load accepted a bad file:\n" + p.stdout)
            self.assertIn("Failed to load nodelet", p.stdout)
            time.sleep(1.0)
            self.assertIsNone(mgr.poll(), "the manager died with the bad nodelet")
            # The good nodelet loads into the same manager afterwards (the name is free again).
            good = subprocess.Popen(["rosrun", "nodelet", "nodelet", "load",
                                     "adas_haptics/AdasTransform", "/bad_mgr", "__name:=adas_in_mgr",
                                     "__ns:=/mgr_good", "_vehicle_file:=" + VEHICLE,
                                     "_adas_file:=" + cfg(AD)],
                                    stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, universal_newlines=True)
            try:
                out = good.communicate(timeout=3.0)[0]
                self.fail("load client of a good nodelet exited (%d):\n%s" % (good.returncode, out))
            except subprocess.TimeoutExpired:
                pass  # a load client stays while its nodelet runs
            finally:
                good.terminate()
                good.wait(10)
            self.assertIsNone(mgr.poll(), "the manager died")
            log.flush()
            log.seek(0)
            text = log.read()
            self.assertIn(bad, text)
            self.assertIn("'adas.max_speed' = -1", text)
        finally:
            mgr.terminate()
            mgr.wait(10)
            log.close()


def _bad(case):
    name, nodelet, params, needles = case
    return lambda self: self.check_refused(name, nodelet, params, needles)


def _good(label, needles):
    return lambda self: self.check_good(label, needles)


for _c in CASES:
    setattr(BadConfig, "test_bad_%s" % _c[0], _bad(_c))
for _g in GOOD:
    setattr(BadConfig, "test_good_%s_starts" % _g[0], _good(_g[0], _g[3]))


class LinkFile(unittest.TestCase):
    """scripts/two_computers.sh refuses a bad config/network/link.yaml before it starts anything
    (the good case uses `env`, which only prints the exports)."""

    SCRIPT = os.path.join(BRINGUP, "scripts", "two_computers.sh")
    LINK = "network/link.yaml"

    def run_script(self, *args):
        p = subprocess.run(["bash", self.SCRIPT] + list(args), stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=20,
                           universal_newlines=True)
        return p.returncode, p.stdout

    def test_good_link_file(self):
        rc, out = self.run_script("env", "vehicle", "--link", cfg(self.LINK))
        self.assertEqual(rc, 0, out)
        self.assertIn("export ROS_MASTER_URI=http://192.168.50.1:11311", out)
        self.assertIn("export ROS_IP=192.168.50.1", out)

    def check(self, tag, pattern, repl, needles, role="vehicle"):
        path = mutate(self.LINK, pattern, repl, "link_" + tag)
        for mode in (["env", role], [role]):  # both refuse before roslaunch
            rc, out = self.run_script(*(mode + ["--link", path]))
            self.assertNotEqual(rc, 0, "%s accepted %s:\n%s" % (mode, tag, out))
            self.assertIn(path, out, out)
            for n in needles:
                self.assertIn(n, out, "%s: message does not name %r:\n%s" % (tag, n, out))
            self.assertNotIn("ROS_MASTER_URI=", out, out)

    def test_bad_vehicle_address(self):
        self.check("bad_address", r"^  address: 192.168.50.1", "  address: 192.168.500.1",
                   ["vehicle_computer.address", "192.168.500.1"])

    def test_bad_interface_pc_address(self):
        self.check("bad_ipc_address", r"^  address: 192.168.50.2", "  address: pc.local",
                   ["interface_pc.address", "pc.local"], role="interface")

    def test_missing_vehicle_address(self):
        self.check("no_address", r"^  address: 192.168.50.1.*\n", "",
                   ["vehicle_computer.address", "missing"])

    def test_missing_interface(self):
        self.check("no_interface", r"^  interface: wlan0.*\n", "",
                   ["vehicle_computer.interface", "missing"])

    def test_bad_interface_name(self):
        self.check("bad_interface", r"^  interface: wlan0", "  interface: [wlan0, eth0]",
                   ["vehicle_computer.interface"])

    def test_port_out_of_range(self):
        self.check("port_range", r"^master_port: 11311", "master_port: 70000",
                   ["master_port", "70000"])

    def test_port_not_integer(self):
        self.check("port_float", r"^master_port: 11311", "master_port: 11311.5", ["master_port"])

    def test_port_not_a_number(self):
        self.check("port_text", r"^master_port: 11311", "master_port: ros", ["master_port"])

    def test_misspelt_key(self):
        self.check("misspelt", r"^master_port:", "master_prot:", ["master_prot", "not a known key"])

    def test_misspelt_nested_key(self):
        self.check("misspelt_nested", r"^  interface: wlan0", "  interfce: wlan0",
                   ["vehicle_computer.interfce", "not a known key"])

    def test_missing_section(self):
        self.check("no_section", r"^interface_pc:\n.*\n", "", ["interface_pc", "missing"])

    def test_missing_file(self):
        path = missing("link")
        rc, out = self.run_script("env", "vehicle", "--link", path)
        self.assertNotEqual(rc, 0, out)
        self.assertIn(path, out)


def all_tests():
    suite = unittest.TestSuite()
    for case in (BadConfig, LinkFile):
        suite.addTests(unittest.defaultTestLoader.loadTestsFromTestCase(case))
    return suite


if __name__ == "__main__":
    rostest.rosrun(PKG, "bad_config", "__main__.all_tests")
