#include "core/mapping/FastPoseSearch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace ghostlab {
namespace {

/// The map max-pooled over blocks of side 2^level: cell (x, y) is occupied when any map
/// cell in [x, x + 2^level) x [y, y + 2^level) is. Defined for x in [-(2^level - 1), W).
struct PooledMap {
  int pad = 0, width = 0, height = 0;
  std::vector<std::uint8_t> cells;
  int at(int x, int y) const {
    x += pad;
    y += pad;
    if (x < 0 || y < 0 || x >= width || y >= height) return 0;
    return cells[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
};

std::vector<PooledMap> poolLevels(const CrossSectionGrid& map, int levels) {
  std::vector<PooledMap> out(std::size_t(levels) + 1);
  out[0].width = map.width();
  out[0].height = map.height();
  out[0].cells = map.cells();
  for (int l = 1; l <= levels; ++l) {
    const PooledMap& prev = out[std::size_t(l) - 1];
    PooledMap& m = out[std::size_t(l)];
    const int half = 1 << (l - 1);
    m.pad = (1 << l) - 1;
    m.width = map.width() + m.pad;
    m.height = map.height() + m.pad;
    m.cells.assign(std::size_t(m.width) * std::size_t(m.height), 0);
    for (int y = -m.pad; y < map.height(); ++y)
      for (int x = -m.pad; x < map.width(); ++x) {
        const int v = prev.at(x, y) | prev.at(x + half, y) | prev.at(x, y + half) | prev.at(x + half, y + half);
        m.cells[std::size_t(y + m.pad) * std::size_t(m.width) + std::size_t(x + m.pad)] = std::uint8_t(v);
      }
  }
  return out;
}

struct Node {
  int k, di, dj, level;  // block [di, di + 2^level) x [dj, dj + 2^level) at heading k
  int bound;
};

class BranchAndBound {
 public:
  BranchAndBound(const CrossSectionGrid& map, const SearchWindow& w, const std::vector<PooledMap>& pooled,
                 const std::vector<std::vector<Eigen::Vector2i>>& rotated)
      : map_(map), w_(w), pooled_(pooled), rotated_(rotated) {}

  int bound(int k, int di, int dj, int level) const {
    const PooledMap& m = pooled_[std::size_t(level)];
    int n = 0;
    for (const Eigen::Vector2i& c : rotated_[std::size_t(k)]) n += m.at(c.x() + di, c.y() + dj);
    return n;
  }

  /// Smallest squared offset of the block's translations clipped to the window.
  int minDistance2(const Node& n) const {
    auto axis = [](int lo, int hi) { return lo > 0 ? lo : (hi < 0 ? hi : 0); };
    const int size = (1 << n.level) - 1;
    const int x = axis(n.di, std::min(n.di + size, w_.halfCellsX));
    const int y = axis(n.dj, std::min(n.dj + size, w_.halfCellsY));
    return x * x + y * y;
  }

  /// Whether no pose of the node can beat the best found so far.
  bool dominated(const Node& n) {
    const int best = bestScore_.load(std::memory_order_relaxed);
    if (n.bound < best) return true;
    if (n.bound > best) return false;
    std::lock_guard<std::mutex> lock(mutex_);
    if (n.bound != best_.score) return n.bound < best_.score;
    const auto bk = w_.key(best_.k, best_.di, best_.dj);
    // Lower bound of the keys in the block: (min d^2, |k - centre|, k, -inf, -inf).
    const auto lower = std::tuple(minDistance2(n), std::abs(n.k - w_.centreStep()), n.k);
    return lower > std::tuple(std::get<0>(bk), std::get<1>(bk), std::get<2>(bk));
  }

  void offer(int k, int di, int dj, int score) {
    std::lock_guard<std::mutex> lock(mutex_);
    PoseScore cand{Pose2{}, score, k, di, dj};
    if (best_.score < 0 || preferred(w_, cand, best_)) {
      best_ = cand;
      bestScore_.store(score, std::memory_order_relaxed);
    }
  }

  void descend(const Node& n) {
    if (dominated(n)) return;
    if (n.level == 0) {
      offer(n.k, n.di, n.dj, n.bound);
      return;
    }
    const int half = 1 << (n.level - 1);
    Node kids[4];
    int count = 0;
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) {
        const int di = n.di + a * half, dj = n.dj + b * half;
        if (di > w_.halfCellsX || dj > w_.halfCellsY) continue;
        kids[count++] = {n.k, di, dj, n.level - 1, bound(n.k, di, dj, n.level - 1)};
      }
    evaluated_.fetch_add(std::uint64_t(count), std::memory_order_relaxed);
    for (int i = 1; i < count; ++i)  // best bound first (insertion sort of <= 4)
      for (int j = i; j > 0 && kids[j].bound > kids[j - 1].bound; --j) std::swap(kids[j], kids[j - 1]);
    for (int i = 0; i < count; ++i) descend(kids[i]);
  }

  PoseScore best() const { return best_; }
  std::uint64_t evaluated() const { return evaluated_.load(); }
  void addEvaluated(std::uint64_t n) { evaluated_.fetch_add(n); }

 private:
  const CrossSectionGrid& map_;
  const SearchWindow& w_;
  const std::vector<PooledMap>& pooled_;
  const std::vector<std::vector<Eigen::Vector2i>>& rotated_;
  std::mutex mutex_;
  PoseScore best_;
  std::atomic<int> bestScore_{-1};
  std::atomic<std::uint64_t> evaluated_{0};
};

}  // namespace

SearchResult searchFast(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                        const SearchWindow& w) {
  SearchResult r;
  r.nx = w.nx();
  r.ny = w.ny();
  r.headingCount = w.headingCount;

  int levels = 0;
  while ((1 << levels) < std::max(w.nx(), w.ny()) && levels < 6) ++levels;
  const std::vector<PooledMap> pooled = poolLevels(map, levels);
  std::vector<std::vector<Eigen::Vector2i>> rotated(std::size_t(w.headingCount));
  tbb::parallel_for(0, w.headingCount, [&](int k) { rotated[std::size_t(k)] = rotatedScanCells(map, scan, w, k); });

  BranchAndBound bb(map, w, pooled, rotated);
  const int side = 1 << levels;
  std::vector<Node> roots;
  for (int k = 0; k < w.headingCount; ++k)
    for (int dj = -w.halfCellsY; dj <= w.halfCellsY; dj += side)
      for (int di = -w.halfCellsX; di <= w.halfCellsX; di += side) roots.push_back({k, di, dj, levels, 0});
  tbb::parallel_for(std::size_t(0), roots.size(),
                    [&](std::size_t i) { roots[i].bound = bb.bound(roots[i].k, roots[i].di, roots[i].dj, levels); });
  bb.addEvaluated(roots.size());
  std::stable_sort(roots.begin(), roots.end(), [](const Node& a, const Node& b) { return a.bound > b.bound; });
  // Seed the best with the window's centre pose so ties and pruning start from a real pose.
  bb.offer(w.centreStep(), 0, 0, scorePose(map, scan, w, w.centreStep(), 0, 0));
  tbb::parallel_for(std::size_t(0), roots.size(), [&](std::size_t i) { bb.descend(roots[i]); });

  r.best = bb.best();
  r.best.pose = w.pose(r.best.k, r.best.di, r.best.dj, map.resolution());
  r.evaluated = bb.evaluated();
  return r;
}

}  // namespace ghostlab
