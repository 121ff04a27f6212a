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

inline ImVec4 toImColour(const Rgb8& c) { return ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f); }

}  // namespace ghostlab::ui
