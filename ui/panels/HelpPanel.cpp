// Help: every shortcut and mouse gesture, from the same table the window acts on.
#include <imgui.h>

#include "ui/app/Shortcuts.h"
#include "ui/tools/LabelingShortcuts.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawHelpPanel(PanelContext& ctx) {
  if (!ctx.state.panels.help) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
  if (ImGui::Begin("Help: shortcuts", &ctx.state.panels.help, ImGuiWindowFlags_NoSavedSettings)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableSetupColumn("Keys", ImGuiTableColumnFlags_WidthFixed, 150);
      ImGui::TableSetupColumn("Action");
      ImGui::TableHeadersRow();
      for (const auto& g : gestures()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(g.input.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(g.description.c_str());
      }
      for (const auto& [input, description] : labelGestures()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(input.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(description.c_str());
      }
      for (const auto& s : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.description.c_str());
      }
      for (const auto& s : labelShortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.description.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
