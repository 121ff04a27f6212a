// Help: every shortcut and mouse gesture, from the same table the window acts on.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "ui/state/Shortcuts.h"
#include "ui/tools/LabelingShortcuts.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawHelpPanel(PanelContext& ctx) {
  if (!ctx.state.panels.help) return;
  struct Row {
    const std::string& keys;
    const std::string& action;
  };
  std::vector<Row> rows;
  for (const auto& g : gestures()) rows.push_back({g.input, g.description});
  for (const auto& [input, description] : labelGestures()) rows.push_back({input, description});
  for (const auto& sc : shortcuts()) rows.push_back({sc.keys, sc.description});
  const std::vector<LabelShortcut> labelKeys = labelShortcuts(ctx.session ? ctx.session->classes() : LabelClasses::builtIn());
  for (const auto& sc : labelKeys) rows.push_back({sc.keys, sc.description});
  // As wide as its longest rows, so no key or action is cut; on a smaller window the
  // actions wrap and the table scrolls.
  float keysW = 0, actionW = 0;
  for (const Row& r : rows) {
    keysW = std::max(keysW, ImGui::CalcTextSize(r.keys.c_str()).x);
    actionW = std::max(actionW, ImGui::CalcTextSize(r.action.c_str()).x);
  }
  const ImGuiStyle& style = ImGui::GetStyle();
  const float wanted = keysW + actionW + 4 * style.CellPadding.x + 2 * style.WindowPadding.x + style.ScrollbarSize + 8;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(wanted, vp->Size.x - 40), vp->Size.y - 80), ImGuiCond_Appearing);
  if (ImGui::Begin("Help: shortcuts", &ctx.state.panels.help, ImGuiWindowFlags_NoSavedSettings)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY)) {
      ImGui::TableSetupScrollFreeze(0, 1);
      ImGui::TableSetupColumn("Keys", ImGuiTableColumnFlags_WidthFixed, keysW);
      ImGui::TableSetupColumn("Action", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableHeadersRow();
      for (const Row& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", r.action.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
