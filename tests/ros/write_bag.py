#!/usr/bin/python3
"""Writes a small two-robot bag with python3-rosbag (not with GhostLab), for the import test.

robot1: 3 clouds, unorganized, fields x y z intensity (float32), point_step 16,
        100 points each; odometry at 10 Hz from t=100.0 moving +x at 1 m/s;
        tf_static robot1/base_link -> robot1/laser: translation (0.2, 0, 0.3).
robot2: 2 clouds, organized 4 x 5, fields x y z (float32) + rgb (packed float32),
        point_step 16, with 3 NaN cells each (17 valid points a cloud); odometry fixed at
        (1, 2) facing +y; cloud frame robot2/base_link (no mount).
Usage: write_bag.py OUT.bag [--big-endian]
  --big-endian: robot2's second cloud claims is_bigendian (the importer must refuse it).
"""
import math
import struct
import sys

import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import PointCloud2, PointField
from tf2_msgs.msg import TFMessage


def odom(ns, t, x, y, yaw):
    m = Odometry()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = ns + "/odom"
    m.child_frame_id = ns + "/base_link"
    m.pose.pose.position.x = x
    m.pose.pose.position.y = y
    m.pose.pose.orientation.z = math.sin(yaw / 2)
    m.pose.pose.orientation.w = math.cos(yaw / 2)
    return m


def robot1_cloud(t, k):
    m = PointCloud2()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = "robot1/laser"
    m.height, m.width = 1, 100
    m.fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                PointField("z", 8, PointField.FLOAT32, 1), PointField("intensity", 12, PointField.FLOAT32, 1)]
    m.is_bigendian = False
    m.point_step, m.row_step = 16, 1600
    m.data = b"".join(struct.pack("<ffff", 1.0 + 0.01 * i, 0.0, 0.0, float(i + k)) for i in range(100))
    m.is_dense = True
    return m


def robot2_cloud(t):
    m = PointCloud2()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = "robot2/base_link"
    m.height, m.width = 4, 5
    m.fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                PointField("z", 8, PointField.FLOAT32, 1), PointField("rgb", 12, PointField.FLOAT32, 1)]
    m.is_bigendian = False
    m.point_step, m.row_step = 16, 80
    nan_cells = {(0, 0), (1, 3), (3, 4)}
    rgb = struct.unpack("<f", struct.pack("<I", 0x00FF8010))[0]
    out = []
    for r in range(4):
        for c in range(5):
            if (r, c) in nan_cells:
                out.append(struct.pack("<ffff", float("nan"), float("nan"), float("nan"), rgb))
            else:
                out.append(struct.pack("<ffff", 1.0, 0.1 * c, 0.1 * r, rgb))
    m.data = b"".join(out)
    m.is_dense = False
    return m


def main(path, big_endian):
    with rosbag.Bag(path, "w") as bag:
        tf = TFMessage()
        ts = TransformStamped()
        ts.header.stamp = rospy.Time.from_sec(100.0)
        ts.header.frame_id = "robot1/base_link"
        ts.child_frame_id = "robot1/laser"
        ts.transform.translation.x = 0.2
        ts.transform.translation.z = 0.3
        ts.transform.rotation.w = 1.0
        tf.transforms.append(ts)
        bag.write("/tf_static", tf, rospy.Time.from_sec(100.0))
        for i in range(11):  # 100.0 .. 101.0
            t = 100.0 + 0.1 * i
            bag.write("/robot1/odom", odom("robot1", t, 1.0 * (t - 100.0), 0.0, 0.0), rospy.Time.from_sec(t))
            bag.write("/robot2/odom", odom("robot2", t, 1.0, 2.0, math.pi / 2), rospy.Time.from_sec(t))
        for k, t in enumerate([100.25, 100.5, 100.75]):
            bag.write("/robot1/points", robot1_cloud(t, k), rospy.Time.from_sec(t))
        for t in [100.3, 100.6]:
            cloud = robot2_cloud(t)
            cloud.is_bigendian = big_endian and t > 100.5
            bag.write("/robot2/points", cloud, rospy.Time.from_sec(t))


if __name__ == "__main__":
    main(sys.argv[1], "--big-endian" in sys.argv[2:])
