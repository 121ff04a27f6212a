#pragma once
// Clicking an ImGui button of the real Viewer the way a user does: the pointer moves along a
// row of the window until ImGui's own hover test reports the button, then the left button is
// pressed and released there (one mouse state a frame). No pixel positions are written into
// the tests, so a change of wording or layout moves the click with the button.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <initializer_list>
#include <vector>

#include "ui/state/InputEvent.h"
#include "ui/app/Viewer.h"

namespace ghostlab::ui::clicks {

inline constexpr double kDt = 1.0 / 30;

/// The id a button `label` has at the top level of window `w`.
inline ImGuiID buttonId(const ImGuiWindow& w, const char* label) { return ImHashStr(label, 0, w.ID); }

/// The ids a button `label` has at the top level of each tab item (BeginTabItem pushes the
/// tab's id), read from the viewer's ImGui context after a frame.
inline std::vector<ImGuiID> buttonIdsInTabs(const char* label) {
  std::vector<ImGuiID> out;
  ImGuiContext& g = *GImGui;
  for (int i = 0; i < g.TabBars.GetMapSize(); ++i)
    if (ImGuiTabBar* bar = g.TabBars.TryGetMapData(i))
      for (const ImGuiTabItem& t : bar->Tabs) out.push_back(ImHashStr(label, 0, t.ID));
  return out;
}

/// Sweeps the pointer across window `w` at height rowY + each of `offsets`, every `step`
/// pixels, until the hovered item is one of `ids`; then clicks there. False when never hovered.
inline bool clickHovered(Viewer& v, const ImGuiWindow& w, const std::vector<ImGuiID>& ids, float rowY,
                         std::initializer_list<float> offsets = {0.0f}, float step = 4.0f) {
  const float x0 = w.Pos.x + 4.0f, x1 = w.Pos.x + w.Size.x;
  for (const float dy : offsets)
    for (float x = x0; x < x1; x += step) {
      v.frame({InputEvent::move(x, rowY + dy)}, kDt);
      if (std::find(ids.begin(), ids.end(), GImGui->HoveredId) == ids.end()) continue;
      v.frame({InputEvent::button(input::kLeft, input::kPress)}, kDt);
      v.frame({InputEvent::button(input::kLeft, input::kRelease)}, kDt);
      v.frame({}, kDt);
      return true;
    }
  return false;
}

/// The window `title` when it was drawn in the last frame (ImGuiWindow::Active is that
/// frame's state once it is over; WasActive would be the frame before's), else null.
inline const ImGuiWindow* shownWindow(const char* title) {
  const ImGuiWindow* w = ImGui::FindWindowByName(title);
  return w && w->Active ? w : nullptr;
}

}  // namespace ghostlab::ui::clicks
