#pragma once
// Exhaustive scan alignment on the sub-ceiling cross-section (seed 2, Sec. III-B): every pose
// of a grid over (x, y, theta) is scored by the number of coincident cells between the
// map and the scan's cross-section placed at that pose, and the best is kept together with
// the score distribution (the paper's Fig. 4).
//
// The pose grid: headings theta_k = thetaStart + k * angleStep (k < headingCount) and
// translations centre + (di, dj) * r for |di| <= halfCellsX, |dj| <= halfCellsY, with r the
// map's resolution. The translation step is one cell, so the score of (k, di, dj) is
// defined on cells: rotate each scan point by theta_k, add the centre, take its map cell,
// shift that cell by (di, dj); the score is the number of distinct shifted cells occupied
// in the map. Every search in this folder scores exactly this, so they can be compared.
//
// Ties go to the pose nearest the centre: smallest di^2 + dj^2, then smallest
// |k - centreStep()|, then smallest k, dj, di.
#include <Eigen/Core>
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/mapping/CrossSection.h"
#include "core/model/Pose2.h"

namespace ghostlab {

struct SearchWindow {
  double centreX = 0, centreY = 0;
  double thetaStart = 0, angleStep = 0.5 * M_PI / 180.0;
  int headingCount = 1;
  int halfCellsX = 0, halfCellsY = 0;

  /// A window about `centre`: +-halfMetres (rounded to whole cells of `resolution`) and
  /// +-halfAngle (rounded to whole steps) about its heading. halfAngle >= pi gives one
  /// full turn of headings.
  static SearchWindow around(const Pose2& centre, double halfMetres, double halfAngle,
                             double resolution, double angleStep = 0.5 * M_PI / 180.0);

  int nx() const { return 2 * halfCellsX + 1; }
  int ny() const { return 2 * halfCellsY + 1; }
  int centreStep() const { return (headingCount - 1) / 2; }
  double heading(int k) const { return thetaStart + k * angleStep; }
  std::uint64_t poseCount() const { return std::uint64_t(headingCount) * std::uint64_t(nx()) * std::uint64_t(ny()); }
  /// The pose of grid point (k, di, dj) at map resolution r.
  Pose2 pose(int k, int di, int dj, double r) const {
    return {centreX + di * r, centreY + dj * r, Pose2::wrapAngle(heading(k))};
  }
  /// Tie-break key of (k, di, dj): smaller is preferred among equal scores.
  std::tuple<int, int, int, int, int> key(int k, int di, int dj) const {
    return {di * di + dj * dj, std::abs(k - centreStep()), k, dj, di};
  }
};

struct PoseScore {
  Pose2 pose;
  int score = -1;
  int k = 0, di = 0, dj = 0;  // grid indices (di, dj relative to the centre)
};

struct SearchResult {
  PoseScore best;
  int nx = 0, ny = 0, headingCount = 0;
  /// Best score over all headings at each translation, row-major (dj major, from -half),
  /// and the heading index that gave it: the score surface of the paper's Fig. 4. Empty
  /// for searches that do not score every pose (the fast search).
  std::vector<int> surface, surfaceHeading;
  /// Every score, [k][dj][di], when asked for.
  std::vector<int> volume;
  std::uint64_t evaluated = 0;  // poses scored exactly (or search nodes bounded, fast search)
};

/// Map cell (local index) of scan point p rotated by (c, s) = (cos, sin) of a heading and
/// moved to the window centre: the one formula every search uses.
inline Eigen::Vector2i rotatedCell(const CrossSectionGrid& map, const Eigen::Vector2d& p, double c,
                                   double s, double cx, double cy) {
  return map.cellOf(c * p.x() - s * p.y() + cx, s * p.x() + c * p.y() + cy);
}

/// Distinct map cells (local indices, possibly outside the map) of the scan rotated by
/// heading k and moved to the window centre: the precomputed rotation of the fast searches.
std::vector<Eigen::Vector2i> rotatedScanCells(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                                              const SearchWindow& window, int k);

/// The plain exhaustive loop: for every pose, transform every scan point and count the
/// distinct occupied cells. The reference the faster searches are checked against.
SearchResult searchPlain(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                         const SearchWindow& window, bool keepVolume = false);

/// The same scores for every pose, with each heading's rotated cells computed once and the
/// work spread over the cores (TBB). Same best pose, surface and volume as searchPlain.
SearchResult searchDistribution(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                                const SearchWindow& window, bool keepVolume = false);

/// Score of one grid pose (k, di, dj).
int scorePose(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
              const SearchWindow& window, int k, int di, int dj);

/// Match metric at any pose (off the grid too): distinct occupied map cells under the scan
/// points moved by `pose`.
int scoreAtPose(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan, const Pose2& pose);

/// Whether a is preferred to b (higher score, then the smaller tie-break key).
bool preferred(const SearchWindow& w, const PoseScore& a, const PoseScore& b);

}  // namespace ghostlab
