#pragma once
// Colour blocks tab: the IBF editor. Automatic or explicit blocks; the list of RGB ranges
// with swatches and numeric bounds, add, delete, duplicate; "fit from selection" (mean +- k
// SD of the selected points' colours, k adjustable, refit in place); the cloud's colour
// distribution on two channels with the blocks drawn over it; and the points the selected
// block removes (highlightMask, for the view to colour).
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/ColourBlockSet.h"
#include "core/analysis/ColourHistogram.h"
#include "core/analysis/VfaEditor.h"
#include "ui/panels/PanelContext.h"
#include "ui/panels/SpotlightPanel.h"  // EditorEvents

namespace ghostlab::ui {

struct ColourBlockPanelState {
  int selected = -1;
  float fitK = 1.0f;
  float fitMinHalfWidth = 0.0f;
  int planeA = 0, planeB = 1;  // channels of the distribution view (0 r, 1 g, 2 b; a < b)
  int bins = 32;
  std::optional<ColourHistogram> histogram;  // rebuilt when the session or bins change
  const Session* histogramOf = nullptr;
  std::size_t histogramPoints = 0;
  bool highlight = true;        // show the selected block's removed points in the view
  Mask highlightMask;           // 1 = removed by the selected block (empty = none)
  std::size_t highlightCount = 0, highlightOnly = 0;
  std::vector<float> highlightKey;  // what highlightMask was computed for
  const Session* highlightOf = nullptr;
  std::string error;
};

/// `spotlights` are the boxes the block's effect is measured within (the SPF in use).
EditorEvents drawColourBlockPanel(PanelContext& ctx, VfaEditor& editor, ColourBlockPanelState& ps,
                                  const std::vector<Eigen::AlignedBox3f>& spotlights);

}  // namespace ghostlab::ui
