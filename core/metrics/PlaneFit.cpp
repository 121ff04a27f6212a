#include "core/metrics/PlaneFit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace ghostlab {

namespace {

bool planeThrough(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                  const Eigen::Vector3f& up, Plane& out) {
  Eigen::Vector3f nrm = (b - a).cross(c - a);
  const float len = nrm.norm();
  if (!(len > 1e-9f)) return false;
  nrm /= len;
  if (nrm.dot(up) < 0) nrm = -nrm;
  out.normal = nrm;
  out.offset = nrm.dot(a);
  return true;
}

std::size_t countWithin(const float* pts, std::size_t n, const Plane& p, float thr) {
  std::size_t c = 0;
  const float nx = p.normal.x(), ny = p.normal.y(), nz = p.normal.z(), d = p.offset;
  for (std::size_t i = 0; i < n; ++i) {
    const float e = nx * pts[3 * i] + ny * pts[3 * i + 1] + nz * pts[3 * i + 2] - d;
    c += std::abs(e) <= thr;
  }
  return c;
}

}  // namespace

PlaneFitResult fitPlane(const float* xyz, std::size_t n, const std::uint8_t* use, const PlaneFitParams& params) {
  if (params.iterations < 1) throw std::invalid_argument("plane fit: iterations must be >= 1");
  if (!(params.threshold > 0.0f)) throw std::invalid_argument("plane fit: threshold must be > 0");
  if (params.scoringSamples < 0) throw std::invalid_argument("plane fit: scoring_samples must be >= 0");
  PlaneFitResult res;
  // Candidates, compacted (xyz interleaved) so every pass below is a straight loop.
  std::vector<float> cand;
  if (use) {
    cand.reserve(3 * n / 2);
    for (std::size_t i = 0; i < n; ++i)
      if (use[i]) cand.insert(cand.end(), xyz + 3 * i, xyz + 3 * i + 3);
  }
  const float* pts = use ? cand.data() : xyz;
  const std::size_t m = use ? cand.size() / 3 : n;
  res.candidates = m;
  if (m < 3) return res;

  const std::size_t budget = params.scoringSamples == 0 ? m : std::min<std::size_t>(m, std::size_t(params.scoringSamples));
  const std::size_t stride = std::max<std::size_t>(1, m / budget);
  std::vector<float> score;
  score.reserve(3 * (m / stride + 1));
  for (std::size_t i = 0; i < m; i += stride) score.insert(score.end(), pts + 3 * i, pts + 3 * i + 3);
  const std::size_t ns = score.size() / 3;

  // Hypotheses drawn serially from the seed: the same seed gives the same planes.
  const float cosTilt = params.maxTiltDeg > 0 ? std::cos(params.maxTiltDeg * float(M_PI) / 180.0f) : -1.0f;
  std::mt19937_64 rng(params.seed);
  std::uniform_int_distribution<std::size_t> pick(0, m - 1);
  std::vector<Plane> hyp(std::size_t(params.iterations));
  std::vector<std::uint8_t> valid(hyp.size(), 0);
  for (std::size_t h = 0; h < hyp.size(); ++h) {
    const std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
    if (a == b || b == c || a == c) continue;
    auto P = [&](std::size_t i) { return Eigen::Vector3f(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]); };
    Plane pl;
    if (!planeThrough(P(a), P(b), P(c), params.up, pl)) continue;
    if (pl.normal.dot(params.up) < cosTilt) continue;
    hyp[h] = pl;
    valid[h] = 1;
  }
  std::vector<std::size_t> counts(hyp.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, hyp.size(), 8), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t h = r.begin(); h < r.end(); ++h)
      if (valid[h]) counts[h] = countWithin(score.data(), ns, hyp[h], params.threshold);
  });
  std::size_t best = hyp.size();
  for (std::size_t h = 0; h < hyp.size(); ++h)
    if (valid[h] && (best == hyp.size() || counts[h] > counts[best])) best = h;
  if (best == hyp.size()) return res;

  res.found = true;
  res.model = hyp[best];
  // Exact inlier count and least-squares refinement on all candidates.
  struct Acc {
    double n = 0;
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  };
  const Plane model = res.model;
  const float thr = params.threshold;
  const Acc acc = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, m, 1 << 15), Acc{},
      [&](const tbb::blocked_range<std::size_t>& r, Acc a) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const float* p = pts + 3 * i;
          if (std::abs(model.signedDistance(p)) > thr) continue;
          const Eigen::Vector3d v(p[0], p[1], p[2]);
          a.n += 1;
          a.s += v;
          a.ss += v * v.transpose();
        }
        return a;
      },
      [](Acc a, const Acc& b) {
        a.n += b.n;
        a.s += b.s;
        a.ss += b.ss;
        return a;
      });
  res.inliers = std::size_t(acc.n);
  res.refined = model;
  if (acc.n >= 3) {
    const Eigen::Vector3d mean = acc.s / acc.n;
    const Eigen::Matrix3d cov = acc.ss / acc.n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3d nrm = es.eigenvectors().col(0).normalized();
    if (nrm.dot(params.up.cast<double>()) < 0) nrm = -nrm;
    res.refined.normal = nrm.cast<float>();
    res.refined.offset = float(nrm.dot(mean));
  }
  return res;
}

}  // namespace ghostlab
