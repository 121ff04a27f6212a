#pragma once
// Where the panels sit in a window of a given size: menu bar on top, status bar at the
// bottom, the Data panel left, the tabbed panel right, the timeline over the Log at the
// bottom, the 3-D view in what is left. Closed panels give their room to the view.
#include "ui/app/AppState.h"
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

struct WindowLayout {
  PanelRect menu, left, right, timeline, log, status, centre;
};

inline constexpr float kMenuHeight = 19, kStatusHeight = 22, kLeftWidth = 270, kRightWidth = 330;
inline constexpr float kTimelineHeight = 58, kLogCollapsed = 26, kLogExpanded = 170;

WindowLayout layoutWindow(const PanelsOpen& panels, float width, float height);

}  // namespace ghostlab::ui
