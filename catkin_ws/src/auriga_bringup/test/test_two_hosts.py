#!/usr/bin/python3
"""rostest: the two-computer split (paper Figure 4) on two hosts made of network namespaces.

Builds a vehicle computer and an interface PC (`ip netns`, a veth pair named as in
config/network/link.yaml), plus an outsider host on a second interface of the vehicle, starts
each side with scripts/two_computers.sh exactly as a user does (the vehicle with --firewall), and
drives the simulated vehicle in reverse from the interface PC through the link while the link is
cut (`ip link set down`), delayed (`tc netem`, or a `tbf` bandwidth collapse on kernels without
netem) and lossy (nftables random drop). Everything is removed afterwards.

Asserted (the vehicle's clock, from /adas/state and the ground truth):
  * no motion command is ever sent with wheel/pedal data older than the ADAS timeout;
  * each link fault stops the vehicle: zero command within 0.3 s of the last good command,
    no hitch reaching its limit during the stop;
  * after the link returns it moves again only once the driver has released the pedal;
  * the dashboard on the interface PC receives camera images over the link, the outsider cannot
    reach the master, the vehicle records the run (a closed bag with /wheel/controls).
Per fault it prints: time to zero command, time to standstill, distance travelled after the last
good command, largest hitch angle reached.
"""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospkg
import rostest
import yaml

PKG = "auriga_bringup"
WHEEL_STALE, WAITING_PEDAL_RELEASE = 1, 7
DEG = 57.29577951308232


def sh(*args, check=True):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if check and p.returncode != 0:
        raise RuntimeError("%s exited %d: %s" % (" ".join(args), p.returncode, p.stdout.strip()))
    return p.stdout


def read_jsonl(path):
    out = []
    try:
        with open(path) as f:
            for line in f:
                if line.endswith("\n"):
                    out.append(json.loads(line))
    except FileNotFoundError:
        pass
    return out


def stop_summary(states):
    """{stop reason: (records, first detail)} of /adas/state records, for messages."""
    out = {}
    for x in states:
        if x["r"] != 0:
            n, d = out.get(x["r"], (0, x["d"]))
            out[x["r"]] = (n + 1, d)
    return out


class TwoHosts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.procs = []
        cls.ns = []
        if os.geteuid() != 0 or not shutil.which("ip") or not shutil.which("nft"):
            raise unittest.SkipTest("needs root with ip (iproute2) and nft (nftables): "
                                    "network namespaces, veth, firewall")
        # root in a container may still not be allowed to make or enter namespaces (`ip netns
        # exec` needs / to be a mount point): say so, do not fail
        probe = "a2h_probe_%d" % os.getpid()
        out = sh("ip", "netns", "add", probe, check=False)
        if probe not in sh("ip", "netns", "list", check=False):
            raise unittest.SkipTest("cannot create network namespaces here: " + out.strip())
        run = subprocess.run(["ip", "netns", "exec", probe, "true"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, universal_newlines=True)
        sh("ip", "netns", "del", probe, check=False)
        if run.returncode != 0:
            raise unittest.SkipTest("cannot run in a network namespace here: " + run.stdout.strip())
        here = os.path.dirname(os.path.abspath(__file__))
        cls.repo = rospkg.RosPack().get_path(PKG)
        cls.probe = os.path.join(here, "link_probe.py")
        cls.tmp = tempfile.mkdtemp(prefix="two_hosts_")
        with open(os.path.join(cls.repo, "config", "network", "link.yaml")) as f:
            cls.link = yaml.safe_load(f)
        with open(os.path.join(cls.repo, "config", "adas", "adas.yaml")) as f:
            cls.timeout = yaml.safe_load(f)["adas"]["controls_timeout"]
        cls.load_stops = []  # stops without a fault (the loaded machine's own), before a fault
        try:
            cls.build_hosts()
            cls.start_stack()
        except BaseException:
            cls.tearDownClass()  # unittest does not when setUpClass fails: no namespace is left
            raise

    @classmethod
    def build_hosts(cls):
        tag = str(os.getpid())
        cls.V, cls.I, cls.O = ("a2h_veh_" + tag, "a2h_ifc_" + tag, "a2h_out_" + tag)
        v_if = cls.link["vehicle_computer"]["interface"]
        v_ip, i_ip = cls.link["vehicle_computer"]["address"], cls.link["interface_pc"]["address"]
        for n in (cls.V, cls.I, cls.O):
            sh("ip", "netns", "add", n)
            cls.ns.append(n)
            sh("ip", "-n", n, "link", "set", "lo", "up")
        # the link: vehicle <-> interface PC (the names the hosts see are those of link.yaml)
        sh("ip", "link", "add", "a2v" + tag, "type", "veth", "peer", "name", "a2i" + tag)
        sh("ip", "link", "set", "a2v" + tag, "netns", cls.V)
        sh("ip", "link", "set", "a2i" + tag, "netns", cls.I)
        sh("ip", "-n", cls.V, "link", "set", "a2v" + tag, "name", v_if)
        sh("ip", "-n", cls.I, "link", "set", "a2i" + tag, "name", "link0")
        sh("ip", "-n", cls.V, "addr", "add", v_ip + "/24", "dev", v_if)
        sh("ip", "-n", cls.I, "addr", "add", i_ip + "/24", "dev", "link0")
        sh("ip", "-n", cls.V, "link", "set", v_if, "up")
        sh("ip", "-n", cls.I, "link", "set", "link0", "up")
        # a second network of the vehicle computer, with an outsider on it
        sh("ip", "link", "add", "a2o" + tag, "type", "veth", "peer", "name", "a2x" + tag)
        sh("ip", "link", "set", "a2o" + tag, "netns", cls.V)
        sh("ip", "link", "set", "a2x" + tag, "netns", cls.O)
        sh("ip", "-n", cls.V, "link", "set", "a2o" + tag, "name", "eth1")
        sh("ip", "-n", cls.O, "link", "set", "a2x" + tag, "name", "eth0")
        sh("ip", "-n", cls.V, "addr", "add", "10.99.0.1/24", "dev", "eth1")
        sh("ip", "-n", cls.O, "addr", "add", "10.99.0.2/24", "dev", "eth0")
        sh("ip", "-n", cls.V, "link", "set", "eth1", "up")
        sh("ip", "-n", cls.O, "link", "set", "eth0", "up")
        cls.v_if, cls.v_ip, cls.i_ip = v_if, v_ip, i_ip

    @classmethod
    def spawn(cls, ns, name, args, stdin=None):
        env = dict(os.environ)
        for k in ("ROS_MASTER_URI", "ROS_IP", "ROS_HOSTNAME"):
            env.pop(k, None)
        env["ROS_HOME"] = os.path.join(cls.tmp, "ros_" + name)
        env["ROS_LOG_DIR"] = os.path.join(cls.tmp, "ros_" + name, "log")
        env["PYTHONUNBUFFERED"] = "1"
        log = open(os.path.join(cls.tmp, name + ".log"), "w")
        p = subprocess.Popen(["ip", "netns", "exec", ns] + args, stdout=log, stderr=subprocess.STDOUT,
                             stdin=stdin, env=env, start_new_session=True,
                             universal_newlines=True)
        cls.procs.append((name, p))
        return p

    @classmethod
    def ros_env_args(cls, role):
        exports = sh(os.path.join(cls.repo, "scripts", "two_computers.sh"), "env", role)
        return ["env"] + [e.split(" ", 1)[1] for e in exports.strip().splitlines()]

    @classmethod
    def start_stack(cls):
        script = os.path.join(cls.repo, "scripts", "two_computers.sh")
        cls.bag_dir = os.path.join(cls.tmp, "bag")
        cls.spawn(cls.V, "vehicle", [script, "vehicle", "--firewall", "vehicle:=auriga_off_on",
                                      "bag_dir:=" + cls.bag_dir])
        cls.spawn(cls.I, "interface", [script, "interface", "wheel:=sim", "driver:=none"])
        # probes: the monitor on the vehicle computer, the driver on the interface PC
        cls.mon_file = os.path.join(cls.tmp, "monitor.jsonl")
        cls.drv_file = os.path.join(cls.tmp, "driver.jsonl")
        cls.wait_for(lambda: "/use_sim_time" in sh("ip", "netns", "exec", cls.V,
                                                   *cls.ros_env_args("vehicle"), "rosparam",
                                                   "list", check=False), 90, "the vehicle's master")
        cls.spawn(cls.V, "monitor", cls.ros_env_args("vehicle") + [cls.probe, "monitor", cls.mon_file])
        cls.driver = cls.spawn(cls.I, "driver", cls.ros_env_args("interface") +
                               [cls.probe, "driver", cls.drv_file], stdin=subprocess.PIPE)
        # the link works end to end: fresh wheel data at the ADAS, from the interface PC
        cls.wait_for(lambda: any(r["k"] == "s" and 0 <= r["ca"] < 0.1 for r in cls.tail(200)), 120,
                     "fresh wheel data from the interface PC at the ADAS")

    @classmethod
    def tail(cls, n):
        return read_jsonl(cls.mon_file)[-n:]

    @classmethod
    def wait_for(cls, cond, timeout, what):
        t0 = time.time()
        while time.time() - t0 < timeout:
            if cond():
                return time.time() - t0
            for name, p in cls.procs:
                if p.poll() is not None and name in ("vehicle", "interface"):
                    raise AssertionError("%s exited (%d) while waiting for %s; log:\n%s" % (
                        name, p.returncode, what, cls.log(name)))
            time.sleep(0.2)
        raise AssertionError("timed out after %d s waiting for %s; logs in %s\n%s" % (
            timeout, what, cls.tmp, cls.log("vehicle")[-3000:]))

    @classmethod
    def log(cls, name):
        try:
            with open(os.path.join(cls.tmp, name + ".log")) as f:
                return f.read()
        except OSError:
            return ""

    @classmethod
    def tell(cls, line):
        cls.driver.stdin.write(line + "\n")
        cls.driver.stdin.flush()

    @classmethod
    def tearDownClass(cls):
        for name, p in reversed(cls.procs):
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
        for name, p in reversed(cls.procs):
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        for n in cls.ns:
            sh("ip", "netns", "pids", n, check=False)
            for pid in sh("ip", "netns", "pids", n, check=False).split():
                try:
                    os.kill(int(pid), signal.SIGKILL)
                except (ProcessLookupError, ValueError):
                    pass
            sh("ip", "netns", "del", n, check=False)
        cls.leftover = [n for n in cls.ns if n in sh("ip", "netns", "list", check=False)]
        if os.environ.get("KEEP_TWO_HOSTS_LOGS"):
            print("logs kept in", cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    # -- helpers for the phases ------------------------------------------------------------------
    def moving(self, v=0.1):
        g = [r for r in self.tail(100) if r["k"] == "g"]
        return bool(g) and abs(g[-1]["v"]) > v

    def drive(self, tries=3):
        """Releases the pedal, selects reverse, presses the pedal, waits until the vehicle moves.
        A stop while driving off (late wheel data on a loaded machine: the ADAS then waits for a
        pedal release, as after any stop) is answered as a driver does, by releasing the pedal and
        pressing it again; it is counted with the stops without a fault."""
        for k in range(tries):
            self.tell("pedal 0")
            time.sleep(0.5)
            self.tell("lever -1")
            self.tell("torque 0.15")
            time.sleep(0.5)
            self.tell("pedal 0.6")
            try:
                self.wait_for(lambda: self.moving(0.2), 20, "the vehicle to move in reverse")
                time.sleep(2.0)
                return
            except AssertionError:
                states = [r for r in self.tail(2000) if r["k"] == "s"]
                why = stop_summary(states[-500:])
                print("driving off: the vehicle did not move (stops %s)" % why)
                self.load_stops.append(("driving off", why))
                if k == tries - 1 or any(p.poll() is not None for _, p in self.procs):
                    raise

    def steady(self, what, tries=3):
        """Before a fault: the vehicle has moved on fresh wheel data, without a stop, for the last
        second. On a loaded machine the wheel data can arrive late over the link without any fault,
        and the ADAS is right to stop then; such a stop is counted, printed and driven out of
        first, so that each fault starts from a moving vehicle. Returns the vehicle's time."""
        for k in range(tries):
            states = [r for r in self.tail(800) if r["k"] == "s"]
            last = [x for x in states if x["t"] >= states[-1]["t"] - 1.0] if states else []
            if (last and last[-1]["t"] - last[0]["t"] > 0.9 and
                    all(x["r"] == 0 and x["cv"] != 0 for x in last) and self.moving(0.1)):
                return self.now()
            why = stop_summary(last)
            print("before %s: not moving on fresh data without a fault (stops %s): driving again"
                  % (what, why or "none, standing"))
            self.load_stops.append((what, why))
            self.drive()
        self.fail("before %s: the vehicle could not be kept moving for 1 s without a fault "
                  "(%d tries): %s" % (what, tries, self.load_stops))

    def recover(self, what):
        """After a fault: fresh data again, the vehicle waits for the pedal release (pressed
        throughout), then the release and a new press make it move."""
        self.wait_for(lambda: any(r["k"] == "s" and r["r"] == WAITING_PEDAL_RELEASE and
                                  0 <= r["ca"] < 0.1 for r in self.tail(50)), 60,
                      "fresh data and WAITING_PEDAL_RELEASE after " + what)
        time.sleep(1.0)  # still pressed: must stay still
        self.assertFalse(self.moving(0.01), "moved before the pedal was released after " + what)
        self.drive()

    # -- the run ---------------------------------------------------------------------------------
    def now(self):
        """The vehicle's clock now: the time of the monitor's latest record."""
        return self.tail(1)[-1]["t"]

    def test_two_hosts(self):
        # the dashboard of the interface PC shows the vehicle's cameras
        self.wait_for(lambda: any(r["k"] == "img" for r in read_jsonl(self.drv_file)), 60,
                      "dashboard images at the interface PC")
        self.check_listeners_and_firewall()
        self.drive()
        faults = []  # (name, vehicle time at the fault's start)

        # 1. link cut
        faults.append(("link down 2 s", self.steady("the link cut")))
        sh("ip", "-n", self.V, "link", "set", self.v_if, "down")
        time.sleep(2.0)
        sh("ip", "-n", self.V, "link", "set", self.v_if, "up")
        self.recover("the link cut")

        # 2. delay: netem where the kernel has it, else a bandwidth collapse (queueing delay)
        qdisc = ["netem", "delay", "400ms"]
        faults.append(("", self.steady("the delay")))
        out = sh("ip", "netns", "exec", self.I, "tc", "qdisc", "add", "dev", "link0", "root",
                 *qdisc, check=False)
        if out.strip():  # "Specified qdisc kind is unknown" without CONFIG_NET_SCH_NETEM
            print("tc netem unavailable (%s): tbf bandwidth collapse instead" % out.strip())
            qdisc = ["tbf", "rate", "16kbit", "burst", "1600", "latency", "2s"]
            sh("ip", "netns", "exec", self.I, "tc", "qdisc", "add", "dev", "link0", "root", *qdisc)
        faults[-1] = ("delay: tc " + " ".join(qdisc[:3]), faults[-1][1])
        time.sleep(4.0)
        sh("ip", "netns", "exec", self.I, "tc", "qdisc", "del", "dev", "link0", "root")
        self.recover("the delay")

        # 3. loss: 60 % of the packets arriving at the vehicle computer dropped (nftables)
        rules = ("table inet link_fault {\n chain lossy {\n"
                 "  type filter hook input priority -10; policy accept;\n"
                 "  iifname \"%s\" numgen random mod 100 < 60 drop\n }\n}\n" % self.v_if)
        faults.append(("60 % packet loss", self.steady("the packet loss")))
        subprocess.run(["ip", "netns", "exec", self.V, "nft", "-f", "-"], input=rules, check=True,
                       universal_newlines=True)
        time.sleep(4.0)
        sh("ip", "netns", "exec", self.V, "nft", "delete", "table", "inet", "link_fault")
        self.recover("the packet loss")
        time.sleep(1.0)
        self.tell("pedal 0")
        time.sleep(1.0)

        self.check_run(read_jsonl(self.mon_file), faults)
        print("stops without a fault before one (a loaded machine): %d %s" % (
            len(self.load_stops), self.load_stops))
        self.check_bag()

    def check_listeners_and_firewall(self):
        listeners = sh("ip", "netns", "exec", self.V, "ss", "-ltnH").split("\n")
        addrs = sorted({ln.split()[3].rsplit(":", 1)[0] for ln in listeners if ln.strip()})
        print("vehicle computer: %d listening TCP sockets on %s (ROS 1 binds INADDR_ANY; the "
              "firewall limits them to %s)" % (len(listeners), addrs, self.v_if))
        port = self.link.get("master_port", 11311)

        def reach(ns, host):
            code = ("import socket,sys\ns=socket.socket();s.settimeout(2)\n"
                    "sys.exit(s.connect_ex((%r,%d)))" % (host, port))
            return subprocess.run(["ip", "netns", "exec", ns, "/usr/bin/python3", "-c",
                                   code]).returncode == 0

        self.assertTrue(reach(self.I, self.v_ip), "the interface PC cannot reach the master")
        self.assertFalse(reach(self.O, "10.99.0.1"),
                         "the master is reachable from eth1: the firewall is not in force")

    def check_run(self, recs, faults):
        states = [r for r in recs if r["k"] == "s"]
        truth = [r for r in recs if r["k"] == "g"]
        self.assertGreater(len(states), 1000, "too few /adas/state messages")
        def stale(x):  # wheel data older than the ADAS's timeout (or none yet)
            return not (0 <= x["ca"] <= self.timeout + 1e-6)

        # (a) never a motion command on stale wheel data
        bad = [x for x in states if (x["cv"] != 0 or x["cw"] != 0) and stale(x)]
        self.assertEqual(bad, [], "motion commanded with stale wheel data")
        # (b) stops: a WHEEL_STALE right after a motion command
        stops = [i for i in range(1, len(states))
                 if states[i]["r"] == WHEEL_STALE and states[i - 1]["cv"] != 0]
        print("\nlink faults, from the last good command (vehicle clock):")
        print("%-24s %9s %11s %9s  %s" % ("fault", "zero cmd", "standstill", "distance",
                                           "closest hitch: at the fault -> largest / limit"))
        for n, (name, t_fault) in enumerate(faults):
            t_end = faults[n + 1][1] if n + 1 < len(faults) else float("inf")
            mine = [i for i in stops if t_fault <= states[i]["t"] < t_end]
            if not mine:
                # Stopped for another reason just before (a loaded machine's late hitch angles):
                # the fault must then find the vehicle at zero command within 0.3 s of its last
                # good wheel data, and (a) keeps it there while the data is stale.
                first = next((y for y in states if t_fault <= y["t"] < t_end and stale(y)), None)
                self.assertIsNotNone(first, "%s: the wheel data never went stale at the vehicle "
                                     "(the fault did not reach it)" % name)
                t_last = first["t"] - first["ca"]
                zero = next((y for y in states if t_fault <= y["t"] <= t_last + 0.3 and
                             y["cv"] == 0 and y["cw"] == 0), None)
                self.assertIsNotNone(zero, "%s: the vehicle did not stop" % name)
                print("%-24s already stopped when the fault reached it: reason %d at %.3f s (%s)"
                      % (name, zero["r"], zero["t"], zero["d"]))
                continue
            for k, i in enumerate(mine):
                x = states[i]
                t_last = x["t"] - x["ca"]  # the last good command's time
                t_zero = next(y["t"] for y in states[i - 1:] if y["cv"] == 0 and y["cw"] == 0)
                seg = [g for g in truth if t_last <= g["t"] <= t_last + 3.0]
                still = next((g["t"] for g in seg if abs(g["v"]) < 0.01), float("nan"))
                dist = sum(((b["x"] - a["x"]) ** 2 + (b["y"] - a["y"]) ** 2) ** 0.5
                           for a, b in zip(seg, seg[1:]) if b["t"] <= still)
                during = [y for y in states if t_last <= y["t"] <= t_last + 3.0]
                h = min(range(len(x["b"])), key=lambda j: x["lim"][j] - abs(x["b"][j]))
                peak = max(abs(y["b"][h]) for y in during)
                margin = min(min(lim - abs(b) for b, lim in zip(y["b"], y["lim"])) for y in during)
                print("%-24s %7.3f s %9.3f s %7.3f m  hitch_%d %.1f -> %.1f / %.1f deg" % (
                    name if k == 0 else "  again, recovering", t_zero - t_last, still - t_last,
                    dist, h + 1, abs(x["b"][h]) * DEG, peak * DEG, x["lim"][h] * DEG))
                # the bound is the fault's: a later stop in the window while recovering can come
                # from a vehicle computer starved of CPU (its ADAS cycle late; the motors' own
                # command timeout still stops it), which is printed but not held to it
                if k == 0:
                    self.assertLessEqual(t_zero - t_last, 0.3, "%s: zero command too late" % name)
                self.assertGreater(margin, 0.0, "%s: a hitch reached its limit in the stop" % name)
                # (c) no motion again before a released pedal has been seen
                resumed = next((j for j in range(i, len(states)) if states[j]["cv"] != 0), None)
                if resumed is not None:
                    released = [y for y in states[i:resumed]
                                if y["p"] <= 0.05 and 0 <= y["ca"] <= self.timeout]
                    self.assertTrue(released, "%s: moved again without a pedal release" % name)

    def check_bag(self):
        """Stops the vehicle computer (SIGINT, as at the end of a run): the recorder closes the bag,
        which holds the wheel data as it arrived over the link."""
        for name, p in self.procs:
            if name == "vehicle":
                os.killpg(p.pid, signal.SIGINT)
                p.wait(timeout=60)
        path = os.path.join(self.bag_dir, "run.bag")
        self.assertTrue(os.path.exists(path), "no bag at %s: %s" % (path, os.listdir(self.bag_dir)))
        with rosbag.Bag(path) as bag:
            info = bag.get_type_and_topic_info().topics
        print("recorded on the vehicle computer:", {t: info[t].message_count for t in sorted(info)})
        for topic in ("/wheel/controls", "/adas/state", "/cmd_vel", "/scan", "/hitch_angles"):
            self.assertIn(topic, info)
            self.assertGreater(info[topic].message_count, 100, topic)


if __name__ == "__main__":
    rostest.rosrun(PKG, "two_hosts", TwoHosts)
