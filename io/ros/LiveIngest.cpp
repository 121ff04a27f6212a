#include "io/ros/LiveIngest.h"

#include <algorithm>
#include <stdexcept>

#include "io/ros/LaserScanPoints.h"

namespace ghostlab::io {

std::size_t LiveFaults::totalMalformed() const {
  std::size_t n = 0;
  for (const auto& [k, v] : malformed) n += v;
  return n;
}

LiveIngest::LiveIngest(LiveIngestOptions o) : opt_(o) {}

int LiveIngest::addRobot(const std::string& name, SensorKind sensor, const std::string& bodyFrame,
                         std::optional<RobotBody> body, const std::string& sensorTopic) {
  std::lock_guard lock(mutex_);
  Slot s;
  s.name = name;
  s.sensorTopicHint = sensorTopic;
  s.sensor = sensor;
  s.body = body;
  s.bodyFrame = bodyFrame.empty() ? defaultBodyFrame(name) : bodyFrame;
  s.counts.name = name;
  for (StampJumpGuard* g : {&s.cloudStamps, &s.odomStamps, &s.estimateStamps, &s.truthStamps})
    *g = StampJumpGuard(opt_.maxStampJump);
  slots_.push_back(std::move(s));
  return int(slots_.size() - 1);
}

std::size_t LiveIngest::slotCount() const {
  std::lock_guard lock(mutex_);
  return slots_.size();
}

void LiveIngest::seen(Slot& s, double now) {
  if (s.stale) {
    s.stale = false;
    ++s.counts.reconnects;
    ++faults_.reconnects;
    s.lastReleased.reset();  // a restarted robot may begin again at earlier stamps
    s.maxArrived.reset();
    s.latency.restart();
    for (StampJumpGuard* g : {&s.cloudStamps, &s.odomStamps, &s.estimateStamps, &s.truthStamps}) g->reset();
  }
  s.lastSeen = std::max(s.lastSeen, now);
}

StampJumpGuard::Verdict LiveIngest::checkStamp(Slot& s, StampJumpGuard& guard, double stamp) {
  const StampJumpGuard::Verdict v = guard.check(stamp);
  if (v == StampJumpGuard::Verdict::Refuse) {
    ++s.counts.stampJumps;
    ++faults_.stampJumps;
  } else if (v == StampJumpGuard::Verdict::NewBase) {
    ++s.counts.clockJumps;
    ++faults_.clockJumps;
  }
  return v;
}

void LiveIngest::onPose(int slot, PoseKind kind, const StampedPose& pose, double now) {
  std::lock_guard lock(mutex_);
  Slot& s = slots_.at(std::size_t(slot));
  seen(s, now);
  StampJumpGuard& guard = kind == PoseKind::Odometry ? s.odomStamps : kind == PoseKind::Estimate ? s.estimateStamps : s.truthStamps;
  PoseTrack& track = kind == PoseKind::Odometry ? s.odom : kind == PoseKind::Estimate ? s.estimate : s.truth;
  const StampJumpGuard::Verdict v = checkStamp(s, guard, pose.stamp);
  if (v == StampJumpGuard::Verdict::Refuse) return;
  if (v == StampJumpGuard::Verdict::NewBase) track = PoseTrack{};  // the old time base's poses place nothing now
  track.add(pose);
}

void LiveIngest::onTransform(const std::string& parent, const std::string& child, const Eigen::Isometry3d& t,
                             bool moving, double stamp) {
  std::lock_guard lock(mutex_);
  tf_.set(parent, child, t);
  if (!moving) return;
  const std::string frame = TransformTree::normalise(child);
  for (Slot& s : slots_)
    if (TransformTree::normalise(s.bodyFrame) == frame) {
      StampedPose p;
      p.stamp = stamp;
      p.translation = t.translation();
      p.rotation = Eigen::Quaterniond(t.linear());
      s.tfBody.add(p);
    }
}

void LiveIngest::onTeam(const TeamInfo& team) {
  std::lock_guard lock(mutex_);
  team_ = team;
}

void LiveIngest::onCloud(int slot, double stamp, const std::string& frameId, const CloudView& cloud, double now,
                         std::optional<std::uint32_t> seq) {
  Pending p{stamp, now, frameId, {}, std::nullopt, cloud.height > 1};
  std::optional<CloudFault> fault;
  try {
    p.cloud = decodePointCloud(cloud);  // outside the lock: the ingest thread keeps popping
  } catch (const CloudError& e) {
    fault = e.fault;
  }
  std::function<void()> hook;
  {
    std::lock_guard lock(mutex_);
    Slot& s = slots_.at(std::size_t(slot));
    hook = arrivalHook_;
    if (fault) {
      seen(s, now);
      s.arrivals.push_back(now);
      ++faults_.malformed[*fault];
      ++s.counts.malformed;
      return;
    }
    enqueue(s, std::move(p), now, seq);
  }
  if (hook) hook();
}

void LiveIngest::onScan(int slot, double stamp, const std::string& frameId, LaserScanData scan, double now,
                        std::optional<std::uint32_t> seq) {
  Pending p{stamp, now, frameId, {}, std::move(scan), false};
  std::function<void()> hook;
  {
    std::lock_guard lock(mutex_);
    hook = arrivalHook_;
    enqueue(slots_.at(std::size_t(slot)), std::move(p), now, seq);
  }
  if (hook) hook();
}

void LiveIngest::setArrivalHook(std::function<void()> hook) {
  std::lock_guard lock(mutex_);
  arrivalHook_ = std::move(hook);
}

bool LiveIngest::holdsFrames() const {
  std::lock_guard lock(mutex_);
  if (!ready_.empty()) return true;
  return std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.pending.empty(); });
}

void LiveIngest::enqueue(Slot& s, Pending p, double now, std::optional<std::uint32_t> seq) {
  seen(s, now);
  s.arrivals.push_back(now);
  while (!s.arrivals.empty() && s.arrivals.front() < now - opt_.rateWindow) s.arrivals.pop_front();
  if (!s.firstSeq && seq) s.firstSeq = seq;
  const double stamp = p.stamp;
  const StampJumpGuard::Verdict v = checkStamp(s, s.cloudStamps, stamp);
  if (v == StampJumpGuard::Verdict::Refuse) return;
  if (v == StampJumpGuard::Verdict::NewBase) {
    s.lastReleased.reset();  // the ordering starts again in the new time base
    s.maxArrived.reset();
    s.latency.restart();
  }
  s.latency.observe(stamp, now);
  if (s.lastReleased && stamp < *s.lastReleased) {
    ++s.counts.late;
    ++faults_.late;
    return;
  }
  if (s.maxArrived && stamp < *s.maxArrived) {
    ++s.counts.reordered;
    ++faults_.reordered;
  }
  s.maxArrived = std::max(stamp, s.maxArrived.value_or(stamp));
  s.pending.push_back(std::move(p));
}

void LiveIngest::onDescription(int slot, const std::string& urdf, const std::string& source) {
  std::lock_guard lock(mutex_);
  if (slot < 0) {
    teamUrdf_ = urdf;
    teamUrdfSource_ = source;
    awaitingTeamUrdf_ = false;
    return;
  }
  Slot& s = slots_.at(std::size_t(slot));
  s.urdf = urdf;
  s.urdfSource = source;
  s.awaitingUrdf = false;
}

void LiveIngest::awaitLatched(int slot, bool tfStatic) {
  std::lock_guard lock(mutex_);
  if (tfStatic) awaitingTfStatic_ = true;
  else if (slot < 0) awaitingTeamUrdf_ = !teamUrdf_;
  else slots_.at(std::size_t(slot)).awaitingUrdf = !slots_.at(std::size_t(slot)).urdf;
}

void LiveIngest::onTfStatic() {
  std::lock_guard lock(mutex_);
  awaitingTfStatic_ = false;
}

bool LiveIngest::awaitingLatched(const Slot& s) const {
  if (s.robot >= 0) return false;  // joined: described once, as a recorded log's robot is
  return awaitingTfStatic_ || s.awaitingUrdf || (awaitingTeamUrdf_ && !s.urdf);
}

void LiveIngest::noteMasterLost() {
  std::lock_guard lock(mutex_);
  ++faults_.masterLost;
}
void LiveIngest::noteMasterBack() {
  std::lock_guard lock(mutex_);
  ++faults_.masterReconnects;
}

void LiveIngest::release(Slot& s, std::size_t index) {
  Pending p = std::move(s.pending[index]);
  s.pending.erase(s.pending.begin() + std::ptrdiff_t(index));
  if (!origin_) origin_ = team_ ? team_->stampOrigin : p.stamp;
  if (s.robot < 0) {
    RobotEvidence e;
    e.index = int(robots_.size());
    e.name = s.name;
    e.bodyFrame = s.bodyFrame;
    e.configSensor = s.sensor;
    e.configBody = s.body;
    e.team = team_ ? &*team_ : nullptr;
    if (s.urdf) {
      e.urdf = &*s.urdf;
      e.urdfSource = *s.urdfSource;
    } else if (teamUrdf_) {
      e.urdf = &*teamUrdf_;
      e.urdfSource = *teamUrdfSource_;
    }
    e.sensorTopic = s.sensorTopicHint.empty() ? s.name : s.sensorTopicHint;
    e.sensorFrame = p.frameId;
    e.laserScan = p.scan.has_value();
    e.organized = p.organized;
    e.planar = !p.scan && !p.organized && liesInSensorPlane(p.cloud.points);
    e.firstSeq = s.firstSeq;
    e.live = true;
    RobotLogInfo info;
    Robot r = describeRobot(e, tf_, info, notes_);
    r.id = int(robots_.size());
    s.robot = r.id;
    robots_.push_back(r);
    robotInfo_.push_back(info);
  }
  s.lastReleased = p.stamp;

  FrameData out;
  FrameMeta& m = out.meta;
  m.robot = s.robot;
  m.stamp = p.stamp - *origin_;
  m.droppedInvalid = p.cloud.droppedInvalid;
  const Robot& rb = robots_[std::size_t(s.robot)];
  bool clamped = false;
  const PoseTrack& odometry = !s.odom.empty() ? s.odom : s.tfBody;
  const PoseSource how = posesAt(p.stamp, {&odometry, &s.estimate, &s.truth}, rb.mount, 0.05, m, clamped);
  if (clamped) ++s.counts.clampedPoses;

  if (p.scan) {
    const PoseTrack& motion = !s.estimate.empty() ? s.estimate : !s.odom.empty() ? s.odom : s.tfBody;
    SensorPoseAt sensorAt;
    if (!motion.empty())
      sensorAt = [&](double t, Eigen::Isometry3d& world) {
        StampedPose sp;
        if (!motion.at(t, sp)) return false;
        world = sp.isometry() * rb.mount;
        return true;
      };
    try {
      ScanPoints scan = laserScanPoints(*p.scan, p.stamp, sensorAt);
      p.cloud.points = std::move(scan.points);
      s.counts.droppedInvalid += scan.droppedRanges;
    } catch (const std::exception&) {
      ++faults_.malformed[CloudFault::SizeMismatch];
      ++s.counts.malformed;
    }
  }
  // Keep the pose tracks small: nothing earlier than this cloud is needed again.
  s.odom.forgetBefore(p.stamp);
  s.tfBody.forgetBefore(p.stamp);
  s.estimate.forgetBefore(p.stamp);
  s.truth.forgetBefore(p.stamp);

  out.points = std::move(p.cloud.points);
  out.truth = std::move(p.cloud.labels);
  ++s.counts.frames;
  s.counts.points += out.points.size();
  s.counts.droppedInvalid += m.droppedInvalid;
  ++releasedFrames_;
  releasedPoints_ += out.points.size();
  ready_.emplace_back(std::move(out), how);
}

void LiveIngest::releaseDue(double now, bool all) {
  // While some cloud's window has passed, the earliest-stamped pending cloud of any robot goes
  // next (ties: the robot listed first), so frames leave in stamp order across robots, and
  // clouds of one stamp in robot order however they arrived (as a recorded log yields them).
  for (;;) {
    bool anyDue = false;
    Slot* best = nullptr;
    std::size_t bestIndex = 0;
    for (Slot& s : slots_)
      for (std::size_t i = 0; i < s.pending.size(); ++i) {
        anyDue = anyDue || all || now - s.pending[i].arrival >= opt_.reorderWindow;
        if (!best || s.pending[i].stamp < best->pending[bestIndex].stamp) {
          best = &s;
          bestIndex = i;
        }
      }
    if (!anyDue) break;
    // The next frame's robot would join without a latched topic that is on its way: everything
    // waits for it (the frames stay in stamp order), at most latchedGrace after that frame came.
    if (!all && awaitingLatched(*best) && now - best->pending[bestIndex].arrival < opt_.latchedGrace) break;
    release(*best, bestIndex);
  }
}

void LiveIngest::tick(double now) {
  std::lock_guard lock(mutex_);
  releaseDue(now, false);
  for (Slot& s : slots_) {
    if (s.lastSeen >= 0 && !s.stale && now - s.lastSeen > opt_.staleAfter) {
      s.stale = true;
      ++s.counts.staleEvents;
      ++faults_.staleEvents;
    }
  }
}

void LiveIngest::flush() {
  std::lock_guard lock(mutex_);
  releaseDue(0, true);
}

bool LiveIngest::pop(FrameData& out, PoseSource& how) {
  std::lock_guard lock(mutex_);
  if (ready_.empty()) return false;
  out = std::move(ready_.front().first);
  how = ready_.front().second;
  ready_.pop_front();
  return true;
}

std::vector<Robot> LiveIngest::robots() const {
  std::lock_guard lock(mutex_);
  return robots_;
}

std::vector<RobotLiveStatus> LiveIngest::status(double now) const {
  std::lock_guard lock(mutex_);
  std::vector<RobotLiveStatus> out;
  for (const Slot& s : slots_) {
    RobotLiveStatus st = s.counts;
    st.joined = s.robot >= 0;
    st.stale = s.stale;
    st.pending = s.pending.size();
    st.latency = s.latency.last();
    st.meanLatency = s.latency.mean();
    st.age = s.latency.age();
    st.lastSeenAgo = s.lastSeen < 0 ? -1.0 : now - s.lastSeen;
    std::size_t n = 0;
    for (double a : s.arrivals)
      if (a >= now - opt_.rateWindow) ++n;
    st.rateHz = double(n) / opt_.rateWindow;
    out.push_back(st);
  }
  return out;
}

std::vector<std::string> LiveIngest::notes() const {
  std::lock_guard lock(mutex_);
  return notes_;
}

std::vector<RobotLogInfo> LiveIngest::robotInfo() const {
  std::lock_guard lock(mutex_);
  return robotInfo_;
}

LiveFaults LiveIngest::faults() const {
  std::lock_guard lock(mutex_);
  return faults_;
}
std::size_t LiveIngest::releasedFrames() const {
  std::lock_guard lock(mutex_);
  return releasedFrames_;
}
std::size_t LiveIngest::readyCount() const {
  std::lock_guard lock(mutex_);
  return ready_.size();
}
std::size_t LiveIngest::releasedPoints() const {
  std::lock_guard lock(mutex_);
  return releasedPoints_;
}
std::optional<double> LiveIngest::stampOrigin() const {
  std::lock_guard lock(mutex_);
  return origin_;
}

}  // namespace ghostlab::io
