// Writes a GhostLab session (manifest.json + binary PCD frames) as a ROS 2 MCAP log with
// the reference implementations (@mcap/core's McapWriter, @foxglove/rosmsg2-serialization),
// then reads the file back with @mcap/core's McapStreamReader to say what a reader must
// find in it (for a file cut short: what survives the cut).
//
//   node write_team_mcap.mjs SESSION OUT.mcap [--compression zstd|lz4|none] [--unchunked]
//        [--summary full|index|none] [--shuffle] [--cut FRACTION] [--expect OUT.json]
//        [--jsonl OUT.jsonl] [--chunk-size BYTES] [--part I/N]
//        [--fault short-cdr|big-endian|orphan-channel] [--plain]
//        [--as-robots [--laserscan all|I,J] [--urdf] [--no-tf-static] [--no-amcl] [--fov-deg D] [--step-deg D]]
//
// Topics per robot NAME: /NAME/points (PointCloud2: x y z float32, rgb uint32, intensity
// float32, the frame's sensor-frame points), /NAME/odom (Odometry, the frame's odometry),
// /NAME/amcl_pose (PoseWithCovarianceStamped, its estimate and covariance), /NAME/goal_pose
// (PoseStamped, the estimate), /NAME/scan (one LaserScan); /tf (TFMessage: map -> NAME/base_link
// per frame), /tf_static (the sensor mounts), /ghostlab/note (std_msgs/String). --plain writes
// only what a robot team publishes: /NAME/points, /NAME/odom, /NAME/amcl_pose, /tf, /tf_static.
// --as-robots writes instead what tests/ros/write_team_bag.py writes as a ROS 1 bag (the team
// as real robots record it: LaserScan or PointCloud2 robots, a URDF per robot, with or without
// tf_static and amcl_pose; team_messages.mjs's buildRobotTeamMessages says what).
import fs from "node:fs";
import path from "node:path";
import { crc32 } from "@foxglove/crc";
import { McapWriter, McapStreamReader, McapRecordBuilder } from "@mcap/core";
import { MessageWriter, MessageReader } from "@foxglove/rosmsg2-serialization";
import { parse } from "@foxglove/rosmsg";
import * as zstd from "@foxglove/wasm-zstd";
import lz4decompress from "@foxglove/wasm-lz4";
import lz4js from "lz4js";
import { schemaText } from "./ros2msg.mjs";
import { buildMessages, buildRobotTeamMessages, robotTeamOption } from "./team_messages.mjs";


function parseArgs(argv) {
  const a = { compression: "zstd", chunked: true, summary: "full", shuffle: false, cut: 0, chunkSize: 96 * 1024, robots: {} };
  a.session = argv[0];
  a.out = argv[1];
  for (let i = 2; i < argv.length; ++i) {
    const k = argv[i];
    const used = robotTeamOption(argv, i, a.robots);
    if (used) i += used - 1;
    else if (k === "--as-robots") a.asRobots = true;
    else if (k === "--compression") a.compression = argv[++i];
    else if (k === "--unchunked") a.chunked = false;
    else if (k === "--summary") a.summary = argv[++i];
    else if (k === "--shuffle") a.shuffle = true;
    else if (k === "--cut") a.cut = Number(argv[++i]);
    else if (k === "--expect") a.expect = argv[++i];
    else if (k === "--jsonl") a.jsonl = argv[++i];
    else if (k === "--chunk-size") a.chunkSize = Number(argv[++i]);
    else if (k === "--fault") a.fault = argv[++i];
    else if (k === "--plain") a.plain = true;
    else if (k === "--part") a.part = argv[++i].split("/").map(Number);
    else throw new Error(`unknown option ${k}`);
  }
  if (!a.session || !a.out) throw new Error("usage: write_team_mcap.mjs SESSION OUT.mcap [options]");
  if (!["zstd", "lz4", "none"].includes(a.compression)) throw new Error(`bad --compression ${a.compression}`);
  if (!["full", "index", "none"].includes(a.summary)) throw new Error(`bad --summary ${a.summary}`);
  return a;
}

/** Groups of 7 reversed: log times run backwards inside a chunk and chunks overlap in time. */
function shuffled(msgs) {
  const out = [];
  for (let i = 0; i < msgs.length; i += 7) out.push(...msgs.slice(i, i + 7).reverse());
  return out;
}

class MemoryWritable {
  constructor() { this.parts = []; this.size = 0n; }
  position() { return this.size; }
  async write(buf) { this.parts.push(Buffer.from(buf)); this.size += BigInt(buf.byteLength); }
  bytes() { return Buffer.concat(this.parts); }
}

async function writeMcap(msgs, a) {
  await zstd.isLoaded;
  const w = new MemoryWritable();
  const full = a.summary === "full", index = a.summary !== "none";
  const compressChunk = a.compression === "none" ? undefined
    : a.compression === "zstd" ? (d) => ({ compression: "zstd", compressedData: zstd.compress(d, 3) })
    : (d) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4js.compress(d)) });
  const writer = new McapWriter({
    writable: w, useChunks: a.chunked, chunkSize: a.chunkSize, compressChunk,
    useStatistics: full, useSummaryOffsets: index, useChunkIndex: index, useMessageIndex: index,
    repeatSchemas: index, repeatChannels: index, useAttachmentIndex: index, useMetadataIndex: index,
  });
  await writer.start({ profile: "ros2", library: "ghostlab-test/@mcap/core" });
  const channels = new Map(), writers = new Map(), seen = {};
  const faultTopic = (leaf) => msgs.find((m) => m.topic.endsWith("/" + leaf)).topic;
  let seq = 0;
  for (const m of msgs) {
    if (!channels.has(m.topic)) {
      const text = schemaText(m.type);
      const schemaId = await writer.registerSchema({ name: m.type, encoding: "ros2msg", data: new TextEncoder().encode(text) });
      channels.set(m.topic, await writer.registerChannel({ topic: m.topic, schemaId, messageEncoding: "cdr", metadata: new Map() }));
    }
    if (!writers.has(m.type)) writers.set(m.type, new MessageWriter(parse(schemaText(m.type), { ros2: true })));
    let data = writers.get(m.type).writeMessage(m.msg);
    const nth = (seen[m.topic] = (seen[m.topic] ?? 0) + 1) - 1;
    if (a.fault === "short-cdr" && m.topic === faultTopic("odom") && nth === 2) data = data.subarray(0, 60);
    if (a.fault === "big-endian" && m.topic === faultTopic("amcl_pose") && nth === 2) {
      data = Uint8Array.from(data);
      data[1] = 0x00;  // encapsulation 00 00: CDR_BE
    }
    await writer.addMessage({ channelId: channels.get(m.topic), sequence: seq++, logTime: m.t, publishTime: m.t, data });
  }
  await writer.end();
  return w.bytes();
}

/**
 * Appends to the data section of an unchunked file without summary (which ends in Data End,
 * Footer, magic): a channel whose schema id no Schema record defines (/ghost9/points, two
 * messages) and a channel of a type GhostLab does not read (/custom/blob, one message), with
 * the data-section CRC recomputed. McapWriter refuses to write the first itself.
 */
function withOrphanChannels(bytes, t) {
  const dataEnd = bytes.length - 13 - 29 - 8;
  if (bytes[dataEnd] !== 0x0f || bytes[dataEnd + 13] !== 0x02) throw new Error("orphan-channel needs --unchunked --summary none");
  const b = new McapRecordBuilder();
  b.writeSchema({ id: 77, name: "custom_msgs/msg/Blob", encoding: "ros2msg", data: new TextEncoder().encode("uint8[] data\n") });
  b.writeChannel({ id: 900, schemaId: 999, topic: "/ghost9/points", messageEncoding: "cdr", metadata: new Map() });
  b.writeChannel({ id: 901, schemaId: 77, topic: "/custom/blob", messageEncoding: "cdr", metadata: new Map() });
  const data = Uint8Array.from([0, 1, 0, 0, 4, 0, 0, 0, 1, 2, 3, 4]);
  for (const channelId of [900, 900, 901]) b.writeMessage({ channelId, sequence: 0, logTime: t, publishTime: t, data });
  const head = Buffer.concat([bytes.subarray(0, dataEnd), Buffer.from(b.buffer)]);
  const end = Buffer.alloc(13);
  end[0] = 0x0f;
  end.writeBigUInt64LE(4n, 1);
  end.writeUInt32LE(crc32(head), 9);
  return Buffer.concat([head, end, bytes.subarray(dataEnd + 13)]);
}

/** What @mcap/core's stream reader finds in `bytes`, decoded by rosmsg2-serialization. */
function expectationOf(bytes) {
  const reader = new McapStreamReader({
    decompressHandlers: { zstd: (d, n) => zstd.decompress(d, Number(n)), lz4: (d, n) => lz4decompress(d, Number(n)) },
  });
  reader.append(bytes);
  const schemas = new Map(), channels = new Map(), readers = new Map();
  const topics = {};
  let lastTime = -1n, ordered = true;
  const ex = { topics, messages: 0 };
  const entries = [];
  for (;;) {
    let rec;
    try {
      rec = reader.nextRecord();
    } catch (e) {
      ex.readerError = String(e.message ?? e);
      break;
    }
    if (!rec) {
      ex.complete = reader.done();
      break;
    }
    if (rec.type === "Schema") schemas.set(rec.id, rec);
    else if (rec.type === "Channel") channels.set(rec.id, rec);
    else if (rec.type === "Message") {
      const ch = channels.get(rec.channelId), sc = schemas.get(ch.schemaId);
      if (!sc || sc.name.startsWith("custom_msgs/")) {  // no schema, or a type the team never writes
        ex.skipped = (ex.skipped ?? 0) + 1;
        continue;
      }
      if (!readers.has(sc.name)) readers.set(sc.name, new MessageReader(parse(new TextDecoder().decode(sc.data), { ros2: true })));
      let m;
      try {
        if (rec.data[1] !== 0x01) throw new Error("not CDR_LE");
        m = readers.get(sc.name).readMessage(rec.data);
      } catch (e) {
        ex.undecodable = [...(ex.undecodable ?? []), `${ch.topic}: ${e.message}`];
        continue;
      }
      entries.push({ logTime: rec.logTime, topic: ch.topic, type: sc.name, m });
    }
  }
  // What a reader must hand out: log-time order, file order among equal times.
  for (const e of entries) {
    if (e.logTime < lastTime) ordered = false;
    lastTime = e.logTime;
  }
  entries.sort((x, y) => (x.logTime < y.logTime ? -1 : x.logTime > y.logTime ? 1 : 0));
  for (const { logTime, topic, type, m } of entries) {
    {
      const sc = { name: type }, ch = { topic };
      const rec = { logTime };
      const t = (topics[ch.topic] ??= { type: sc.name, count: 0, points: 0, xsum: 0, poses: [], transforms: 0, texts: [], scans: [] });
      t.count++;
      ex.messages++;
      const stamp = (h) => h.stamp.sec + h.stamp.nanosec * 1e-9;
      if (sc.name === "sensor_msgs/msg/PointCloud2") {
        t.points += m.width * m.height;
        const dv = new DataView(m.data.buffer, m.data.byteOffset, m.data.byteLength);
        let xs = 0;
        for (let i = 0; i < m.width * m.height; ++i) xs += dv.getFloat32(i * m.point_step, true);
        t.xsum += xs;
        t.poses.push([stamp(m.header)]);
      } else if (sc.name === "nav_msgs/msg/Odometry" || sc.name === "geometry_msgs/msg/PoseWithCovarianceStamped") {
        const p = m.pose.pose, c = m.pose.covariance;
        t.poses.push([stamp(m.header), p.position.x, p.position.y, p.position.z,
                      p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z, c[0], c[1], c[5], c[7], c[35]]);
      } else if (sc.name === "geometry_msgs/msg/PoseStamped") {
        const p = m.pose;
        t.poses.push([stamp(m.header), p.position.x, p.position.y, p.position.z,
                      p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z]);
      } else if (sc.name === "tf2_msgs/msg/TFMessage") {
        t.transforms += m.transforms.length;
        for (const tr of m.transforms)
          t.poses.push([stamp(tr.header), tr.transform.translation.x, tr.transform.translation.y, tr.transform.translation.z,
                        tr.transform.rotation.w, tr.transform.rotation.x, tr.transform.rotation.y, tr.transform.rotation.z,
                        tr.header.frame_id, tr.child_frame_id]);
      } else if (sc.name === "std_msgs/msg/String") {
        t.texts.push(m.data);
      } else if (sc.name === "sensor_msgs/msg/LaserScan") {
        t.scans.push([stamp(m.header), m.angle_min, m.angle_max, m.angle_increment, ...Array.from(m.ranges).map(String)]);
      }
    }
  }
  ex.fileOrderIsLogOrder = ordered;
  return ex;
}

await zstd.isLoaded;
await lz4decompress.isLoaded;
const a = parseArgs(process.argv.slice(2));
let msgs = a.asRobots ? buildRobotTeamMessages(a.session, a.robots) : buildMessages(a.session);
if (a.plain) msgs = msgs.filter((m) => /\/(points|odom|amcl_pose)$/.test(m.topic) || m.topic === "/tf" || m.topic === "/tf_static");
if (a.part) msgs = msgs.slice(Math.floor((msgs.length * a.part[0]) / a.part[1]), Math.floor((msgs.length * (a.part[0] + 1)) / a.part[1]));
if (a.shuffle) msgs = shuffled(msgs);
let bytes = await writeMcap(msgs, a);
if (a.fault === "orphan-channel") bytes = withOrphanChannels(bytes, msgs[msgs.length - 1].t);
const whole = expectationOf(bytes);
if (!a.fault && whole.messages !== msgs.length) throw new Error(`reference reader found ${whole.messages} of ${msgs.length} messages (${whole.readerError ?? "no error"})`);
if (a.cut > 0) bytes = bytes.subarray(0, Math.floor(bytes.length * a.cut));
fs.writeFileSync(a.out, bytes);
const ex = a.cut > 0 ? expectationOf(bytes) : whole;
ex.written = msgs.length;
ex.bytes = bytes.length;
if (a.expect) fs.writeFileSync(a.expect, JSON.stringify(ex));
if (a.jsonl) {
  // For the .db3 writer: one message a line, the CDR bytes from the reference serializer
  // (`data`) and a zstd frame of them (`zdata`, for rosbag2's compression_mode MESSAGE).
  const lines = [];
  const ws = new Map();
  for (const m of msgs) {
    if (!ws.has(m.type)) ws.set(m.type, new MessageWriter(parse(schemaText(m.type), { ros2: true })));
    const cdr = ws.get(m.type).writeMessage(m.msg);
    lines.push(JSON.stringify({ topic: m.topic, type: m.type, t: m.t.toString(), data: Buffer.from(cdr).toString("base64"),
                                zdata: Buffer.from(zstd.compress(cdr, 3)).toString("base64") }));
  }
  fs.writeFileSync(a.jsonl, lines.join("\n") + "\n");
}
console.log(`${a.out}: ${bytes.length} bytes, ${ex.messages} messages (${a.compression}, ${a.chunked ? "chunked" : "unchunked"}, summary ${a.summary}${a.shuffle ? ", shuffled" : ""}${a.cut ? `, cut at ${a.cut}` : ""})`);
