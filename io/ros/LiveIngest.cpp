#include "io/ros/LiveIngest.h"

#include <algorithm>
#include <stdexcept>

namespace ghostlab::io {

std::size_t LiveFaults::totalMalformed() const {
  std::size_t n = 0;
  for (const auto& [k, v] : malformed) n += v;
  return n;
}

LiveIngest::LiveIngest(LiveIngestOptions o) : opt_(o) {}

int LiveIngest::addRobot(const std::string& name, SensorKind sensor, const std::string& bodyFrame) {
  std::lock_guard lock(mutex_);
  Slot s;
  s.name = name;
  s.sensor = sensor;
  s.bodyFrame = bodyFrame.empty() ? (name.empty() ? "base_link" : name + "/base_link") : bodyFrame;
  s.counts.name = name;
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
  }
  s.lastSeen = std::max(s.lastSeen, now);
}

void LiveIngest::onPose(int slot, PoseKind kind, const StampedPose& pose, double now) {
  std::lock_guard lock(mutex_);
  Slot& s = slots_.at(std::size_t(slot));
  seen(s, now);
  (kind == PoseKind::Odometry ? s.odom : kind == PoseKind::Estimate ? s.estimate : s.truth).add(pose);
}

void LiveIngest::onTransform(const std::string& parent, const std::string& child, const Eigen::Isometry3d& t) {
  std::lock_guard lock(mutex_);
  tf_.set(parent, child, t);
}

void LiveIngest::onTeam(const TeamInfo& team) {
  std::lock_guard lock(mutex_);
  team_ = team;
}

void LiveIngest::onCloud(int slot, double stamp, const std::string& frameId, const CloudView& cloud, double now) {
  Pending p{stamp, now, frameId, {}};
  std::optional<CloudFault> fault;
  try {
    p.cloud = decodePointCloud(cloud);  // outside the lock: the ingest thread keeps popping
  } catch (const CloudError& e) {
    fault = e.fault;
  }
  std::lock_guard lock(mutex_);
  Slot& s = slots_.at(std::size_t(slot));
  seen(s, now);
  s.arrivals.push_back(now);
  while (!s.arrivals.empty() && s.arrivals.front() < now - opt_.rateWindow) s.arrivals.pop_front();
  if (fault) {
    ++faults_.malformed[*fault];
    ++s.counts.malformed;
    return;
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
    Robot r;
    if (team_)
      for (std::size_t k = 0; k < team_->namespaces.size(); ++k)
        if (team_->namespaces[k] == s.name) r = team_->robots[k];
    if (r.name.empty()) r.name = s.name;
    if (r.sensor == SensorKind::Unknown) r.sensor = s.sensor;
    Eigen::Isometry3d mount;
    if (tf_.lookup(s.bodyFrame, p.frameId, mount)) r.mount = mount;
    r.id = int(robots_.size());
    s.robot = r.id;
    robots_.push_back(r);
  }
  s.lastReleased = p.stamp;

  FrameData out;
  FrameMeta& m = out.meta;
  m.robot = s.robot;
  m.stamp = p.stamp - *origin_;
  m.droppedInvalid = p.cloud.droppedInvalid;
  const Robot& rb = robots_[std::size_t(s.robot)];
  PoseSource how = PoseSource::AsGiven;
  StampedPose pose;
  bool clamped = false, anyClamped = false;
  std::optional<Pose2> odom;
  if (s.odom.at(p.stamp, pose, &clamped, 0.05)) {
    odom = Pose2::fromIsometry(pose.isometry());
    anyClamped |= clamped;
  }
  if (s.estimate.at(p.stamp, pose, &clamped, 0.05)) {
    anyClamped |= clamped;
    const Eigen::Isometry3d body = pose.isometry();
    m.estimate = Pose2::fromIsometry(body);
    m.covariance = pose.covariance;
    m.sensorPose = body * rb.mount;
    m.odometry = odom.value_or(m.estimate);
  } else if (odom) {
    how = PoseSource::Filter;
    m.odometry = *odom;
  } else {
    m.sensorPose = rb.mount;
  }
  if (anyClamped) ++s.counts.clampedPoses;
  if (s.truth.at(p.stamp, pose)) m.truth = Pose2::fromIsometry(pose.isometry());
  // Keep the pose tracks small: nothing earlier than this cloud is needed again.
  s.odom.forgetBefore(p.stamp);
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
  // Each robot whose window has passed for some cloud offers its earliest-stamped cloud;
  // the earliest of those goes first, so robots interleave in stamp order too.
  for (;;) {
    Slot* best = nullptr;
    std::size_t bestIndex = 0;
    for (Slot& s : slots_) {
      if (s.pending.empty()) continue;
      bool due = all;
      for (const Pending& p : s.pending) due = due || now - p.arrival >= opt_.reorderWindow;
      if (!due) continue;
      std::size_t first = 0;
      for (std::size_t i = 1; i < s.pending.size(); ++i)
        if (s.pending[i].stamp < s.pending[first].stamp) first = i;
      if (!best || s.pending[first].stamp < best->pending[bestIndex].stamp) {
        best = &s;
        bestIndex = first;
      }
    }
    if (!best) break;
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
