#!/usr/bin/python3
"""rostest: the simulator's lockstep (~cmd_sync, ~sync_topics, ~cmd_sync_timeout).

The simulator runs as fast as it can (real-time factor 0), so only the lockstep holds it back.
This node plays the control loop: it publishes /cmd_vel and /probe (a second topic of the loop,
in ~sync_topics) every 10 ms of wall time. Then:
  1. /probe paused for less than the timeout: simulated time stays within cmd_sync (+ one
     message in flight) of where it was at the last probe, although /cmd_vel still arrives;
  2. /probe back: simulated time runs again;
  3. /probe paused for longer than the timeout: the simulator waits for the timeout, then goes
     on without it (a real loss is simulated as such) and says so on /rosout;
  4. /probe back: it says so, and a new short pause holds the clock again;
  5. /probe_out (in ~sync_outputs, a consumer's output) paused: the clock runs on to its own,
     wider window (~sync_outputs_window) past it, and is held there.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock, Log
from std_msgs.msg import Empty

PKG = "auriga_bringup"
# [s] of simulated time allowed past a window: messages in flight and this node's own view of
# /clock, which lags the simulator by a few hundredths of a second when the machine is loaded
SLACK = 0.06


class Lockstep(unittest.TestCase):
    def setUp(self):
        rospy.init_node("lockstep_test")
        self.sync = rospy.get_param("~cmd_sync")
        self.timeout = rospy.get_param("~cmd_sync_timeout")
        self.clock = 0.0
        self.logs = []
        self.window = rospy.get_param("~sync_outputs_window")
        self.probe_on = True
        self.probe_clock = 0.0  # simulated time when the last probe was sent
        self.out_on = True
        self.out_clock = 0.0  # ... the last /probe_out
        self.lock = threading.Lock()
        rospy.Subscriber("/clock", Clock, self.on_clock)
        rospy.Subscriber("/rosout", Log, lambda m: self.logs.append(m.msg))
        self.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=10, tcp_nodelay=True)
        self.probe = rospy.Publisher("/probe", Empty, queue_size=10, tcp_nodelay=True)
        self.out = rospy.Publisher("/probe_out", Empty, queue_size=10, tcp_nodelay=True)
        self.running = True
        self.thread = threading.Thread(target=self.loop)
        self.thread.start()

    def tearDown(self):
        self.running = False
        self.thread.join()

    def on_clock(self, m):
        with self.lock:
            self.clock = m.clock.to_sec()

    def now(self):
        with self.lock:
            return self.clock

    def loop(self):
        while self.running and not rospy.is_shutdown():
            self.cmd.publish(Twist())
            if self.probe_on:
                self.probe_clock = self.now()
                self.probe.publish(Empty())
            if self.out_on:
                self.out_clock = self.now()
                self.out.publish(Empty())
            time.sleep(0.01)

    def advance(self, wall):
        """Simulated seconds that pass in `wall` seconds of wall time."""
        t0 = self.now()
        time.sleep(wall)
        return self.now() - t0

    def wait_log(self, needle, wall):
        t0 = time.time()
        while time.time() - t0 < wall:
            if any(needle in m for m in self.logs):
                return True
            time.sleep(0.05)
        return False

    def test_lockstep(self):
        t0 = time.time()
        while self.now() < 1.0 and time.time() - t0 < 30:
            time.sleep(0.1)
        self.assertGreaterEqual(self.now(), 1.0, "the simulation did not start")
        running = self.advance(1.0)
        print("both topics arriving: %.2f s simulated in 1 s of wall time" % running)
        self.assertGreater(running, 0.5, "the lockstep holds the clock with every topic arriving")

        # 1. short pause of /probe: held within cmd_sync (+ SLACK for messages in flight)
        self.probe_on = False
        time.sleep(0.05)
        last = self.probe_clock
        held = self.advance(0.4 * self.timeout)
        ahead = self.now() - last
        print("probe paused %.1f s: clock %.3f s past the last probe (cmd_sync %.3f)" % (
            0.4 * self.timeout, ahead, self.sync))
        self.assertLess(ahead, self.sync + SLACK,
                        "the clock ran ahead of /probe (beyond the slack for messages in flight)")
        self.assertLess(held, 0.03)

        # 2. back: runs again
        self.probe_on = True
        self.assertGreater(self.advance(1.0), 0.5, "the clock did not run again with /probe back")

        # 3. long pause: waits out the timeout, then runs on without /probe, and says so
        self.probe_on = False
        time.sleep(0.05)
        self.assertLess(self.advance(0.5 * self.timeout), 0.03, "the clock ran before the timeout")
        time.sleep(0.6 * self.timeout)
        after = self.advance(1.0)
        print("probe lost: %.2f s simulated in the next 1 s of wall time" % after)
        self.assertGreater(after, 0.5, "the clock stayed held after the timeout")
        self.assertTrue(self.wait_log("lockstep: nothing on /probe", 2.0),
                        "no message that /probe is no longer waited for")

        # 4. back: said, and waited for again
        self.probe_on = True
        self.assertTrue(self.wait_log("lockstep: /probe is back", 2.0),
                        "no message that /probe is back")
        time.sleep(0.5)
        self.probe_on = False
        time.sleep(0.05)
        last = self.probe_clock
        self.advance(0.4 * self.timeout)
        self.assertLess(self.now() - last, self.sync + SLACK, "/probe not waited for again")

        # 5. a consumer's output paused: held at its wider window past its last arrival
        self.probe_on = True
        time.sleep(0.5)
        self.out_on = False
        time.sleep(0.05)
        last = self.out_clock
        self.advance(0.4 * self.timeout)
        ahead = self.now() - last
        print("probe_out paused %.1f s: clock %.3f s past its last message (window %.3f)" % (
            0.4 * self.timeout, ahead, self.window))
        self.assertGreater(ahead, self.window - 0.05, "held before the output's window")
        self.assertLess(ahead, self.window + SLACK, "the clock ran ahead of /probe_out")
        self.out_on = True


if __name__ == "__main__":
    rostest.rosrun(PKG, "lockstep", Lockstep, sys.argv)
