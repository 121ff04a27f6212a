// The inner edge of a docked side panel as a handle. The panels are fixed ImGui windows
// (ImGui's own resizing would also move their outer edges), so the handle is a small
// window of its own over the edge: a grip of kGrip pixels, half over the panel, half over
// the view, that turns the pointer into a resize arrow and draws the edge lit while it is
// hovered or dragged.
#include <imgui.h>

#include <algorithm>

#include "ui/state/AppState.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

namespace {
constexpr float kGrip = 8;
}

bool drawPanelEdge(const char* id, const PanelRect& panel, bool edgeOnRight, float& width, float defaultWidth) {
  const float edge = edgeOnRight ? panel.x + panel.w : panel.x;
  ImGui::SetNextWindowPos(ImVec2(edge - kGrip / 2, panel.y));
  ImGui::SetNextWindowSize(ImVec2(kGrip, panel.h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                     ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoFocusOnAppearing;
  // (Not NoBringToFrontOnFocus: ImGui puts a new window with it behind all the others,
  // so the panel under the grip would take its clicks.)
  bool changed = false;
  if (ImGui::Begin(id, nullptr, flags)) {
    ImGui::InvisibleButton("##edge", ImVec2(kGrip, std::max(1.0f, panel.h)));
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    if (hovered || active) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
      const ImU32 colour = ImGui::GetColorU32(active ? ImGuiCol_SeparatorActive : ImGuiCol_SeparatorHovered);
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(edge - 1, panel.y), ImVec2(edge + 1, panel.y + panel.h), colour);
    }
    if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      width = defaultWidth;
      changed = true;
    } else if (active && ImGui::GetIO().MouseDelta.x != 0) {
      // From the width on screen, not the one asked for: a panel the window squeezed
      // follows the pointer at once instead of after a dead stretch.
      const float dx = ImGui::GetIO().MouseDelta.x;
      width = std::clamp(panel.w + (edgeOnRight ? dx : -dx), kMinSidePanelWidth, kMaxSidePanelWidth);
      changed = true;
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
  return changed;
}

}  // namespace ghostlab::ui
