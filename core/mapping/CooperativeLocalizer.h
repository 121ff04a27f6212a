#pragma once
// Mapping and localization of a stop-and-scan team on the sub-ceiling cross-section
// (seed 2), robots alone or cooperating.
//   single:      each robot keeps its own occupancy list and aligns each scan, from its
//                odometry prediction, on its own earlier scans.
//   cooperative: all scans merge into one occupancy list in the observer robot's frame.
//                At each scan instant the observer aligns first; every other robot is then
//                placed by its sightings of robots already placed at that instant, in the
//                order mutual detection (pose fixed), seen by a placed robot (heading
//                swept), seeing a placed robot (circle swept), matching along the locus;
//                a robot with none is aligned by exhaustive search like the observer.
//                Then the team pose graph refines every scan of every robot together
//                (TeamRefinement.h), the sequential poses its initial guess.
// Anchoring (what the map frame and the first scans are tied to):
//   observer:    only the observer's first pose is anchored (at its start pose, the frame
//                of the map: the truth when the session has it, so errors are in the truth's
//                frame, its estimate otherwise). Every other robot's first scan is placed
//                from sightings of robots already placed or by a search over the whole map,
//                as a real team would. The default.
//   truth_starts: every robot's first scan at its known start pose (the truth when the
//                session has it): the earlier behaviour, kept for comparison; it borrows
//                what a real team does not know.
// Single mode anchors every robot's first scan at its start pose (each robot's own map).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/mapping/BeaconDetector.h"
#include "core/mapping/CrossSection.h"
#include "core/mapping/OccupancyList.h"
#include "core/mapping/Sighting.h"
#include "core/mapping/TeamRefinement.h"
#include "core/model/Pose2.h"

namespace ghostlab {

class Session;

enum class LocalizationMode { Single, Cooperative };
const char* toString(LocalizationMode m);
/// Parses "single" / "cooperative"; false on anything else.
bool parseLocalizationMode(const std::string& s, LocalizationMode& out);

enum class Anchoring { Observer, TruthStarts };
const char* toString(Anchoring a);
/// Parses "observer" / "truth_starts"; false on anything else.
bool parseAnchoring(const std::string& s, Anchoring& out);

struct LocalizationParams {
  LocalizationMode mode = LocalizationMode::Cooperative;
  int observer = 0;
  float resolution = 0.1f;                      // m, voxels and cross-section cells
  double angleStep = 0.5 * M_PI / 180.0;        // rad
  HeightBand band{2.8, 3.3};                    // sub-ceiling slab (3.5 m ceiling)
  double searchHalfMetres = 0.5;                // exhaustive search about the prediction
  double searchHalfAngle = 10.0 * M_PI / 180.0;
  /// Map-matching window about a pose placed along a sighting's locus (0 = keep it as is).
  /// Measured on mirror-team: refining moved poses away from the truth (the score snaps to
  /// cells), so it is off by default.
  double refineHalfMetres = 0.0;
  double refineHalfAngle = 2.0 * M_PI / 180.0;
  /// Locate a searched pose within its cell (centre of the best-scoring sub-cell poses).
  bool subCell = true;
  int minScore = 8;  // a best match with fewer coincident cells keeps the prediction
  double associationGate = 1.0;                 // m, sighting to predicted team-mate
  BeaconDetectionParams beacons;
  MutualDetectionParams mutual;
  OccupancyUpdate occupancy;
  Anchoring anchoring = Anchoring::Observer;  // cooperative mode only
  /// Coincident cells a swept placement of a robot's first unanchored scan needs (a sighting
  /// locus over every heading, or a search over the whole map and every heading).
  int firstScanMinScore = 30;
  RefinementParams refinement;   // the team pose graph after the sequential placement
};

/// How a scan's pose was found.
enum class PoseFix { Anchor, Search, Odometry, SeenBy, Seeing, Mutual };
const char* toString(PoseFix f);

struct ScanLocalization {
  std::size_t frame = 0;
  int robot = 0;
  double stamp = 0;
  Pose2 pose;        // localized body pose (refined when the refinement ran)
  Pose2 sequential;  // the sequential placement (the refinement's initial guess)
  Pose2 odometry;    // dead-reckoned from the anchor (no correction), for comparison
  std::optional<Pose2> truth;
  double positionError = 0, headingError = 0;        // vs truth (m, rad); 0 without truth
  double odometryPositionError = 0;                  // dead reckoning vs truth (m)
  double sequentialPositionError = 0, sequentialHeadingError = 0;
  PoseFix fix = PoseFix::Anchor;
  int score = 0;     // coincident cells of the accepted pose (0 for anchors)
  int partner = -1;  // the placed robot of a sighting fix
};

struct LocalizationReport {
  LocalizationMode mode = LocalizationMode::Cooperative;
  std::vector<ScanLocalization> scans;  // session frame order
  bool hasTruth = false;
  // Over the scans that are not anchors (and have truth):
  std::size_t evaluated = 0;
  double meanPositionError = 0, medianPositionError = 0, maxPositionError = 0;
  double meanHeadingError = 0;     // rad
  double meanOdometryError = 0;    // dead reckoning, m
  double meanSequentialError = 0, meanSequentialHeadingError = 0;  // before refinement
  Anchoring anchoring = Anchoring::Observer;
  /// The sightings used (associated to a team-mate scanning at the same instant).
  std::vector<TeamSighting> teamSightings;
  bool refined = false;
  RefinementResult refinement;  // when refined
  /// Position errors in bins of `binWidth` m; the last bin holds everything beyond.
  double binWidth = 0.05;
  std::vector<std::size_t> histogram;
  std::size_t sightings = 0, associated = 0, mutualDetections = 0;
};

/// Localizes every frame of the session (frames of one robot in time order; robots scan at
/// shared instants). Throws std::invalid_argument for an observer out of range, frames of
/// robots with no body points, or a non-positive resolution.
LocalizationReport localize(const Session& session, const LocalizationParams& params = {},
                            Progress* progress = nullptr);

/// (Re)computes the errors and the summary of the report from each scan's pose, sequential
/// pose and odometry against the truth (after a re-solve of the graph, say).
void scoreLocalization(LocalizationReport& report);

/// Moves every frame to its localized pose (the cloud is re-registered from the kept
/// sensor-frame points).
void applyLocalization(Session& session, const LocalizationReport& report);

/// An occupancy list of the session's frames at their current sensor poses, rays from each
/// sensor origin (for its size against a dense grid, and for the map view).
OccupancyList buildOccupancyList(const Session& session, float resolution, const OccupancyUpdate& update = {},
                                 Progress* progress = nullptr);

}  // namespace ghostlab
