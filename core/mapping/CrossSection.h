#pragma once
// The sub-ceiling cross-section (seed 2, Sec. III-B): occupied cells of a horizontal slab
// just under the ceiling (2.8 m to 3.3 m under a 3.5 m ceiling by default) flattened to a
// 2-D grid. Walls and pillars up there change rarely and are seen over the clutter, so it
// is the map that scans are aligned on.
//
// Cells are global: cell (i, j) covers [i r, (i+1) r) x [j r, (j+1) r) for resolution r, so
// grids built from different scans at the same resolution line up cell for cell.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/Pose2.h"

namespace ghostlab {

struct HeightBand {
  double zMin = 2.8;  // m, inclusive
  double zMax = 3.3;  // m, exclusive
  bool contains(double z) const { return z >= zMin && z < zMax; }
};

/// A dense 2-D occupancy image over the bounding box of a set of global cells.
class CrossSectionGrid {
 public:
  CrossSectionGrid() = default;
  /// An empty grid whose local cell (0, 0) is global cell (originX, originY).
  CrossSectionGrid(int originX, int originY, int width, int height, double resolution);
  /// The smallest grid holding every listed global cell, with those cells occupied.
  /// Throws std::invalid_argument for a resolution <= 0.
  static CrossSectionGrid fromCells(const std::vector<Eigen::Vector2i>& cells, double resolution);

  int width() const { return width_; }
  int height() const { return height_; }
  int originX() const { return originX_; }
  int originY() const { return originY_; }
  double resolution() const { return resolution_; }

  /// Local cell index; false outside the grid.
  bool occupied(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < width_ && iy < height_ &&
           cells_[std::size_t(iy) * std::size_t(width_) + std::size_t(ix)] != 0;
  }
  void set(int ix, int iy);  // ignored outside the grid
  /// Local index of the cell holding world point (x, y); may lie outside the grid.
  Eigen::Vector2i cellOf(double x, double y) const;
  std::size_t occupiedCount() const;
  /// Global indices of the occupied cells, row by row.
  std::vector<Eigen::Vector2i> occupiedCells() const;
  const std::vector<std::uint8_t>& cells() const { return cells_; }  // row-major, 0/1

 private:
  int originX_ = 0, originY_ = 0, width_ = 0, height_ = 0;
  double resolution_ = 0.1;
  std::vector<std::uint8_t> cells_;
};

/// Global cell of world coordinate v at resolution r.
inline int cellIndex(double v, double r) { return int(std::floor(v / r)); }

/// Distinct global cells (sorted) of the points, taken to the world by `toWorld`, whose
/// world height lies in the band. `xyz` holds 3 floats a point.
std::vector<Eigen::Vector2i> crossSectionCells(const float* xyz, std::size_t count,
                                               const Eigen::Isometry3d& toWorld,
                                               const HeightBand& band, double resolution);
class OccupancyList;
/// The cross-section of a 3-D occupancy list (seed 2: iterate the occupied voxels, insert
/// the 2-D cell of each whose centre height lies in the band): distinct cells, sorted,
/// at the list's resolution.
std::vector<Eigen::Vector2i> crossSectionCells(const OccupancyList& list, const HeightBand& band);

/// The global cell of each cross-section point (x, y in the robot's frame) with the robot
/// at `pose`, in the points' order (repeats kept).
std::vector<Eigen::Vector2i> cellsAtPose(const std::vector<Eigen::Vector2d>& section, const Pose2& pose, double resolution);

/// Centres of global cells.
std::vector<Eigen::Vector2d> cellCentres(const std::vector<Eigen::Vector2i>& cells, double resolution);

/// Match metric of two cross-sections at the same resolution: the number of global cells
/// occupied in both. Throws std::invalid_argument when the resolutions differ.
std::size_t coincidentCells(const CrossSectionGrid& a, const CrossSectionGrid& b);

}  // namespace ghostlab
