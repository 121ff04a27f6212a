#pragma once
// Seeded, repeatable RANSAC plane fitting. Every hypothesis (3 random points from the
// candidates, drawn from one seeded generator) is scored on a fixed, evenly strided subset
// of at most `scoringSamples` candidates, in parallel; the best hypothesis (most inliers,
// the earliest on ties) is then counted on all candidates and refined by least squares on
// its inliers. Same iteration budget and threshold as a textbook RANSAC, a fraction of its
// point tests: the subset's inlier ratio estimates the full one to within a fraction of a
// percent at 65 K samples, and only the winner needs the exact count.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "core/model/Labels.h"

namespace ghostlab {

/// normal . p - offset = 0, |normal| = 1. signedDistance > 0 on the side the normal points to.
struct Plane {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  float offset = 0.0f;
  float signedDistance(const float* p) const {
    return normal.x() * p[0] + normal.y() * p[1] + normal.z() * p[2] - offset;
  }
};

struct PlaneFitParams {
  int iterations = 1000;
  float threshold = 0.01f;        // inlier distance (m)
  std::uint64_t seed = 1;
  int scoringSamples = 65536;     // hypotheses scored on this many candidates; 0 = all
  float maxTiltDeg = 0.0f;        // > 0: only planes whose normal is within this of `up`
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();  // unit; normals are oriented towards it
};

struct PlaneFitResult {
  bool found = false;
  Plane model;            // the best 3-point hypothesis
  Plane refined;          // least squares on the model's inliers
  std::size_t inliers = 0;      // candidates within threshold of the model
  std::size_t candidates = 0;
};

/// Fits a plane to the points i with use[i] != 0 (all points when use is null). Normals
/// are oriented with normal . up >= 0 (upwards for a floor). Throws std::invalid_argument for
/// iterations < 1 or threshold <= 0.
PlaneFitResult fitPlane(const float* xyz, std::size_t n, const std::uint8_t* use, const PlaneFitParams& params);

}  // namespace ghostlab
