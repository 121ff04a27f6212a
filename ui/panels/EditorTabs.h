#pragma once
// What the right panel's editor tabs (Filters' parameter form, Spotlights, Colour blocks,
// Runs) edit and report:
// the viewer owns the editor, the tabs' states and the run history (ui/app/EditorBinding)
// and passes them in through PanelContext::editorTabs; the tabs leave their events here
// for the viewer to act on after the panels are drawn.
#include <Eigen/Geometry>
#include <vector>

#include "core/analysis/FilterParamsForm.h"
#include "core/analysis/RunHistory.h"
#include "core/analysis/VfaEditor.h"
#include "ui/panels/ColourBlockPanel.h"
#include "ui/panels/FiltersTab.h"
#include "ui/panels/RunHistoryPanel.h"
#include "ui/panels/SpotlightPanel.h"

namespace ghostlab::ui {

struct EditorTabs {
  VfaEditor& editor;
  SpotlightPanelState& spotlights;
  ColourBlockPanelState& colourBlocks;
  RunHistoryPanelState& runs;
  RunHistory& history;
  /// The spotlights the colour-block tab measures a block's effect within.
  const std::vector<Eigen::AlignedBox3f>& spotlightsInUse;
  // Filled by the tabs drawn this frame.
  EditorEvents spotlightEvents, colourBlockEvents;
  RunHistoryEvents runEvents;
  // The Filters tab's form (its edits are seen through form.revision()).
  FilterParamsForm& form;
  FiltersTabState& filters;
  FiltersTabEvents filterEvents;
};

}  // namespace ghostlab::ui
