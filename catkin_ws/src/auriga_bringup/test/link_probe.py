#!/usr/bin/python3
"""Probes of the two-computer test (test_two_hosts.py), each run inside one host's namespace.

  link_probe.py driver OUT.jsonl     (interface PC) publishes wheel/driver_input at 100 Hz as told
                                     on stdin ("pedal 0.6", "lever -1", "torque 0.2"), counts the
                                     dashboard images that reach it over the link
  link_probe.py monitor OUT.jsonl    (vehicle computer) writes /adas/state, /ground_truth/base_link
                                     and the arrivals of /wheel/controls, one JSON object per line

Times are the vehicle's simulated clock (/clock), in seconds.
"""
import json
import sys
import threading

import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image

from adas_haptics.msg import AdasState, DriverControls, DriverInput


class Writer:
    def __init__(self, path):
        self.f = open(path, "w", buffering=1)
        self.lock = threading.Lock()

    def __call__(self, **record):
        line = json.dumps(record, separators=(",", ":"))
        with self.lock:
            self.f.write(line + "\n")


def monitor(out):
    write = Writer(out)

    def on_state(m):
        write(k="s", t=m.header.stamp.to_sec(), r=m.stop_reason, cv=m.cmd_v, cw=m.cmd_w,
              ca=m.controls_age, ha=m.hitch_age, p=m.pedal, b=list(m.hitch_angles),
              lim=list(m.hitch_limits), d=m.stop_detail)

    def on_truth(m):
        write(k="g", t=m.header.stamp.to_sec(), x=m.pose.pose.position.x, y=m.pose.pose.position.y,
              v=m.twist.twist.linear.x)

    def on_controls(m):
        write(k="c", t=rospy.get_rostime().to_sec(), s=m.header.stamp.to_sec(), p=m.pedal)

    rospy.Subscriber("adas/state", AdasState, on_state, queue_size=100, tcp_nodelay=True)
    rospy.Subscriber("ground_truth/base_link", Odometry, on_truth, queue_size=100)
    rospy.Subscriber("wheel/controls", DriverControls, on_controls, queue_size=100,
                     tcp_nodelay=True)
    rospy.spin()


def driver(out):
    write = Writer(out)
    cmd = {"pedal": 0.0, "lever": 0, "torque": 0.0}
    images = [0]
    pub = rospy.Publisher("wheel/driver_input", DriverInput, queue_size=10)

    def on_image(_):
        images[0] += 1
        if images[0] % 10 == 1:
            write(k="img", n=images[0], t=rospy.get_rostime().to_sec())

    rospy.Subscriber("dashboard/image", Image, on_image, queue_size=1, buff_size=2 ** 24)

    def tick(_):
        m = DriverInput()
        m.header.stamp = rospy.get_rostime()
        m.torque = cmd["torque"]
        m.pedal = cmd["pedal"]
        m.lever = int(cmd["lever"])
        pub.publish(m)

    rospy.Timer(rospy.Duration(0.01), tick)
    for line in sys.stdin:
        parts = line.split()
        if len(parts) == 2 and parts[0] in cmd:
            cmd[parts[0]] = float(parts[1])
            write(k="cmd", what=parts[0], value=float(parts[1]), t=rospy.get_rostime().to_sec())
        if rospy.is_shutdown():
            break
    rospy.signal_shutdown("stdin closed")


if __name__ == "__main__":
    mode, out = sys.argv[1], sys.argv[2]
    rospy.init_node("link_probe_" + mode, disable_signals=False)
    {"monitor": monitor, "driver": driver}[mode](out)
