// Bottom: the collapsible Log of messages and errors (file and reason).
#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawLogPanel(PanelContext& ctx, const PanelRect& r) {
  if (!beginDocked("##log", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    ImGui::End();
    return;
  }
  PanelsOpen& p = ctx.state.panels;
  const std::size_t errors = ctx.log.errorCount();
  const char* arrow = p.logExpanded ? "v Log" : "> Log";
  if (ImGui::SmallButton(arrow)) p.logExpanded = !p.logExpanded;
  ImGui::SameLine();
  if (errors) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%zu error%s", errors, errors == 1 ? "" : "s");
  else ImGui::TextDisabled("%zu messages", ctx.log.entries().size());
  if (!ctx.log.entries().empty()) {
    ImGui::SameLine();
    const auto& last = ctx.log.entries().back();
    ImGui::TextDisabled("| %s", last.text.c_str());
  }
  if (p.logExpanded) {
    ImGui::BeginChild("entries", ImVec2(0, 0), true, ImGuiWindowFlags_HorizontalScrollbar);
    for (const auto& e : ctx.log.entries()) {
      const ImVec4 colour = e.level == LogLevel::Error     ? ImVec4(1, 0.45f, 0.35f, 1)
                            : e.level == LogLevel::Warning ? ImVec4(1, 0.8f, 0.3f, 1)
                                                           : ImVec4(0.85f, 0.85f, 0.85f, 1);
      ImGui::TextColored(colour, "[%6zu] %s", e.frame, e.text.c_str());
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
    ImGui::EndChild();
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
