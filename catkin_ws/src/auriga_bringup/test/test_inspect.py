#!/usr/bin/python3
"""rostest: inspect.launch plays a bag and publishes what RViz shows (paths, ADAS text, images)."""
import sys
import time
import unittest

import rospy
import rosunit
from nav_msgs.msg import Path
from sensor_msgs.msg import Image
from visualization_msgs.msg import Marker


class Inspect(unittest.TestCase):
    def test_playback_outputs(self):
        rospy.init_node("test_inspect")
        got = {}

        def keep(key):
            return lambda m: got.__setitem__(key, m)

        for u in ("base_link", "trailer_1", "trailer_2"):
            rospy.Subscriber("/inspect/path/" + u, Path, keep(u))
        rospy.Subscriber("/inspect/adas_text", Marker, keep("text"))
        rospy.Subscriber("/rear_camera/image_playback", Image, keep("rear"))
        t0 = time.time()
        while time.time() - t0 < 60 and not rospy.is_shutdown():
            if all(k in got for k in ("base_link", "trailer_1", "trailer_2", "text", "rear")) and \
                    len(got["trailer_2"].poses) > 10:
                break
            time.sleep(0.2)
        for k in ("base_link", "trailer_1", "trailer_2", "text", "rear"):
            self.assertTrue(k in got, "nothing on the topic of %s (got: %s)" % (k, sorted(got)))
        self.assertGreater(len(got["trailer_2"].poses), 10)
        self.assertIn("g_m", got["text"].text)
        self.assertEqual(got["rear"].width, 320)  # the bag's half-size JPEG copies, decoded


if __name__ == "__main__":
    rosunit.unitrun("auriga_bringup", "inspect", Inspect, sys.argv)
