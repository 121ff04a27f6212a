// Reads an MCAP file with the reference implementations and prints what it holds as JSON:
// @mcap/core's McapIndexedReader (through the summary, chunk and message indexes, so a
// broken index shows) and McapStreamReader (record by record, CRCs checked) must agree; each
// message is decoded by @foxglove/rosmsg2-serialization from the ros2msg schema in the file.
//
//   node read_mcap.mjs FILE.mcap > OUT.json
import fs from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { parse } from "@foxglove/rosmsg";
import * as zstd from "@foxglove/wasm-zstd";
import lz4decompress from "@foxglove/wasm-lz4";

await zstd.isLoaded;
await lz4decompress.isLoaded;
const file = process.argv[2];
const bytes = fs.readFileSync(file);
const decompressHandlers = { zstd: (d, n) => zstd.decompress(d, Number(n)), lz4: (d, n) => lz4decompress(d, Number(n)) };

const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  },
  decompressHandlers,
});
const readers = new Map();
const readerOf = (schema) => {
  if (!readers.has(schema.id)) {
    if (schema.encoding !== "ros2msg") throw new Error(`schema ${schema.name}: encoding ${schema.encoding}`);
    readers.set(schema.id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
  }
  return readers.get(schema.id);
};

const out = { library: indexed.header.library, profile: indexed.header.profile, chunks: indexed.chunkIndexes.length,
              compression: [...new Set(indexed.chunkIndexes.map((c) => c.compression))],
              statistics: indexed.statistics ? Number(indexed.statistics.messageCount) : null, topics: {}, messages: 0 };
let last = -1n;
for await (const rec of indexed.readMessages()) {
  const ch = indexed.channelsById.get(rec.channelId);
  const sc = indexed.schemasById.get(ch.schemaId);
  if (ch.messageEncoding !== "cdr") throw new Error(`${ch.topic}: message encoding ${ch.messageEncoding}`);
  const m = readerOf(sc).readMessage(rec.data);
  if (readerOf(sc).lastReadHadTrailingBytes()) throw new Error(`${ch.topic}: trailing bytes after the message`);
  if (rec.logTime < last) throw new Error("indexed reader: messages out of log-time order");
  last = rec.logTime;
  ++out.messages;
  const t = (out.topics[ch.topic] ??= { type: sc.name, count: 0, points: 0, xsum: 0, stamps: [], labels: {}, poses: [], texts: [] });
  ++t.count;
  const stamp = (h) => h.stamp.sec + h.stamp.nanosec * 1e-9;
  if (m.header) t.stamps.push(stamp(m.header));
  if (rec.logTime !== BigInt(m.header ? m.header.stamp.sec : 0) * 1000000000n + BigInt(m.header ? m.header.stamp.nanosec : 0) && m.header)
    throw new Error(`${ch.topic}: log time differs from the header stamp`);
  if (sc.name === "sensor_msgs/msg/PointCloud2") {
    const n = m.width * m.height;
    t.points += n;
    t.fields = m.fields.map((f) => `${f.name}:${f.offset}:${f.datatype}`).join(" ");
    const dv = new DataView(m.data.buffer, m.data.byteOffset, m.data.byteLength);
    const label = m.fields.find((f) => f.name === "label");
    let xs = 0;
    for (let i = 0; i < n; ++i) {
      xs += dv.getFloat32(i * m.point_step, true);
      if (label) {
        const c = dv.getUint8(i * m.point_step + label.offset);
        t.labels[c] = (t.labels[c] ?? 0) + 1;
      }
    }
    t.xsum += xs;
  } else if (sc.name === "nav_msgs/msg/Odometry" || sc.name === "geometry_msgs/msg/PoseWithCovarianceStamped") {
    const p = m.pose.pose, c = m.pose.covariance;
    t.poses.push([stamp(m.header), p.position.x, p.position.y, p.position.z, p.orientation.w, p.orientation.x,
                  p.orientation.y, p.orientation.z, c[0], c[7], c[35]]);
  } else if (sc.name === "tf2_msgs/msg/TFMessage") {
    for (const tr of m.transforms)
      t.poses.push([stamp(tr.header), tr.transform.translation.x, tr.transform.translation.y, tr.transform.translation.z,
                    tr.transform.rotation.w, tr.transform.rotation.x, tr.transform.rotation.y, tr.transform.rotation.z,
                    tr.header.frame_id, tr.child_frame_id]);
  } else if (sc.name === "std_msgs/msg/String") {
    t.texts.push(m.data);
  }
}

// The stream reader sees the same number of messages (and checks every chunk CRC).
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
let streamed = 0;
for (let r; (r = stream.nextRecord()); ) if (r.type === "Message") ++streamed;
if (!stream.done()) throw new Error("stream reader: file incomplete");
out.streamed = streamed;
process.stdout.write(JSON.stringify(out));
