#include "io/ros/RecordedLogSource.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/analysis/BodyFromSightings.h"
#include "io/ros/LaserScanPoints.h"
#include "io/ros/PoseTrack.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros/TransformTree.h"

namespace ghostlab::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The points a sensor message holds, as far as its own sizes agree (0 when they do not:
/// the decoder says what is wrong when it comes to it).
std::size_t pointsOf(const LogMessage& m) {
  if (m.kind == LogMessageKind::LaserScan) return m.scan.ranges.size();
  if (m.kind != LogMessageKind::PointCloud2) return 0;
  const CloudView& c = m.cloud;
  if (c.pointStep == 0 || std::uint64_t(c.height) * c.rowStep != c.dataSize ||
      std::uint64_t(c.width) * c.pointStep > c.rowStep)
    return 0;
  return std::size_t(c.width) * c.height;
}

/// A 2-D laser published as a PointCloud2 (liesInSensorPlane).
bool isPlanarCloud(const CloudView& view) {
  try {
    return liesInSensorPlane(decodePointCloud(view).points);
  } catch (const CloudError&) {
    return false;  // next() names the problem when the frame is read
  }
}

}  // namespace

struct RecordedLogSource::Impl {
  std::unique_ptr<RecordedLog> log;
  RecordedLogOptions opt;
  std::string sessionName;
  RosTopicMap map;
  std::vector<Robot> robots;
  std::vector<RobotLogInfo> info;
  std::optional<Room> room;
  std::vector<PoseTrack> odom, pose, truth;
  std::map<std::string, PoseTrack> bodyTf;  // /tf transforms to a body frame, by child frame
  std::map<std::string, std::string> descriptions;  // URDF text by topic
  TransformTree tf;
  double origin = 0, logStart = kInf;
  std::unique_ptr<LogCursor> sensors;
  std::size_t sensorCount = 0;
  std::size_t pointHint = 0;  // each robot's first scan's points times its scans
  LogImportStats stats;
  std::vector<std::string> notes;

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(log->path() + ": " + what); }
  struct Decoded {
    double logTime = 0, stamp = 0;
    FrameData data;
    PoseSource how = PoseSource::AsGiven;
  };
  std::deque<Decoded> ready;    // decoded frames of one log instant, in yield order
  std::optional<Decoded> held;  // the first frame of the next instant

  void open();
  bool nextMessage(LogMessage& m);
  Decoded decode(const LogMessage& m);
  void readPosesAndTf(std::optional<TeamInfo>& team);
  void setUpRobots(const std::optional<TeamInfo>& team);
  /// The points of the first message on `topic` (0 when it has none or it cannot be decoded:
  /// the import says why when it comes to it).
  std::size_t firstPointsOn(const std::string& topic) const {
    try {
      LogMessage m;
      return log->read({topic}, ReadPattern::Head)->next(m) ? pointsOf(m) : 0;
    } catch (const std::runtime_error&) {
      return 0;
    }
  }
  /// The robot's body pose track: its estimate, else odometry, else /tf to its body frame.
  const PoseTrack* motionTrack(std::size_t r) const;
  std::string bodyFrameOf(std::size_t r) const {
    const RobotTopics& rt = map.robots[r];
    if (!rt.bodyFrame.empty()) return rt.bodyFrame;
    return defaultBodyFrame(rt.name);
  }
};

void RecordedLogSource::Impl::open() {
  std::vector<TopicInfo> topics = log->topics();
  for (TopicInfo& t : topics) t.datatype = rosDatatype(t.datatype);
  map = RosTopicMap::make(opt.config, topics);

  std::optional<TeamInfo> team;
  readPosesAndTf(team);
  if (team && opt.config.robots.empty()) {
    // A GhostLab bag: keep the exported robot order (namespaces listed in the team info).
    // The pose tracks move with their robots (read once: a second pass would decompress
    // every chunk of an MCAP log again).
    RosTopicMap ordered = map;
    ordered.robots.clear();
    std::vector<PoseTrack> o, p, t;
    auto adopt = [&](const RobotTopics& r, std::optional<std::size_t> from) {
      ordered.robots.push_back(r);
      o.push_back(from ? std::move(odom[*from]) : PoseTrack{});
      p.push_back(from ? std::move(pose[*from]) : PoseTrack{});
      t.push_back(from ? std::move(truth[*from]) : PoseTrack{});
    };
    for (const std::string& ns : team->namespaces) {
      auto r = std::find_if(map.robots.begin(), map.robots.end(), [&](const RobotTopics& x) { return x.name == ns; });
      if (r == map.robots.end()) {
        RobotTopics empty;
        empty.name = ns;
        adopt(empty, std::nullopt);
      } else {
        adopt(*r, std::size_t(r - map.robots.begin()));
      }
    }
    for (std::size_t i = 0; i < map.robots.size(); ++i)
      if (std::find(team->namespaces.begin(), team->namespaces.end(), map.robots[i].name) == team->namespaces.end())
        adopt(map.robots[i], i);
    map = std::move(ordered);
    odom = std::move(o);
    pose = std::move(p);
    truth = std::move(t);
  }
  if (map.robots.empty())
    fail("no sensor_msgs/PointCloud2 or LaserScan topic found (robots are found by namespace, e.g. /robot1/points)");
  std::vector<std::string> sensorTopics;
  for (const RobotTopics& r : map.robots) sensorTopics.insert(sensorTopics.end(), r.clouds.begin(), r.clouds.end());
  {
    // The log begins with its first message of any kind we read (for startOffset).
    LogMessage m;
    if (log->read(sensorTopics, ReadPattern::Head)->next(m)) logStart = std::min(logStart, m.logTime);
  }
  setUpRobots(team);
  for (const std::string& t : sensorTopics) sensorCount += log->messageCount(t);
  sensors = log->read(sensorTopics);
}

void RecordedLogSource::Impl::readPosesAndTf(std::optional<TeamInfo>& team) {
  const std::size_t n = map.robots.size();
  odom.assign(n, {});
  pose.assign(n, {});
  truth.assign(n, {});
  bodyTf.clear();
  std::vector<std::string> topics{map.tfTopic, map.tfStaticTopic, map.teamTopic, map.descriptionTopic};
  for (const RobotTopics& r : map.robots)
    for (const std::string* t : {&r.odom, &r.pose, &r.truth, &r.description})
      if (!t->empty()) topics.push_back(*t);
  auto cursor = log->read(topics);
  LogMessage m;
  while (cursor->next(m)) {
    logStart = std::min(logStart, m.logTime);
    int robot = -1;
    const TopicRole role = map.roleOf(m.topic, robot);
    switch (role) {
      case TopicRole::Odometry:
      case TopicRole::Truth:
        if (m.kind != LogMessageKind::Odometry) fail(m.topic + " is not nav_msgs/Odometry (" + m.datatype + ")");
        (role == TopicRole::Odometry ? odom : truth)[std::size_t(robot)].add(m.pose);
        if (role == TopicRole::Odometry && map.robots[std::size_t(robot)].bodyFrame.empty() && !m.childFrame.empty())
          map.robots[std::size_t(robot)].bodyFrame = m.childFrame;
        break;
      case TopicRole::Pose:
        if (m.kind != LogMessageKind::PoseWithCovarianceStamped && m.kind != LogMessageKind::PoseStamped)
          fail(m.topic + " is not geometry_msgs/PoseWithCovarianceStamped or PoseStamped (" + m.datatype + ")");
        pose[std::size_t(robot)].add(m.pose);
        break;
      case TopicRole::Tf:
      case TopicRole::TfStatic:
        if (m.kind != LogMessageKind::Transforms) break;  // some other type on /tf: not ours to read
        for (const LogTransform& t : m.transforms) {
          tf.set(t.parent, t.child, t.parentFromChild);
          const std::string leaf = t.child.substr(t.child.rfind('/') + 1);
          if (role == TopicRole::Tf && (leaf == "base_link" || leaf == "base_footprint")) {
            StampedPose p;
            p.stamp = t.stamp;
            p.translation = t.parentFromChild.translation();
            p.rotation = Eigen::Quaterniond(t.parentFromChild.linear());
            bodyTf[TransformTree::normalise(t.child)].add(p);
          }
        }
        break;
      case TopicRole::Team:
        if (m.kind == LogMessageKind::String) team = decodeTeamInfo(m.text, log->path());
        break;
      case TopicRole::Description:
        if (m.kind == LogMessageKind::String) descriptions[m.topic] = m.text;
        break;
      default:
        break;
    }
  }
}

const PoseTrack* RecordedLogSource::Impl::motionTrack(std::size_t r) const {
  if (!pose[r].empty()) return &pose[r];
  if (!odom[r].empty()) return &odom[r];
  auto it = bodyTf.find(TransformTree::normalise(bodyFrameOf(r)));
  return it == bodyTf.end() ? nullptr : &it->second;
}

void RecordedLogSource::Impl::setUpRobots(const std::optional<TeamInfo>& team) {
  robots.clear();
  info.assign(map.robots.size(), {});
  double first = kInf;
  for (std::size_t i = 0; i < map.robots.size(); ++i) {
    const RobotTopics& rt = map.robots[i];
    RobotEvidence e;
    e.index = int(i);
    e.name = rt.name;
    e.bodyFrame = bodyFrameOf(i);
    e.configSensor = rt.sensor;
    e.configBody = rt.body;
    e.team = team ? &*team : nullptr;
    // The robot's URDF: its own topic, else the team's /robot_description.
    for (const std::string* t : {&rt.description, static_cast<const std::string*>(&map.descriptionTopic)})
      if (!e.urdf && !t->empty() && descriptions.count(*t)) {
        e.urdf = &descriptions.at(*t);
        e.urdfSource = log->path() + ": " + *t;
      }
    // The first sensor message says which frame the sensor is in, and what it is.
    if (!rt.clouds.empty()) {
      // Head: usually the first message, a scan up to startOffset at most.
      auto c = log->read(rt.clouds, opt.startOffset > 0 ? ReadPattern::Stream : ReadPattern::Head);
      LogMessage m;
      bool found = false;
      while (!found && c->next(m)) found = opt.startOffset <= 0 || m.logTime >= logStart + opt.startOffset;
      if (found) {
        if (m.kind != LogMessageKind::PointCloud2 && m.kind != LogMessageKind::LaserScan)
          fail(m.topic + " is not sensor_msgs/PointCloud2 or LaserScan (" + m.datatype + ")");
        first = std::min(first, m.header.stamp);
        e.sensorTopic = m.topic;
        e.sensorFrame = m.header.frameId;
        e.laserScan = m.kind == LogMessageKind::LaserScan;
        e.organized = m.kind == LogMessageKind::PointCloud2 && m.cloud.height > 1;
        if (m.kind == LogMessageKind::PointCloud2 && !e.organized) e.planar = isPlanarCloud(m.cloud);
        if (m.header.hasSeq) e.firstSeq = m.header.seq;
        pointHint += pointsOf(m) * log->messageCount(m.topic);
      }
    }
    for (const std::string& t : rt.clouds)
      if (t != e.sensorTopic) pointHint += firstPointsOn(t) * log->messageCount(t);
    Robot r = describeRobot(e, tf, info[i], notes);
    r.id = int(i);
    if (info[i].mountSource == "none") ++stats.missingMounts;
    robots.push_back(r);
  }
  for (const auto* tracks : {&odom, &pose, &truth})
    for (const PoseTrack& t : *tracks)
      if (!t.empty()) first = std::min(first, t.firstStamp());
  origin = team ? team->stampOrigin : (std::isfinite(first) ? first : 0.0);
  if (team) {
    room = team->room;
    sessionName = team->name;
  }
  if (sessionName.empty()) sessionName = std::filesystem::path(log->path()).stem().string();
}

RecordedLogSource::RecordedLogSource(std::unique_ptr<RecordedLog> log, RecordedLogOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->log = std::move(log);
  impl_->opt = std::move(options);
  impl_->open();
}

RecordedLogSource::~RecordedLogSource() = default;

std::string RecordedLogSource::name() const { return impl_->sessionName; }
const std::vector<Robot>& RecordedLogSource::robots() const { return impl_->robots; }
std::optional<Room> RecordedLogSource::room() const { return impl_->room; }
std::size_t RecordedLogSource::frameCountHint() const { return impl_->sensorCount; }
std::size_t RecordedLogSource::pointCountHint() const { return std::min(impl_->pointHint, kMaxPointHint); }
const RecordedLog& RecordedLogSource::log() const { return *impl_->log; }
const RosTopicMap& RecordedLogSource::topics() const { return impl_->map; }
const LogImportStats& RecordedLogSource::stats() const { return impl_->stats; }
const std::vector<RobotLogInfo>& RecordedLogSource::robotInfo() const { return impl_->info; }
double RecordedLogSource::stampOrigin() const { return impl_->origin; }

std::vector<std::string> RecordedLogSource::warnings() const {
  std::vector<std::string> out = impl_->log->warnings();
  out.insert(out.end(), impl_->notes.begin(), impl_->notes.end());
  return out;
}

void RecordedLogSource::finish(Session& session) {
  for (std::string& w : warnings()) session.importNotes.push_back(std::move(w));
  estimateDefaultBodies(session);  // a body nothing in the log gave, from its sightings
}

bool RecordedLogSource::Impl::nextMessage(LogMessage& m) {
  for (;;) {
    if (!sensors || !sensors->next(m)) return false;
    if (opt.startOffset <= 0 || m.logTime >= logStart + opt.startOffset) return true;
  }
}

bool RecordedLogSource::next(FrameData& out, PoseSource& how) {
  // Messages logged at one instant are yielded by (stamp, robot), as the live ingest releases
  // them, so a log and the same team joined live make their frames in the same order.
  Impl& d = *impl_;
  if (d.ready.empty()) {
    if (d.held) {
      d.ready.push_back(std::move(*d.held));
      d.held.reset();
    } else {
      LogMessage m;
      if (!d.nextMessage(m)) return false;
      d.ready.push_back(d.decode(m));
    }
    LogMessage m;
    while (d.nextMessage(m)) {
      Impl::Decoded f = d.decode(m);
      if (f.logTime != d.ready.front().logTime) {
        d.held = std::move(f);
        break;
      }
      d.ready.push_back(std::move(f));
    }
    std::stable_sort(d.ready.begin(), d.ready.end(), [](const Impl::Decoded& a, const Impl::Decoded& b) {
      return a.stamp != b.stamp ? a.stamp < b.stamp : a.data.meta.robot < b.data.meta.robot;
    });
  }
  out = std::move(d.ready.front().data);
  how = d.ready.front().how;
  d.ready.pop_front();
  return true;
}

RecordedLogSource::Impl::Decoded RecordedLogSource::Impl::decode(const LogMessage& m) {
  Impl& d = *this;
  Decoded frame;
  frame.logTime = m.logTime;
  frame.stamp = m.header.stamp;
  FrameData& out = frame.data;
  PoseSource& how = frame.how;
  int robot = -1;
  const TopicRole role = d.map.roleOf(m.topic, robot);
  ++d.stats.clouds;
  const double ts = m.header.stamp;
  const std::string where = m.topic + " message " + std::to_string(m.index) + " (stamp " + std::to_string(ts) + "): ";
  // (The sensor topics read are the robots' clouds, but a config may name the tf, team or
  // description topic as one: a topic has one role.)
  if (role != TopicRole::Cloud || robot < 0 || std::size_t(robot) >= d.robots.size())
    d.fail(where + "not a robot's sensor topic (it is " + std::string(role == TopicRole::Ignored ? "mapped to no robot" : "the team's tf, team or description topic") + ")");
  const std::size_t r = std::size_t(robot);
  const Robot& rb = d.robots[r];
  const PoseTrack* motion = d.motionTrack(r);

  if (m.kind == LogMessageKind::LaserScan) {
    ++d.stats.scans;
    SensorPoseAt sensorAt;
    if (motion)
      sensorAt = [&](double t, Eigen::Isometry3d& world) {
        StampedPose p;
        if (!motion->at(t, p)) return false;
        world = p.isometry() * rb.mount;
        return true;
      };
    ScanPoints scan;
    try {
      scan = laserScanPoints(m.scan, ts, sensorAt);
    } catch (const std::exception& e) {
      d.fail(where + e.what());
    }
    out.points = std::move(scan.points);
    d.stats.droppedRanges += scan.droppedRanges;
  } else if (m.kind == LogMessageKind::PointCloud2) {
    DecodedCloud decoded;
    try {
      decoded = decodePointCloud(m.cloud);
    } catch (const CloudError& e) {
      d.fail(where + e.what());
    }
    out.points = std::move(decoded.points);
    out.truth = std::move(decoded.labels);
    out.meta.droppedInvalid = decoded.droppedInvalid;
    d.stats.droppedInvalid += decoded.droppedInvalid;
  } else {
    d.fail(m.topic + " is not sensor_msgs/PointCloud2 or LaserScan (" + m.datatype + ")");
  }

  FrameMeta& meta = out.meta;
  meta.robot = robot;
  meta.stamp = ts - d.origin;
  const PoseTrack* odometry = !d.odom[r].empty() ? &d.odom[r] : (d.pose[r].empty() ? motion : nullptr);
  bool clamped = false;
  how = posesAt(ts, {odometry, &d.pose[r], &d.truth[r]}, rb.mount, 1e-6, meta, clamped);
  if (clamped) ++d.stats.clampedPoses;
  d.stats.points += out.points.size();
  return frame;
}

}  // namespace ghostlab::io
