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

