#!/usr/bin/python3
"""Test helper: plays a bag under simulated time once the nodes under test listen, so that a
loaded machine that starts them slowly does not make them miss the bag's first messages (its
single /tf_static, say).

  play_bag.py BAG [--from-carmen LOG] [--ready TOPIC ...] [--subscribed TOPIC ...] [-- OPTIONS]

--from-carmen LOG  first writes the CARMEN log into BAG with carmen_to_bag (at test time: no bag
                   of the real slice is committed)
--ready TOPIC      a std_msgs/String topic (latched) that must have said something
                   (/laser_odom/status: the nodelet has subscribed)
--subscribed TOPIC a topic that must have a subscriber (the test's)
OPTIONS            passed to rosbag play, which is always given --clock
"""
import subprocess
import sys
import time

import rosgraph
import rospy
from std_msgs.msg import String


def main():
    args = rospy.myargv(sys.argv)[1:]
    play_opts = []
    if '--' in args:
        i = args.index('--')
        args, play_opts = args[:i], args[i + 1:]
    opts = {'--from-carmen': [], '--ready': [], '--subscribed': []}
    rest = []
    while args:
        a = args.pop(0)
        if a in opts:
            opts[a].append(args.pop(0))
        else:
            rest.append(a)
    if len(rest) != 1:
        sys.exit(__doc__)
    bag = rest[0]
    for log in opts['--from-carmen']:
        rc = subprocess.call(['rosrun', 'laser_odom', 'carmen_to_bag', log, bag])
        if rc != 0:
            sys.exit('play_bag.py: carmen_to_bag exited %d' % rc)
    rospy.init_node('play_bag', anonymous=True)
    for topic in opts['--ready']:
        rospy.loginfo('play_bag: waiting for %s', topic)
        rospy.wait_for_message(topic, String)
    master = rosgraph.Master(rospy.get_name())
    for topic in opts['--subscribed']:
        rospy.loginfo('play_bag: waiting for a subscriber of %s', topic)
        while not rospy.is_shutdown():
            _, subscribers, _ = master.getSystemState()
            if any(t == topic and nodes for t, nodes in subscribers):
                break
            time.sleep(0.1)
    player = rospy.get_name().lstrip('/') + '_player'
    sys.exit(subprocess.call(['rosbag', 'play', '--clock', '--quiet'] + play_opts +
                             [bag, '__name:=' + player]))


if __name__ == '__main__':
    main()
