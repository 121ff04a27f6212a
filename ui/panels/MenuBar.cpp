// The main menu: File, Edit, View, Filters, Help.
#include <imgui.h>

#include <utility>

#include "core/filters/FilterRegistry.h"
#include "ui/panels/Panels.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

void drawMenuBar(PanelContext& ctx) {
  AppState& s = ctx.state;
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) s.panels.fileBrowser = true;
    if (ImGui::MenuItem("Open the demo team")) ctx.commands.open("");
    if (ImGui::BeginMenu("Recent", !ctx.recent.empty())) {
      for (const auto& r : ctx.recent)
        if (ImGui::MenuItem(r.c_str())) ctx.commands.open(r);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (LabelingTools* lt = ctx.labeling) {
      if (ImGui::MenuItem("Save labels", "Ctrl+S", false, !lt->labeling().labels().empty())) lt->save();
      const std::string home = lt->exportStem();
      if (ImGui::BeginMenu("Export labels")) {
        if (ImGui::MenuItem("SemanticKITTI .label")) lt->exportLabels(home + ".labels.label");
        if (ImGui::MenuItem("PCD with a label field")) lt->exportLabels(home + ".labels.pcd");
        ImGui::TextDisabled("beside the session; other paths: the Labels tab");
        ImGui::EndMenu();
      }
      if (ImGui::BeginMenu("Import labels")) {
        if (ImGui::MenuItem("SemanticKITTI .label")) lt->importLabels(home + ".labels.label");
        if (ImGui::MenuItem("PCD with a label field")) lt->importLabels(home + ".labels.pcd");
        ImGui::TextDisabled("beside the session; other paths: the Labels tab");
        ImGui::EndMenu();
      }
      ImGui::Separator();
    }
    if (ImGui::MenuItem("Screenshot", "F12")) ctx.commands.saveScreenshot("");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) ctx.commands.quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit", ctx.labeling != nullptr)) {  // always there, so the bar's layout stays put
    LabelingTools* lt = ctx.labeling;
    const auto& h = lt->labeling().history();
    const std::string undo = "Undo " + h.undoDescription(), redo = "Redo " + h.redoDescription();
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.canUndo())) lt->undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, h.canRedo())) lt->redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Invert selection", "I")) lt->invertSelection(s);
    if (ImGui::MenuItem("Clear selection", "Delete")) lt->clearSelection(s);
    if (ImGui::MenuItem("Grow selection", "G")) lt->growSelection(s.tools.growRadius, s);
    ImGui::Separator();
    if (ImGui::BeginMenu("Tool")) {
      const char* keys[] = {"Esc", "S", "L", "B", "X"};
      int k = 0;
      for (ViewTool t : {ViewTool::Orbit, ViewTool::Rectangle, ViewTool::Lasso, ViewTool::Brush, ViewTool::Box})
        if (ImGui::MenuItem(toString(t), keys[k++], s.tools.tool == toString(t))) s.tools.tool = toString(t);
      ImGui::EndMenu();
    }
    ImGui::MenuItem("Visible points only", nullptr, &s.tools.visibleOnly);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::BeginMenu("Colour by")) {
      for (ColourMode m : allColourModes()) {
        const char* name = toString(m);
        if (ImGui::MenuItem(name, nullptr, s.colourMode == name)) {
          s.colourMode = name;
          ctx.commands.stateChanged();
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::SliderFloat("Point size", &s.pointSize, 1, 10, "%.0f px")) ctx.commands.stateChanged();
    ImGui::Separator();
    if (ImGui::MenuItem("Top", "8")) ctx.commands.applyView("top");
    if (ImGui::MenuItem("Front", "5")) ctx.commands.applyView("front");
    if (ImGui::MenuItem("Side", "6")) ctx.commands.applyView("side");
    if (ImGui::MenuItem("Iso", "7")) ctx.commands.applyView("iso");
    if (ctx.session && ImGui::BeginMenu("From a robot's sensor")) {
      for (const auto& r : ctx.session->robots)
        if (ImGui::MenuItem(r.name.c_str()))
          ctx.commands.applyView("robot:" + std::to_string(r.id) + "@" + std::to_string(ctx.player.time()));
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Up")) {
      // "" = what the source says (a depth camera's cloud: optical; robot teams: z).
      const std::string fromSource =
          std::string("As the source says") + (ctx.session && s.up.empty() ? std::string(" (") + toString(ctx.session->up) + ")" : "");
      const std::pair<std::string, const char*> ups[] = {{"", fromSource.c_str()},
                                                         {"z", "z up (robot teams, ROS, lidar)"},
                                                         {"y", "y up (graphics tools)"},
                                                         {"optical", "optical: y down, z forward (depth cameras)"}};
      for (const auto& [name, label] : ups)
        if (ImGui::MenuItem(label, nullptr, s.up == name)) {
          s.up = name;
          ctx.commands.stateChanged();
        }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Reset camera", "R")) ctx.commands.applyView("reset");
    if (ImGui::MenuItem("Focus", "F")) ctx.commands.applyView("focus");
    ImGui::Separator();
    bool changed = false;
    changed |= ImGui::MenuItem("Trajectories", nullptr, &s.showTrajectories);
    changed |= ImGui::MenuItem("Robot bodies", nullptr, &s.showBodies);
    changed |= ImGui::MenuItem("Floor plane", nullptr, &s.showFloorPlane);
    if (changed) ctx.commands.stateChanged();
    ImGui::Separator();
    ImGui::MenuItem("Data panel", "F7", &s.panels.data);
    ImGui::MenuItem("Filters / Metrics panel", "F8", &s.panels.right);
    ImGui::MenuItem("Timeline", nullptr, &s.panels.timeline);
    ImGui::MenuItem("Log", nullptr, &s.panels.log);
    ImGui::MenuItem("Legend", nullptr, &s.panels.legend);
    ImGui::MenuItem("Tool strip", nullptr, &s.panels.toolStrip);
    ImGui::MenuItem("Status bar", nullptr, &s.panels.statusBar);
    // The right panel's editor, map and live tabs, opened from here too.
    if (ImGui::BeginMenu("Right panel tab")) {
      const std::pair<const char*, RightTab> tabs[] = {{"Spotlights", RightTab::Spotlights},
                                                       {"Colour blocks", RightTab::ColourBlocks},
                                                       {"Runs", RightTab::Runs},
                                                       {"Map", RightTab::Map},
                                                       {"Connect (live robots)", RightTab::Connect}};
      for (const auto& [label, t] : tabs) {
        if (t == RightTab::Connect && !ctx.connectTab) continue;  // a build without ROS
        if (ImGui::MenuItem(label, nullptr, s.panels.right && s.rightTab == t)) {
          s.panels.right = true;
          s.rightTab = t;
          ctx.selectTab = true;  // the panel (drawn after the menu) opens it this frame
        }
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Filters", ctx.session != nullptr)) {
    for (const auto& name : filterNames()) {
      if (name == "pipeline") continue;  // needs stages: edited in the Filters tab later
      if (ImGui::MenuItem(name.c_str())) {
        s.filterName = name;
        ctx.commands.runFilter(name);
      }
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Shortcuts", "F1", &s.panels.help);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace ghostlab::ui
