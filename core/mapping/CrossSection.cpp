#include "core/mapping/CrossSection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/mapping/OccupancyList.h"

namespace ghostlab {

CrossSectionGrid::CrossSectionGrid(int originX, int originY, int width, int height, double resolution)
    : originX_(originX), originY_(originY), width_(std::max(0, width)), height_(std::max(0, height)),
      resolution_(resolution),
      cells_(std::size_t(std::max(0, width)) * std::size_t(std::max(0, height)), 0) {
  if (!(resolution > 0)) throw std::invalid_argument("cross-section resolution must be > 0");
}

CrossSectionGrid CrossSectionGrid::fromCells(const std::vector<Eigen::Vector2i>& cells, double resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("cross-section resolution must be > 0");
  if (cells.empty()) return CrossSectionGrid(0, 0, 0, 0, resolution);
  Eigen::Vector2i lo = cells.front(), hi = cells.front();
  for (const auto& c : cells) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  CrossSectionGrid g(lo.x(), lo.y(), hi.x() - lo.x() + 1, hi.y() - lo.y() + 1, resolution);
  for (const auto& c : cells) g.set(c.x() - lo.x(), c.y() - lo.y());
  return g;
}

void CrossSectionGrid::set(int ix, int iy) {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return;
  cells_[std::size_t(iy) * std::size_t(width_) + std::size_t(ix)] = 1;
}

Eigen::Vector2i CrossSectionGrid::cellOf(double x, double y) const {
  return {cellIndex(x, resolution_) - originX_, cellIndex(y, resolution_) - originY_};
}

std::size_t CrossSectionGrid::occupiedCount() const {
  return std::size_t(std::count(cells_.begin(), cells_.end(), std::uint8_t(1)));
}

std::vector<Eigen::Vector2i> CrossSectionGrid::occupiedCells() const {
  std::vector<Eigen::Vector2i> out;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      if (occupied(x, y)) out.emplace_back(x + originX_, y + originY_);
  return out;
}

std::vector<Eigen::Vector2i> crossSectionCells(const float* xyz, std::size_t count,
                                               const Eigen::Isometry3d& toWorld,
                                               const HeightBand& band, double resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("cross-section resolution must be > 0");
  std::vector<Eigen::Vector2i> out;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p = toWorld * Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    if (!band.contains(p.z())) continue;
    out.emplace_back(cellIndex(p.x(), resolution), cellIndex(p.y(), resolution));
  }
  auto less = [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {
void sortUnique(std::vector<Eigen::Vector2i>& cells) {
  auto less = [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  };
  std::sort(cells.begin(), cells.end(), less);
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}
}  // namespace

std::vector<Eigen::Vector2i> crossSectionCells(const OccupancyList& list, const HeightBand& band) {
  std::vector<Eigen::Vector2i> out;
  const double r = list.resolution();
  const float above = list.update().occupiedAbove;
  for (const auto& [key, logOdds] : list.cells()) {
    if (!(logOdds > above)) continue;
    if (!band.contains((key.z + 0.5) * r)) continue;
    out.emplace_back(key.x, key.y);
  }
  sortUnique(out);
  return out;
}

std::vector<Eigen::Vector2i> cellsAtPose(const std::vector<Eigen::Vector2d>& section, const Pose2& pose, double r) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<Eigen::Vector2i> out;
  out.reserve(section.size());
  for (const Eigen::Vector2d& q : section)
    out.emplace_back(cellIndex(c * q.x() - s * q.y() + pose.x, r), cellIndex(s * q.x() + c * q.y() + pose.y, r));
  return out;
}

std::vector<Eigen::Vector2d> cellCentres(const std::vector<Eigen::Vector2i>& cells, double r) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(cells.size());
  for (const auto& c : cells) out.emplace_back((c.x() + 0.5) * r, (c.y() + 0.5) * r);
  return out;
}

std::size_t coincidentCells(const CrossSectionGrid& a, const CrossSectionGrid& b) {
  if (std::abs(a.resolution() - b.resolution()) > 1e-12)
    throw std::invalid_argument("cross-sections have different resolutions");
  std::size_t n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.occupied(x, y) && b.occupied(x + a.originX() - b.originX(), y + a.originY() - b.originY())) ++n;
  return n;
}

}  // namespace ghostlab
