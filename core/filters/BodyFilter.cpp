#include "core/filters/BodyFilter.h"
#include "core/SimdClones.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/filters/RobotFrameLoop.h"
#include "core/mapping/BeaconDetector.h"

namespace ghostlab {

namespace {

struct Mate {
  float x, y, c, s;      // position and heading (cos, sin)
  float hx, hy, z0, z1;  // body half sizes (inflated) and height range
  float mhx, mhy, mz1;   // mast half sizes (inflated) and top (it starts at z1)
};


// keep[j] = 0 for the points of one block inside any mate's body or mast box: the block is
// de-interleaved so the per-mate loop vectorises; built for AVX2 as well as the baseline.
GHOSTLAB_AVX2_CLONES
void keepOutsideBodies(const float* xyz, std::size_t n, const Mate* mates, std::size_t nm, std::uint8_t* keep) {
  alignas(64) float px[kFrameBlock], py[kFrameBlock], pz[kFrameBlock];
  alignas(64) std::uint8_t out[kFrameBlock];
  splitBlock(xyz, n, px, py, pz, out);
  for (std::size_t k = 0; k < nm; ++k) {
    const Mate m = mates[k];
    for (std::size_t j = 0; j < n; ++j) {
      const float dx = px[j] - m.x, dy = py[j] - m.y;
      const float lx = std::abs(m.c * dx + m.s * dy), ly = std::abs(-m.s * dx + m.c * dy);
      const float z = pz[j];
      const bool low = (z >= m.z0) & (z <= m.z1), high = (z >= m.z0) & (z <= m.mz1);
      const bool inBody = (lx <= m.hx) & (ly <= m.hy) & low;
      const bool inMast = (lx <= m.mhx) & (ly <= m.mhy) & high;
      out[j] &= std::uint8_t(!(inBody | inMast));
    }
  }
  for (std::size_t j = 0; j < n; ++j) keep[j] = out[j];
}

constexpr float kSightingNoise = 0.02f;  // m: a sighted beacon's axis against the body's points

/// The frame's beacon sightings, each named for the mate nearest the sighted beacon within
/// that mate's inflated reach (k standard deviations of its position, at least 0.3 m).
std::vector<Sighting> sightingsOfMates(const Session& session, std::size_t f, const FrameTeam& team, float k) {
  std::vector<Sighting> found = detectBeacons(session, f);
  if (found.empty()) return found;
  const Pose2& observer = session.frames()[f].meta.estimate;
  std::vector<Pose2> positions(session.robots.size(), Pose2{1e9, 1e9, 0});  // robots not in `team` match nothing
  double reach = 0.3;
  for (const TeamMatePose& m : team.mates) {
    positions[std::size_t(m.robot)] = m.pose;
    const Eigen::Matrix2d cxy = m.covariance.topLeftCorner<2, 2>();
    const double lmax =
        std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cxy, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
    reach = std::max(reach, k * std::sqrt(lmax));
  }
  associateTargets(found, observer, positions, reach);
  return found;
}

}  // namespace

Mask BodyFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.k >= 0.0f)) throw std::invalid_argument("body: k must be >= 0");
  if (!(params.margin >= 0.0f)) throw std::invalid_argument("body: margin must be >= 0");
  if (!(params.floorGap >= 0.0f)) throw std::invalid_argument("body: floor_gap must be >= 0");
  const bool beacons = params.beacons != 0;
  Mask keep = runPerFrameBlocks(session, active, [&](std::size_t f, const FrameTeam& team) {
    std::vector<Mate> mates;
    std::vector<Sighting> sightings;
    const Pose2& observer = session.frames()[f].meta.estimate;
    if (beacons && !team.mates.empty()) sightings = sightingsOfMates(session, f, team, params.k);
    for (const TeamMatePose& m : team.mates) {
      const RobotBody& b = session.robots[std::size_t(m.robot)].body;
      const Eigen::Matrix2d cxy = m.covariance.topLeftCorner<2, 2>();
      const double lmax = std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cxy,
                                        Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
      const double sth = std::sqrt(std::max(0.0, m.covariance(2, 2)));
      const float e = float(params.k * (std::sqrt(lmax) + sth * b.reachRadius())) + params.margin;
      Mate mt;
      mt.c = float(std::cos(m.pose.theta));
      mt.s = float(std::sin(m.pose.theta));
      const Pose2 centre = m.pose.compose({b.centre.x(), b.centre.y(), 0.0});  // an estimated body's box off the pose
      mt.x = float(centre.x);
      mt.y = float(centre.y);
      mt.hx = 0.5f * b.size.x() + e;
      mt.hy = 0.5f * b.size.y() + e;
      mt.z0 = std::max(b.wheelClearance, params.floorGap);
      mt.z1 = b.topOfBody() + params.margin;
      const float mastHalf = std::max(0.5f * b.mastSize.x(), b.beaconRadius);
      const float mastHalfY = std::max(0.5f * b.mastSize.y(), b.beaconRadius);
      mt.mhx = mastHalf + e;
      mt.mhy = mastHalfY + e;
      mt.mz1 = b.topOfMast() + b.beaconHeight + params.margin;
      for (const Sighting& x : sightings) {
        if (x.target != m.robot) continue;
        // The beacon's axis is the body centre; only the heading is still the estimate's.
        const float tight = float(params.k * sth * b.footprintRadius()) + params.margin + kSightingNoise;
        mt.x = float(observer.x + x.range * std::cos(observer.theta + x.bearing));
        mt.y = float(observer.y + x.range * std::sin(observer.theta + x.bearing));
        mt.hx = 0.5f * b.size.x() + tight;
        mt.hy = 0.5f * b.size.y() + tight;
        mt.mhx = mastHalf + tight;
        mt.mhy = mastHalfY + tight;
      }
      mates.push_back(mt);
    }
    return mates;
  }, keepOutsideBodies);
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
