#include "ui/app/LiveBinding.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "core/analysis/LiveFilter.h"
#include "core/analysis/RerunScheduler.h"
#include "core/analysis/SessionReplica.h"
#include "core/filters/FilterRegistry.h"
#include "ui/jobs/JobRunner.h"

#include "io/ros2/FoxgloveLiveSource.h"
#ifdef GHOSTLAB_WITH_ROS
#include "io/ros/RosLiveSource.h"
#endif

namespace ghostlab::ui {

namespace {
/// What a filter run hands back to the UI thread. The worker fills it as its last act, so
/// once `finished` the replica is the UI's again (whether the job's apply has run or not).
struct RunMailbox {
  std::mutex mutex;
  bool finished = false, ok = false;
  Mask mask;
  std::string error;
};

/// A streamed session (and the continuous filter's replica of it) is reserved for this
/// much up front. Reserving only takes address space: pages count as resident once points
/// are written to them. What it saves is the UI thread copying the whole cloud each time
/// an array doubles (40-65 ms a time on a 1-2 M-point cloud, measured).
constexpr std::size_t kLiveReservePoints = std::size_t(32) << 20;  // 32 Mi points
constexpr std::size_t kLiveReserveFrames = std::size_t(64) << 10;

std::shared_ptr<Session> reservedLiveSession() {
  auto s = std::make_shared<Session>();
  s->reserve(kLiveReserveFrames, kLiveReservePoints);
  return s;
}
}  // namespace

struct LiveBinding::Impl {
#ifdef GHOSTLAB_WITH_ROS
  std::unique_ptr<io::RosLiveSource> ros;
#endif
  std::unique_ptr<io::FoxgloveLiveSource> foxglove;  // ROS 2 robots through a Foxglove bridge
  std::unique_ptr<io::FrameSource> attached;
  std::string attachedName;
  bool attachPending = false;
  std::string sessionName;  // the viewer source the frames stream into
  bool disconnectPending = false;

  // Continuous filtering.
  std::unique_ptr<LiveFilter> filter;
  std::string filterName;
  const Session* filteredSession = nullptr;
  std::shared_ptr<Session> replica;  // the runs' copy of the streamed session
  std::optional<LiveFilterRun> run;  // planned and running
  std::shared_ptr<RunMailbox> mailbox;
  std::uint64_t jobId = 0;
  std::vector<std::uint64_t> unreported;  // jobs started whose outcome is not reported yet
  SteadyClock steady;
  const Clock* clock = &steady;  // tests set their own (LiveBinding::useClock)
  double lastIntake = -1e300;
  std::function<void()> wake;
  const io::FrameSource* hooked = nullptr;  // the source given `wake`, and whether it took it
  bool hookedWakes = false;

  io::FrameSource* source() const {
#ifdef GHOSTLAB_WITH_ROS
    if (ros) return ros.get();
#endif
    if (foxglove) return foxglove.get();
    return attached.get();
  }
};

namespace {

/// The status table and the master/bridge counts, from either source's status.
void showStatus(ConnectTab& tab, const std::vector<io::RobotLiveStatus>& status, const io::LiveFaults& f) {
  tab.robots.clear();
  for (const io::RobotLiveStatus& r : status)
    tab.robots.push_back({r.name, r.joined, r.stale, r.frames, r.points, r.rateHz, r.latency, r.lastSeenAgo,
                          r.malformed, r.late, r.reordered, r.reconnects, r.stampJumps});
  tab.masterLost = f.masterLost;
  tab.masterReconnects = f.masterReconnects;
}

}  // namespace

LiveBinding::LiveBinding() : impl_(std::make_unique<Impl>()) {
  // The master the shell points at, as roscpp itself would pick it.
  if (const char* env = std::getenv("ROS_MASTER_URI"); env && *env)
    std::snprintf(tab.masterUri, sizeof tab.masterUri, "%s", env);
  for (const std::string& n : filterNames())
    if (n != "pipeline") tab.filterChoices.push_back(n);  // an empty pipeline filters nothing
#ifndef GHOSTLAB_WITH_ROS
  tab.ros1Available = false;
  tab.transport = LiveTransport::FoxgloveBridge;
#endif
}
LiveBinding::~LiveBinding() { disconnect(); }

bool LiveBinding::available() {
  return true;  // a Foxglove bridge (ROS 2) needs no ROS install; a ROS 1 master needs GHOSTLAB_WITH_ROS
}

std::size_t LiveBinding::pump(io::FrameSource& source, Session& session, std::size_t maxPoints) {
  // appendAll stops at the first "nothing ready yet" of a live source; it syncs robots.
  return io::appendAll(source, session, nullptr, maxPoints);
}

void LiveBinding::disconnect() {
#ifdef GHOSTLAB_WITH_ROS
  if (impl_->ros) impl_->ros->close();
  impl_->ros.reset();
#endif
  if (impl_->foxglove) impl_->foxglove->close();
  impl_->foxglove.reset();
  impl_->attached.reset();
  tab.connected = false;
}

void LiveBinding::attach(std::unique_ptr<io::FrameSource> source, std::string name) {
  disconnect();
  impl_->attached = std::move(source);
  impl_->attachedName = std::move(name);
  impl_->attachPending = true;
}

void LiveBinding::useClock(const Clock* clock) { impl_->clock = clock ? clock : &impl_->steady; }

bool LiveBinding::ownsJob(std::uint64_t id) const {
  const Impl& m = *impl_;
  return id != 0 && (id == m.jobId || std::find(m.unreported.begin(), m.unreported.end(), id) != m.unreported.end());
}

bool LiveBinding::takeOutcome(std::uint64_t id) {
  Impl& m = *impl_;
  const auto it = std::find(m.unreported.begin(), m.unreported.end(), id);
  if (it == m.unreported.end()) return false;
  m.unreported.erase(it);
  return true;
}
std::size_t LiveBinding::filterRuns() const { return impl_->filter ? impl_->filter->runs() : 0; }
std::size_t LiveBinding::filteredFrames() const { return impl_->filter ? impl_->filter->coveredFrames() : 0; }

void LiveBinding::afterPanels(LiveHost& host) {
  Impl& m = *impl_;
  if (tab.disconnectRequested) m.disconnectPending = true;
  io::FrameSource* src = m.source();
  if (m.disconnectPending && src && !host.sessionInUse) {  // else: once the jobs end
    m.disconnectPending = false;
#ifdef GHOSTLAB_WITH_ROS
    if (m.ros) m.ros->close();  // the frames still in the reorder window come out now
#endif
    if (m.foxglove) m.foxglove->close();
    if (host.session && host.source == m.sessionName) {
      const std::size_t n = pump(*src, *host.session);
      if (n && host.grew) host.grew(n);
    }
    disconnect();
    host.log.info("live: disconnected from " + (tab.masterShown.empty() ? m.sessionName : tab.masterShown));
  } else if (m.disconnectPending && !src) {
    m.disconnectPending = false;
  }
  auto showNew = [&](const std::string& name) {
    m.sessionName = name;
    auto s = reservedLiveSession();
    s->name = "live";
    host.show(s, m.sessionName);
    host.session = s;
    host.source = m.sessionName;
  };
  if (tab.connectRequested && !m.source() && tab.transport == LiveTransport::FoxgloveBridge) {
    io::FoxgloveLiveOptions o;
    o.url = tab.bridgeUrl;
    o.queueMessages = std::max<std::size_t>(tab.bridgeQueue, 1);
    try {
      m.foxglove = std::make_unique<io::FoxgloveLiveSource>(o);
      tab.error.clear();
      tab.connected = true;
      tab.masterShown = o.url;
      showNew("live:" + o.url);
      host.log.info("live: connecting to the Foxglove bridge " + o.url);
    } catch (const std::exception& e) {
      tab.error = e.what();
      host.log.error(std::string("live: ") + e.what());
    }
  }
#ifdef GHOSTLAB_WITH_ROS
  if (tab.connectRequested && !m.source() && tab.transport == LiveTransport::Ros1Master) {
    io::RosLiveOptions o;
    o.masterUri = tab.masterUri;
    try {
      m.ros = std::make_unique<io::RosLiveSource>(o);
      tab.error.clear();
      tab.connected = true;
      tab.masterShown = m.ros->master().uri;
      showNew("live:" + tab.masterShown);
      host.log.info("live: listening through " + tab.masterShown);
    } catch (const std::exception& e) {
      tab.error = e.what();
      host.log.error(std::string("live: ") + e.what());
    }
  }
#endif
  if (m.attachPending) {
    m.attachPending = false;
    tab.connected = true;
    tab.masterUp = true;  // no master: the source was attached in-process
    tab.masterShown = "(none: " + m.attachedName + ")";
    showNew(m.attachedName);
    host.log.info("live: streaming " + m.attachedName);
  }
  src = m.source();
  if (src != m.hooked) {  // a new source: it wakes the window when a message comes in
    m.hooked = src;
    m.hookedWakes = src && m.wake && src->wakeOnArrival(m.wake);
  }
  const double now = m.clock->now();
  const bool intakeDue = host.deterministic || now - m.lastIntake >= intakeInterval;
  if (src && intakeDue && host.session && host.source == m.sessionName && !host.sessionInUse) {
    m.lastIntake = now;
    try {
      const std::size_t n = pump(*src, *host.session, host.deterministic ? 0 : kIntakePoints);
      if (n && host.grew) host.grew(n);
    } catch (const std::exception& e) {
      tab.error = e.what();
    }
  }
#ifdef GHOSTLAB_WITH_ROS
  if (m.ros) {
    const auto master = m.ros->master();
    tab.masterUp = master.up;
    tab.masterShown = master.uri;
    showStatus(tab, m.ros->status(), m.ros->faults());
  }
#endif
  if (m.foxglove) {
    const auto c = m.foxglove->connection();
    tab.masterUp = c.up;
    tab.masterShown = c.url;
    if (!c.error.empty()) tab.error = c.error;  // a bridge speaking neither subprotocol
    showStatus(tab, m.foxglove->status(), m.foxglove->faults());
    const auto t = m.foxglove->transportFaults();
    tab.received = t.received;
    tab.dropped = t.dropped;
    tab.droppedClouds = t.droppedClouds;
    tab.queuePeak = t.queuePeak;
    tab.queueLimit = m.foxglove->options().queueMessages;
  }
  if (src && host.session && host.source == m.sessionName) {
    tab.frames = host.session->frames().size();
    tab.points = host.session->pointCount();
  }
  keepFiltering(host);
  tab.connectRequested = tab.disconnectRequested = false;
}

void LiveBinding::keepFiltering(LiveHost& host) {
  Impl& m = *impl_;
  const bool streamed = host.session && !m.sessionName.empty() && host.source == m.sessionName;
  const bool want = tab.filterContinuously && streamed;
  if (m.filter && (!want || m.filterName != tab.filterName || m.filteredSession != host.session.get())) {
    if (m.jobId && host.jobs) host.jobs->cancel(m.jobId);  // its result would be for another filter
    m.filter.reset();
    m.replica.reset();  // the cancelled job keeps its own reference until it ends
    m.run.reset();
    m.mailbox.reset();
    m.jobId = 0;
    tab.filterState.clear();
    tab.filterRows.clear();
  }
  if (!want) return;
  if (!m.filter) {
    try {
      LiveFilterOptions o;
      if (host.deterministic) o = {0.0, 0.0};
      m.filter = std::make_unique<LiveFilter>(makeFilter(tab.filterName), o);
    } catch (const std::exception& e) {
      tab.filterState = e.what();
      tab.filterContinuously = false;
      return;
    }
    m.filterName = tab.filterName;
    m.filteredSession = host.session.get();
    m.replica = reservedLiveSession();
    host.log.info("live: filtering continuously with " + m.filterName +
                  (m.filter->incremental() ? " (incremental)" : " (whole cloud, throttled)"));
  }
  LiveFilter& lf = *m.filter;
  if (m.run && m.mailbox) {  // a run in flight: taken once its worker has finished
    std::unique_lock lock(m.mailbox->mutex);
    if (m.mailbox->finished) {
      const bool ok = m.mailbox->ok;
      Mask mask = std::move(m.mailbox->mask);
      const std::string error = m.mailbox->error;
      lock.unlock();
      if (ok) {
        lf.merge(*m.run, mask, m.clock->now());
        if (host.filtered) host.filtered(lf.maskFor(host.session->pointCount()));
        tab.filterHasTruth = m.replica->hasTruth();
        tab.filterRows.clear();  // counted once a run, over what it covered
        const auto counts = countByRobot(*m.replica, lf.mask());
        for (std::size_t r = 0; r < counts.size(); ++r)
          tab.filterRows.push_back({m.replica->robots[r].name, counts[r].kept, counts[r].removed, counts[r].ghosts,
                                    counts[r].ghostsRemoved});
      } else {
        lf.abandon(m.clock->now());
        if (!error.empty()) host.log.error("live filter " + m.filterName + ": " + error);
      }
      m.run.reset();
      m.mailbox.reset();
      m.jobId = 0;
    }
  }
  if (!m.run) {
    catchUpReplica(*host.session, *m.replica);  // nothing reads the replica now
    if (lf.due(*m.replica, m.clock->now())) {
      m.run = lf.plan(*m.replica, m.clock->now());
      m.mailbox = std::make_shared<RunMailbox>();
      auto work = [filter = std::shared_ptr<Filter>(lf.filter().clone()), replica = m.replica, run = *m.run,
                   box = m.mailbox](Progress& p) -> JobRunner::Apply {
        Mask mask;
        std::string error;
        bool ok = false;
        try {
          mask = LiveFilter::compute(*filter, *replica, run, &p);
          ok = true;
        } catch (const Cancelled&) {
        } catch (const std::exception& e) {
          error = e.what();
        }
        std::lock_guard lock(box->mutex);
        box->mask = std::move(mask);
        box->ok = ok;
        box->error = error;
        box->finished = true;
        return {};  // the UI takes the result from the mailbox (keepFiltering)
      };
      if (host.jobs) {
        m.jobId = host.jobs->start("live filter " + m.filterName, std::move(work));
        m.unreported.push_back(m.jobId);
      } else {
        Progress p;
        work(p);
        keepFiltering(host);  // take it now
        return;
      }
    }
  }
  char b[200];
  std::snprintf(b, sizeof b, "%s, %s: %zu runs, last %.0f ms; %zu of %zu frames filtered%s", m.filterName.c_str(),
                lf.incremental() ? "incremental" : "whole cloud every run", lf.runs(), lf.lastRunSeconds() * 1000.0,
                lf.coveredFrames(), host.session->frames().size(), m.run ? " (running)" : "");
  tab.filterState = b;
}

void LiveBinding::setWake(std::function<void()> wake) { impl_->wake = std::move(wake); }

double LiveBinding::idleWaitSeconds() const {
  const Impl& m = *impl_;
  const io::FrameSource* src = m.source();
  if (!src) return std::numeric_limits<double>::infinity();
  if (m.hooked == src && m.hookedWakes && !src->holdsFrames()) return std::numeric_limits<double>::infinity();
  return intakeInterval;
}

bool LiveBinding::streaming(const std::string& source) const {
  return !impl_->sessionName.empty() && source == impl_->sessionName && impl_->source() != nullptr;
}

}  // namespace ghostlab::ui
