// Bottom: the timeline (the cloud as fused up to t), play/pause and speed.
#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawTimelinePanel(PanelContext& ctx, const PanelRect& r) {
  if (!beginDocked("##timeline", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    ImGui::End();
    return;
  }
  TimelinePlayer& p = ctx.player;
  const bool any = ctx.session && p.end() > p.start();
  ImGui::BeginDisabled(!any);
  if (ImGui::Button(p.playing() ? "Pause" : "Play", ImVec2(60, 0))) p.toggle();
  ImGui::SameLine();
  if (ImGui::Button("|<")) p.seek(p.start());
  ImGui::SameLine();
  if (ImGui::Button(">|")) p.seek(p.end());
  ImGui::SameLine();
  float t = float(p.time());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 250);
  if (ImGui::SliderFloat("##t", &t, float(p.start()), float(p.end()), "t = %.2f s")) {
    p.pause();
    p.seek(t);
  }
  ImGui::SameLine();
  float speed = float(p.speed());
  ImGui::SetNextItemWidth(90);
  // A drag field, not a slider: a slider's grab sat over the value's decimal point at 90 px.
  if (ImGui::DragFloat("speed", &speed, 0.02f, 0.25f, 16.0f, "%.2fx",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    p.setSpeed(speed);
  ImGui::SameLine();
  bool loop = p.looping();
  if (ImGui::Checkbox("loop", &loop)) p.setLooping(loop);
  ImGui::EndDisabled();
  if (ctx.session) {
    ImGui::TextDisabled("%.2f s of %.2f s", p.time() - p.start(), p.end() - p.start());
    ImGui::SameLine();
    ImGui::TextDisabled("| drawn %zu points", ctx.stats.drawnPoints);
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
