#pragma once
// Refinement of a team's placed scans by the team pose graph (TeamPoseGraph.h): after the
// sequential placement (CooperativeLocalizer.h, kept as the initial guess) every scan of
// every robot is refined together. Each round
//   1. rebuilds the occupancy list from the current poses (only the rays that can reach
//      the sub-ceiling band, which gives the same band cells as all rays),
//   2. matches each scan's cross-section on the map of the other scans (the band cells of
//      the occupancy list that some other scan's returns support): a ScanMatch constraint
//      whose mean and information come from the score distribution about the best pose,
//      weights exp((score - best) / temperature) over a lattice of half cells and steps,
//   3. matches each scan on the scan of another robot at another time that overlaps it
//      most (a LoopClosure constraint, the same way),
//   4. adds odometry between a robot's consecutive stops and the sightings of the
//      placement (each with its beacon-measurement covariance), and solves.
// Rounds go on while the graph's error drops: the cost per constraint of the graph measured
// at a round's poses, evaluated at those poses (how far they are from agreeing with the
// odometry, the sightings and the fresh matches); the best round is kept. The map
// disagreement (the mean fraction of a scan's cross-section cells the other scans' map does
// not hold) is reported alongside.
#include <cstddef>
#include <vector>

#include "core/mapping/CrossSection.h"
#include "core/mapping/OccupancyList.h"
#include "core/mapping/Sighting.h"
#include "core/mapping/TeamPoseGraph.h"
#include "core/model/Pose2.h"

namespace ghostlab {

class Session;

struct RefinementParams {
  bool enabled = true;
  int maxRounds = 4;
  int minRounds = 0;             // rounds kept whatever the disagreement says
  double matchHalfMetres = 0.3;  // best-pose search about the current pose
  double matchHalfAngle = 3.0 * M_PI / 180.0;
  double scanThinning = 0.125;   // cells: one band point kept per square of this side
  int minMatchScore = 8;         // weaker matches add no constraint
  double temperature = 2.0;      // coincident cells: the score distribution's softness
  double floorSigmaXY = 0.02;    // m, added to every match's spread (cells quantize)
  double floorSigmaTheta = 0.3 * M_PI / 180.0;
  bool mapPriors = false;         // ScanMatch on the map of all other scans (absolute; see below)
  /// Scales the map matches' information: the map is built from the poses being refined,
  /// so an absolute match partly pins a scan to the team's current errors.
  double mapPriorWeight = 1.0;
  int pairMatchesPerScan = 2;     // relative matches on the most overlapping earlier scans
  int minLoopScore = 20;         // coincident cells between the two scans
  double loopMaxDistance = 4.0;  // m between the two scans' poses
  // Odometry: sigma = base + per metre driven.
  double odoSigmaXY = 0.02, odoSigmaXYPerMetre = 0.03;
  double odoSigmaTheta = 1.0 * M_PI / 180.0, odoSigmaThetaPerMetre = 2.0 * M_PI / 180.0;
  // Beacon measurement.
  double rangeSigma = 0.05;
  double bearingSigma = 1.0 * M_PI / 180.0;
  GraphSolveOptions solver;
};

/// A sighting of the placement, with the frame of the sighted robot at that instant.
struct TeamSighting {
  Sighting sighting;               // observer's frame in sighting.frame
  std::size_t targetFrame = 0;
  bool mutual = false;             // one of a mutual detection
};

struct RefinementResult {
  std::vector<Pose2> poses;        // refined body pose per frame (the best round's)
  /// The graph whose solution `poses` are (node i is frame i; the first round's graph
  /// when no round improved on the initial poses), and that solution.
  TeamPoseGraph graph;
  GraphSolveResult solution;
  int rounds = 0;                  // rounds whose solution was kept (0: the initial poses)
  std::vector<double> disagreement;  // map disagreement at the poses of each round
  /// Mean graph cost per constraint at the poses of each round, the graph measured there
  /// (rounds go on while it drops).
  std::vector<double> graphError;
  double seconds = 0;              // whole refinement
};

/// Refines `initial` (one body pose per session frame, in the map frame); `fixed` marks
/// the anchored frames. Throws std::invalid_argument when the sizes do not match the
/// session's frames.
RefinementResult refineTeam(const Session& session, const std::vector<Pose2>& initial,
                            const std::vector<bool>& fixed, const std::vector<TeamSighting>& sightings,
                            float resolution, const HeightBand& band, double angleStep,
                            const OccupancyUpdate& occupancy, const RefinementParams& params = {});

/// x-y (body frame) of the frame's returns whose height (through the robot's mount) lies
/// in the band.
std::vector<Eigen::Vector2d> bodySectionPoints(const Session& session, std::size_t frame, const HeightBand& band);

/// The mean map disagreement of the session's frames at `poses` (see above).
double mapDisagreement(const Session& session, const std::vector<Pose2>& poses, float resolution,
                       const HeightBand& band, const OccupancyUpdate& occupancy);

}  // namespace ghostlab
