#pragma once
// Map tab (issue 8, "In the GUI"): the sub-ceiling cross-section grid of the fused cloud for
// an adjustable height band, the overhead depth map coloured by height, the robots' poses
// (estimated trajectories) and their beacon sightings as lines, the match-score surface of
// a chosen scan (the paper's Fig. 4) and "apply localization". The heavy work (score
// surface, sightings, localization) runs in the viewer's jobs (ui/app/MapBinding): the tab
// only asks for it through its events and shows the results left in the state.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/mapping/CooperativeLocalizer.h"
#include "core/mapping/CrossSection.h"
#include "core/mapping/PoseSearch.h"
#include "core/mapping/Sighting.h"
#include "core/model/Session.h"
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

struct MapTab {
  // Settings.
  float zMin = 2.8f, zMax = 3.3f;  // the band (m)
  float resolution = 0.1f;         // m
  int scanFrame = 0;               // the scan whose score surface is asked for
  float searchHalfMetres = 1.0f;
  float searchHalfAngleDeg = 10.0f;
  bool showDepth = true, showSection = true, showPoses = true, showSightings = true;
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
  std::string message;
  // Events for the viewer, set by the tab this frame.
  bool surfaceRequested = false, sightingsRequested = false, localizeRequested = false;

  HeightBand band() const { return HeightBand{zMin, zMax}; }
  /// The layers for this session and settings (rebuilt when any changed).
  const MapLayers& layersFor(const Session& session);
};

void drawMapPanel(PanelContext& ctx, MapTab& tab);

}  // namespace ghostlab::ui
