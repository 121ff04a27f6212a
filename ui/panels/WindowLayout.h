#pragma once
// Where the panels sit in a window of a given size: menu bar on top, status bar at the
// bottom, the Data panel left, the tabbed panel right, the timeline over the Log at the
// bottom, the 3-D view in what is left. Closed panels give their room to the view. The
// side panels are as wide as the state asks (the user drags their inner edges), within
// kMinSidePanelWidth and kSideShare of the window each, and together they leave the view
// at least 1 - kSidesShare of it.
#include "ui/state/AppState.h"
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

struct WindowLayout {
  PanelRect menu, left, right, timeline, log, status, centre;
};

inline constexpr float kMenuHeight = 19, kStatusHeight = 22;
inline constexpr float kSideShare = 0.6f, kSidesShare = 0.8f;
inline constexpr float kTimelineHeight = 58, kLogCollapsed = 26, kLogExpanded = 170;

WindowLayout layoutWindow(const PanelsOpen& panels, float width, float height);

}  // namespace ghostlab::ui
