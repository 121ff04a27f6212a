#!/usr/bin/python3
"""Writes a GhostLab session log (manifest.json + frames/*.pcd + labels/truth.label) as the
ROS 1 bag a real robot team would record, with python3-rosbag (not with GhostLab): no
GhostLab team message, only standard messages.

Per robot NS (the robot's name made a valid ROS name, else robotI):
  /NS/odom         nav_msgs/Odometry, NS/odom -> NS/base_link, the frame's odometry pose
  /NS/amcl_pose    geometry_msgs/PoseWithCovarianceStamped in "map", the frame's estimate
  /NS/ground_truth nav_msgs/Odometry, the true pose (when the session has one)
  /NS/scan         sensor_msgs/LaserScan (robots given with --laserscan; a 2-D laser whose
                   beams are `--step-deg` apart over `--fov-deg`, centred on +x), or
  /NS/points       sensor_msgs/PointCloud2, x y z intensity (F4) + label (U1, the truth code)
  header.seq counts from 0 per topic, as a ROS publisher does; frame_id NS/laser.
/tf_static: NS/base_link -> NS/laser, the robot's mount (unless --no-tf-static).
/NS/robot_description (std_msgs/String, with --urdf): a URDF with the robot's body as
collision boxes (base and mast) and the fixed joint base_link -> laser at the mount.

--no-amcl leaves the estimate out: the robots' poses then come from odometry alone.
--odom-as-tf gives the odometry as /tf (NS/odom -> NS/base_link) instead of /NS/odom.
Usage: write_team_bag.py SESSION_DIR OUT.bag [--laserscan all|I,J] [--urdf] [--no-tf-static]
       [--no-amcl] [--odom-as-tf] [--fov-deg 180] [--step-deg 1]
"""
import argparse
import json
import math
import os
import re
import struct

import numpy as np
import rosbag
import rospy
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan, PointCloud2, PointField
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

ORIGIN = 1000.0  # ROS time (s) of session time 0


def read_pcd(path):
    with open(path, "rb") as f:
        data = f.read()
    header = {}
    pos = 0
    while True:
        end = data.index(b"\n", pos)
        line = data[pos:end].decode()
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        key, _, rest = line.partition(" ")
        header[key] = rest.split()
        if key == "DATA":
            break
    assert header["DATA"][0] == "binary", path
    fields, sizes, types = header["FIELDS"], [int(s) for s in header["SIZE"]], header["TYPE"]
    dtype = np.dtype([(n, {"F": "<f", "U": "<u", "I": "<i"}[t] + str(s)) for n, s, t in zip(fields, sizes, types)])
    n = int(header["POINTS"][0])
    return np.frombuffer(data, dtype=dtype, count=n, offset=pos)


def quat_of_yaw(yaw):
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def quat_of_matrix(m):
    # Rotation matrix (row-major 9) to quaternion (x, y, z, w), Shepperd's method.
    r = np.array(m, dtype=float).reshape(3, 3)
    t = np.trace(r)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        return ((r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s)
    i = int(np.argmax([r[0, 0], r[1, 1], r[2, 2]]))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k]) * 2
    q = [0.0, 0.0, 0.0]
    q[i] = 0.25 * s
    q[j] = (r[j, i] + r[i, j]) / s
    q[k] = (r[k, i] + r[i, k]) / s
    return (q[0], q[1], q[2], (r[k, j] - r[j, k]) / s)


def set_pose(p, pose2):
    p.position.x, p.position.y = pose2["x"], pose2["y"]
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = quat_of_yaw(pose2["theta"])


def namespaces(robots):
    out, used = [], set()
    for i, r in enumerate(robots):
        ns = r["name"] if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", r["name"]) else "robot%d" % i
        while ns in used:
            ns += "_"
        used.add(ns)
        out.append(ns)
    return out


def urdf_of(robot):
    b = robot["body"]
    l, w, h = b["size"]
    wc = b["wheel_clearance"]
    ml, mw, mh = b["mast_size"]
    t = robot["mount"]["translation"]
    r = np.array(robot["mount"]["rotation"], dtype=float).reshape(3, 3)
    # Fixed-axis roll, pitch, yaw of the mount (URDF's rpy).
    pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
    roll = math.atan2(r[2, 1], r[2, 2])
    yaw = math.atan2(r[1, 0], r[0, 0])
    return f"""<?xml version="1.0"?>
<robot name="{robot['name']}">
  <link name="base_footprint"/>
  <joint name="footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision><origin xyz="0 0 {wc + h / 2}" rpy="0 0 0"/><geometry><box size="{l} {w} {h}"/></geometry></collision>
  </link>
  <link name="mast">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="{ml} {mw} {mh}"/></geometry></collision>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/><child link="mast"/><origin xyz="0 0 {wc + h + mh / 2}" rpy="0 0 0"/>
  </joint>
  <link name="laser"/>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="{t[0]} {t[1]} {t[2]}" rpy="{roll} {pitch} {yaw}"/>
  </joint>
</robot>
"""


def scan_of(points, fov_deg, step_deg):
    n = int(round(fov_deg / step_deg)) + 1
    angle_min = -math.radians(fov_deg) / 2
    inc = math.radians(step_deg)
    ranges = [float("inf")] * n
    intensities = [0.0] * n
    for p in points:
        a = math.atan2(float(p["y"]), float(p["x"]))
        i = int(round((a - angle_min) / inc))
        assert 0 <= i < n, (a, i)
        ranges[i] = math.hypot(float(p["x"]), float(p["y"]))
        intensities[i] = float(p["intensity"])
    m = LaserScan()
    m.angle_min, m.angle_max, m.angle_increment = angle_min, angle_min + (n - 1) * inc, inc
    m.time_increment, m.scan_time = 0.0, 0.0
    m.range_min, m.range_max = 0.05, 80.0
    m.ranges, m.intensities = ranges, intensities
    return m


def cloud_of(points, labels):
    m = PointCloud2()
    m.height, m.width = 1, len(points)
    m.fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                PointField("z", 8, PointField.FLOAT32, 1), PointField("intensity", 12, PointField.FLOAT32, 1),
                PointField("label", 16, PointField.UINT8, 1)]
    m.is_bigendian, m.is_dense = False, True
    m.point_step = 20
    m.row_step = 20 * len(points)
    out = np.zeros(len(points), dtype=np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("i", "<f4"), ("l", "u1"),
                                                ("pad", "u1", 3)]))
    out["x"], out["y"], out["z"], out["i"] = points["x"], points["y"], points["z"], points["intensity"]
    out["l"] = labels
    m.data = out.tobytes()
    return m


def write_estimate(bag, n, stamp, f, next_seq):
    p = PoseWithCovarianceStamped()
    p.header.seq = next_seq(n + "/amcl_pose")
    p.header.stamp, p.header.frame_id = stamp, "map"
    set_pose(p.pose.pose, f["estimate"])
    c = f["covariance"]
    idx = [0, 1, 5]
    cov = [0.0] * 36
    for ri in range(3):
        for ci in range(3):
            cov[6 * idx[ri] + idx[ci]] = c[3 * ri + ci]
    p.pose.covariance = cov
    bag.write("/" + n + "/amcl_pose", p, stamp)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("session")
    ap.add_argument("out")
    ap.add_argument("--laserscan", default="")
    ap.add_argument("--urdf", action="store_true")
    ap.add_argument("--no-tf-static", action="store_true")
    ap.add_argument("--no-amcl", action="store_true")
    ap.add_argument("--odom-as-tf", action="store_true")
    ap.add_argument("--fov-deg", type=float, default=180.0)
    ap.add_argument("--step-deg", type=float, default=1.0)
    ap.add_argument("--compression", choices=["none", "lz4", "bz2"], default="none",
                    help="the chunks' compression, as `rosbag record --lz4` / `--bz2` writes them")
    a = ap.parse_args()

    man = json.load(open(os.path.join(a.session, "manifest.json")))
    robots = man["robots"]
    ns = namespaces(robots)
    scans = set(range(len(robots))) if a.laserscan == "all" else {int(x) for x in a.laserscan.split(",") if x}
    truth = None
    if man.get("labels", {}).get("truth"):
        truth = np.fromfile(os.path.join(a.session, man["labels"]["truth"]), dtype="<u4")
    t0 = rospy.Time.from_sec(ORIGIN + min(0.0, min(f["stamp"] for f in man["frames"])) - 0.5)
    seq = {}

    def next_seq(topic):
        seq[topic] = seq.get(topic, -1) + 1
        return seq[topic]

    with rosbag.Bag(a.out, "w", compression=a.compression) as bag:
        if not a.no_tf_static:
            tf = TFMessage()
            for i, r in enumerate(robots):
                ts = TransformStamped()
                ts.header.stamp = t0
                ts.header.frame_id, ts.child_frame_id = ns[i] + "/base_link", ns[i] + "/laser"
                tr = r["mount"]["translation"]
                ts.transform.translation.x, ts.transform.translation.y, ts.transform.translation.z = tr
                q = quat_of_matrix(r["mount"]["rotation"])
                ts.transform.rotation.x, ts.transform.rotation.y, ts.transform.rotation.z, ts.transform.rotation.w = q
                tf.transforms.append(ts)
            bag.write("/tf_static", tf, t0)
        if a.urdf:
            for i, r in enumerate(robots):
                bag.write("/" + ns[i] + "/robot_description", String(data=urdf_of(r)), t0)
        offset = 0
        for f in man["frames"]:
            r = f["robot"]
            n = ns[r]
            stamp = rospy.Time.from_sec(ORIGIN + f["stamp"])
            pts = read_pcd(os.path.join(a.session, f["file"]))
            labels = truth[offset:offset + len(pts)] if truth is not None else np.zeros(len(pts), dtype="<u4")
            offset += len(pts)

            if a.odom_as_tf:
                ts = TransformStamped()
                ts.header.stamp, ts.header.frame_id, ts.child_frame_id = stamp, n + "/odom", n + "/base_link"
                ts.transform.translation.x, ts.transform.translation.y = f["odometry"]["x"], f["odometry"]["y"]
                q = quat_of_yaw(f["odometry"]["theta"])
                ts.transform.rotation.x, ts.transform.rotation.y, ts.transform.rotation.z, ts.transform.rotation.w = q
                bag.write("/tf", TFMessage(transforms=[ts]), stamp)
            else:
                o = Odometry()
                o.header.seq = next_seq(n + "/odom")
                o.header.stamp, o.header.frame_id, o.child_frame_id = stamp, n + "/odom", n + "/base_link"
                set_pose(o.pose.pose, f["odometry"])
                bag.write("/" + n + "/odom", o, stamp)

            if not a.no_amcl:
                write_estimate(bag, n, stamp, f, next_seq)

            if f.get("truth"):
                g = Odometry()
                g.header.seq = next_seq(n + "/ground_truth")
                g.header.stamp, g.header.frame_id, g.child_frame_id = stamp, "map", n + "/base_link"
                set_pose(g.pose.pose, f["truth"])
                bag.write("/" + n + "/ground_truth", g, stamp)

            if r in scans:
                m = scan_of(pts, a.fov_deg, a.step_deg)
                topic = "/" + n + "/scan"
            else:
                m = cloud_of(pts, labels.astype(np.uint8))
                topic = "/" + n + "/points"
            m.header.seq = next_seq(topic)
            m.header.stamp, m.header.frame_id = stamp, n + "/laser"
            bag.write(topic, m, stamp)


if __name__ == "__main__":
    main()
