// ghostlab live: subscribe to a robot team through a ROS 1 master or a ROS 2 Foxglove
// WebSocket bridge (--url, io/ros2/FoxgloveLiveSource), fuse frames as they
// arrive, report per-robot status and faults, optionally record the session log. With
// --filter/--params a filter runs continuously as the frames come (core/analysis/LiveFilter:
// per-frame filters incrementally, the others as throttled whole-cloud runs, on this
// thread between drains: the source keeps buffering meanwhile, nothing is lost); the
// kept/removed and ghost counts per robot go into the status and the report, and the final
// mask is recorded beside the session (DIR/filter/mask.label + params.json, the form
// `ghostlab filter -o` writes).
#include <sys/resource.h>

#include <cstdio>
#include <memory>
#include <string>

#include "app/CommandRegistry.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/analysis/LiveFilter.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"
#include "io/FrameSource.h"
#include "io/LabelFile.h"
#include "io/SessionWriter.h"
#include "io/ros2/FoxgloveLiveSource.h"
#if GHOSTLAB_WITH_ROS
#include "io/ros/RosLiveSource.h"
#endif

namespace ghostlab::app {
namespace {

struct LiveOptions {
  std::string master, url, config, record, filter, params;
  double filterInterval = 0.5;
  double duration = 0;
  std::size_t expectFrames = 0;
  std::size_t queue = 0;  // --queue: 0 = the source's default
  bool json = false;
};

std::atomic<bool> gStop{false};
void onSignal(int) { gStop = true; }

nlohmann::json statusJson(const io::RobotLiveStatus& s) {
  return {{"name", s.name},           {"joined", s.joined},         {"stale", s.stale},
          {"frames", s.frames},       {"points", s.points},         {"rate_hz", s.rateHz},
          {"latency_s", s.latency},   {"mean_latency_s", s.meanLatency}, {"age_s", s.age},
          {"last_seen_s", s.lastSeenAgo},
          {"pending", s.pending},     {"reordered", s.reordered},   {"late", s.late},
          {"malformed", s.malformed}, {"stale_events", s.staleEvents}, {"reconnects", s.reconnects},
          {"stamp_jumps", s.stampJumps}, {"clock_jumps", s.clockJumps},
          {"dropped_invalid", s.droppedInvalid}, {"clamped_poses", s.clampedPoses}};
}

nlohmann::json faultsJson(const io::LiveFaults& f) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : f.malformed) m[io::toString(k)] = v;
  return {{"malformed", m},          {"malformed_total", f.totalMalformed()}, {"reordered", f.reordered},
          {"late", f.late},          {"stale_events", f.staleEvents},        {"reconnects", f.reconnects},
          {"stamp_jumps", f.stampJumps}, {"clock_jumps", f.clockJumps},
          {"master_lost", f.masterLost}, {"master_reconnects", f.masterReconnects}};
}

/// The process's peak resident memory (MB, getrusage's ru_maxrss).
double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::json filterJson(const LiveFilter& lf, const Session& s) {
  const Mask keep = lf.maskFor(s.pointCount());
  const auto counts = countByRobot(s, keep);
  nlohmann::json robots = nlohmann::json::array();
  RobotFilterCounts all;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    const auto& c = counts[r];
    nlohmann::json j{{"name", s.robots[r].name}, {"kept", c.kept}, {"removed", c.removed}};
    if (s.hasTruth()) j["ghosts"] = c.ghosts, j["ghosts_removed"] = c.ghostsRemoved;
    robots.push_back(j);
    all.kept += c.kept, all.removed += c.removed, all.ghosts += c.ghosts, all.ghostsRemoved += c.ghostsRemoved;
  }
  nlohmann::json j{{"name", lf.filter().name()},        {"incremental", lf.incremental()},
                   {"runs", lf.runs()},                 {"run_seconds_total", lf.totalRunSeconds()},
                   {"last_run_s", lf.lastRunSeconds()}, {"computed_points", lf.computedPoints()},
                   {"frames_covered", lf.coveredFrames()}, {"kept", all.kept},
                   {"removed", all.removed},            {"robots", robots}};
  if (s.hasTruth()) j["ghosts"] = all.ghosts, j["ghosts_removed"] = all.ghostsRemoved;
  return j;
}

void printFilterTable(const LiveFilter& lf, const Session& s) {
  std::fprintf(stderr, "filter %s (%s): %zu runs, last %.3f s, %zu of %zu frames covered\n", lf.filter().name().c_str(),
               lf.incremental() ? "incremental" : "whole cloud, throttled", lf.runs(), lf.lastRunSeconds(),
               lf.coveredFrames(), s.frames().size());
  std::fprintf(stderr, "  %-16s %10s %10s %16s\n", "robot", "kept", "removed", "ghosts removed");
  const auto counts = countByRobot(s, lf.maskFor(s.pointCount()));
  for (std::size_t r = 0; r < counts.size(); ++r) {
    const auto& c = counts[r];
    char ghosts[48] = "-";
    if (s.hasTruth()) std::snprintf(ghosts, sizeof ghosts, "%zu / %zu", c.ghostsRemoved, c.ghosts);
    std::fprintf(stderr, "  %-16s %10zu %10zu %16s\n", s.robots[r].name.c_str(), c.kept, c.removed, ghosts);
  }
}

/// Where the team comes from: a ROS 1 master or a Foxglove bridge.
struct Link {
  const char* kind;
  std::string uri;
  bool up = false;
  std::string fatal;  // the source gave up (a bridge speaking neither subprotocol)
};
#if GHOSTLAB_WITH_ROS
Link linkOf(const io::RosLiveSource& src) {
  const auto m = src.master();
  return {"master", m.uri, m.up, ""};
}
nlohmann::json transportJson(const io::RosLiveSource&) { return nullptr; }
#endif
Link linkOf(const io::FoxgloveLiveSource& src) {
  const auto c = src.connection();
  return {"bridge", c.url, c.up, c.error};
}
nlohmann::json transportJson(const io::FoxgloveLiveSource& src) {
  const auto c = src.connection();
  const auto f = src.transportFaults();
  return {{"subprotocol", c.subprotocol},          {"error", c.error},
          {"received", f.received},                {"dropped", f.dropped},
          {"dropped_clouds", f.droppedClouds},     {"queue_peak", f.queuePeak},
          {"unknown_subscription", f.unknownSubscription},
          {"malformed_frames", f.malformedFrames}, {"undecodable", f.undecodable},
          {"unadvertised", f.unadvertised},        {"disconnects", f.disconnects},
          {"reconnects", f.reconnects},            {"last_problem", f.lastProblem}};
}

template <class Source>
void printStatusTable(const Source& src, const Session& s) {
  const Link m = linkOf(src);
  std::fprintf(stderr, "%s %s (%s): %zu frames, %zu points\n", m.kind, m.uri.c_str(), m.up ? "up" : "DOWN",
               s.frames().size(), s.pointCount());
  std::fprintf(stderr, "  %-16s %7s %10s %7s %9s %9s %s\n", "robot", "frames", "points", "Hz", "latency", "seen", "state");
  for (const auto& r : src.status())
    std::fprintf(stderr, "  %-16s %7zu %10zu %7.1f %8.3fs %8.1fs %s\n", r.name.c_str(), r.frames, r.points, r.rateHz,
                 r.latency, r.lastSeenAgo, r.stale ? "STALE" : "ok");
}

template <class Source>
int fuseLive(const LiveOptions& o, std::unique_ptr<Source>& src, std::unique_ptr<LiveFilter>& liveFilter);

/// The continuous filter --filter or --params asks for. Throws for a bad name or file.
std::unique_ptr<LiveFilter> makeLiveFilter(const LiveOptions& o) {
  return std::make_unique<LiveFilter>(o.params.empty() ? io::filterFromSpec(o.filter) : io::readFilterParams(o.params),
                                      LiveFilterOptions{o.filterInterval, 1.0});
}

int runLive(const LiveOptions& o) {
  io::RosConfig config;
  try {
    if (!o.config.empty()) config = io::readRosConfig(o.config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  std::unique_ptr<LiveFilter> liveFilter;
  if (!o.filter.empty() || !o.params.empty()) {
    if (!o.filter.empty() && !o.params.empty()) {
      std::fprintf(stderr, "ghostlab live: give at most one of --filter NAME and --params FILE\n");
      return kBadInput;
    }
    try {
      liveFilter = makeLiveFilter(o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ghostlab: %s\n", e.what());
      return kBadInput;
    }
  }
  if (!o.url.empty()) {
    if (!o.master.empty()) {
      std::fprintf(stderr, "ghostlab live: give at most one of --master (ROS 1) and --url (a Foxglove bridge)\n");
      return kBadInput;
    }
    io::FoxgloveLiveOptions fo;
    fo.url = o.url;
    fo.config = config;
    if (o.queue > 0) fo.queueMessages = o.queue;
    std::unique_ptr<io::FoxgloveLiveSource> src;
    try {
      src = std::make_unique<io::FoxgloveLiveSource>(fo);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ghostlab: %s\n", e.what());
      return kBadInput;
    }
    return fuseLive(o, src, liveFilter);
  }
#if GHOSTLAB_WITH_ROS
  io::RosLiveOptions lo;
  lo.masterUri = o.master;
  lo.config = config;
  std::unique_ptr<io::RosLiveSource> src;
  try {
    src = std::make_unique<io::RosLiveSource>(lo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  return fuseLive(o, src, liveFilter);
#else
  std::fprintf(stderr, "ghostlab live: this build has no ROS 1 support (GHOSTLAB_WITH_ROS); use --url ws://HOST:8765 "
                       "for a ROS 2 Foxglove bridge\n");
  return kBadInput;
#endif
}

template <class Source>
int fuseLive(const LiveOptions& o, std::unique_ptr<Source>& src, std::unique_ptr<LiveFilter>& liveFilter) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto lastReport = start;
  std::optional<Clock::time_point> firstAppend, lastAppend;
  std::size_t firstFramePoints = 0;
  Session session;
  session.name = "live";
  auto drain = [&] {
    const std::size_t before = session.frames().size();
    io::appendAll(*src, session);
    if (session.frames().size() > before) {
      if (!firstAppend) {
        firstAppend = Clock::now();
        firstFramePoints = session.frames().front().count;
      }
      lastAppend = Clock::now();
    }
  };
  auto filterIfDue = [&] {
    if (liveFilter && liveFilter->due(session, steadySeconds())) liveFilter->runNow(session, steadySeconds());
  };
  for (;;) {
    drain();
    filterIfDue();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (gStop) break;
    if (!linkOf(*src).fatal.empty()) break;  // nothing will ever come
    if (o.expectFrames > 0 && session.frames().size() >= o.expectFrames) break;
    if (o.duration > 0 && elapsed >= o.duration) break;
    if (!o.json && Clock::now() - lastReport >= std::chrono::seconds(1)) {
      printStatusTable(*src, session);
      if (liveFilter) printFilterTable(*liveFilter, session);
      lastReport = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  src->close();  // what is still in the reorder window is released, not lost
  std::vector<RobotBody> bodies;
  for (const Robot& r : session.robots) bodies.push_back(r.body);
  drain();  // (closing: robots whose bodies nobody published get them from their sightings)
  bool bodiesChanged = false;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    bodiesChanged |= session.robots[i].body.size != bodies[i].size || session.robots[i].body.mastSize != bodies[i].mastSize;
  if (liveFilter && bodiesChanged) liveFilter = makeLiveFilter(o);  // the whole log again, with the bodies found
  if (liveFilter && !liveFilter->upToDate(session)) liveFilter->runNow(session, steadySeconds());  // the final run
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  double ingestSpan = 0, ingestRate = 0;
  if (firstAppend && lastAppend && *lastAppend > *firstAppend) {
    ingestSpan = std::chrono::duration<double>(*lastAppend - *firstAppend).count();
    ingestRate = double(session.pointCount() - firstFramePoints) / ingestSpan;
  }
  std::string recorded;
  int code = kOk;
  if (!o.record.empty()) {
    try {
      io::writeSession(session, o.record);
      if (liveFilter) {
        const std::filesystem::path dir = std::filesystem::path(o.record) / "filter";
        std::filesystem::create_directories(dir);
        const Mask keep = liveFilter->maskFor(session.pointCount());
        io::writeLabelValues(dir / "mask.label", std::vector<std::uint32_t>(keep.begin(), keep.end()));
        io::writeFilterParams(dir / "params.json", liveFilter->filter());
      }
      recorded = o.record;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ghostlab: %s\n", e.what());
      code = kFailure;
    }
  }
  const Link link = linkOf(*src);
  if (!link.fatal.empty()) {
    std::fprintf(stderr, "ghostlab: %s\n", link.fatal.c_str());
    code = kFailure;
  }
  if (o.expectFrames > 0 && session.frames().size() < o.expectFrames) {
    std::fprintf(stderr, "ghostlab live: expected %zu frames, received %zu\n", o.expectFrames, session.frames().size());
    code = kFailure;
  }
  if (o.json) {
    nlohmann::json j;
    j[link.kind] = link.uri;
    j[std::string(link.kind) + "_up"] = link.up;
    if (const nlohmann::json t = transportJson(*src); !t.is_null()) j["transport"] = t;
    j["frames"] = session.frames().size();
    j["points"] = session.pointCount();
    j["robots_joined"] = session.robots.size();
    j["elapsed_s"] = elapsed;
    j["ingest_span_s"] = ingestSpan;
    j["ingest_points_per_s"] = ingestRate;
    j["peak_rss_mb"] = peakRssMb();
    j["robots"] = nlohmann::json::array();
    for (const auto& r : src->status()) j["robots"].push_back(statusJson(r));
    j["faults"] = faultsJson(src->faults());
    j["notes"] = src->notes();  // frames sent before the subscription, mounts nobody published
    if (liveFilter) j["filter"] = filterJson(*liveFilter, session);
    if (!recorded.empty()) j["recorded"] = recorded;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    printStatusTable(*src, session);
    for (const std::string& n : src->notes()) std::fprintf(stderr, "note: %s\n", n.c_str());
    if (liveFilter) printFilterTable(*liveFilter, session);
    const auto f = src->faults();
    std::printf("live: %zu frames, %zu points in %.1f s (ingest %.0f points/s); faults: %zu malformed, %zu reordered, "
                "%zu late, %zu stamp jumps, %zu stale, %zu reconnects, master lost %zu / back %zu%s%s\n",
                session.frames().size(), session.pointCount(), elapsed, ingestRate, f.totalMalformed(), f.reordered,
                f.late, f.stampJumps, f.staleEvents, f.reconnects, f.masterLost, f.masterReconnects,
                recorded.empty() ? "" : "; recorded to ", recorded.c_str());
    if (liveFilter) {
      const auto counts = countByRobot(session, liveFilter->maskFor(session.pointCount()));
      RobotFilterCounts all;
      for (const auto& c : counts) all.kept += c.kept, all.removed += c.removed, all.ghosts += c.ghosts, all.ghostsRemoved += c.ghostsRemoved;
      std::printf("filter %s: kept %zu, removed %zu", liveFilter->filter().name().c_str(), all.kept, all.removed);
      if (session.hasTruth()) std::printf(", ghosts removed %zu of %zu", all.ghostsRemoved, all.ghosts);
      std::printf(" (%zu runs, %s)\n", liveFilter->runs(), liveFilter->incremental() ? "incremental" : "whole cloud");
    }
  }
  return code;
}

RegisterCommand reg("live", 70, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<LiveOptions>();
  CLI::App* c = parent.add_subcommand("live", "Fuse a live robot team from ROS 1 topics or a ROS 2 Foxglove bridge (headless)");
  c->add_option("--master", opts->master, "ROS master URI (default: $ROS_MASTER_URI, else http://127.0.0.1:11311)");
  c->add_option("--url", opts->url, "A Foxglove WebSocket server (foxglove_bridge, ROS 2): ws://HOST:8765");
  c->add_option("--config", opts->config, "JSON topic mapping and ingest settings (robots, reorder_window, stale_after)");
  c->add_option("--record", opts->record, "Write the fused session log to this directory at the end");
  c->add_option("--duration", opts->duration, "Stop after this many seconds (0: until Ctrl-C or --expect-frames)");
  c->add_option("--expect-frames", opts->expectFrames, "Stop once this many frames are fused; fail if fewer arrive");
  c->add_option("--filter", opts->filter, "Run this filter (or preset) continuously on the fused frames (position, direction, body: incremental; the others: throttled whole-cloud runs)");
  c->add_option("--params", opts->params, "Same, from a filter parameter file (as `ghostlab filter --params`)");
  c->add_option("--filter-interval", opts->filterInterval, "Seconds at least between continuous filter runs (default 0.5)");
  c->add_option("--queue", opts->queue,
                 "Foxglove bridge: messages waiting for the ingest before clouds are dropped (default 1024; poses and tf are kept)");
  c->add_flag("--json", opts->json, "Print the final report as JSON on stdout");
  return [opts] { return runLive(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
