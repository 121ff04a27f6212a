#!/usr/bin/python3
"""Publishes a bag's static messages as a running robot team does: /tf_static and every
*/robot_description topic latched (robot_state_publisher's habit), and each URDF also as the
parameter NS/robot_description. A subscriber that joins the team late still gets them, which
`rosbag play -s T` alone would not give. Runs until killed; prints "latched N" when ready.

Usage: latch_statics.py BAG
"""
import sys

import rosbag
import rospy
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage


def main(path):
    rospy.init_node("latch_statics", anonymous=True, disable_signals=True)
    tf = TFMessage()
    urdfs = {}
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            if topic == "/tf_static":
                tf.transforms.extend(msg.transforms)
            elif topic.endswith("/robot_description"):
                urdfs[topic] = msg.data
    pubs = []
    if tf.transforms:
        p = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        p.publish(tf)
        pubs.append(p)
    for topic, text in urdfs.items():
        rospy.set_param(topic, text)
        p = rospy.Publisher(topic, String, queue_size=1, latch=True)
        p.publish(String(data=text))
        pubs.append(p)
    print("latched %d" % len(pubs), flush=True)
    rospy.spin()


if __name__ == "__main__":
    main(sys.argv[1])
