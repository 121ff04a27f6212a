#include "core/mapping/BeaconDetector.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/Session.h"

namespace ghostlab {

std::vector<Sighting> detectBeacons(const float* xyz, const float* intensity, std::size_t count, int observer,
                                    double stamp, const BeaconDetectionParams& p) {
  // Candidate returns: bright, at beacon height, far enough to be told from diffuse ones.
  std::vector<Eigen::Vector3d> cand;
  for (std::size_t i = 0; i < count; ++i) {
    if (intensity[i] < p.minIntensity) continue;
    const Eigen::Vector3d q(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    if (std::abs(q.z() - p.beaconHeight) > p.heightTolerance) continue;
    if (std::hypot(q.x(), q.y()) < p.minRange) continue;
    cand.push_back(q);
    // So many bright returns at beacon height are no beacons: intensities on another
    // scale (0-255, say) or a bright wall. Nothing is sighted rather than everything.
    if (cand.size() > p.maxReturns) return {};
  }
  // Single-linkage clusters in x-y (at most maxReturns returns: quadratic is fine).
  std::vector<int> cluster(cand.size(), -1);
  int clusters = 0;
  const double gap2 = p.clusterGap * p.clusterGap;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    if (cluster[i] >= 0) continue;
    cluster[i] = clusters;
    std::vector<std::size_t> stack{i};
    while (!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      for (std::size_t b = 0; b < cand.size(); ++b) {
        if (cluster[b] >= 0) continue;
        if ((cand[a] - cand[b]).head<2>().squaredNorm() <= gap2) {
          cluster[b] = clusters;
          stack.push_back(b);
        }
      }
    }
    ++clusters;
  }
  std::vector<Sighting> out;
  for (int c = 0; c < clusters; ++c) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < cand.size(); ++i)
      if (cluster[i] == c) {
        sum += cand[i];
        ++n;
      }
    if (n < p.minReturns) continue;
    const Eigen::Vector3d m = sum / double(n);
    Sighting s;
    s.observer = observer;
    s.stamp = stamp;
    s.bearing = std::atan2(m.y(), m.x());
    // Returns from the side of a cylinder facing the observer lie on average
    // (pi / 4) r nearer than its axis (mean depth of a half circle seen from afar).
    s.range = std::hypot(m.x(), m.y()) + M_PI / 4 * p.beaconRadius;
    s.height = m.z();
    s.returns = n;
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](const Sighting& a, const Sighting& b) { return a.bearing < b.bearing; });
  return out;
}

std::vector<Sighting> detectBeacons(const Session& session, std::size_t frame, const BeaconDetectionParams& p) {
  const Frame& f = session.frames().at(frame);
  const auto& stored = session.cloud().intensity;
  if (stored.empty()) return {};  // no intensity: no return is bright
  const Robot& robot = session.robotOfFrame(frame);
  const Eigen::Matrix3f R = robot.mount.linear().cast<float>();
  const Eigen::Vector3f t = robot.mount.translation().cast<float>();
  std::vector<float> body(f.localXyz.size());
  for (std::size_t i = 0; i < f.count; ++i) {
    const Eigen::Vector3f q = R * Eigen::Map<const Eigen::Vector3f>(f.localXyz.data() + 3 * i) + t;
    body[3 * i] = q.x();
    body[3 * i + 1] = q.y();
    body[3 * i + 2] = q.z();
  }
  auto out = detectBeacons(body.data(), stored.data() + f.offset, f.count, f.meta.robot, f.meta.stamp, p);
  for (Sighting& s : out) s.frame = frame;
  return out;
}

void associateTargets(std::vector<Sighting>& sightings, const Pose2& observerPose, const std::vector<Pose2>& positions,
                      double gate) {
  // Greedy by distance over all (sighting, robot) pairs, nearest first.
  struct Pair {
    double d;
    std::size_t s;
    int r;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < sightings.size(); ++i) {
    Sighting& s = sightings[i];
    s.target = -1;
    const double a = observerPose.theta + s.bearing;
    const double bx = observerPose.x + s.range * std::cos(a), by = observerPose.y + s.range * std::sin(a);
    for (std::size_t r = 0; r < positions.size(); ++r) {
      if (int(r) == s.observer) continue;
      const double d = std::hypot(positions[r].x - bx, positions[r].y - by);
      if (d <= gate) pairs.push_back({d, i, int(r)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<bool> robotTaken(positions.size(), false);
  for (const Pair& p : pairs) {
    if (sightings[p.s].target >= 0 || robotTaken[std::size_t(p.r)]) continue;
    sightings[p.s].target = p.r;
    robotTaken[std::size_t(p.r)] = true;
  }
}

}  // namespace ghostlab
