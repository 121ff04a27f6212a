// Live ingest into the window: the lap-stereo-large team (about 2.3 M points, 4 stereo
// robots) sent as PointCloud2 bytes + odometry, from a producer thread as ROS callbacks
// would, straight into LiveIngest (decode, reorder window, poses) - no master, no
// transport - and streamed into the GUI Viewer through its live binding (the Connect tab's
// path: pump, incremental scene refresh, continuous filter) while the viewer renders
// offscreen at 1280x800. Issue 9's target: ingest >= 1 M points/s while the GUI keeps
// >= 10 frames/s. Counters: ingest_points_per_s (fused points / wall time from the first
// cloud sent to the last frame in the view: it includes view_lag_ms, so it is below the
// feed's rate), feed_points_per_s (the points handed to LiveIngest / the time from the
// first send to the end of the last: what the stream delivered), feed_late_ms (the most
// a message went out past its schedule: a starved feeder shows here), feed_send_ms (the
// feeder's time inside onPose + onCloud, decode included), view_lag_ms (from the last
// send to the frame that has every point: the reorder window, the 0.1 s intake interval
// and a frame), fps (viewer frames over the same span),
// worst_frame_ms (the longest window frame: an intake refresh over the whole cloud),
// rss_MB (the process's resident size at the end; meaningful for a row run alone).
// Names start with "ui/": `bench --ui`.
#if GHOSTLAB_WITH_ROS
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "app/bench/BenchData.h"
#include "app/bench/ProcessMemory.h"
#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"
#include "ui/app/LiveBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

namespace {
using namespace ghostlab;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

/// One frame of the team as a robot publishes it: cloud bytes (x y z rgb intensity, point
/// step 20, sensor frame) and its odometry.
struct Message {
  int robot = 0;
  double stamp = 0;
  io::StampedPose odom;
  std::vector<std::uint8_t> bytes;
  std::size_t points = 0;
};

const std::vector<Message>& messages() {
  static const std::vector<Message> all = [] {
    const Session& s = bench::stereoLarge();
    std::vector<Message> out;
    for (const Frame& f : s.frames()) {
      Message m;
      m.robot = f.meta.robot;
      m.stamp = 1000.0 + f.meta.stamp;
      m.odom.stamp = m.stamp;
      m.odom.translation = {f.meta.odometry.x, f.meta.odometry.y, 0};
      m.odom.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(f.meta.odometry.theta, Eigen::Vector3d::UnitZ()));
      m.points = f.count;
      m.bytes.resize(20 * f.count);
      for (std::size_t i = 0; i < f.count; ++i) {
        std::uint8_t* p = m.bytes.data() + 20 * i;
        std::memcpy(p, f.localXyz.data() + 3 * i, 12);
        const std::uint8_t* c = s.cloud().rgb.data() + 3 * (f.offset + i);
        const std::uint32_t packed = (std::uint32_t(c[0]) << 16) | (std::uint32_t(c[1]) << 8) | c[2];
        std::memcpy(p + 12, &packed, 4);
        const float intensity = s.cloud().intensityAt(f.offset + i);
        std::memcpy(p + 16, &intensity, 4);
      }
      out.push_back(std::move(m));
    }
    return out;
  }();
  return all;
}

/// LiveIngest as a FrameSource, the way RosLiveSource yields it (tick, then pop).
class IngestSource : public io::FrameSource {
 public:
  explicit IngestSource(io::LiveIngest& in) : in_(in) {}
  std::string name() const override { return "live-bench"; }
  const std::vector<Robot>& robots() const override { return robots_; }
  bool done() const override { return false; }
  bool next(FrameData& out, PoseSource& how) override {
    in_.tick(seconds(Clock::now()));
    if (!in_.pop(out, how)) return false;
    if (robots_.size() < std::size_t(out.meta.robot) + 1) robots_ = in_.robots();
    return true;
  }

 private:
  io::LiveIngest& in_;
  std::vector<Robot> robots_;
};

/// What the feeder did: when its last message went out, how far behind its schedule it
/// fell at worst, and how long its sends (decode into the ingest) took in all.
struct FeedRecord {
  Clock::time_point lastSent;        // when the last message had been handed over
  double worstLateMs = 0;            // a message's send time past its schedule
  double sendSeconds = 0;            // inside onPose + onCloud, summed
};

/// Sends every message at `rate` points per second (0: as fast as it goes): message k goes
/// out when the points before it are due, so the feed's rate is the points handed over by
/// the end of the last send over that time.
void produce(io::LiveIngest& in, double rate, Clock::time_point t0, std::atomic<bool>& done, FeedRecord& rec) {
  std::size_t sent = 0;
  io::CloudView view;
  view.pointStep = 20;
  view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"rgb", 12, 7, 1}, {"intensity", 16, 7, 1}};
  for (const Message& m : messages()) {
    if (rate > 0) {
      const auto due = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(double(sent) / rate));
      std::this_thread::sleep_until(due);
      rec.worstLateMs = std::max(rec.worstLateMs, std::chrono::duration<double, std::milli>(Clock::now() - due).count());
    }
    view.width = std::uint32_t(m.points);
    view.rowStep = std::uint32_t(20 * m.points);
    view.data = m.bytes.data();
    view.dataSize = m.bytes.size();
    const auto s0 = Clock::now();
    const double now = seconds(s0);
    in.onPose(m.robot, io::LiveIngest::PoseKind::Odometry, m.odom, now);
    in.onCloud(m.robot, m.stamp, "", view, now);
    rec.lastSent = Clock::now();
    rec.sendSeconds += std::chrono::duration<double>(rec.lastSent - s0).count();
    sent += m.points;
  }
  done = true;
}

void BM_LiveIntoWindow(benchmark::State& st, double rate, bool moving, const char* filter, const char* backendName = "osmesa") {
  const auto& msgs = messages();
  std::size_t total = 0;
  for (const Message& m : msgs) total += m.points;
  const Session& team = bench::stereoLarge();
  double ingest = 0, feed = 0, late = 0, sendMs = 0, lag = 0, fps = 0, span = 0, runs = 0, worst = 0, rss = 0;
  for (auto _ : st) {
    auto backend = ui::makeBackend(backendName, 1280, 800);
    ui::ViewerOptions o;
    o.recentFile = "-";
    ui::Viewer v(*backend, o);
    io::LiveIngest in({0.05, 10.0, 2.0});
    for (const Robot& r : team.robots) in.addRobot(r.name, r.sensor);
    v.live().attach(std::make_unique<IngestSource>(in), "live:bench");
    if (filter) {
      v.live().tab.filterContinuously = true;
      v.live().tab.filterName = filter;
    }
    v.frame({}, 1.0 / 30);  // VTK is set up in the context (an interactive viewer's first frame)
    v.frame({}, 1.0 / 30);  // the live session is shown
    // Four more, as an idle window draws before its stream starts: the window's first
    // renders (its framebuffers, the cloud's and the context's shaders: 110 ms measured
    // in one of them) are the start-up's, not the intake's.
    for (int i = 0; i < 4; ++i) {
      v.frame({}, 1.0 / 30);
      backend->present();
    }
    v.simulateMotion(moving);
    backend->present();
    std::atomic<bool> sent{false};
    FeedRecord rec;
    const auto t0 = Clock::now();
    std::thread producer(produce, std::ref(in), rate, t0, std::ref(sent), std::ref(rec));
    const std::uint64_t frame0 = v.frameNumber();
    worst = 0;
    while (v.session()->pointCount() < total && Clock::now() - t0 < std::chrono::seconds(120)) {
      v.simulateMotion(moving);  // the view re-frames the growing cloud, which ends a simulated motion
      const auto f0 = Clock::now();
      v.frame({}, 1.0 / 30);
      backend->present();
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - f0).count();
      worst = std::max(worst, ms);
    }
    const auto t1 = Clock::now();
    producer.join();
    span = std::chrono::duration<double>(t1 - t0).count();
    feed = double(total) / std::chrono::duration<double>(rec.lastSent - t0).count();
    late = rec.worstLateMs;
    sendMs = rec.sendSeconds * 1e3;
    lag = std::chrono::duration<double, std::milli>(t1 - rec.lastSent).count();
    ingest = double(v.session()->pointCount()) / span;
    fps = double(v.frameNumber() - frame0) / span;
    runs = double(v.live().filterRuns());
    rss = double(bench::processMemory().rss);
  }
  st.counters["points"] = double(total);
  st.counters["ingest_points_per_s"] = ingest;
  st.counters["feed_points_per_s"] = feed;
  st.counters["feed_late_ms"] = late;
  st.counters["feed_send_ms"] = sendMs;
  st.counters["view_lag_ms"] = lag;
  st.counters["fps"] = fps;
  st.counters["span_s"] = span;
  st.counters["worst_frame_ms"] = worst;
  st.counters["rss_MB"] = rss / 1e6;  // the whole process's at the end: run one row alone to read it
  if (filter) st.counters["filter_runs"] = runs;
}

BENCHMARK_CAPTURE(BM_LiveIntoWindow, paced_motion, 1.5e6, true, nullptr)
    ->Name("ui/live/fed-LiveIngest-1.5M-pts-s/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_LiveIntoWindow, paced_rest, 1.5e6, false, nullptr)
    ->Name("ui/live/fed-LiveIngest-1.5M-pts-s/rest-full/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_LiveIntoWindow, paced_rest_egl, 1.5e6, false, nullptr, "egl")
    ->Name("ui/live/fed-LiveIngest-1.5M-pts-s/rest-full/egl/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_LiveIntoWindow, unpaced_motion, 0.0, true, nullptr)
    ->Name("ui/live/fed-LiveIngest-max-rate/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_LiveIntoWindow, paced_motion_position, 1.5e6, true, "position")
    ->Name("ui/live/fed-LiveIngest-1.5M-pts-s+filter-position/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_LiveIntoWindow, paced_motion_frequency, 1.5e6, true, "frequency")
    ->Name("ui/live/fed-LiveIngest-1.5M-pts-s+filter-frequency/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
#endif  // GHOSTLAB_WITH_ROS
