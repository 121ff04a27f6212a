#include "core/filters/OccupancyFilter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/filters/DenseGrid.h"
#include "core/mapping/VoxelRay.h"

namespace ghostlab {

namespace {

struct Ray {
  std::uint32_t cell;
  std::uint32_t point;
};

// Surface normal of an occupied cell from the occupied cells of its 3x3x3 neighbourhood
// (smallest principal axis); zero when fewer than 4 are occupied or the spread is not flat.
Eigen::Vector3f cellNormal(const DenseGrid& g, const std::vector<std::uint32_t>& hits, int x, int y, int z) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  Eigen::Matrix3f sq = Eigen::Matrix3f::Zero();
  int n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int X = x + dx, Y = y + dy, Z = z + dz;
        if (!g.contains(X, Y, Z) || hits[g.index(X, Y, Z)] == 0) continue;
        const Eigen::Vector3f v{float(dx), float(dy), float(dz)};
        sum += v;
        sq += v * v.transpose();
        ++n;
      }
  if (n < 4) return Eigen::Vector3f::Zero();
  const Eigen::Vector3f mean = sum / float(n);
  const Eigen::Matrix3f cov = sq / float(n) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es;
  es.computeDirect(cov);
  const Eigen::Vector3f ev = es.eigenvalues();  // ascending
  if (!(ev(0) < 0.5f * ev(1))) return Eigen::Vector3f::Zero();
  return es.eigenvectors().col(0).normalized();
}

}  // namespace

Mask OccupancyFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.hit >= 0.0f)) throw std::invalid_argument("occupancy: hit must be >= 0");
  if (!(params.miss <= 0.0f)) throw std::invalid_argument("occupancy: miss must be <= 0");
  if (!(params.clearance >= 0.0f)) throw std::invalid_argument("occupancy: clearance must be >= 0");
  const FusedCloud& cloud = session.cloud();
  const auto& frames = session.frames();
  const std::size_t n = cloud.size();
  Mask keep(n, 0);
  if (n == 0) return keep;
  Eigen::AlignedBox3f box = activeBounds(cloud, active);
  if (box.isEmpty()) return keep;
  for (const Frame& f : frames) box.extend(f.meta.sensorPose.translation().cast<float>());
  const DenseGrid grid = DenseGrid::covering(box, params.resolution, "occupancy");
  if (grid.cells() > std::size_t(UINT32_MAX)) throw std::invalid_argument("occupancy: grid too large");
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;

  // 1. Each frame's distinct end cells (one ray each); a hit per (frame, cell).
  std::vector<std::vector<Ray>> rays(frames.size());
  std::vector<std::uint32_t> hits(grid.cells(), 0), misses(grid.cells(), 0);
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    const Frame& fr = frames[f];
    std::vector<Ray>& r = rays[f];
    r.reserve(fr.count);
    for (std::size_t i = fr.offset; i < fr.offset + fr.count; ++i)
      if (!act || act[i]) r.push_back({std::uint32_t(grid.index(xyz + 3 * i)), std::uint32_t(i)});
    std::stable_sort(r.begin(), r.end(), [](const Ray& a, const Ray& b) { return a.cell < b.cell; });
    r.erase(std::unique(r.begin(), r.end(), [](const Ray& a, const Ray& b) { return a.cell == b.cell; }), r.end());
    for (const Ray& ray : r) std::atomic_ref<std::uint32_t>(hits[ray.cell]).fetch_add(1, std::memory_order_relaxed);
  });
  reportProgress(progress, 0.2);

  // 2. Surface normals of the occupied cells, packed as 3 signed bytes (+1 spare).
  std::vector<std::int8_t> normals(4 * grid.cells(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.cells(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c < r.end(); ++c) {
                        if (hits[c] == 0) continue;
                        const int x = int(c % std::size_t(grid.nx));
                        const int y = int((c / std::size_t(grid.nx)) % std::size_t(grid.ny));
                        const int z = int(c / (std::size_t(grid.nx) * std::size_t(grid.ny)));
                        const Eigen::Vector3f nrm = cellNormal(grid, hits, x, y, z);
                        for (int a = 0; a < 3; ++a) normals[4 * c + std::size_t(a)] = std::int8_t(std::lround(127.0f * nrm[a]));
                      }
                    });
  reportProgress(progress, 0.3);

  // 3. Carve: each ray lowers the occupied cells it passes through.
  const float maxStop = 10.0f * params.clearance;
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    const Eigen::Vector3f o = frames[f].meta.sensorPose.translation().cast<float>() - grid.origin;
    for (const Ray& ray : rays[f]) {
      const Eigen::Vector3f e = Eigen::Map<const Eigen::Vector3f>(xyz + 3 * std::size_t(ray.point)) - grid.origin;
      const Eigen::Vector3f d = e - o;
      const float len = d.norm();
      if (!(len > 0.0f)) continue;
      const std::int8_t* nb = normals.data() + 4 * std::size_t(ray.cell);
      const Eigen::Vector3f nrm(float(nb[0]) / 127.0f, float(nb[1]) / 127.0f, float(nb[2]) / 127.0f);
      float stop = params.clearance;
      if (nrm.squaredNorm() > 0.5f) {
        const float c = std::abs(nrm.dot(d)) / len;
        stop = c * maxStop > params.clearance ? params.clearance / c : maxStop;
      }
      traverseRay(o, e, grid.resolution,
                  [&](const VoxelKey& k) {
                    if (!grid.contains(k.x, k.y, k.z)) return;
                    const std::size_t c = grid.index(k.x, k.y, k.z);
                    if (hits[c] != 0)
                      std::atomic_ref<std::uint32_t>(misses[c]).fetch_add(1, std::memory_order_relaxed);
                  },
                  stop);
    }
  });
  reportProgress(progress, 0.9);

  // 4. Classify the points by their cell's log-odds.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const std::size_t c = grid.index(xyz + 3 * i);
      const float l = float(hits[c]) * params.hit + float(misses[c]) * params.miss;
      const std::uint8_t k = l >= params.threshold;
      keep[i] = act ? std::uint8_t(k & act[i]) : k;
    }
  });
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
