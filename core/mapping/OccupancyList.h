#pragma once
// Seed 2's occupancy list: a hash map from integer voxel to occupancy log-odds. Each ray
// lowers the cells it passes through and raises the cell it ends in; only cells a ray has
// touched are stored, and occupiedCells() lists those likely occupied.
// Log-odds rather than the paper's probabilities so updates are additions (same order,
// same result as the Bayesian update with constant sensor model).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/mapping/VoxelMap.h"
#include "core/mapping/VoxelRay.h"

namespace ghostlab {

struct OccupancyUpdate {
  float hit = 0.85f;      // log-odds added to the cell a ray ends in (p = 0.7)
  float miss = -0.4f;     // log-odds added to each cell a ray passes through (p = 0.4)
  float minLogOdds = -2.0f;  // clamping keeps the map able to change its mind
  float maxLogOdds = 3.5f;
  float occupiedAbove = 0.0f;  // a cell is occupied when its log-odds exceed this
};

class OccupancyList {
 public:
  /// Throws std::invalid_argument unless resolution > 0 and miss <= 0 <= hit.
  explicit OccupancyList(float resolution, OccupancyUpdate update = {});

  float resolution() const { return resolution_; }
  const OccupancyUpdate& update() const { return update_; }

  /// One ray: every cell from origin's up to (not including) end's loses `miss`; end's
  /// cell gains `hit`.
  void insertRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& end);
  /// A scan: n points (xyz interleaved, world frame) seen from one origin.
  void insertScan(const Eigen::Vector3f& origin, const float* xyz, std::size_t n);

  /// Log-odds of a cell; 0 (unknown) for a cell no ray touched.
  float logOdds(const VoxelKey& k) const;
  float probability(const VoxelKey& k) const;
  bool known(const VoxelKey& k) const { return cells_.count(k) != 0; }
  bool occupied(const VoxelKey& k) const { return logOdds(k) > update_.occupiedAbove; }
  VoxelKey keyOf(const Eigen::Vector3f& p) const { return voxelOf(p, resolution_); }

  /// Cells touched by any ray.
  std::size_t size() const { return cells_.size(); }
  /// Cells likely occupied (log-odds above the threshold), in unspecified order.
  std::vector<VoxelKey> occupiedCells() const;
  std::size_t occupiedCount() const;
  /// Every touched cell with its log-odds: iterate as `for (const auto& [key, logOdds] : cells())`.
  const VoxelMap& cells() const { return cells_; }
  void clear() { cells_.clear(); }

 private:
  void add(const VoxelKey& k, float delta);

  float resolution_;
  OccupancyUpdate update_;
  VoxelMap cells_;
};

}  // namespace ghostlab
