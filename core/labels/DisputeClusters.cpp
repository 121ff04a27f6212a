#include "core/labels/DisputeClusters.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ghostlab::labels {

// Cells of side radius / sqrt(3): any two points of one cell lie within `radius` of each
// other, so a cell's points are connected among themselves and the flood runs over cells,
// not points. Two cells join when some pair of their points is within `radius`; such a pair
// can only lie in cells up to 2 apart on each axis (2 cells span 1.15 radius). Each pair of
// cells is tested once (the 62 forward offsets of the 124), stopping at the first close
// pair, and the pieces are kept in a union-find over cells. The cells are a sorted array of
// 64-bit keys (binary search for neighbours), no hash map.
// Measured on lap-stereo-large (bench: ui/labels_dispute_clusters-lap-stereo-large).
namespace {
constexpr int kBits = 21;  // per axis in the key
constexpr std::int64_t kOffset = std::int64_t(1) << (kBits - 1);
constexpr std::int64_t kMask = (std::int64_t(1) << kBits) - 1;

std::uint64_t keyOf(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (std::uint64_t((x + kOffset) & kMask) << (2 * kBits)) | (std::uint64_t((y + kOffset) & kMask) << kBits) |
         std::uint64_t((z + kOffset) & kMask);
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  bool joined(std::uint32_t a, std::uint32_t b) { return find(a) == find(b); }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};
}  // namespace

std::vector<DisputeCluster> clusterDisputes(const FusedCloud& cloud, const std::vector<std::uint32_t>& points,
                                            float radius) {
  if (!(radius > 0)) throw std::invalid_argument("cluster radius must be positive");
  const std::size_t n = points.size();
  for (std::uint32_t p : points)
    if (p >= cloud.size())
      throw std::invalid_argument("disputed point " + std::to_string(p) + " of a cloud of " + std::to_string(cloud.size()));
  if (n == 0) return {};
  const double inv = std::sqrt(3.0) / double(radius) * (1.0 + 1e-6);  // a hair under radius / sqrt(3)
  const float r2 = radius * radius;
  // (key, k) sorted by key: each cell's points are one run.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  std::vector<std::int64_t> cx(n), cy(n), cz(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = cloud.point(points[k]);
    cx[k] = std::int64_t(std::floor(double(p.x()) * inv));
    cy[k] = std::int64_t(std::floor(double(p.y()) * inv));
    cz[k] = std::int64_t(std::floor(double(p.z()) * inv));
    keyed[k] = {keyOf(cx[k], cy[k], cz[k]), std::uint32_t(k)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint64_t> cellKey;      // per cell
  std::vector<std::uint32_t> cellStart;    // per cell, into keyed; one more at the end
  for (std::size_t j = 0; j < n; ++j)
    if (j == 0 || keyed[j].first != keyed[j - 1].first) {
      cellKey.push_back(keyed[j].first);
      cellStart.push_back(std::uint32_t(j));
    }
  cellStart.push_back(std::uint32_t(n));
  const std::size_t cells = cellKey.size();
  // The points of a cell, gathered for the pair tests.
  std::vector<Eigen::Vector3f> xyz(n);
  for (std::size_t j = 0; j < n; ++j) xyz[j] = cloud.point(points[keyed[j].second]);
  auto close = [&](std::size_t a, std::size_t b) {
    for (std::uint32_t i = cellStart[a]; i < cellStart[a + 1]; ++i)
      for (std::uint32_t j = cellStart[b]; j < cellStart[b + 1]; ++j)
        if ((xyz[i] - xyz[j]).squaredNorm() <= r2) return true;
    return false;
  };
  UnionFind uf(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const std::uint32_t k = keyed[cellStart[c]].second;
    for (int dx = 0; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -2; dz <= 2; ++dz) {
          // Forward offsets only: (dx, dy, dz) > (0, 0, 0) lexicographically.
          if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
          const std::uint64_t key = keyOf(cx[k] + dx, cy[k] + dy, cz[k] + dz);
          const auto it = std::lower_bound(cellKey.begin() + std::ptrdiff_t(c) + 1, cellKey.end(), key);
          if (it == cellKey.end() || *it != key) continue;
          const std::size_t d = std::size_t(it - cellKey.begin());
          if (!uf.joined(std::uint32_t(c), std::uint32_t(d)) && close(c, d)) uf.join(std::uint32_t(c), std::uint32_t(d));
        }
  }
  // Pieces by root, members ascending.
  std::vector<std::uint32_t> pieceOfRoot(cells, std::uint32_t(-1));
  std::vector<std::uint32_t> pieceOf(n);
  std::vector<DisputeCluster> out;
  for (std::size_t c = 0; c < cells; ++c) {
    const std::uint32_t root = uf.find(std::uint32_t(c));
    if (pieceOfRoot[root] == std::uint32_t(-1)) {
      pieceOfRoot[root] = std::uint32_t(out.size());
      out.emplace_back();
    }
    for (std::uint32_t j = cellStart[c]; j < cellStart[c + 1]; ++j) pieceOf[keyed[j].second] = pieceOfRoot[root];
  }
  for (std::size_t k = 0; k < n; ++k) {  // ascending k: members come out sorted
    DisputeCluster& cl = out[pieceOf[k]];
    cl.members.push_back(std::uint32_t(k));
    cl.box.extend(cloud.point(points[k]));
  }
  std::sort(out.begin(), out.end(), [](const DisputeCluster& a, const DisputeCluster& b) {
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    return a.members.front() < b.members.front();
  });
  return out;
}

}  // namespace ghostlab::labels
