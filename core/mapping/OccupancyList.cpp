#include "core/mapping/OccupancyList.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostlab {

OccupancyList::OccupancyList(float resolution, OccupancyUpdate update)
    : resolution_(resolution), update_(update) {
  if (!(resolution > 0.0f)) throw std::invalid_argument("occupancy list: resolution must be > 0");
  if (!(update.miss <= 0.0f && update.hit >= 0.0f))
    throw std::invalid_argument("occupancy list: need miss <= 0 <= hit");
  if (!(update.minLogOdds <= update.maxLogOdds))
    throw std::invalid_argument("occupancy list: minLogOdds must not exceed maxLogOdds");
}

void OccupancyList::add(const VoxelKey& k, float delta) {
  float& v = cells_[k];
  v = std::clamp(v + delta, update_.minLogOdds, update_.maxLogOdds);
}

void OccupancyList::insertRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& end) {
  const VoxelKey last =
      traverseRay(origin, end, resolution_, [&](const VoxelKey& k) { add(k, update_.miss); });
  add(last, update_.hit);
}

void OccupancyList::insertScan(const Eigen::Vector3f& origin, const float* xyz, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    insertRay(origin, Eigen::Map<const Eigen::Vector3f>(xyz + 3 * i));
}

float OccupancyList::logOdds(const VoxelKey& k) const {
  const float* v = cells_.find(k);
  return v ? *v : 0.0f;
}

float OccupancyList::probability(const VoxelKey& k) const {
  return 1.0f - 1.0f / (1.0f + std::exp(logOdds(k)));
}

std::vector<VoxelKey> OccupancyList::occupiedCells() const {
  std::vector<VoxelKey> out;
  for (const auto& [k, v] : cells_)
    if (v > update_.occupiedAbove) out.push_back(k);
  return out;
}

std::size_t OccupancyList::occupiedCount() const {
  std::size_t n = 0;
  for (const auto& [k, v] : cells_) n += v > update_.occupiedAbove;
  return n;
}

}  // namespace ghostlab
