#pragma once
// What the right panel's editor tabs (Spotlights, Colour blocks, Runs) edit and report:
// the viewer owns the editor, the tabs' states and the run history (ui/app/EditorBinding)
// and passes them in through PanelContext::editorTabs; the tabs leave their events here
// for the viewer to act on after the panels are drawn.
#include <Eigen/Geometry>
#include <vector>

#include "core/analysis/RunHistory.h"
#include "core/analysis/VfaEditor.h"
#include "ui/panels/ColourBlockPanel.h"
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
};

}  // namespace ghostlab::ui
