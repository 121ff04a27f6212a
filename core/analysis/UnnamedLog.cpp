#include "core/analysis/UnnamedLog.h"

#include <algorithm>
#include <string>

#include "core/analysis/BodyFromSightings.h"

namespace ghostlab {

std::vector<Robot> unnamedRobots(int count) {
  std::vector<Robot> out;
  for (int i = 0; i < std::max(1, count); ++i) {
    Robot r;
    r.id = i;
    r.name = "robot" + std::to_string(i);
    r.sensor = SensorKind::Unknown;
    r.displayColour = teamColour(i);
    r.bodySource = "default";
    r.hasBody = count > 1;
    out.push_back(r);
  }
  return out;
}

std::vector<int> robotOfFrames(const Session& session) {
  std::vector<int> out;
  out.reserve(session.frames().size());
  for (const Frame& f : session.frames()) out.push_back(f.meta.robot);
  return out;
}

Session asUnnamedLog(const Session& s, ScanTracks* tracksOut) {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(s.frames().size());
  for (const Frame& f : s.frames()) poses.push_back(f.meta.sensorPose);
  const ScanTracks tracks = inferScanTracks(poses);
  Session out;
  out.name = s.name;
  out.robots = unnamedRobots(tracks.robots);
  out.reserve(s.frames().size(), s.pointCount());
  for (std::size_t i = 0; i < s.frames().size(); ++i) {
    const Frame& f = s.frames()[i];
    FrameData d;
    d.meta.robot = tracks.robotOfScan[i];
    d.meta.stamp = double(i);  // the layout has no stamps: one scan per second, as KthReader
    d.meta.sensorPose = f.meta.sensorPose;
    d.meta.estimate = Pose2::fromIsometry(f.meta.sensorPose);
    d.meta.odometry = d.meta.estimate;
    d.meta.covariance.setZero();
    d.points.xyz = f.localXyz;
    const FusedCloud& c = s.cloud();
    if (!c.intensity.empty()) d.points.intensity.assign(c.intensity.begin() + std::ptrdiff_t(f.offset),
                                                       c.intensity.begin() + std::ptrdiff_t(f.offset + f.count));
    if (s.hasTruth()) {
      d.truth.reserve(f.count);
      for (std::size_t k = f.offset; k < f.offset + f.count; ++k)
        d.truth.push_back(label::isGhost(s.truth().codes[k]) ? label::ghostOf(0) : label::kStatic);
    }
    out.append(std::move(d), PoseSource::AsGiven);
  }
  if (out.robots.size() > 1) {
    BodyFromSightingsParams bp;
    bp.nearestOnly = true;  // as KthReader: a team parked close must not lend bodies
    estimateDefaultBodies(out, bp);
  }
  if (tracksOut) *tracksOut = tracks;
  return out;
}

}  // namespace ghostlab
