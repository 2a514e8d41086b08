#!/usr/bin/python3
"""rostest (record_full_rate.test): at full sensor rates the recorder of an experiment loses nothing.

The simulator waits until the recorder subscribes to every topic compared (~wait_for_subscribers),
runs --duration simulated seconds and, when it stops, writes what it published per topic
(~stats_file = DIR/published.yaml). Here the recorder is started first: record_experiment with the
lane experiments' options (--lz4) and the topics given, raw camera images among them. Once the
simulator has stopped and the bag no longer grows, the recorder gets SIGINT (what roslaunch sends at
the end of an experiment) and must close the bag. Then, per topic, the messages in the bag from the
simulator's node (--publisher, the connection's callerid: robot_state_publisher also publishes /tf)
must equal the published count. Prints the table, the CPU load and the bag's write rate; no timing
is asserted beyond generous limits (a loaded machine only runs slower).

    test_record_full_rate.py --dir DIR --duration S --rate RTF --publisher NODE TOPIC...

No rospy node here: it would subscribe to /clock (1 kHz) and add to the load measured.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time
import unittest
import xmlrpc.client

import rosbag
import rosgraph
import rosunit
import yaml

HERE = os.path.dirname(os.path.realpath(__file__))
RECORDER = os.path.join(HERE, "..", "scripts", "record_experiment")
# Nominal rates of test/record_full_rate.yaml [Hz]: published counts below 90 % of these mean
# that the configuration was not applied (they depend on simulated time only).
NOMINAL = {"/scan": 75.0, "/odom": 100.0 / 3, "/hitch_angles": 100.0, "/tf": 200.0 / 3,
           "/ground_truth/base_link": 100.0, "/ground_truth/trailer_1": 100.0,
           "/ground_truth/trailer_2": 100.0, "/front_camera/image_raw": 12.0,
           "/rear_camera/image_raw": 12.0}
MAX_WALL_FACTOR = 8.0  # the run may take this many times its nominal wall time on a slow machine


def parse_args(argv):
    p = argparse.ArgumentParser()
    p.add_argument("--dir", required=True)
    p.add_argument("--duration", type=float, required=True)
    p.add_argument("--rate", type=float, default=1.0)
    p.add_argument("--publisher", required=True)
    p.add_argument("--compression", default="lz4", choices=["lz4", "bz2", "none"])
    p.add_argument("topics", nargs="+")
    # rostest adds --gtest_output=... and the node's remappings (__name:=...)
    args, _ = p.parse_known_args([a for a in argv if not a.startswith("--gtest_output")
                                  and a != "--text" and ":=" not in a])
    return args


def cpu_seconds(pid):
    """utime + stime of a process [s], None once it is gone."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def machine_busy():
    """(busy, total) jiffies of all cores since boot."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    idle = v[3] + v[4]
    return sum(v) - idle, sum(v)


def node_pid(name):
    master = rosgraph.Master("/test_record_full_rate")
    return xmlrpc.client.ServerProxy(master.lookupNode(name)).getPid("/test_record_full_rate")[2]


def wait_for(cond, timeout, what, recorder=None):
    t0 = time.time()
    while not cond():
        if recorder is not None and recorder.poll() is not None:
            raise AssertionError("the recorder exited (%d) while waiting for %s" % (recorder.returncode, what))
        if time.time() - t0 > timeout:
            raise AssertionError("no %s within %.0f s of wall time" % (what, timeout))
        time.sleep(0.1)
    return time.time()


class RecordFullRate(unittest.TestCase):
    def test_no_message_lost(self):
        a = ARGS
        os.makedirs(a.dir, exist_ok=True)
        bag = os.path.join(a.dir, "run.bag")
        stats = os.path.join(a.dir, "published.yaml")
        for stale in (bag, bag + ".active", stats):
            if os.path.exists(stale):
                os.remove(stale)
        log = open(os.path.join(a.dir, "recorder.log"), "w")
        nominal_wall = a.duration / a.rate if a.rate > 0 else a.duration
        max_wall = 60.0 + MAX_WALL_FACTOR * nominal_wall

        # as lane_experiment.launch runs it (node name, --lz4), with this test's topic list
        options = ["--lz4"] if a.compression == "lz4" else ["--bz2"] if a.compression == "bz2" else []
        recorder = subprocess.Popen([RECORDER, a.dir, "-O", bag] + options + a.topics + ["__name:=recorder"],
                                    stdout=log, stderr=subprocess.STDOUT)
        try:
            # The bag is opened once the recorder has a valid (simulated) time: the first /clock.
            t_start = wait_for(lambda: os.path.exists(bag + ".active"), max_wall, "bag being written", recorder)
            sim_pid = node_pid(a.publisher)
            cpu0 = {"simulator": cpu_seconds(sim_pid), "recorder": cpu_seconds(recorder.pid)}
            busy0 = machine_busy()
            cpu1 = dict(cpu0)
            while not os.path.exists(stats):  # sampled: the simulator's process may end with it
                self.assertIsNone(recorder.poll(), "the recorder exited (%s) during the run" % recorder.returncode)
                self.assertLess(time.time() - t_start, max_wall, "the simulator did not stop within %.0f s" % max_wall)
                for k, pid in (("simulator", sim_pid), ("recorder", recorder.pid)):
                    c = cpu_seconds(pid)
                    cpu1[k] = c if c is not None else cpu1[k]
                time.sleep(0.2)
            t_end = time.time()
            busy1 = machine_busy()
            for k, pid in (("simulator", sim_pid), ("recorder", recorder.pid)):
                c = cpu_seconds(pid)
                cpu1[k] = c if c is not None else cpu1[k]
            wall = t_end - t_start

            # The simulator has stopped publishing: let the recorder drain, until the bag stops
            # growing for 2 s (at most 60 s), then stop it as roslaunch does.
            last, stable_since = -1, time.time()
            t0 = time.time()
            while time.time() - stable_since < 2.0 and time.time() - t0 < 60.0:
                size = os.path.getsize(bag + ".active")
                if size != last:
                    last, stable_since = size, time.time()
                time.sleep(0.25)
            recorder.send_signal(signal.SIGINT)
            t_sigint = time.time()
            try:
                rc = recorder.wait(timeout=60)
            except subprocess.TimeoutExpired:
                self.fail("the recorder did not exit within 60 s of SIGINT")
            close_time = time.time() - t_sigint
        finally:
            if recorder.poll() is None:
                recorder.kill()
                recorder.wait()
            log.close()
        with open(os.path.join(a.dir, "recorder.log")) as f:
            recorder_log = f.read()
        warnings = [l for l in recorder_log.splitlines() if "WARN" in l or "ERROR" in l]
        self.assertEqual(rc, 0, "recorder exit code %d:\n%s" % (rc, recorder_log[-2000:]))
        self.assertTrue(os.path.exists(bag), "the recorder did not close the bag")
        self.assertFalse(os.path.exists(bag + ".active"), "the bag was left .active")

        with open(stats) as f:
            published = yaml.safe_load(f)
        recorded, size_bytes, other = {}, {}, {}
        t_read = time.time()
        with rosbag.Bag(bag) as b:
            for topic, msg, _, header in b.read_messages(raw=True, return_connection_header=True):
                caller = header.get("callerid", b"")
                caller = caller.decode() if isinstance(caller, bytes) else caller
                size_bytes[topic] = size_bytes.get(topic, 0) + len(msg[1])
                if caller == a.publisher:
                    recorded[topic] = recorded.get(topic, 0) + 1
                else:
                    other[(topic, caller)] = other.get((topic, caller), 0) + 1
        t_read = time.time() - t_read
        bag_mb = os.path.getsize(bag) / 1e6
        raw_mb = sum(size_bytes.values()) / 1e6

        rows, lost = [], {}
        for topic in a.topics:
            n_pub, n_rec = published.get(topic, 0), recorded.get(topic, 0)
            rows.append((topic, n_pub, n_rec, n_pub - n_rec, n_pub / a.duration))
            if n_pub != n_rec:
                lost[topic] = n_pub - n_rec
        cpu = {k: (cpu1[k] - cpu0[k]) / wall * 100.0 if cpu0[k] is not None else float("nan") for k in cpu0}
        machine = (busy1[0] - busy0[0]) / max(1, busy1[1] - busy0[1]) * 100.0
        print("\nPublished by the simulator (%s) vs recorded, %.0f s simulated at real-time factor %g:"
              % (a.publisher, a.duration, a.rate))
        print("%-28s %10s %10s %6s %10s" % ("topic", "published", "recorded", "lost", "rate [Hz]"))
        for r in rows:
            print("%-28s %10d %10d %6d %10.2f" % r)
        for (topic, caller), n in sorted(other.items()):
            print("%-28s %10s %10d         (from %s, not compared)" % (topic, "", n, caller))
        print("wall time of the run %.1f s (achieved real-time factor %.2f)" % (wall, a.duration / wall))
        print("bag %.1f MB (compression %s) of %.1f MB of messages: %.2f MB/s written, %.2f MB/s recorded"
              % (bag_mb, a.compression, raw_mb, bag_mb / wall, raw_mb / wall))
        print("CPU: simulator's process %.0f %%, recorder %.0f %% (of one core); machine %.0f %% of %d cores"
              % (cpu["simulator"], cpu["recorder"], machine, os.cpu_count()))
        print("recorder closed the bag %.1f s after SIGINT; bag read in %.1f s" % (close_time, t_read))
        if warnings:
            print("recorder warnings:\n  " + "\n  ".join(warnings))
        summary = {"duration": a.duration, "rate": a.rate, "wall": wall, "bag_mb": bag_mb, "raw_mb": raw_mb,
                   "cpu_percent": cpu, "machine_percent": machine, "close_time": close_time,
                   "published": published, "recorded": recorded, "lost": lost, "warnings": warnings,
                   "compression": a.compression}
        with open(os.path.join(a.dir, "summary.json"), "w") as f:
            json.dump(summary, f, indent=1)

        for topic, rate in NOMINAL.items():
            self.assertGreaterEqual(published.get(topic, 0), 0.9 * rate * a.duration,
                                    "%s published less than at its nominal %.1f Hz" % (topic, rate))
        self.assertEqual(lost, {}, "messages published but not in the bag (negative: more in the bag)")
        os.remove(bag)  # hundreds of MB; kept when the test fails


if __name__ == "__main__":
    ARGS = parse_args(sys.argv[1:])
    rosunit.unitrun("auriga_bringup", "record_full_rate", RecordFullRate,
                    sys.argv[:1] + [a for a in sys.argv[1:] if a.startswith("--gtest_output") or a == "--text"])
