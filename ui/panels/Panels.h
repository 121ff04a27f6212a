#pragma once
// The panels of the window, one file each (ui/panels/<Name>.cpp). Each draws itself with
// ImGui inside its rectangle, reads the PanelContext and edits the AppState or asks for a
// command; none touches VTK or the session.
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

void drawMenuBar(PanelContext& ctx);                          // MenuBar.cpp
void drawDataPanel(PanelContext& ctx, const PanelRect& r);    // DataPanel.cpp
void drawRightPanel(PanelContext& ctx, const PanelRect& r);   // RightPanel.cpp (tabs)
void drawFiltersTab(PanelContext& ctx);                       // FiltersTab.cpp
void drawMetricsTab(PanelContext& ctx);                       // MetricsTab.cpp
void drawTimelinePanel(PanelContext& ctx, const PanelRect& r);  // TimelinePanel.cpp
void drawLogPanel(PanelContext& ctx, const PanelRect& r);     // LogPanel.cpp
void drawStatusBar(PanelContext& ctx, const PanelRect& r);    // StatusBar.cpp
void drawViewOverlay(PanelContext& ctx, const PanelRect& centre);  // ViewOverlay.cpp: tool strip, legend, jobs
void drawHelpPanel(PanelContext& ctx);                        // HelpPanel.cpp
void drawFileBrowser(PanelContext& ctx);                      // FileBrowser.cpp
void drawErrorMessage(PanelContext& ctx, bool& acknowledged); // ErrorMessage.cpp
void drawLabelsTab(PanelContext& ctx);                        // LabelsPanel.cpp
void drawLabelPrompts(PanelContext& ctx);                     // LabelPrompts.cpp: recover, unsaved changes
/// The inner edge of a docked side panel as a handle (PanelEdge.cpp): dragging it sets
/// `width` (what the state asks for, within kMinSidePanelWidth..kMaxSidePanelWidth);
/// a double-click puts back `defaultWidth`. True when it changed `width` this frame.
bool drawPanelEdge(const char* id, const PanelRect& panel, bool edgeOnRight, float& width, float defaultWidth);

}  // namespace ghostlab::ui
