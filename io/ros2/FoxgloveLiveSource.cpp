#include "io/ros2/FoxgloveLiveSource.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "core/analysis/BodyFromSightings.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros2/CdrMessages.h"
#include "io/ros2/CdrReader.h"
#include "io/ros2/FoxgloveClient.h"

namespace ghostlab::io {

namespace {

struct ChannelInfo {
  std::string topic, datatype, encoding;
};

/// A message waiting for the worker, with everything needed to route it.
struct Queued {
  std::string topic, datatype, encoding;
  TopicRole role = TopicRole::Ignored;
  int slot = -1;
  std::vector<std::uint8_t> bytes;
  double arrival = 0;
};

}  // namespace

struct FoxgloveLiveSource::Impl {
  FoxgloveLiveOptions opt;
  LiveIngest ingest;
  mutable std::mutex mutex;  // map, channels, subscriptions, slots, faults, connection
  RosTopicMap map;
  bool mapMade = false;
  std::map<std::uint32_t, ChannelInfo> channels;
  std::map<std::uint32_t, std::uint32_t> channelOfSub, subOfChannel;
  std::uint32_t nextSub = 1;
  std::map<std::string, int> slotOfRobotName;
  FoxgloveFaults faults;
  FoxgloveConnection conn;

  std::mutex queueMutex;
  std::condition_variable queueWake;
  std::deque<Queued> queue;
  std::size_t queueBytes = 0;
  bool workerStop = false;
  std::thread worker;

  std::unique_ptr<ros2::FoxgloveClient> client;
  std::atomic<bool> closed{false};

  explicit Impl(FoxgloveLiveOptions o)
      : opt(std::move(o)), ingest(LiveIngestOptions{opt.config.reorderWindow, opt.config.staleAfter, 2.0}) {
    conn.url = opt.url;
  }

  void problem(const std::string& what, std::size_t FoxgloveFaults::*counter) {
    std::lock_guard lock(mutex);
    ++(faults.*counter);
    faults.lastProblem = what;
  }

  int slotFor(std::size_t i) {  // under mutex
    const RobotTopics& r = map.robots[i];
    auto it = slotOfRobotName.find(r.name);
    if (it != slotOfRobotName.end()) return it->second;
    const int slot = ingest.addRobot(r.name, r.sensor, r.bodyFrame, r.body);
    slotOfRobotName[r.name] = slot;
    return slot;
  }

  void onAdvertised(const std::vector<ros2::FoxgloveChannel>& advertised) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> subscribe;
    ros2::FoxgloveClient* sender = nullptr;
    {
      std::lock_guard lock(mutex);
      sender = client.get();  // (set under this lock before any callback can take it)
      for (const ros2::FoxgloveChannel& c : advertised) channels[c.id] = {c.topic, rosDatatype(c.schemaName), c.encoding};
      std::vector<TopicInfo> topics;
      for (const auto& [id, c] : channels) topics.push_back({c.topic, c.datatype});
      if (!mapMade) {
        map = RosTopicMap::make(opt.config, topics);
        mapMade = true;
      } else if (opt.config.robots.empty()) {
        map.extend(topics);
      }
      for (std::size_t i = 0; i < map.robots.size(); ++i) slotFor(i);
      for (const auto& [id, c] : channels) {
        if (subOfChannel.count(id)) continue;
        int robot = -1;
        if (map.roleOf(c.topic, robot) == TopicRole::Ignored) continue;
        const std::uint32_t sub = nextSub++;
        subOfChannel[id] = sub;
        channelOfSub[sub] = id;
        subscribe.emplace_back(sub, id);
        // Transient-local topics: the bridge sends their last message on subscribing, maybe
        // after the first clouds; robots joining meanwhile wait for it (LiveIngest).
        const TopicRole role = map.roleOf(c.topic, robot);
        if (role == TopicRole::TfStatic) ingest.awaitLatched(-1, true);
        else if (role == TopicRole::Description)
          ingest.awaitLatched(robot >= 0 && std::size_t(robot) < map.robots.size() ? slotFor(std::size_t(robot)) : -1);
      }
    }
    if (!subscribe.empty()) sender->send(ros2::foxgloveSubscribe(subscribe));
  }

  void onUnadvertised(const std::vector<std::uint32_t>& ids) {
    std::lock_guard lock(mutex);
    for (std::uint32_t id : ids) {
      auto s = subOfChannel.find(id);
      if (s != subOfChannel.end()) {
        ++faults.unadvertised;
        faults.lastProblem = opt.url + ": channel " + std::to_string(id) + " (" + channels[id].topic +
                             ") was unadvertised mid-stream";
        channelOfSub.erase(s->second);
        subOfChannel.erase(s);
      }
      channels.erase(id);
    }
  }

  void onMessage(const ros2::FoxgloveMessageData& d) {
    Queued q;
    {
      std::lock_guard lock(mutex);
      auto s = channelOfSub.find(d.subscription);
      if (s == channelOfSub.end()) {
        ++faults.unknownSubscription;
        faults.lastProblem = opt.url + ": a message for subscription " + std::to_string(d.subscription) + ", which we do not hold";
        return;
      }
      const ChannelInfo& c = channels[s->second];
      q.topic = c.topic;
      q.datatype = c.datatype;
      q.encoding = c.encoding;
      int robot = -1;
      q.role = map.roleOf(c.topic, robot);
      q.slot = robot >= 0 && std::size_t(robot) < map.robots.size() ? slotFor(std::size_t(robot)) : -1;
    }
    q.arrival = FoxgloveLiveSource::now();
    const bool bulk = q.role == TopicRole::Cloud;
    std::size_t waiting = 0;
    bool dropped = false;
    {
      std::lock_guard lock(queueMutex);
      const bool full = bulk ? queue.size() >= opt.queueMessages || queueBytes + d.size > opt.queueBytes
                             : queue.size() >= 4 * opt.queueMessages || queueBytes + d.size > opt.queueBytes + (16u << 20);
      if (full) {
        dropped = true;
      } else {
        q.bytes.assign(d.data, d.data + d.size);
        queueBytes += d.size;
        queue.push_back(std::move(q));
        waiting = queue.size();
      }
    }
    {
      std::lock_guard lock(mutex);
      ++faults.received;
      faults.queuePeak = std::max(faults.queuePeak, waiting);
      if (dropped) {
        ++faults.dropped;
        if (bulk) ++faults.droppedClouds;
        faults.lastProblem = opt.url + ": the ingest falls behind the server: " + std::to_string(faults.dropped) +
                             " messages dropped (queue of " + std::to_string(opt.queueMessages) + " full)";
      }
    }
    if (!dropped) queueWake.notify_one();
  }

  void ingestOne(Queued& q) {
    LogMessage m;
    m.topic = q.topic;
    m.datatype = q.datatype;
    try {
      if (q.encoding != "cdr") throw ros2::CdrError("message encoding '" + q.encoding + "' is not cdr");
      ros2::decodeCdrMessage(q.bytes.data(), q.bytes.size(), m);
    } catch (const ros2::CdrError& e) {
      problem(opt.url + ": " + q.topic + " (" + q.datatype + "): " + e.what(), &FoxgloveFaults::undecodable);
      return;
    }
    switch (q.role) {
      case TopicRole::Cloud:
        if (q.slot < 0) break;
        if (m.kind == LogMessageKind::PointCloud2) ingest.onCloud(q.slot, m.header.stamp, m.header.frameId, m.cloud, q.arrival);
        else if (m.kind == LogMessageKind::LaserScan)
          ingest.onScan(q.slot, m.header.stamp, m.header.frameId, std::move(m.scan), q.arrival);
        break;
      case TopicRole::Odometry:
      case TopicRole::Truth:
        if (q.slot >= 0 && m.kind == LogMessageKind::Odometry)
          ingest.onPose(q.slot, q.role == TopicRole::Odometry ? LiveIngest::PoseKind::Odometry : LiveIngest::PoseKind::Truth,
                        m.pose, q.arrival);
        break;
      case TopicRole::Pose:
        if (q.slot >= 0 && (m.kind == LogMessageKind::PoseWithCovarianceStamped || m.kind == LogMessageKind::PoseStamped))
          ingest.onPose(q.slot, LiveIngest::PoseKind::Estimate, m.pose, q.arrival);
        break;
      case TopicRole::Tf:
      case TopicRole::TfStatic:
        if (m.kind == LogMessageKind::Transforms)
          for (const LogTransform& t : m.transforms)
            ingest.onTransform(t.parent, t.child, t.parentFromChild, q.role == TopicRole::Tf, t.stamp);
        if (q.role == TopicRole::TfStatic) ingest.onTfStatic();
        break;
      case TopicRole::Team:
        if (m.kind == LogMessageKind::String) {
          try {
            ingest.onTeam(decodeTeamInfo(m.text, q.topic));
          } catch (const std::exception&) {
            // A bad team description leaves discovery's names in place.
          }
        }
        break;
      case TopicRole::Description:
        if (m.kind == LogMessageKind::String) ingest.onDescription(q.slot, m.text, "topic " + q.topic);
        break;
      case TopicRole::Ignored:
        break;
    }
  }

  void work() {
    for (;;) {
      Queued q;
      {
        std::unique_lock lock(queueMutex);
        queueWake.wait(lock, [&] { return workerStop || !queue.empty(); });
        if (queue.empty()) return;  // stopping, and everything queued was ingested
        q = std::move(queue.front());
        queue.pop_front();
        queueBytes -= q.bytes.size();
      }
      if (opt.beforeIngest) opt.beforeIngest();
      ingestOne(q);
    }
  }
};

FoxgloveLiveSource::FoxgloveLiveSource(FoxgloveLiveOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& d = *impl_;
  d.worker = std::thread([&d] { d.work(); });
  ros2::FoxgloveClientEvents ev;
  ev.connected = [&d](const std::string& sub) {
    std::lock_guard lock(d.mutex);
    const bool again = d.conn.subprotocol.size() > 0;
    d.conn.up = true;
    d.conn.subprotocol = sub;
    if (again) {
      ++d.faults.reconnects;
      d.ingest.noteMasterBack();
    }
  };
  ev.disconnected = [&d](const std::string& why) {
    std::lock_guard lock(d.mutex);
    d.conn.up = false;
    ++d.faults.disconnects;
    d.faults.lastProblem = why;
    d.ingest.noteMasterLost();
    // The server forgets our subscriptions; it advertises its channels again on reconnection.
    d.channels.clear();
    d.channelOfSub.clear();
    d.subOfChannel.clear();
  };
  ev.advertised = [&d](const std::vector<ros2::FoxgloveChannel>& c) { d.onAdvertised(c); };
  ev.unadvertised = [&d](const std::vector<std::uint32_t>& ids) { d.onUnadvertised(ids); };
  ev.message = [&d](const ros2::FoxgloveMessageData& m) { d.onMessage(m); };
  ev.problem = [&d](const std::string& what) { d.problem(what, &FoxgloveFaults::malformedFrames); };
  ev.fatal = [&d](const std::string& what) {
    std::lock_guard lock(d.mutex);
    d.conn.error = what;
  };
  ros2::FoxgloveClientOptions co;
  co.minBackoff = d.opt.minBackoff;
  co.maxBackoff = d.opt.maxBackoff;
  try {
    // The client's thread starts connecting inside its constructor: a server that
    // advertises at once calls onAdvertised, which sends through d.client, before
    // make_unique has returned. The callbacks take d.mutex, so they wait for it here (TSan
    // saw the read of a d.client not yet assigned; a fast enough server made it null).
    std::lock_guard lock(d.mutex);
    d.client = std::make_unique<ros2::FoxgloveClient>(d.opt.url, std::move(ev), co);
  } catch (...) {
    {
      std::lock_guard lock(d.queueMutex);
      d.workerStop = true;
    }
    d.queueWake.notify_all();
    d.worker.join();
    throw;
  }
}

FoxgloveLiveSource::~FoxgloveLiveSource() { close(); }

void FoxgloveLiveSource::close() {
  Impl& d = *impl_;
  if (d.closed.exchange(true)) return;
  d.client->stop();
  {
    std::lock_guard lock(d.queueMutex);
    d.workerStop = true;
  }
  d.queueWake.notify_all();
  d.worker.join();  // after the queue is ingested
  d.ingest.flush();
}

double FoxgloveLiveSource::now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

const FoxgloveLiveOptions& FoxgloveLiveSource::options() const { return impl_->opt; }

const std::vector<Robot>& FoxgloveLiveSource::robots() const {
  robots_ = impl_->ingest.robots();
  return robots_;
}

bool FoxgloveLiveSource::next(FrameData& out, PoseSource& how) {
  if (!impl_->closed) impl_->ingest.tick(now());
  return impl_->ingest.pop(out, how);
}

bool FoxgloveLiveSource::wakeOnArrival(std::function<void()> wake) {
  impl_->ingest.setArrivalHook(std::move(wake));
  return true;
}

bool FoxgloveLiveSource::holdsFrames() const { return impl_->ingest.holdsFrames(); }

bool FoxgloveLiveSource::done() const { return impl_->closed && impl_->ingest.readyCount() == 0; }

void FoxgloveLiveSource::finish(Session& session) {
  for (std::string& n : notes()) session.importNotes.push_back(std::move(n));
  estimateDefaultBodies(session);  // a body nothing the team published gave, from its sightings
}

std::vector<RobotLiveStatus> FoxgloveLiveSource::status() const { return impl_->ingest.status(now()); }
std::vector<std::string> FoxgloveLiveSource::notes() const { return impl_->ingest.notes(); }
LiveFaults FoxgloveLiveSource::faults() const { return impl_->ingest.faults(); }

FoxgloveFaults FoxgloveLiveSource::transportFaults() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->faults;
}

FoxgloveConnection FoxgloveLiveSource::connection() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->conn;
}

}  // namespace ghostlab::io
