#include "core/analysis/BodyFromSightings.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace ghostlab {

namespace {

std::int64_t voxelKey(float x, float y, float z, float r) {
  // (Clamped first: a coordinate of 1e30 from a damaged log would not fit an int64, which
  // is undefined behaviour; found by fuzzing, tests/fuzz/regressions/mcap.)
  const auto c = [r](float v) {
    float q = std::floor(v / r);
    if (!(q > -1e15f)) q = -1e15f;  // (NaN too)
    if (!(q < 1e15f)) q = 1e15f;
    return std::int64_t(q) & 0x1FFFFF;
  };
  return (c(x) << 42) | (c(y) << 21) | c(z);
}

float quantile(std::vector<float> v, float q) {
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * float(v.size() - 1) + 0.5f));
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

}  // namespace

std::optional<BodySightings> bodyFromSightings(const Session& s, int robot, const BodyFromSightingsParams& p) {
  const std::size_t nr = s.robots.size();
  if (robot < 0 || std::size_t(robot) >= nr || nr < 2) return std::nullopt;
  const float r2 = p.searchRadius * p.searchRadius;
  const float* xyz = s.cloud().xyz.data();

  // Each frame's robot positions (nullopt where a robot has no pose then).
  const auto& frames = s.frames();
  std::vector<std::vector<std::optional<Pose2>>> at(frames.size(), std::vector<std::optional<Pose2>>(nr));
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t k = 0; k < nr; ++k) {
      Pose2 pose;
      if (s.estimatedPoseAt(int(k), frames[f].meta.stamp, pose)) at[f][k] = pose;
    }
  auto nearRobot = [&](std::size_t f, std::size_t k, const float* q) {
    if (!at[f][k]) return false;
    const double dx = q[0] - at[f][k]->x, dy = q[1] - at[f][k]->y;
    return dx * dx + dy * dy < double(r2);
  };

  // Static evidence: voxels holding a point that no robot was near when it was returned.
  std::unordered_set<std::int64_t> still;
  for (std::size_t f = 0; f < frames.size(); ++f)
    for (std::size_t i = frames[f].offset; i < frames[f].offset + frames[f].count; ++i) {
      const float* q = xyz + 3 * i;
      bool near = false;
      for (std::size_t k = 0; k < nr && !near; ++k) near = k != std::size_t(frames[f].meta.robot) && nearRobot(f, k, q);
      if (!near) still.insert(voxelKey(q[0], q[1], q[2], p.voxel));
    }

  // Sightings of `robot`, in its pose frame (signed: an estimated robot's pose is its
  // sensor's, which sits off the body centre), each with the frame that returned it.
  struct Seen {
    float x, y, z;
    std::size_t frame;
  };
  std::vector<Seen> seen;
  std::size_t seenFrames = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].meta.robot == robot || !at[f][std::size_t(robot)]) continue;
    const Pose2& rp = *at[f][std::size_t(robot)];
    const double c = std::cos(rp.theta), sn = std::sin(rp.theta);
    bool any = false;
    for (std::size_t i = frames[f].offset; i < frames[f].offset + frames[f].count; ++i) {
      const float* q = xyz + 3 * i;
      if (q[2] < p.floorGap || q[2] > p.maxHeight || !nearRobot(f, std::size_t(robot), q)) continue;
      if (still.count(voxelKey(q[0], q[1], q[2], p.voxel))) continue;
      const double dx = q[0] - rp.x, dy = q[1] - rp.y;
      if (p.nearestOnly) {
        bool nearer = false;
        for (std::size_t k = 0; k < nr && !nearer; ++k) {
          if (k == std::size_t(robot) || k == std::size_t(frames[f].meta.robot) || !at[f][k]) continue;
          const double ex = q[0] - at[f][k]->x, ey = q[1] - at[f][k]->y;
          nearer = ex * ex + ey * ey < dx * dx + dy * dy;
        }
        if (nearer) continue;
      }
      seen.push_back({float(c * dx + sn * dy), float(-sn * dx + c * dy), q[2], f});
      any = true;
    }
    seenFrames += any;
  }
  if (seen.size() < p.minSightings || seenFrames < p.minFrames) return std::nullopt;

  // The body moves with the robot; whatever else lies near it (a wall the static evidence
  // missed, a team-mate driving by) moves in the robot's frame from one frame to the next.
  // So a column of the robot's frame is body when many frames returned a point in it.
  // Columns, not voxels: a tilted scan plane crosses the body at another height each time.
  // (Counting the distinct places the robot was seen from, in place of frames, was measured
  // too: better on the mirror teams, worse on the tilted lasers, worst seed 96.2 against 98.4.)
  auto columnKey = [&](const Seen& x) { return voxelKey(x.x, x.y, 0.0f, p.cell); };
  std::unordered_map<std::int64_t, std::pair<std::size_t, std::size_t>> columns;  // frames, last frame
  for (const Seen& x : seen) {
    auto& e = columns[columnKey(x)];
    if (e.first == 0 || e.second != x.frame) {
      ++e.first;
      e.second = x.frame;
    }
  }
  const std::size_t least =
      std::max<std::size_t>(2, std::size_t(std::ceil(double(p.minFrameShare) * double(seenFrames))));
  std::vector<float> bx, ay, bz;
  for (const Seen& x : seen) {
    if (columns[columnKey(x)].first < least) continue;
    bx.push_back(x.x);
    ay.push_back(std::abs(x.y));
    bz.push_back(x.z);
  }
  if (bx.size() < p.minSightings) return std::nullopt;

  BodySightings out;
  out.sightings = bx.size();
  out.frames = seenFrames;
  RobotBody& b = out.body;
  // Forward and back as seen; left and right alike (a sensor on the robot's centre line).
  const float back = quantile(bx, p.trim), front = quantile(bx, 1 - p.trim);
  const float half = quantile(ay, 1 - p.trim);
  b.size = Eigen::Vector3f(front - back, 2 * half, quantile(bz, 1 - p.trim));
  b.centre = Eigen::Vector2f(0.5f * (front + back), 0.0f);
  b.wheelClearance = 0;
  b.mastSize = Eigen::Vector3f::Zero();  // one box: what was seen of the robot, mast and all
  b.beaconRadius = b.beaconHeight = 0;
  return out;
}

std::size_t estimateDefaultBodies(Session& session, const BodyFromSightingsParams& params) {
  std::size_t changed = 0;
  for (Robot& r : session.robots) {
    if (r.bodySource != "default") continue;
    const auto est = bodyFromSightings(session, r.id, params);
    if (!est) continue;
    r.body = est->body;
    r.bodySource = "estimated from " + std::to_string(est->sightings) + " sightings";
    ++changed;
  }
  return changed;
}

}  // namespace ghostlab
