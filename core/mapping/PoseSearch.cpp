#include "core/mapping/PoseSearch.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace ghostlab {

SearchWindow SearchWindow::around(const Pose2& centre, double halfMetres, double halfAngle,
                                  double resolution, double angleStep) {
  SearchWindow w;
  w.centreX = centre.x;
  w.centreY = centre.y;
  w.angleStep = angleStep;
  w.halfCellsX = w.halfCellsY = std::max(0, int(std::lround(halfMetres / resolution)));
  if (halfAngle >= M_PI) {
    w.headingCount = std::max(1, int(std::lround(2 * M_PI / angleStep)));
    // Centre step (headingCount-1)/2 lands on (or next to) the centre heading.
    w.thetaStart = centre.theta - ((w.headingCount - 1) / 2) * angleStep;
  } else {
    const int half = std::max(0, int(std::lround(halfAngle / angleStep)));
    w.headingCount = 2 * half + 1;
    w.thetaStart = centre.theta - half * angleStep;
  }
  return w;
}

bool preferred(const SearchWindow& w, const PoseScore& a, const PoseScore& b) {
  if (a.score != b.score) return a.score > b.score;
  return w.key(a.k, a.di, a.dj) < w.key(b.k, b.di, b.dj);
}

namespace {

void fillSurface(SearchResult& r, const SearchWindow& w, int k, int di, int dj, int score) {
  const std::size_t idx = std::size_t(dj + w.halfCellsY) * std::size_t(w.nx()) + std::size_t(di + w.halfCellsX);
  const int old = r.surface[idx];
  if (score > old ||
      (score == old && std::tuple(std::abs(k - w.centreStep()), k) <
                           std::tuple(std::abs(r.surfaceHeading[idx] - w.centreStep()), r.surfaceHeading[idx]))) {
    r.surface[idx] = score;
    r.surfaceHeading[idx] = k;
  }
}

SearchResult emptyResult(const SearchWindow& w, bool keepVolume) {
  SearchResult r;
  r.nx = w.nx();
  r.ny = w.ny();
  r.headingCount = w.headingCount;
  r.surface.assign(std::size_t(r.nx) * std::size_t(r.ny), -1);
  r.surfaceHeading.assign(r.surface.size(), 0);
  if (keepVolume) r.volume.assign(std::size_t(w.poseCount()), 0);
  return r;
}

}  // namespace

SearchResult searchPlain(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                         const SearchWindow& w, bool keepVolume) {
  SearchResult r = emptyResult(w, keepVolume);
  // Stamp per map cell, so each occupied cell counts once per pose.
  std::vector<std::uint32_t> stamp(std::size_t(map.width()) * std::size_t(map.height()), 0);
  std::uint32_t pose = 0;
  for (int k = 0; k < w.headingCount; ++k) {
    const double th = w.heading(k), c = std::cos(th), s = std::sin(th);
    for (int dj = -w.halfCellsY; dj <= w.halfCellsY; ++dj) {
      for (int di = -w.halfCellsX; di <= w.halfCellsX; ++di) {
        ++pose;
        int score = 0;
        for (const Eigen::Vector2d& p : scan) {
          const Eigen::Vector2i cell = rotatedCell(map, p, c, s, w.centreX, w.centreY) + Eigen::Vector2i(di, dj);
          if (!map.occupied(cell.x(), cell.y())) continue;
          std::uint32_t& st = stamp[std::size_t(cell.y()) * std::size_t(map.width()) + std::size_t(cell.x())];
          if (st == pose) continue;
          st = pose;
          ++score;
        }
        PoseScore cand{w.pose(k, di, dj, map.resolution()), score, k, di, dj};
        if (r.best.score < 0 || preferred(w, cand, r.best)) r.best = cand;
        fillSurface(r, w, k, di, dj, score);
        if (keepVolume)
          r.volume[(std::size_t(k) * std::size_t(r.ny) + std::size_t(dj + w.halfCellsY)) * std::size_t(r.nx) +
                   std::size_t(di + w.halfCellsX)] = score;
      }
    }
  }
  r.evaluated = w.poseCount();
  return r;
}

std::vector<Eigen::Vector2i> rotatedScanCells(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                                          const SearchWindow& w, int k) {
  const double th = w.heading(k), c = std::cos(th), s = std::sin(th);
  std::vector<Eigen::Vector2i> cells;
  cells.reserve(scan.size());
  for (const Eigen::Vector2d& p : scan) cells.push_back(rotatedCell(map, p, c, s, w.centreX, w.centreY));
  auto less = [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  };
  std::sort(cells.begin(), cells.end(), less);
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

int scorePose(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan, const SearchWindow& w,
              int k, int di, int dj) {
  int score = 0;
  for (const Eigen::Vector2i& c : rotatedScanCells(map, scan, w, k))
    if (map.occupied(c.x() + di, c.y() + dj)) ++score;
  return score;
}

int scoreAtPose(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan, const Pose2& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Eigen::Vector2i> cells;
  cells.reserve(scan.size());
  for (const Eigen::Vector2d& p : scan) {
    const Eigen::Vector2i cell = rotatedCell(map, p, c, s, pose.x, pose.y);
    if (map.occupied(cell.x(), cell.y())) cells.push_back(cell);
  }
  auto less = [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  };
  std::sort(cells.begin(), cells.end(), less);
  return int(std::unique(cells.begin(), cells.end()) - cells.begin());
}

SearchResult searchDistribution(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                                const SearchWindow& w, bool keepVolume) {
  SearchResult r = emptyResult(w, keepVolume);
  std::vector<std::vector<Eigen::Vector2i>> rotated(std::size_t(w.headingCount));
  tbb::parallel_for(0, w.headingCount, [&](int k) { rotated[std::size_t(k)] = rotatedScanCells(map, scan, w, k); });

  // One task per row of translations: it owns its row of the surface and of the volume.
  std::vector<PoseScore> rowBest(std::size_t(w.ny()));
  tbb::parallel_for(tbb::blocked_range<int>(-w.halfCellsY, w.halfCellsY + 1), [&](const tbb::blocked_range<int>& rows) {
    for (int dj = rows.begin(); dj != rows.end(); ++dj) {
      PoseScore best;
      for (int k = 0; k < w.headingCount; ++k) {
        const auto& cells = rotated[std::size_t(k)];
        for (int di = -w.halfCellsX; di <= w.halfCellsX; ++di) {
          int score = 0;
          for (const Eigen::Vector2i& c : cells)
            if (map.occupied(c.x() + di, c.y() + dj)) ++score;
          PoseScore cand{Pose2{}, score, k, di, dj};
          if (best.score < 0 || preferred(w, cand, best)) best = cand;
          fillSurface(r, w, k, di, dj, score);
          if (keepVolume)
            r.volume[(std::size_t(k) * std::size_t(r.ny) + std::size_t(dj + w.halfCellsY)) * std::size_t(r.nx) +
                     std::size_t(di + w.halfCellsX)] = score;
        }
      }
      rowBest[std::size_t(dj + w.halfCellsY)] = best;
    }
  });
  for (const PoseScore& b : rowBest)
    if (r.best.score < 0 || preferred(w, b, r.best)) r.best = b;
  r.best.pose = w.pose(r.best.k, r.best.di, r.best.dj, map.resolution());
  r.evaluated = w.poseCount();
  return r;
}

}  // namespace ghostlab
