#!/usr/bin/python3
"""Test helper of carmen_bag.test: writes a CARMEN log into a bag with carmen_to_bag (at test
time: no bag of the real slice is committed), waits until laser_odom and the test listen, then
plays the bag under simulated time.

  play_carmen.py LOG.log OUT.bag RATE [--ready TOPIC ...]

Each --ready TOPIC (std_msgs/String, latched) must have said something before the bag is played:
/laser_odom/status (the nodelet has subscribed) and the test's own ready topic.
"""
import subprocess
import sys

import rospy
from std_msgs.msg import String


def main():
    args = rospy.myargv(sys.argv)[1:]
    ready = []
    while '--ready' in args:
        i = args.index('--ready')
        ready.append(args[i + 1])
        del args[i:i + 2]
    log, bag, rate = args
    rc = subprocess.call(['rosrun', 'laser_odom', 'carmen_to_bag', log, bag])
    if rc != 0:
        sys.exit('play_carmen.py: carmen_to_bag exited %d' % rc)
    rospy.init_node('play_carmen')
    for topic in ready:
        rospy.loginfo('play_carmen: waiting for %s', topic)
        rospy.wait_for_message(topic, String)
    player = rospy.get_name() + '_player'
    sys.exit(subprocess.call(['rosbag', 'play', '--clock', '--quiet', '-d', '1', '-r', rate, bag,
                              '__name:=' + player.lstrip('/')]))


if __name__ == '__main__':
    main()
