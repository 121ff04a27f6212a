#pragma once
// A docked panel: an ImGui window fixed at a rectangle, no move/resize/collapse.
#include <imgui.h>

#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

inline bool beginDocked(const char* name, const PanelRect& r, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
  constexpr ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                     ImGuiWindowFlags_NoBringToFrontOnFocus;
  return ImGui::Begin(name, nullptr, flags | extra);
}

/// The widths of a button and of a checkbox with `label`, as ImGui will draw them.
inline float buttonWidth(const char* label) { return ImGui::CalcTextSize(label).x + 2 * ImGui::GetStyle().FramePadding.x; }
inline float checkboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}
/// Puts the next item (`width` pixels) on the last one's line when it fits before `right`
/// (screen x; by default the window's content edge), else on a line of its own: a row of
/// widgets wraps in a narrow panel instead of running off its edge.
inline void sameLineIfFits(float width, float right = -1) {
  if (right < 0) right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

inline ImVec4 toImColour(const Rgb8& c) { return ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f); }

}  // namespace ghostlab::ui
