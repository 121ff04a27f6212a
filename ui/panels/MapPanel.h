#pragma once
// Map tab (issue 8, "In the GUI"): the sub-ceiling cross-section grid of the fused cloud for
// an adjustable height band, the overhead depth map coloured by height, the robots' poses
// (estimated trajectories) and their beacon sightings as lines, the match-score surface of
// a chosen scan (the paper's Fig. 4) and "apply localization". After a cooperative
// localization it draws the team pose graph (issue 23): the refined poses as nodes, each
// constraint a line coloured by its kind, thicker the stronger (information x the robust
// loss's weight) and fainter the lower that weight; clicking a line switches the constraint off (dashed) or on again and the
// graph is re-solved in a job; "Apply localization" then applies the re-solved poses. The
// heavy work (score surface, sightings, localization, re-solve) runs in the viewer's jobs
// (ui/app/MapBinding): the tab only asks for it through its events and shows the results
// left in the state.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/mapping/CooperativeLocalizer.h"
#include "core/mapping/CrossSection.h"
#include "core/mapping/PoseSearch.h"
#include "core/mapping/Sighting.h"
#include "core/mapping/TeamPoseGraph.h"
#include "core/model/Session.h"
#include "core/select/SegmentPick.h"
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

/// What the map view draws, computed from the session (no ImGui): a pure function of the
/// session, the band and the resolution.
struct MapLayers {
  /// Occupied cells of the fused cloud whose height lies in the band (global cells).
  CrossSectionGrid section;
  /// Overhead depth map: the highest point of each cell under the band (NaN = none), over
  /// the cloud's x-y extent; local cell (0, 0) is global cell (depthOriginX, depthOriginY).
  int depthOriginX = 0, depthOriginY = 0, depthWidth = 0, depthHeight = 0;
  std::vector<float> depthTop;  // row-major
  float zLow = 0, zHigh = 1;    // height range the colours span (floor to the band)
  /// Each robot's estimated body positions, frame by frame (its trajectory).
  std::vector<std::vector<Pose2>> poses;
  /// World x-y extent of everything above.
  Eigen::AlignedBox2d extent;
};

MapLayers buildMapLayers(const Session& session, const HeightBand& band, double resolution);

/// The cross-section as an image: one pixel per cell (row 0 = the grid's lowest y), RGBA,
/// occupied cells `on`, the rest transparent.
std::vector<std::uint32_t> sectionImage(const CrossSectionGrid& grid, std::uint32_t on);

/// The score surface of one scan (searchDistribution) and what it was computed for.
struct ScoreSurface {
  std::size_t frame = 0;
  SearchWindow window;
  SearchResult result;
  double resolution = 0.1;
  int maxScore = 0;
};

/// The colour a constraint of `kind` is drawn in (RGBA as ImGui packs it: r in the low byte).
std::uint32_t constraintColour(ConstraintKind kind);
/// A constraint's strength as drawn: the robust weight times the square root of the mean of
/// its x-y information's diagonal (about 1 / sigma, per metre).
double constraintStrength(const PoseConstraint& c, double weight);
/// Line width (pixels) for a strength: 1 px at 10 / m and below, one more per doubling, at
/// most kMaxConstraintWidth.
float constraintWidth(double strength);
inline constexpr float kMaxConstraintWidth = 4.0f;
/// Pixels between the lines of constraints that join the same two nodes.
inline constexpr float kConstraintSpacing = 5.0f;
/// Pointer reach (pixels) of a click on a constraint's line.
inline constexpr float kConstraintPickReach = 4.0f;

struct MapTab {
  // Settings.
  float zMin = 2.8f, zMax = 3.3f;  // the band (m)
  float resolution = 0.1f;         // m
  int scanFrame = 0;               // the scan whose score surface is asked for
  float searchHalfMetres = 1.0f;
  float searchHalfAngleDeg = 10.0f;
  bool showDepth = true, showSection = true, showPoses = true, showSightings = true, showGraph = true;
  int mode = 1;  // 0 single, 1 cooperative (localization)
  int anchoring = 0;  // cooperative: 0 the observer's first pose only, 1 every robot's true start
  // Cached layers and results.
  std::optional<MapLayers> layers;
  const Session* layersOf = nullptr;
  std::size_t layersPoints = 0;
  std::uint64_t layersEpoch = 0, epoch = 0;  // epoch: bumped when the cloud moved (re-registered)
  float layersZMin = 0, layersZMax = 0, layersResolution = 0;
  std::optional<ScoreSurface> surface;
  std::vector<Sighting> sightings;
  std::vector<Pose2> sightingObservers;  // the observer's pose for each sighting
  std::optional<LocalizationReport> report;
  /// The report's pose graph (a working copy: constraints switched on and off here) and its
  /// current solution; node i is frame i. Empty without a refined report.
  std::optional<TeamPoseGraph> graph;
  GraphSolveResult solution;
  std::uint64_t graphRevision = 0;  // bumped by every switch; a re-solve of an older one is dropped
  bool resolving = false;           // a re-solve job runs
  bool resolved = false;            // the report holds re-solved poses not yet applied
  /// Where each constraint's line was drawn in the last frame (screen pixels; index = the
  /// constraint's), and the constraint under the pointer (-1: none).
  std::vector<ScreenSegment> graphLines;
  int hoveredConstraint = -1;
  std::string message;
  // Events for the viewer, set by the tab this frame.
  bool surfaceRequested = false, sightingsRequested = false, localizeRequested = false;
  bool resolveRequested = false;

  /// Shows a fresh localization: the report, its graph and solution (every constraint on).
  void setReport(LocalizationReport r);
  /// Switches constraint k off or on; the graph is re-solved after the frame.
  void toggleConstraint(std::size_t k);

  HeightBand band() const { return HeightBand{zMin, zMax}; }
  /// The layers for this session and settings (rebuilt when any changed).
  const MapLayers& layersFor(const Session& session);
};

void drawMapPanel(PanelContext& ctx, MapTab& tab);

}  // namespace ghostlab::ui
