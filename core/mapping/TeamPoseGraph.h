#pragma once
// A team pose graph: every scan of every robot is a node (a planar body pose in the map
// frame, the frame of the observer's first pose); constraints tie the nodes together and
// the solver (Ceres, in the .cpp only) finds the poses that agree with all of them best.
//
// Constraints (each with its information matrix, the inverse of its covariance):
//   Odometry     b in a's frame, from the dead-reckoned increment between a robot's stops.
//   Sighting     a saw b's beacon: b's body centre in a's body frame (range, bearing taken
//                to x-y), 2-D. One factor on both poses: for b it is the seen-by
//                constraint (position known from a), for a the seeing one (a on a circle
//                about b with its heading tied); PoseLocus.h has the two readings when one
//                end is fixed.
//   Mutual       one of the two sightings of a mutual detection (a Sighting factor each;
//                together they fix the relative pose).
//   ScanMatch    with b == a: a's pose in the map frame, from matching its cross-section on
//                the map of the other scans; with b != a: b in a's frame, from matching scan b
//                on scan a (the same robot's, or another robot's at the same instant).
//                Information from the score distribution of the search.
//   LoopClosure  b in a's frame, from matching scan b on scan a of another robot taken at
//                another time.
// Every constraint but odometry goes through a robust loss (Cauchy), so one false sighting
// or a wrong match cannot pull the team: its whitened residual grows and its weight falls.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/model/Pose2.h"

namespace ghostlab {

enum class ConstraintKind { Odometry, Sighting, Mutual, ScanMatch, LoopClosure };
const char* toString(ConstraintKind k);

struct PoseConstraint {
  ConstraintKind kind = ConstraintKind::Odometry;
  std::size_t a = 0, b = 0;   // node indices (a unary ScanMatch has b == a)
  Pose2 relative;             // b in a's frame; a unary ScanMatch: a in the map
  Eigen::Vector2d seen{0, 0}; // Sighting, Mutual: b's body centre in a's body frame (m)
  /// Odometry, LoopClosure, ScanMatch: 3x3 over (x, y, theta); Sighting, Mutual: the
  /// top-left 2x2 over (x, y) is used.
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  bool enabled = true;        // switched-off constraints are left out of the solve
};

/// Information of a beacon sighting at `range`, `bearing` with range and bearing standard
/// deviations: the covariance diag(sr^2, (range sb)^2) turned to the bearing.
Eigen::Matrix2d sightingInformation(double range, double bearing, double rangeSigma, double bearingSigma);

struct TeamPoseGraph {
  std::vector<Pose2> poses;        // initial guess, one per node
  std::vector<bool> fixed;         // held at their initial pose (the anchor); same size
  std::vector<PoseConstraint> constraints;

  std::size_t add(const Pose2& initial, bool isFixed = false) {
    poses.push_back(initial);
    fixed.push_back(isFixed);
    return poses.size() - 1;
  }
};

struct GraphSolveOptions {
  bool robust = true;          // Cauchy loss on every constraint but odometry
  double robustScale = 2.0;    // whitened residual (sigmas) where the loss bends
  int maxIterations = 100;
  int threads = 2;
};

struct GraphSolveResult {
  std::vector<Pose2> poses;
  double initialCost = 0, finalCost = 0;  // Ceres cost (with the robust loss)
  int iterations = 0;
  bool converged = false;
  double seconds = 0;
  /// Whitened residual norm of each constraint at the solution (sigmas; 0 when switched
  /// off), and the weight the robust loss left it (1 = full, near 0 = rejected).
  std::vector<double> residual, weight;
};

/// Solves the graph. With no fixed node the first is held (the gauge). Throws
/// std::invalid_argument for a constraint naming a node out of range.
GraphSolveResult solve(const TeamPoseGraph& graph, const GraphSolveOptions& options = {});

}  // namespace ghostlab
