#include "core/filters/OccupancyFilter.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "core/filters/DenseGrid.h"
#include "core/filters/EmptySpace.h"
#include "core/filters/GridRay.h"
#include "core/filters/OccupancyCalibration.h"
#include "core/filters/OccupiedCells.h"

namespace ghostlab {

namespace {

constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();

// The occupied cells of an occupied cell's 3x3x3 neighbourhood as 27 bits, bit
// (dx + 1) + 3 (dy + 1) + 9 (dz + 1); cells outside the grid are empty. `offsets` are the 27
// neighbours' flat-index offsets, for cells off the grid's faces (no bounds tests).
std::uint32_t neighbourhood(const DenseGrid& g, const OccupiedCells& occ, const std::int64_t (&offsets)[27],
                            std::uint32_t cell) {
  const int x = int(cell % std::uint32_t(g.nx));
  const int y = int((cell / std::uint32_t(g.nx)) % std::uint32_t(g.ny));
  const int z = int(cell / (std::uint32_t(g.nx) * std::uint32_t(g.ny)));
  std::uint32_t bits = 0;
  if (x > 0 && y > 0 && z > 0 && x + 1 < g.nx && y + 1 < g.ny && z + 1 < g.nz) {
    for (int b = 0; b < 27; ++b) bits |= std::uint32_t(occ.test(std::size_t(std::int64_t(cell) + offsets[b]))) << b;
    return bits;
  }
  for (int dz = -1, b = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++b) {
        const int X = x + dx, Y = y + dy, Z = z + dz;
        if (g.contains(X, Y, Z) && occ.test(g.index(X, Y, Z))) bits |= std::uint32_t(1) << b;
      }
  return bits;
}

// Surface normal of an occupied cell from the occupied cells of its 3x3x3 neighbourhood
// (smallest principal axis); zero when fewer than 4 are occupied or the spread is not flat.
// A function of the 27 bits alone, so cells of one pattern (a flat wall's) share it.
Eigen::Vector3f normalOf(std::uint32_t bits) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  Eigen::Matrix3f sq = Eigen::Matrix3f::Zero();
  int n = 0;
  for (int dz = -1, b = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++b) {
        if (!((bits >> b) & 1u)) continue;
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

// One thread's evidence about one occupied cell, in 16 bytes: a ray's look at a cell is one
// cache line, not one per array.
struct CellEvidence {
  std::uint32_t stamp = 0;   // 1 + the last frame that hit or saw through the cell
  std::uint32_t misses = 0;  // frames that saw through it
  std::uint64_t hits = 0;    // frames that hit it; hitsPerRobot: the robots (id % 64) that did, as bits
};

// One thread's evidence, per occupied cell id.
struct Evidence {
  explicit Evidence(std::size_t cells) : cell(cells) {}
  std::vector<CellEvidence> cell;
  std::vector<std::uint32_t> rays;  // scratch: the current frame's first point per end cell
};

// Pose error (m) of a frame's points at range r: sigma_xy + r * sigma_theta.
struct PoseSpread {
  float xy = 0, theta = 0;
  explicit PoseSpread(const Eigen::Matrix3d& cov) {
    const Eigen::Matrix2d cxy = cov.topLeftCorner<2, 2>();
    const double l = cxy.allFinite() ? Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cxy, Eigen::EigenvaluesOnly)
                                           .eigenvalues()
                                           .maxCoeff()
                                     : 0.0;
    xy = float(std::sqrt(std::max(0.0, l)));
    theta = std::isfinite(cov(2, 2)) ? float(std::sqrt(std::max(0.0, cov(2, 2)))) : 0.0f;
  }
};

}  // namespace

std::string OccupancyFilter::choices(const Session& session) const {
  return params.autoCalibrate ? calibrateOccupancy(session, params).describe() : "";
}

Mask OccupancyFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (params.autoCalibrate) {
    OccupancyFilter calibrated(calibrateOccupancy(session, params).params);
    return calibrated.runOn(session, active, progress);
  }
  if (!(params.hit >= 0.0f)) throw std::invalid_argument("occupancy: hit must be >= 0");
  if (!(params.miss <= 0.0f)) throw std::invalid_argument("occupancy: miss must be <= 0");
  if (!(params.clearance >= 0.0f)) throw std::invalid_argument("occupancy: clearance must be >= 0");
  if (!(params.poseSigmas >= 0.0f)) throw std::invalid_argument("occupancy: pose_sigmas must be >= 0");
  if (!(params.maxStop >= 0.0f)) throw std::invalid_argument("occupancy: max_stop must be >= 0");
  if (params.minFrames < 1) throw std::invalid_argument("occupancy: min_frames must be >= 1");
  const FusedCloud& cloud = session.cloud();
  const auto& frames = session.frames();
  const std::size_t n = cloud.size();
  Mask keep(n, 0);
  if (n == 0) return keep;
  Eigen::AlignedBox3f box = activeBounds(cloud, active);
  if (box.isEmpty()) return keep;
  for (const Frame& f : frames) box.extend(f.meta.sensorPose.translation().cast<float>());
  const DenseGrid grid = DenseGrid::covering(box, params.resolution, "occupancy");
  if (grid.cells() >= std::size_t(kNoCell)) throw std::invalid_argument("occupancy: grid too large");
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;

  // 1. Every active point's cell (computed once) and the occupied cells.
  // key[i]: point i's cell, then (after step 1) its occupied cell's compact id.
  const auto key = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  OccupiedCells occ(grid.cells());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      if (act && !act[i]) {
        key[i] = kNoCell;
        continue;
      }
      const std::uint32_t c = std::uint32_t(grid.index(xyz + 3 * i));
      key[i] = c;
      occ.markAtomic(c);
    }
  });
  occ.finish();
  const std::size_t cells = occ.count();
  const std::vector<std::uint32_t> cellList = occ.list();
  // Compact id of every occupied cell by flat index (a load, not a rank, in the ray walks).
  const auto idOf = std::make_unique_for_overwrite<std::uint32_t[]>(grid.cells());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k) idOf[cellList[k]] = std::uint32_t(k);
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      if (key[i] != kNoCell) key[i] = idOf[key[i]];
  });
  reportProgress(progress, 0.15);

  // 2. Surface normals of the occupied cells (one eigen solve per distinct neighbourhood).
  std::vector<Eigen::Vector3f> normal(cells);
  std::int64_t offsets[27];
  for (int dz = -1, b = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++b) offsets[b] = dx + std::int64_t(grid.nx) * (dy + std::int64_t(grid.ny) * dz);
  tbb::enumerable_thread_specific<std::unordered_map<std::uint32_t, Eigen::Vector3f>> normalOfPattern;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 2048), [&](const tbb::blocked_range<std::size_t>& r) {
    auto& known = normalOfPattern.local();
    for (std::size_t k = r.begin(); k < r.end(); ++k) {
      const std::uint32_t bits = neighbourhood(grid, occ, offsets, cellList[k]);
      auto it = known.find(bits);
      if (it == known.end()) it = known.emplace(bits, normalOf(bits)).first;
      normal[k] = it->second;
    }
  });
  const EmptySpace empty(grid, occ);
  const std::uint32_t* ids = idOf.get();
  reportProgress(progress, 0.25);

  // 3. Per frame: its distinct end cells (a hit each), then one ray per end cell, counting
  //    each occupied cell it passes through once per frame (and never one the frame hit).
  const bool perRobot = params.hitsPerRobot != 0;
  tbb::enumerable_thread_specific<Evidence> local([&] { return Evidence(cells); });
  const float maxStop = params.maxStop;
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    Evidence& ev = local.local();
    const Frame& fr = frames[f];
    const std::uint32_t mark = std::uint32_t(f + 1);
    CellEvidence* cell = ev.cell.data();
    const std::uint64_t hit = perRobot ? std::uint64_t(1) << (unsigned(fr.meta.robot) % 64u) : 1;
    ev.rays.clear();
    for (std::size_t i = fr.offset; i < fr.offset + fr.count; ++i) {
      if (key[i] == kNoCell) continue;
      CellEvidence& c = cell[key[i]];
      if (c.stamp == mark) continue;
      c.stamp = mark;
      if (perRobot) c.hits |= hit;
      else c.hits += hit;
      ev.rays.push_back(std::uint32_t(i));
    }
    const Eigen::Vector3f o = fr.meta.sensorPose.translation().cast<float>();
    PoseSpread spread(fr.meta.covariance);
    if (spread.xy == 0.0f && spread.theta == 0.0f) {  // a log with no covariance (benchmark layout)
      spread.xy = params.unknownPoseXY;
      spread.theta = params.unknownPoseThetaDeg * float(M_PI / 180.0);
    }
    for (const std::uint32_t i : ev.rays) {
      const Eigen::Vector3f e = Eigen::Map<const Eigen::Vector3f>(xyz + 3 * std::size_t(i));
      const Eigen::Vector3f d = e - o;
      const float len = d.norm();
      if (!(len > 0.0f)) continue;
      // The pose error is horizontal (x, y, heading): it moves a surface along its normal by
      // its horizontal share only (walls fully, the floor not at all).
      const float poseError = params.poseSigmas * (spread.xy + len * spread.theta);
      const Eigen::Vector3f& nrm = normal[key[i]];
      float stop = std::min(params.clearance + poseError, maxStop);
      if (nrm.squaredNorm() > 0.5f) {
        const float base = params.clearance + poseError * std::sqrt(nrm.x() * nrm.x() + nrm.y() * nrm.y());
        const float c = std::abs(nrm.dot(d)) / len;
        stop = c * maxStop > base ? base / c : maxStop;
      }
      walkOccupiedOnRay(grid, empty, o, e, stop, [cell, ids, mark](std::size_t c) {
        CellEvidence& ce = cell[ids[c]];
        if (ce.stamp == mark) return;
        ce.stamp = mark;
        ++ce.misses;
      });
    }
  });
  reportProgress(progress, 0.85);

  // 4. Merge the threads' counts and decide per occupied cell.
  std::vector<std::uint8_t> removeCell(cells, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k) {
      std::uint32_t h = 0, m = 0;
      std::uint64_t robots = 0;
      for (const Evidence& ev : local) {
        if (perRobot) robots |= ev.cell[k].hits;
        else h += std::uint32_t(ev.cell[k].hits);
        m += ev.cell[k].misses;
      }
      if (perRobot) h = std::uint32_t(__builtin_popcountll(robots));
      const float l = float(h) * params.hit + float(m) * params.miss;
      removeCell[k] = m >= std::uint32_t(params.minFrames) && l < params.threshold;
    }
  });

  // 5. Classify the points by their cell.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i)
      keep[i] = key[i] != kNoCell && !removeCell[key[i]];
  });
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
