#pragma once
// Spotlights tab: the SPF editor. Automatic or explicit boxes; the construction parameters
// (n slices, slice angle, thickness, d % most distant, padding) and a step-by-step view of
// the construction (each slice, its distant points and box); the list of boxes with numeric
// bounds, add, delete, duplicate. Box drags in the 3-D view go through core's BoxDrag (the
// scene owns the pointer); this tab edits the same VfaEditor.
#include <cstddef>
#include <optional>

#include "core/analysis/SpotlightSteps.h"
#include "core/analysis/VfaEditor.h"
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

struct SpotlightPanelState {
  int selected = -1;                     // the box shown highlighted / edited in the view
  std::optional<SpotlightSteps> steps;   // the construction traced (built on request)
  int step = 0;                          // the step shown
  bool showSteps = false;                // the view shows the step (slice points, distant points, box)
  std::string error;                     // why the last construction failed
};

/// What a tab's edits ask of the viewer.
struct EditorEvents {
  bool changed = false;  // the parameters changed: schedule a re-run (core RerunScheduler)
};

EditorEvents drawSpotlightPanel(PanelContext& ctx, VfaEditor& editor, SpotlightPanelState& ps);

}  // namespace ghostlab::ui
