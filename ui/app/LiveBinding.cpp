#include "ui/app/LiveBinding.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#ifdef GHOSTLAB_WITH_ROS
#include "io/ros/RosLiveSource.h"
#endif

namespace ghostlab::ui {

struct LiveBinding::Impl {
#ifdef GHOSTLAB_WITH_ROS
  std::unique_ptr<io::RosLiveSource> source;
#endif
  std::string sessionName;  // the viewer source the frames stream into
  bool disconnectPending = false;
};

LiveBinding::LiveBinding() : impl_(std::make_unique<Impl>()) {
  // The master the shell points at, as roscpp itself would pick it.
  if (const char* env = std::getenv("ROS_MASTER_URI"); env && *env)
    std::snprintf(tab.masterUri, sizeof tab.masterUri, "%s", env);
}
LiveBinding::~LiveBinding() { disconnect(); }

bool LiveBinding::available() {
#ifdef GHOSTLAB_WITH_ROS
  return true;
#else
  return false;
#endif
}

std::size_t LiveBinding::pump(io::FrameSource& source, Session& session) {
  // appendAll stops at the first "nothing ready yet" of a live source; it syncs robots.
  return io::appendAll(source, session);
}

void LiveBinding::disconnect() {
#ifdef GHOSTLAB_WITH_ROS
  if (impl_->source) impl_->source->close();
  impl_->source.reset();
#endif
  tab.connected = false;
}

void LiveBinding::afterPanels(LiveHost& host) {
#ifdef GHOSTLAB_WITH_ROS
  Impl& m = *impl_;
  if (tab.disconnectRequested) m.disconnectPending = true;
  if (m.disconnectPending && m.source && !host.sessionInUse) {  // else: once the jobs end
    m.disconnectPending = false;
    if (host.session && host.source == m.sessionName) {
      m.source->close();  // the frames still in the reorder window come out now
      const std::size_t n = pump(*m.source, *host.session);
      if (n && host.grew) host.grew(n);
    }
    m.source.reset();
    tab.connected = false;
    host.log.info("live: disconnected from " + tab.masterShown);
  }
  if (tab.connectRequested && !m.source) {
    io::RosLiveOptions o;
    o.masterUri = tab.masterUri;
    try {
      m.source = std::make_unique<io::RosLiveSource>(o);
      tab.error.clear();
      tab.connected = true;
      tab.masterShown = m.source->master().uri;
      m.sessionName = "live:" + tab.masterShown;
      auto s = std::make_shared<Session>();
      s->name = "live";
      host.show(s, m.sessionName);
      host.session = s;
      host.source = m.sessionName;
      host.log.info("live: listening through " + tab.masterShown);
    } catch (const std::exception& e) {
      tab.error = e.what();
      host.log.error(std::string("live: ") + e.what());
    }
  }
  if (!m.source) return;
  if (host.session && host.source == m.sessionName && !host.sessionInUse) {
    try {
      const std::size_t n = pump(*m.source, *host.session);
      if (n && host.grew) host.grew(n);
    } catch (const std::exception& e) {
      tab.error = e.what();
    }
  }
  const auto master = m.source->master();
  tab.masterUp = master.up;
  tab.masterShown = master.uri;
  tab.robots.clear();
  for (const io::RobotLiveStatus& r : m.source->status())
    tab.robots.push_back({r.name, r.joined, r.stale, r.frames, r.points, r.rateHz, r.latency, r.lastSeenAgo, r.malformed,
                          r.late, r.reordered, r.reconnects});
  const auto f = m.source->faults();
  tab.masterLost = f.masterLost;
  tab.masterReconnects = f.masterReconnects;
  if (host.session && host.source == m.sessionName) {
    tab.frames = host.session->frames().size();
    tab.points = host.session->pointCount();
  }
#else
  (void)host;
#endif
  tab.connectRequested = tab.disconnectRequested = false;
}

}  // namespace ghostlab::ui
