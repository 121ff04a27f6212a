// ghostlab live: subscribe to a robot team through a ROS 1 master, fuse frames as they
// arrive, report per-robot status and faults, optionally record the session log.
#include <cstdio>
#include <memory>
#include <string>

#include "app/CommandRegistry.h"

#if GHOSTLAB_WITH_ROS
#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/FrameSource.h"
#include "io/SessionWriter.h"
#include "io/ros/RosLiveSource.h"
#endif

namespace ghostlab::app {
namespace {

struct LiveOptions {
  std::string master, config, record;
  double duration = 0;
  std::size_t expectFrames = 0;
  bool json = false;
};

#if GHOSTLAB_WITH_ROS
std::atomic<bool> gStop{false};
void onSignal(int) { gStop = true; }

nlohmann::json statusJson(const io::RobotLiveStatus& s) {
  return {{"name", s.name},           {"joined", s.joined},         {"stale", s.stale},
          {"frames", s.frames},       {"points", s.points},         {"rate_hz", s.rateHz},
          {"latency_s", s.latency},   {"mean_latency_s", s.meanLatency}, {"last_seen_s", s.lastSeenAgo},
          {"pending", s.pending},     {"reordered", s.reordered},   {"late", s.late},
          {"malformed", s.malformed}, {"stale_events", s.staleEvents}, {"reconnects", s.reconnects},
          {"dropped_invalid", s.droppedInvalid}, {"clamped_poses", s.clampedPoses}};
}

nlohmann::json faultsJson(const io::LiveFaults& f) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : f.malformed) m[io::toString(k)] = v;
  return {{"malformed", m},          {"malformed_total", f.totalMalformed()}, {"reordered", f.reordered},
          {"late", f.late},          {"stale_events", f.staleEvents},        {"reconnects", f.reconnects},
          {"master_lost", f.masterLost}, {"master_reconnects", f.masterReconnects}};
}

void printStatusTable(const io::RosLiveSource& src, const Session& s) {
  const auto m = src.master();
  std::fprintf(stderr, "master %s (%s): %zu frames, %zu points\n", m.uri.c_str(), m.up ? "up" : "DOWN",
               s.frames().size(), s.pointCount());
  std::fprintf(stderr, "  %-16s %7s %10s %7s %9s %9s %s\n", "robot", "frames", "points", "Hz", "latency", "seen", "state");
  for (const auto& r : src.status())
    std::fprintf(stderr, "  %-16s %7zu %10zu %7.1f %8.3fs %8.1fs %s\n", r.name.c_str(), r.frames, r.points, r.rateHz,
                 r.latency, r.lastSeenAgo, r.stale ? "STALE" : "ok");
}

int runLive(const LiveOptions& o) {
  io::RosLiveOptions lo;
  lo.masterUri = o.master;
  try {
    if (!o.config.empty()) lo.config = io::readRosConfig(o.config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  std::unique_ptr<io::RosLiveSource> src;
  try {
    src = std::make_unique<io::RosLiveSource>(lo);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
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
  for (;;) {
    drain();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (gStop) break;
    if (o.expectFrames > 0 && session.frames().size() >= o.expectFrames) break;
    if (o.duration > 0 && elapsed >= o.duration) break;
    if (!o.json && Clock::now() - lastReport >= std::chrono::seconds(1)) {
      printStatusTable(*src, session);
      lastReport = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  src->close();  // what is still in the reorder window is released, not lost
  drain();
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
      recorded = o.record;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ghostlab: %s\n", e.what());
      code = kFailure;
    }
  }
  if (o.expectFrames > 0 && session.frames().size() < o.expectFrames) {
    std::fprintf(stderr, "ghostlab live: expected %zu frames, received %zu\n", o.expectFrames, session.frames().size());
    code = kFailure;
  }
  const auto master = src->master();
  if (o.json) {
    nlohmann::json j;
    j["master"] = master.uri;
    j["master_up"] = master.up;
    j["frames"] = session.frames().size();
    j["points"] = session.pointCount();
    j["robots_joined"] = session.robots.size();
    j["elapsed_s"] = elapsed;
    j["ingest_span_s"] = ingestSpan;
    j["ingest_points_per_s"] = ingestRate;
    j["robots"] = nlohmann::json::array();
    for (const auto& r : src->status()) j["robots"].push_back(statusJson(r));
    j["faults"] = faultsJson(src->faults());
    if (!recorded.empty()) j["recorded"] = recorded;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    printStatusTable(*src, session);
    const auto f = src->faults();
    std::printf("live: %zu frames, %zu points in %.1f s (ingest %.0f points/s); faults: %zu malformed, %zu reordered, "
                "%zu late, %zu stale, %zu reconnects, master lost %zu / back %zu%s%s\n",
                session.frames().size(), session.pointCount(), elapsed, ingestRate, f.totalMalformed(), f.reordered,
                f.late, f.staleEvents, f.reconnects, f.masterLost, f.masterReconnects,
                recorded.empty() ? "" : "; recorded to ", recorded.c_str());
  }
  return code;
}
#else
int runLive(const LiveOptions&) {
  std::fprintf(stderr, "ghostlab live: this build has no ROS 1 support (GHOSTLAB_WITH_ROS)\n");
  return kBadInput;
}
#endif

RegisterCommand reg("live", 70, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<LiveOptions>();
  CLI::App* c = parent.add_subcommand("live", "Fuse a live robot team from ROS 1 topics (headless)");
  c->add_option("--master", opts->master, "ROS master URI (default: $ROS_MASTER_URI, else http://127.0.0.1:11311)");
  c->add_option("--config", opts->config, "JSON topic mapping and ingest settings (robots, reorder_window, stale_after)");
  c->add_option("--record", opts->record, "Write the fused session log to this directory at the end");
  c->add_option("--duration", opts->duration, "Stop after this many seconds (0: until Ctrl-C or --expect-frames)");
  c->add_option("--expect-frames", opts->expectFrames, "Stop once this many frames are fused; fail if fewer arrive");
  c->add_flag("--json", opts->json, "Print the final report as JSON on stdout");
  return [opts] { return runLive(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
