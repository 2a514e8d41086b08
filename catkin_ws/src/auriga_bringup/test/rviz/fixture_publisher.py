#!/usr/bin/python3
"""Static test fixture for the RViz layout (config/rviz/simulation.rviz) when no simulator runs.

Publishes, at 2 Hz, everything the layout shows: joint states of the hitches and camera heads
(for robot_state_publisher), an LMS 200-like /scan (361 beams, 0.5 deg, a few REP-117 invalid
returns), the first straight of the lane as /world_markers, /ground_truth/path, and two camera
images read from PNG files (e.g. written by `rosrun auriga_trailers render_scene`).
Parameters (private): ~front_png, ~rear_png, ~hitch ([rad] list), ~rate [Hz].
"""
import math

import cv2
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from sensor_msgs.msg import Image, JointState, LaserScan
from visualization_msgs.msg import Marker, MarkerArray


def image_msg(bgr, frame, stamp):
    msg = Image()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.height, msg.width = bgr.shape[:2]
    msg.encoding = "bgr8"
    msg.step = msg.width * 3
    msg.data = bgr.tobytes()
    return msg


def load(path):
    if not path:
        return None
    img = cv2.imread(path, cv2.IMREAD_COLOR)
    if img is None:
        rospy.logfatal("fixture_publisher: cannot read image '%s'", path)
        raise SystemExit(1)
    return img


def cone_markers():
    arr = MarkerArray()
    for i, x in enumerate(range(0, 19, 3)):
        for side in (-1.5, 1.5):
            m = Marker()
            m.header.frame_id = "map"
            m.ns = "cones"
            m.id = len(arr.markers)
            m.type = Marker.CYLINDER
            m.pose.position.x = float(x)
            m.pose.position.y = side
            m.pose.position.z = 0.25
            m.pose.orientation.w = 1.0
            m.scale.x = m.scale.y = 0.3
            m.scale.z = 0.5
            m.color.r, m.color.g, m.color.b, m.color.a = 0.92, 0.27, 0.08, 1.0
            arr.markers.append(m)
    ground = Marker()
    ground.header.frame_id = "map"
    ground.ns = "zones"
    ground.id = 0
    ground.type = Marker.CUBE
    ground.pose.position.x = 9.0
    ground.pose.position.z = -0.01
    ground.pose.orientation.w = 1.0
    ground.scale.x, ground.scale.y, ground.scale.z = 26.0, 6.0, 0.01
    ground.color.r = ground.color.g = ground.color.b = 0.46
    ground.color.a = 1.0
    arr.markers.append(ground)
    return arr


def main():
    rospy.init_node("rviz_fixture_publisher")
    front = load(rospy.get_param("~front_png", ""))
    rear = load(rospy.get_param("~rear_png", ""))
    hitch = [float(b) for b in rospy.get_param("~hitch", [0.1, -0.17])]
    rate = rospy.Rate(float(rospy.get_param("~rate", 2.0)))
    pub_js = rospy.Publisher("joint_states", JointState, queue_size=1)
    pub_scan = rospy.Publisher("scan", LaserScan, queue_size=1)
    pub_markers = rospy.Publisher("world_markers", MarkerArray, queue_size=1, latch=True)
    pub_path = rospy.Publisher("ground_truth/path", Path, queue_size=1, latch=True)
    pub_front = rospy.Publisher("front_camera/image_raw", Image, queue_size=1)
    pub_rear = rospy.Publisher("rear_camera/image_raw", Image, queue_size=1)
    pub_markers.publish(cone_markers())
    path = Path()
    path.header.frame_id = "map"
    for k in range(40):
        p = PoseStamped()
        p.header.frame_id = "map"
        p.pose.position.x = 5.0 + 0.1 * k
        p.pose.position.y = 0.02 * math.sin(0.2 * k)
        p.pose.orientation.w = 1.0
        path.poses.append(p)
    pub_path.publish(path)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        js = JointState()
        js.header.stamp = now
        js.name = ["hitch_%d" % (i + 1) for i in range(len(hitch))]
        js.position = list(hitch)
        js.name += ["front_camera_pan", "front_camera_tilt", "rear_camera_pan", "rear_camera_tilt"]
        js.position += [0.0, 0.14, 0.0, 0.49]
        pub_js.publish(js)
        scan = LaserScan()
        scan.header.stamp = now
        scan.header.frame_id = "laser"
        scan.angle_min = -math.pi / 2
        scan.angle_max = math.pi / 2
        scan.angle_increment = math.pi / 360
        scan.scan_time = 1.0 / 75
        scan.range_min = 0.0
        scan.range_max = 80.0
        # A wall 9 m ahead (the lane's start in front of the reversing tractor), nothing beyond
        # 60 deg to either side: +inf (REP-117).
        for i in range(361):
            a = scan.angle_min + i * scan.angle_increment
            scan.ranges.append(9.0 / math.cos(a) if abs(a) < math.radians(60) else float("inf"))
        pub_scan.publish(scan)
        if front is not None:
            pub_front.publish(image_msg(front, "front_camera_optical", now))
        if rear is not None:
            pub_rear.publish(image_msg(rear, "rear_camera_optical", now))
        rate.sleep()


if __name__ == "__main__":
    main()
