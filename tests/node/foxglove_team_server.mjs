// A Foxglove WebSocket server (@foxglove/ws-protocol's FoxgloveServer on the `ws` package,
// what foxglove_bridge speaks) publishing a simulated team from a GhostLab session: per robot
// /NAME/points, /NAME/odom, /NAME/amcl_pose, and /tf, /tf_static, CDR-encoded by
// @foxglove/rosmsg2-serialization with ros2msg schemas. Publishing starts once a client has
// subscribed to every channel, at the recorded rate times --speed (0: as fast as it can).
//
//   node foxglove_team_server.mjs SESSION --port PORT [--speed S] [--no-subprotocol]
//        [--restart-after N] [--restart-every N] [--unadvertise-after N] [--garbage] [--start SECONDS]
//        [--latched-after N] [--jump-stamps K] [--vanish-after N]
//        [--as-robots [--laserscan all|I,J] [--urdf] [--no-tf-static] [--no-amcl] [--fov-deg D] [--step-deg D]]
//
// --as-robots publishes the team as write_team_mcap.mjs --as-robots logs it (the same options:
// what real robots publish, team_messages.mjs's buildRobotTeamMessages). --start SECONDS joins
// the team that late: the messages logged before the log's first message + SECONDS are not
// sent, except /tf_static and every */robot_description, which are sent first (transient-local
// topics, which foxglove_bridge hands to a late subscriber); the rest keep their timing from
// the log's first message + SECONDS on. --latched-after N sends those latched messages after
// the first N others instead (foxglove_bridge may deliver a transient-local topic's message
// after the first messages of topics subscribed at the same time).
//
// Faults: --no-subprotocol accepts connections but picks no subprotocol; --restart-after N
// closes the server after N messages and starts a new one on the same port a second later
// (the rest of the team follows once the client is back); --unadvertise-after N removes the
// first robot's /odom channel after N messages; --garbage sends, before the team, a truncated
// binary frame, a message for a subscription nobody holds and a text frame that is not JSON
// (after every restart too); --restart-every N restarts the server after every N messages;
// --jump-stamps K stamps every K-th message with a header of the first robot 3 hours later,
// the next such one 3 hours earlier, and so on; --vanish-after N sends nothing more of the
// second robot after the first N messages (it vanishes mid-frame: its odometry of a stamp
// may have gone, its cloud not).
// Prints "listening PORT" and, at the end, "published N clouds C jumped J jumped_clouds JC
// vanished V vanished_clouds VC" (jumped: messages sent with a jumped stamp; vanished:
// messages not sent; points: of those clouds). --count-only prints that line (and the
// restarts) for the options given and exits without serving.
import wsProtocol from "@foxglove/ws-protocol";
import { WebSocketServer } from "ws";

const { FoxgloveServer } = wsProtocol;
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import { parse } from "@foxglove/rosmsg";
import { schemaText } from "./ros2msg.mjs";
import { buildMessages, buildRobotTeamMessages, robotTeamOption } from "./team_messages.mjs";

const a = { speed: 1, restartAfter: -1, restartEvery: 0, unadvertiseAfter: -1, start: 0, latchedAfter: 0, jumpStamps: 0,
  vanishAfter: -1, robots: {} };
a.session = process.argv[2];
for (let i = 3; i < process.argv.length; ++i) {
  const k = process.argv[i];
  const used = robotTeamOption(process.argv, i, a.robots);
  if (used) i += used - 1;
  else if (k === "--as-robots") a.asRobots = true;
  else if (k === "--start") a.start = Number(process.argv[++i]);
  else if (k === "--latched-after") a.latchedAfter = Number(process.argv[++i]);
  else if (k === "--port") a.port = Number(process.argv[++i]);
  else if (k === "--speed") a.speed = Number(process.argv[++i]);
  else if (k === "--no-subprotocol") a.noSubprotocol = true;
  else if (k === "--restart-after") a.restartAfter = Number(process.argv[++i]);
  else if (k === "--restart-every") a.restartEvery = Number(process.argv[++i]);
  else if (k === "--jump-stamps") a.jumpStamps = Number(process.argv[++i]);
  else if (k === "--vanish-after") a.vanishAfter = Number(process.argv[++i]);
  else if (k === "--count-only") a.countOnly = true;
  else if (k === "--unadvertise-after") a.unadvertiseAfter = Number(process.argv[++i]);
  else if (k === "--garbage") a.garbage = true;
  else throw new Error(`unknown option ${k}`);
}

const logged = a.asRobots ? buildRobotTeamMessages(a.session, a.robots) : buildMessages(a.session).filter(
  (m) => /\/(points|odom|amcl_pose)$/.test(m.topic) || m.topic === "/tf" || m.topic === "/tf_static");
if (!(a.start >= 0)) throw new Error(`bad --start ${a.start}`);
const latched = (m) => m.topic === "/tf_static" || m.topic.endsWith("/robot_description");
const joinAt = logged[0].t + BigInt(Math.round(a.start * 1e9));  // ns
const rest = logged.filter((m) => !latched(m) && m.t >= joinAt);
const msgs = [...rest.slice(0, a.latchedAfter), ...logged.filter(latched), ...rest.slice(a.latchedAfter)];
// Robots by namespace, in the order their clouds first appear.
const robotOf = (topic) => topic.split("/")[1];
const robotNames = [...new Set(logged.filter((m) => m.topic.endsWith("/points") || m.topic.endsWith("/scan")).map((m) => robotOf(m.topic)))];
const isCloud = (m) => m.topic.endsWith("/points") || m.topic.endsWith("/scan");
const pointsOf = (m) => (m.msg.width ?? 0) * (m.msg.height ?? 1);
let jumped = 0, jumpedClouds = 0, jumpedPoints = 0;
if (a.jumpStamps > 0) {
  let k = 0;
  for (const m of msgs) {
    if (robotOf(m.topic) !== robotNames[0] || !m.msg.header || latched(m)) continue;
    if (++k % a.jumpStamps !== 0) continue;
    const shift = (k / a.jumpStamps) % 2 === 1 ? 10800 : -10800;  // 3 hours forward, then back
    m.msg = { ...m.msg, header: { ...m.msg.header, stamp: { ...m.msg.header.stamp, sec: m.msg.header.stamp.sec + shift } } };
    ++jumped;
    if (isCloud(m)) {
      ++jumpedClouds;
      jumpedPoints += pointsOf(m);
    }
  }
}
const writers = new Map();
for (const m of msgs) {
  if (!writers.has(m.type)) writers.set(m.type, new MessageWriter(parse(schemaText(m.type), { ros2: true })));
  m.data = writers.get(m.type).writeMessage(m.msg);
}
const topics = [...new Map(logged.map((m) => [m.topic, m.type])).entries()];
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let server, wss, channelOf, subscribed, sockets;
function start() {
  return new Promise((resolve) => {
    server = new FoxgloveServer({ name: "ghostlab-test-team" });
    channelOf = new Map();
    subscribed = new Set();
    sockets = new Set();
    for (const [topic, type] of topics)
      channelOf.set(topic, server.addChannel({ topic, encoding: "cdr", schemaName: type, schema: schemaText(type), schemaEncoding: "ros2msg" }));
    server.on("subscribe", (id) => subscribed.add(id));
    server.on("unsubscribe", (id) => subscribed.delete(id));
    server.on("error", (e) => console.error("server error:", e));
    wss = new WebSocketServer({
      port: a.port, host: "127.0.0.1",
      handleProtocols: (protocols) => (a.noSubprotocol ? false : server.handleProtocols(protocols)),
    });
    wss.on("listening", () => resolve());
    wss.on("connection", (conn, req) => {
      sockets.add(conn);
      conn.on("close", () => sockets.delete(conn));
      server.handleConnection(conn, `${req.socket.remoteAddress}:${req.socket.remotePort}`);
    });
  });
}
async function stopServer() {
  for (const s of sockets) s.terminate();
  await new Promise((r) => wss.close(() => r()));
}
async function waitForSubscriptions() {
  while ([...channelOf.values()].some((id) => !subscribed.has(id))) await sleep(20);
  await sleep(100);
}

if (a.countOnly) {
  let vanished = 0, vanishedClouds = 0, vanishedPoints = 0, clouds = 0, restarts = 0;
  msgs.forEach((m, sent) => {
    if (sent === a.restartAfter || (a.restartEvery > 0 && sent > 0 && sent % a.restartEvery === 0)) ++restarts;
    if (a.vanishAfter >= 0 && sent >= a.vanishAfter && robotNames.length > 1 && robotOf(m.topic) === robotNames[1]) {
      ++vanished;
      if (isCloud(m)) {
        ++vanishedClouds;
        vanishedPoints += pointsOf(m);
      }
    } else if (isCloud(m)) {
      ++clouds;
    }
  });
  console.log(`published ${msgs.length - vanished} clouds ${clouds} jumped ${jumped} jumped_clouds ${jumpedClouds} ` +
              `jumped_points ${jumpedPoints} vanished ${vanished} vanished_clouds ${vanishedClouds} ` +
              `vanished_points ${vanishedPoints} restarts ${restarts} first ${robotNames[0]} second ${robotNames[1]}`);
  process.exit(0);
}
function sendGarbage() {
  for (const s of sockets) {
    s.send(Uint8Array.from([1, 0, 0]));  // Message Data cut inside its header
    const unknown = new Uint8Array(13 + 4);
    new DataView(unknown.buffer).setUint8(0, 1);
    new DataView(unknown.buffer).setUint32(1, 4242, true);
    s.send(unknown);                     // a subscription nobody holds
    s.send("this is not JSON");
  }
}
await start();
console.log(`listening ${a.port}`);
await waitForSubscriptions();
if (a.garbage) sendGarbage();
let sent = 0, clouds = 0, vanished = 0, vanishedClouds = 0;
const t0 = joinAt;
const wall0 = process.hrtime.bigint();
for (const m of msgs) {
  if (sent === a.restartAfter || (a.restartEvery > 0 && sent > 0 && sent % a.restartEvery === 0)) {
    await stopServer();
    await sleep(a.restartEvery > 0 ? 200 : 1000);
    await start();
    await waitForSubscriptions();
    if (a.garbage) sendGarbage();
  }
  if (sent === a.unadvertiseAfter) {
    const odom = topics.find(([t]) => t.endsWith("/odom"))[0];
    server.removeChannel(channelOf.get(odom));
    channelOf.delete(odom);
  }
  if (a.speed > 0) {
    const due = Number(m.t - t0) / 1e6 / a.speed;  // ms after the start
    const now = Number(process.hrtime.bigint() - wall0) / 1e6;
    if (due > now) await sleep(due - now);  // (the latched messages, before t0, go at once)
  } else if (sent % 16 === 0) {
    await sleep(0);
  }
  if (a.vanishAfter >= 0 && sent >= a.vanishAfter && robotNames.length > 1 && robotOf(m.topic) === robotNames[1]) {
    ++vanished;
    if (isCloud(m)) ++vanishedClouds;
    ++sent;
    continue;
  }
  if (channelOf.has(m.topic)) server.sendMessage(channelOf.get(m.topic), m.t, m.data);
  if (isCloud(m)) ++clouds;
  ++sent;
}
console.log(`published ${sent - vanished} clouds ${clouds} jumped ${jumped} jumped_clouds ${jumpedClouds} vanished ${vanished} vanished_clouds ${vanishedClouds}`);
// Stay up until the test stops us.
await new Promise(() => {});
