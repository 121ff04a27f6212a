// Over the 3-D view: the tool strip (orbit and the selection tools rectangle, lasso, brush
// and box; the views), the legend of the colour mode, and running jobs with progress and
// Cancel.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
// NoBringToFrontOnFocus also puts an overlay under every window there is when it first
// appears (ImGui files such windows at the back), so the legend that comes with a loaded
// session does not cover the Help or the file browser opened before it.
constexpr ImGuiWindowFlags kOverlay = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                      ImGuiWindowFlags_NoBringToFrontOnFocus;

/// Draws the tool strip at the view's top left, its buttons in as many rows as the view's
/// width needs (the strip sizes itself, so the view's edge is the limit); returns its
/// bottom edge.
float toolStrip(PanelContext& ctx, const PanelRect& c) {
  float bottom = c.y;
  const float left = c.x + 8;
  const float right = c.x + c.w - 8 - ImGui::GetStyle().WindowPadding.x;
  ImGui::SetNextWindowPos(ImVec2(left, c.y + 8));
  ImGui::SetNextWindowBgAlpha(0.75f);
  if (ImGui::Begin("##tools", nullptr, kOverlay)) {
    struct T {
      const char* label;
      const char* tool;
      const char* tip;
    };
    const T tools[] = {{"Orbit", "orbit", "Orbit the camera (Esc)"},
                       {"Rect", "rectangle", "Rectangle selection (S); Shift adds, Ctrl subtracts"},
                       {"Lasso", "lasso", "Lasso selection (L); Shift adds, Ctrl subtracts"},
                       {"Brush", "brush", "Brush selection (B); the wheel sizes the brush"},
                       {"Box", "box", "3-D box selection (X): drag its footprint on the floor"}};
    bool first = true;
    for (const auto& t : tools) {
      if (!first) sameLineIfFits(buttonWidth(t.label), right);
      first = false;
      const bool on = ctx.state.tools.tool == t.tool;
      if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::Button(t.label)) ctx.state.tools.tool = t.tool;
      if (on) ImGui::PopStyleColor();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.tip);
    }
    sameLineIfFits(ImGui::CalcTextSize("|").x, right);
    ImGui::TextDisabled("|");
    struct B {
      const char* label;
      const char* view;
      const char* tip;
    };
    const B buttons[] = {{"Top", "top", "Top view (8)"},   {"Front", "front", "Front view (5)"},
                         {"Side", "side", "Side view (6)"}, {"Iso", "iso", "Isometric view (7)"},
                         {"Reset", "reset", "Reset camera (R)"}, {"Focus", "focus", "Focus on selection (F)"}};
    for (const auto& b : buttons) {
      sameLineIfFits(buttonWidth(b.label), right);
      if (ImGui::Button(b.label)) ctx.commands.applyView(b.view);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", b.tip);
    }
    // The hint on a line of its own, wrapped at the view's edge.
    ImGui::PushTextWrapPos(std::max(right - ImGui::GetWindowPos().x, 40.0f));
    if (ctx.state.tools.tool == "orbit") ImGui::TextDisabled("orbit: drag, pan: right drag, zoom: wheel");
    else ImGui::TextDisabled("%s: left drag, %s mode%s | pan: right drag", ctx.state.tools.tool.c_str(),
                             ctx.state.tools.mode.c_str(), ctx.state.tools.visibleOnly ? ", visible only" : "");
    if (ctx.labeling && ctx.labeling->review()) {  // the review's progress and keys
      const LabelingTools& lt = *ctx.labeling;
      const int shown = lt.reviewShown();
      const std::string who = shown < 0 ? std::string("the labels under review")
                                        : std::string(1, char('A' + shown)) + "'s labels (" +
                                              std::filesystem::path(lt.review()->state().sources[std::size_t(shown)]).filename().string() + ")";
      ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "Review: %s", lt.reviewProgress().c_str());
      ImGui::TextDisabled("showing %s | N next, Shift+N back, 1 take A, 2 take B, T toggle, Ctrl+class key", who.c_str());
    }
    ImGui::PopTextWrapPos();
    bottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  }
  ImGui::End();
  return bottom;
}

/// An overlay never grows past the view (less a margin): in a view narrower than its
/// content it is cut at the view's edge rather than slid under a panel.
void keepInside(const PanelRect& c) {
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(c.w - 16, 1.0f), std::max(c.h - 16, 1.0f)));
}

void legend(PanelContext& ctx, const PanelRect& c) {
  const bool entries = ctx.legend && !ctx.legend->entries.empty();  // (none: nothing is open)
  if (!entries && ctx.colourError.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(c.x + c.w - 8, c.y + c.h - 8), 0, ImVec2(1, 1));
  keepInside(c);
  ImGui::SetNextWindowBgAlpha(0.75f);
  if (ImGui::Begin("##legend", nullptr, kOverlay)) {
    if (!ctx.colourError.empty()) {
      ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "%s", ctx.colourError.c_str());
      ImGui::TextDisabled("drawn by robot; another mode: C, or View > Colour by");
    } else {
      ImGui::TextUnformatted(ctx.legend->title.c_str());
      for (const auto& e : ctx.legend->entries) {
        ImGui::ColorButton(e.label.c_str(), toImColour(e.colour), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
        ImGui::SameLine();
        ImGui::Text("%-22s %10zu", e.label.c_str(), e.count);
      }
    }
  }
  ImGui::End();
}

/// The running jobs' progress bars, centred under `top` (the tool strip's bottom).
void jobs(PanelContext& ctx, const PanelRect& c, float top) {
  if (ctx.jobs.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(c.x + 0.5f * c.w, top + 8), 0, ImVec2(0.5f, 0));
  keepInside(c);
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("##jobs", nullptr, kOverlay & ~ImGuiWindowFlags_NoNav)) {
    for (const auto& j : ctx.jobs) {
      ImGui::PushID(int(j.id));
      ImGui::TextUnformatted(j.title.c_str());
      char pct[32];
      std::snprintf(pct, sizeof pct, "%.0f %%", 100.0 * j.fraction);
      ImGui::ProgressBar(float(j.fraction), ImVec2(260, 0), pct);
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) ctx.commands.cancelJob(j.id);
      ImGui::PopID();
    }
  }
  ImGui::End();
}
}  // namespace

void drawViewOverlay(PanelContext& ctx, const PanelRect& centre) {
  if (centre.w < 50 || centre.h < 50) return;
  const float stripBottom = ctx.state.panels.toolStrip ? toolStrip(ctx, centre) : centre.y;
  if (ctx.state.panels.legend) legend(ctx, centre);
  jobs(ctx, centre, stripBottom);
}

}  // namespace ghostlab::ui
