// The ROS 2 messages of a simulated team, from a GhostLab session directory (manifest.json +
// binary PCD frames), in log-time order: {topic, type, t (bigint ns), msg (a plain object
// for @foxglove/rosmsg2-serialization's MessageWriter)}. Shared by the MCAP writer and the
// Foxglove WebSocket test server.
import fs from "node:fs";
import path from "node:path";

const ORIGIN_S = 1700000000;  // ROS time of the session's stamp 0

function readPcd(file) {
  const buf = fs.readFileSync(file);
  const end = buf.indexOf("DATA binary\n");
  if (end < 0) throw new Error(`${file}: not a binary PCD`);
  const header = buf.subarray(0, end).toString("latin1");
  const get = (k) => header.split("\n").find((l) => l.startsWith(k + " ")).split(" ").slice(1);
  const fields = get("FIELDS"), sizes = get("SIZE").map(Number), types = get("TYPE");
  const points = Number(get("POINTS")[0]);
  const step = sizes.reduce((s, x) => s + x, 0);
  const want = ["x", "y", "z", "rgb", "intensity"];
  if (fields.join(" ") !== want.join(" ") || step !== 20 || types.join("") !== "FFFUF")
    throw new Error(`${file}: unexpected fields ${fields} ${types}`);
  const body = buf.subarray(end + "DATA binary\n".length, end + "DATA binary\n".length + points * step);
  if (body.length !== points * step) throw new Error(`${file}: short body`);
  return { points, data: new Uint8Array(body) };
}

function quatOfMatrix(m) {  // row-major 3x3 -> [x, y, z, w]
  const [a, b, c, d, e, f, g, h, i] = m;
  const t = a + e + i;
  let x, y, z, w;
  if (t > 0) {
    const s = Math.sqrt(t + 1) * 2;
    w = 0.25 * s; x = (h - f) / s; y = (c - g) / s; z = (d - b) / s;
  } else if (a > e && a > i) {
    const s = Math.sqrt(1 + a - e - i) * 2;
    w = (h - f) / s; x = 0.25 * s; y = (b + d) / s; z = (c + g) / s;
  } else if (e > i) {
    const s = Math.sqrt(1 + e - a - i) * 2;
    w = (c - g) / s; x = (b + d) / s; y = 0.25 * s; z = (f + h) / s;
  } else {
    const s = Math.sqrt(1 + i - a - e) * 2;
    w = (d - b) / s; x = (c + g) / s; y = (f + h) / s; z = 0.25 * s;
  }
  return [x, y, z, w];
}

const yawQuat = (theta) => ({ x: 0, y: 0, z: Math.sin(theta / 2), w: Math.cos(theta / 2) });
const stampOf = (s) => {
  const ns = BigInt(Math.round((ORIGIN_S + s) * 1e6)) * 1000n;  // microsecond-exact stamps
  return { ns, msg: { sec: Number(ns / 1000000000n), nanosec: Number(ns % 1000000000n) } };
};
function planarCov(c9) {  // 3x3 (x, y, yaw) row-major -> 6x6 at rows/cols 0, 1, 5
  const out = new Array(36).fill(0);
  const idx = [0, 1, 5];
  for (let r = 0; r < 3; ++r) for (let k = 0; k < 3; ++k) out[6 * idx[r] + idx[k]] = c9[3 * r + k];
  return out;
}

export function buildMessages(session) {
  const manifest = JSON.parse(fs.readFileSync(path.join(session, "manifest.json"), "utf8"));
  const msgs = [];  // {topic, type, t (bigint ns), msg}
  const name = (r) => manifest.robots[r].name;
  const t0 = stampOf(manifest.frames.length ? manifest.frames[0].stamp : 0);
  msgs.push({
    topic: "/tf_static", type: "tf2_msgs/msg/TFMessage", t: t0.ns,
    msg: {
      transforms: manifest.robots.map((rb) => {
        const [x, y, z, w] = quatOfMatrix(rb.mount.rotation);
        return {
          header: { stamp: t0.msg, frame_id: `${rb.name}/base_link` }, child_frame_id: `${rb.name}/sensor`,
          transform: { translation: { x: rb.mount.translation[0], y: rb.mount.translation[1], z: rb.mount.translation[2] },
                       rotation: { x, y, z, w } },
        };
      }),
    },
  });
  msgs.push({ topic: "/ghostlab/note", type: "std_msgs/msg/String", t: t0.ns, msg: { data: `team of ${manifest.robots.length}` } });
  manifest.robots.forEach((rb, r) => {
    const ranges = [0.5, 1.25, 2.0, Number.POSITIVE_INFINITY, 3.5].map((v) => v + r);
    msgs.push({
      topic: `/${rb.name}/scan`, type: "sensor_msgs/msg/LaserScan", t: t0.ns,
      msg: { header: { stamp: t0.msg, frame_id: `${rb.name}/laser` }, angle_min: -1.5, angle_max: 1.5, angle_increment: 0.75,
             time_increment: 0, scan_time: 0.1, range_min: 0.1, range_max: 30, ranges, intensities: [1, 2, 3, 4, 5] },
    });
  });
  for (const f of manifest.frames) {
    const n = name(f.robot);
    const st = stampOf(f.stamp);
    const header = (frame_id) => ({ stamp: st.msg, frame_id });
    const cloud = readPcd(path.join(session, f.file));
    msgs.push({
      topic: `/${n}/points`, type: "sensor_msgs/msg/PointCloud2", t: st.ns,
      msg: {
        header: header(`${n}/sensor`), height: 1, width: cloud.points,
        fields: [
          { name: "x", offset: 0, datatype: 7, count: 1 }, { name: "y", offset: 4, datatype: 7, count: 1 },
          { name: "z", offset: 8, datatype: 7, count: 1 }, { name: "rgb", offset: 12, datatype: 6, count: 1 },
          { name: "intensity", offset: 16, datatype: 7, count: 1 },
        ],
        is_bigendian: false, point_step: 20, row_step: 20 * cloud.points, data: cloud.data, is_dense: true,
      },
    });
    const pose = (p) => ({ position: { x: p.x, y: p.y, z: 0 }, orientation: yawQuat(p.theta) });
    msgs.push({
      topic: `/${n}/odom`, type: "nav_msgs/msg/Odometry", t: st.ns,
      msg: { header: header(`${n}/odom`), child_frame_id: `${n}/base_link`,
             pose: { pose: pose(f.odometry), covariance: planarCov([0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.002]) },
             twist: { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } }, covariance: new Array(36).fill(0) } },
    });
    msgs.push({
      topic: `/${n}/amcl_pose`, type: "geometry_msgs/msg/PoseWithCovarianceStamped", t: st.ns,
      msg: { header: header("map"), pose: { pose: pose(f.estimate), covariance: planarCov(f.covariance) } },
    });
    msgs.push({ topic: `/${n}/goal_pose`, type: "geometry_msgs/msg/PoseStamped", t: st.ns,
                msg: { header: header("map"), pose: pose(f.estimate) } });
    msgs.push({
      topic: "/tf", type: "tf2_msgs/msg/TFMessage", t: st.ns,
      msg: { transforms: [{ header: header("map"), child_frame_id: `${n}/base_link`,
                            transform: { translation: { x: f.estimate.x, y: f.estimate.y, z: 0 }, rotation: yawQuat(f.estimate.theta) } }] },
    });
  }
  msgs.sort((a, b) => (a.t < b.t ? -1 : a.t > b.t ? 1 : 0));
  return msgs;
}


// ---------------------------------------------------------------------------------------------
// What a real robot team publishes, mirroring tests/ros/write_team_bag.py (the ROS 1 bag of
// the same team): no GhostLab topic, only standard messages. Per robot NS (its name when a
// valid ROS name, else robotI):
//   /NS/odom         nav_msgs/Odometry, NS/odom -> NS/base_link, the frame's odometry pose
//   /NS/amcl_pose    geometry_msgs/PoseWithCovarianceStamped in "map", the estimate (unless amcl: false)
//   /NS/ground_truth nav_msgs/Odometry in "map", the true pose (when the session has one)
//   /NS/scan         sensor_msgs/LaserScan (robots in `laserscan`: a 2-D laser whose beams are
//                    stepDeg apart over fovDeg, centred on +x, built from the frame's points), or
//   /NS/points       sensor_msgs/PointCloud2, x y z intensity (float32) + label (uint8, the truth code)
//   frame_id NS/laser.
//   /tf_static            NS/base_link -> NS/laser, the mount (unless tfStatic: false)
//   /NS/robot_description std_msgs/String (urdf: true): the body as collision boxes (base and
//                         mast), the fixed joint base_link -> laser at the mount.
// The statics are logged at the first frame's stamp; per frame the order is odometry,
// estimate, truth, then the sensor message.

/** Robot namespaces as write_team_bag.py's namespaces(). */
function namespacesOf(robots) {
  const used = new Set();
  return robots.map((r, i) => {
    let ns = /^[A-Za-z][A-Za-z0-9_]*$/.test(r.name) ? r.name : `robot${i}`;
    while (used.has(ns)) ns += "_";
    used.add(ns);
    return ns;
  });
}

const pyFloat = (x) => {  // Python's str() of a float, as write_team_bag.py's f-strings print it
  const s = String(x);
  return /[.eEn]/.test(s) ? s : `${s}.0`;
};

/** write_team_bag.py's urdf_of. */
function urdfOf(robot) {
  const b = robot.body;
  const [l, w, h] = b.size.map(pyFloat), wc = b.wheel_clearance;
  const [ml, mw, mh] = b.mast_size.map(pyFloat);
  const t = robot.mount.translation.map(pyFloat);
  const r = robot.mount.rotation;  // row-major 3x3
  const pitch = Math.asin(Math.max(-1, Math.min(1, -r[6])));
  const roll = Math.atan2(r[7], r[8]);
  const yaw = Math.atan2(r[3], r[0]);
  const H = b.size[2], MH = b.mast_size[2];
  return `<?xml version="1.0"?>
<robot name="${robot.name}">
  <link name="base_footprint"/>
  <joint name="footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision><origin xyz="0 0 ${pyFloat(wc + H / 2)}" rpy="0 0 0"/><geometry><box size="${l} ${w} ${h}"/></geometry></collision>
  </link>
  <link name="mast">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="${ml} ${mw} ${mh}"/></geometry></collision>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/><child link="mast"/><origin xyz="0 0 ${pyFloat(wc + H + MH / 2)}" rpy="0 0 0"/>
  </joint>
  <link name="laser"/>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="${t[0]} ${t[1]} ${t[2]}" rpy="${pyFloat(roll)} ${pyFloat(pitch)} ${pyFloat(yaw)}"/>
  </joint>
</robot>
`;
}

/** write_team_bag.py's scan_of: one beam per point, by the point's bearing in the sensor's x-y plane. */
function scanOf(cloud, fovDeg, stepDeg) {
  const n = Math.round(fovDeg / stepDeg) + 1;
  const angleMin = (-fovDeg * Math.PI) / 180 / 2, inc = (stepDeg * Math.PI) / 180;
  const ranges = new Float32Array(n).fill(Number.POSITIVE_INFINITY), intensities = new Float32Array(n);
  const dv = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  for (let p = 0; p < cloud.points; ++p) {
    const x = dv.getFloat32(20 * p, true), y = dv.getFloat32(20 * p + 4, true);
    const i = Math.round((Math.atan2(y, x) - angleMin) / inc);
    if (i < 0 || i >= n) throw new Error(`a point at bearing ${Math.atan2(y, x)} is outside the scan`);
    ranges[i] = Math.hypot(x, y);
    intensities[i] = dv.getFloat32(20 * p + 16, true);
  }
  return { angle_min: angleMin, angle_max: angleMin + (n - 1) * inc, angle_increment: inc, time_increment: 0, scan_time: 0,
           range_min: 0.05, range_max: 80, ranges, intensities };
}

/** write_team_bag.py's cloud_of: x y z intensity (float32) + label (uint8), 20 bytes a point. */
function cloudOf(cloud, labels) {
  const src = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  const data = new Uint8Array(20 * cloud.points);
  const dst = new DataView(data.buffer);
  for (let p = 0; p < cloud.points; ++p) {
    for (const o of [0, 4, 8]) dst.setFloat32(20 * p + o, src.getFloat32(20 * p + o, true), true);
    dst.setFloat32(20 * p + 12, src.getFloat32(20 * p + 16, true), true);
    dst.setUint8(20 * p + 16, labels ? labels[p] & 0xff : 0);
  }
  return {
    height: 1, width: cloud.points,
    fields: [
      { name: "x", offset: 0, datatype: 7, count: 1 }, { name: "y", offset: 4, datatype: 7, count: 1 },
      { name: "z", offset: 8, datatype: 7, count: 1 }, { name: "intensity", offset: 12, datatype: 7, count: 1 },
      { name: "label", offset: 16, datatype: 2, count: 1 },
    ],
    is_bigendian: false, point_step: 20, row_step: 20 * cloud.points, data, is_dense: true,
  };
}

/**
 * The messages a robot team records (see above). Options: laserscan ("all" or robot indices),
 * urdf, tfStatic (default true), amcl (default true), fovDeg (180), stepDeg (1).
 */
export function buildRobotTeamMessages(session, o = {}) {
  const opt = { laserscan: [], urdf: false, tfStatic: true, amcl: true, fovDeg: 180, stepDeg: 1, ...o };
  const manifest = JSON.parse(fs.readFileSync(path.join(session, "manifest.json"), "utf8"));
  const robots = manifest.robots, ns = namespacesOf(robots);
  const scans = new Set(opt.laserscan === "all" ? robots.map((_, i) => i) : opt.laserscan);
  let truth = null;
  if (manifest.labels?.truth) {
    const b = fs.readFileSync(path.join(session, manifest.labels.truth));
    truth = new Uint32Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
  }
  const msgs = [];
  const t0 = stampOf(manifest.frames.length ? Math.min(...manifest.frames.map((f) => f.stamp)) : 0);
  if (opt.tfStatic)
    msgs.push({
      topic: "/tf_static", type: "tf2_msgs/msg/TFMessage", t: t0.ns,
      msg: {
        transforms: robots.map((rb, i) => {
          const [x, y, z, w] = quatOfMatrix(rb.mount.rotation);
          return {
            header: { stamp: t0.msg, frame_id: `${ns[i]}/base_link` }, child_frame_id: `${ns[i]}/laser`,
            transform: { translation: { x: rb.mount.translation[0], y: rb.mount.translation[1], z: rb.mount.translation[2] },
                         rotation: { x, y, z, w } },
          };
        }),
      },
    });
  if (opt.urdf)
    robots.forEach((rb, i) =>
      msgs.push({ topic: `/${ns[i]}/robot_description`, type: "std_msgs/msg/String", t: t0.ns, msg: { data: urdfOf(rb) } }));
  let offset = 0;
  const pose = (p) => ({ position: { x: p.x, y: p.y, z: 0 }, orientation: yawQuat(p.theta) });
  const zeroTwist = { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } }, covariance: new Array(36).fill(0) };
  for (const f of manifest.frames) {
    const n = ns[f.robot];
    const st = stampOf(f.stamp);
    const header = (frame_id) => ({ stamp: st.msg, frame_id });
    const cloud = readPcd(path.join(session, f.file));
    const labels = truth ? truth.subarray(offset, offset + cloud.points) : null;
    offset += cloud.points;
    msgs.push({
      topic: `/${n}/odom`, type: "nav_msgs/msg/Odometry", t: st.ns,
      msg: { header: header(`${n}/odom`), child_frame_id: `${n}/base_link`,
             pose: { pose: pose(f.odometry), covariance: new Array(36).fill(0) }, twist: zeroTwist },
    });
    if (opt.amcl)
      msgs.push({
        topic: `/${n}/amcl_pose`, type: "geometry_msgs/msg/PoseWithCovarianceStamped", t: st.ns,
        msg: { header: header("map"), pose: { pose: pose(f.estimate), covariance: planarCov(f.covariance) } },
      });
    if (f.truth)
      msgs.push({
        topic: `/${n}/ground_truth`, type: "nav_msgs/msg/Odometry", t: st.ns,
        msg: { header: header("map"), child_frame_id: `${n}/base_link`,
               pose: { pose: pose(f.truth), covariance: new Array(36).fill(0) }, twist: zeroTwist },
      });
    if (scans.has(f.robot))
      msgs.push({ topic: `/${n}/scan`, type: "sensor_msgs/msg/LaserScan", t: st.ns,
                  msg: { header: header(`${n}/laser`), ...scanOf(cloud, opt.fovDeg, opt.stepDeg) } });
    else
      msgs.push({ topic: `/${n}/points`, type: "sensor_msgs/msg/PointCloud2", t: st.ns,
                  msg: { header: header(`${n}/laser`), ...cloudOf(cloud, labels) } });
  }
  msgs.sort((a, b) => (a.t < b.t ? -1 : a.t > b.t ? 1 : 0));
  return msgs;
}

/** Parses the robot-team options shared by the writer and the server; returns true when `argv[i]` was one. */
export function robotTeamOption(argv, i, o) {
  const k = argv[i];
  if (k === "--laserscan") o.laserscan = argv[i + 1] === "all" ? "all" : argv[i + 1].split(",").filter(Boolean).map(Number);
  else if (k === "--urdf") o.urdf = true;
  else if (k === "--no-tf-static") o.tfStatic = false;
  else if (k === "--no-amcl") o.amcl = false;
  else if (k === "--fov-deg") o.fovDeg = Number(argv[i + 1]);
  else if (k === "--step-deg") o.stepDeg = Number(argv[i + 1]);
  else return 0;
  return ["--urdf", "--no-tf-static", "--no-amcl"].includes(k) ? 1 : 2;
}
