#include "core/sim/TeamSimulator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/sim/DepthCamera.h"
#include "core/sim/DriftingOdometry.h"
#include "core/sim/LaserScanner.h"
#include "core/sim/MirrorScanner.h"
#include "core/sim/RayScene.h"
#include "core/sim/RoomGeometry.h"
#include "core/sim/SeedStreams.h"
#include "core/sim/StereoCamera.h"
#include "core/sim/TrackPath.h"

namespace ghostlab::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kOdometryStep = 0.02;  // m of track per odometry integration step

/// When every robot takes its frames and where along its track it is then.
struct Schedule {
  std::vector<double> stamps;              // per capture instant
  std::vector<std::vector<double>> arc;    // [instant][robot] arc length along the track
};

Schedule makeSchedule(const ScenarioSpec& spec, const std::vector<TrackPath>& paths) {
  const std::size_t n = spec.robots.size();
  const TrackSpec& tr = spec.track;
  Schedule sc;
  std::vector<double> start(n, 0.0), driven(n, 0.0);
  for (std::size_t r = 0; r < n; ++r) {
    const TrackPath& p = paths[r];
    if (p.closed()) {
      const double defaultPhase =
          tr.kind == TrackKind::Figure8 ? double(r) / double(2 * n) : double(r) / double(n);
      start[r] = spec.robots[r].phase.value_or(defaultPhase) * p.length();
      driven[r] = tr.laps * p.length();
    } else {
      driven[r] = p.length();
    }
  }
  const std::size_t cap = spec.maxFramesPerRobot > 0 ? std::size_t(spec.maxFramesPerRobot) : SIZE_MAX;
  if (!tr.stopAndScan) {
    double duration = 0;
    std::size_t scheduled = 0;  // instants an explicit schedule asks for
    for (std::size_t r = 0; r < n; ++r) {
      const std::vector<double>& sch = spec.robots[r].schedule;
      if (!sch.empty() && !paths[r].closed()) scheduled = std::max(scheduled, sch.size());
      else duration = std::max(duration, driven[r] / (tr.speed * spec.robots[r].speedScale));
    }
    const std::size_t k = std::min(cap, std::max(scheduled, std::size_t(std::floor(duration * spec.frameRate + 1e-9)) + 1));
    for (std::size_t i = 0; i < k; ++i) {
      const double t = double(i) / spec.frameRate;
      sc.stamps.push_back(t);
      std::vector<double> a(n);
      for (std::size_t r = 0; r < n; ++r) {
        const std::vector<double>& sch = spec.robots[r].schedule;
        a[r] = !sch.empty() && !paths[r].closed()
                   ? std::clamp(sch[std::min(i, sch.size() - 1)], 0.0, driven[r])
                   : start[r] + std::min(tr.speed * spec.robots[r].speedScale * t, driven[r]);
      }
      sc.arc.push_back(std::move(a));
    }
    return sc;
  }
  // Stop-and-scan: on closed tracks `scans` evenly spaced stops along the driven length; on
  // waypoint tracks one stop at every waypoint. All robots stop together; the next leg
  // starts when the slowest has arrived and every scan is done.
  std::size_t k = 0;
  if (tr.kind == TrackKind::Waypoints) {
    for (const TrackPath& p : paths) k = std::max(k, p.vertexCount());
  } else {
    k = std::size_t(tr.scans);
  }
  k = std::min(k, cap);
  double t = 0;
  for (std::size_t i = 0; i < k; ++i) {
    std::vector<double> a(n);
    for (std::size_t r = 0; r < n; ++r) {
      const TrackPath& p = paths[r];
      a[r] = p.closed() ? start[r] + driven[r] * double(i) / double(tr.scans)
                        : p.vertexArc(std::min(i, p.vertexCount() - 1));
    }
    if (i > 0) {
      double leg = 0;
      for (std::size_t r = 0; r < n; ++r) leg = std::max(leg, a[r] - sc.arc.back()[r]);
      t += tr.scanSeconds + leg / tr.speed;
    }
    sc.stamps.push_back(t);
    sc.arc.push_back(std::move(a));
  }
  return sc;
}

std::vector<TrackPath> makePaths(const ScenarioSpec& spec) {
  std::vector<TrackPath> paths;
  for (const RobotSpec& r : spec.robots) {
    switch (spec.track.kind) {
      case TrackKind::Oval: paths.push_back(TrackPath::oval(spec.track.centre, spec.track.radii)); break;
      case TrackKind::Figure8: paths.push_back(TrackPath::figure8(spec.track.centre, spec.track.radii)); break;
      case TrackKind::Waypoints: paths.push_back(TrackPath::polyline(r.waypoints)); break;
    }
  }
  return paths;
}

}  // namespace

Robot makeRobot(const RobotSpec& spec, int id) {
  Robot r;
  r.id = id;
  r.name = spec.name.empty() ? "robot" + std::to_string(id) : spec.name;
  r.sensor = spec.sensor.kind;
  r.body = spec.body;
  r.displayColour = spec.displayColour;
  r.mount = Eigen::Translation3d(spec.sensor.position) *
            Eigen::AngleAxisd(spec.sensor.yawDeg * kDeg, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(-spec.sensor.pitchDeg * kDeg, Eigen::Vector3d::UnitY());
  return r;
}

Session simulate(const ScenarioSpec& spec, std::uint64_t seed, Progress* progress) {
  validate(spec);
  const std::size_t n = spec.robots.size();
  Session session;
  session.name = spec.name;
  session.importNotes = spec.notes;
  for (std::size_t r = 0; r < n; ++r) session.robots.push_back(makeRobot(spec.robots[r], int(r)));
  session.room = toRoom(spec.room);

  const std::vector<TrackPath> paths = makePaths(spec);
  const Schedule sc = makeSchedule(spec, paths);
  const std::size_t instants = sc.stamps.size();

  // True poses, odometry and pose fixes: sequential per robot (cheap), each robot on its
  // own random stream.
  std::vector<std::vector<Pose2>> truth(instants, std::vector<Pose2>(n));
  std::vector<std::vector<Pose2>> odom(instants, std::vector<Pose2>(n));
  std::vector<std::vector<std::optional<PoseMeasurement>>> fix(
      instants, std::vector<std::optional<PoseMeasurement>>(n));
  for (std::size_t r = 0; r < n; ++r) {
    const TrackPath& path = paths[r];
    for (std::size_t k = 0; k < instants; ++k) truth[k][r] = path.poseAt(sc.arc[k][r]);
    DriftingOdometry od(spec.odometry, truth[0][r], makeRng(seed, Stream::Odometry, r));
    odom[0][r] = od.pose();
    for (std::size_t k = 1; k < instants; ++k) {
      const double a0 = sc.arc[k - 1][r], a1 = sc.arc[k][r];
      const int steps = std::max(1, int(std::ceil((a1 - a0) / kOdometryStep)));
      Pose2 prev = truth[k - 1][r];
      for (int j = 1; j <= steps; ++j) {
        const Pose2 next = j == steps ? truth[k][r] : path.poseAt(a0 + (a1 - a0) * j / steps);
        od.move(prev, next);
        prev = next;
      }
      odom[k][r] = od.pose();
    }
    const MeasurementSpec& ms = spec.measurement;
    if (ms.rateHz > 0) {
      std::mt19937_64 rng = makeRng(seed, Stream::Measurement, r);
      std::normal_distribution<double> g(0.0, 1.0);
      const double sth = ms.sigmaThetaDeg * kDeg;
      for (std::size_t k = 0; k < instants; ++k) {
        // A fix is due at every multiple of 1/rate; the first frame at or after it gets it.
        const bool due = k == 0 || std::floor(sc.stamps[k] * ms.rateHz + 1e-9) >
                                       std::floor(sc.stamps[k - 1] * ms.rateHz + 1e-9);
        if (!due) continue;
        PoseMeasurement m;
        m.pose = {truth[k][r].x + ms.sigmaXY * g(rng), truth[k][r].y + ms.sigmaXY * g(rng),
                  Pose2::wrapAngle(truth[k][r].theta + sth * g(rng))};
        m.covariance = Eigen::Vector3d(ms.sigmaXY * ms.sigmaXY, ms.sigmaXY * ms.sigmaXY, sth * sth).asDiagonal();
        fix[k][r] = m;
      }
    }
  }

  // Points: every frame independently (in parallel), its noise from (seed, frame index).
  const RayScene scene(spec.room, spec.robots);
  const std::size_t frames = instants * n;
  std::vector<FrameData> data(frames);
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frames), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<RobotPlacement> placed(n);
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      const std::size_t k = f / n, r = f % n;
      for (std::size_t q = 0; q < n; ++q) placed[q] = RobotPlacement::of(truth[k][q]);
      FrameData& fd = data[f];
      fd.meta.robot = int(r);
      fd.meta.stamp = sc.stamps[k];
      fd.meta.odometry = odom[k][r];
      fd.meta.truth = truth[k][r];
      fd.meta.measurement = fix[k][r];
      const ScanContext ctx{scene, placed.data(), int(r),
                            truth[k][r].toIsometry() * session.robots[r].mount, sc.stamps[k]};
      std::mt19937_64 rng = makeRng(seed, Stream::Frame, f);
      const SensorSpec& ss = spec.robots[r].sensor;
      switch (ss.kind) {
        case SensorKind::DownLaser:
        case SensorKind::UpLaser:
        case SensorKind::Laser2D: scanLaser(ss.laser, ctx, rng, fd); break;
        case SensorKind::Stereo: scanStereo(ss.stereo, ctx, rng, fd); break;
        case SensorKind::MirrorLaser: scanMirror(ss.mirror, ctx, rng, fd); break;
        case SensorKind::DepthCamera: scanDepth(ss.depth, ctx, rng, fd); break;
        case SensorKind::Unknown:
        case SensorKind::Lidar3D: break;
      }
      const std::size_t d = done.fetch_add(1, std::memory_order_relaxed) + 1;
      if (progress) progress->step(0.9 * double(d) / double(frames));
    }
  });

  std::size_t points = 0;
  for (const FrameData& fd : data) points += fd.points.size();
  session.reserve(frames, points);
  for (std::size_t f = 0; f < frames; ++f) {
    session.append(std::move(data[f]), PoseSource::Filter);
    data[f] = FrameData{};  // release the frame's buffers as soon as they are fused
    if (progress && (f % 64 == 0 || f + 1 == frames)) progress->step(0.9 + 0.1 * double(f + 1) / double(frames));
  }
  return session;
}

}  // namespace ghostlab::sim
