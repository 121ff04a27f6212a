// The two questions about hand labels: recover the autosaved labels found on opening (newer
// than the saved ones), and what to do with unsaved labels before quitting or opening
// another source (save, discard, stay).
#include <chrono>
#include <cstdio>
#include <ctime>

#include <imgui.h>

#include "ui/panels/Panels.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
void resume(PanelContext& ctx, const std::string& what) {
  if (what == "quit") ctx.commands.quit();
  else ctx.commands.open(what == "demo" ? "" : what);
}

std::string when(std::filesystem::file_time_type t) {
  const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      t - std::filesystem::file_time_type::clock::now() + std::chrono::system_clock::now());
  const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::localtime(&tt));
  return b;
}
}  // namespace

void drawLabelPrompts(PanelContext& ctx) {
  if (!ctx.labeling) return;
  LabelingTools& lt = *ctx.labeling;
  const LabelPrompt p = lt.prompt();
  if (p == LabelPrompt::None) return;
  const char* title = p == LabelPrompt::Recover ? "Recover labels?" : "Unsaved labels";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) return;
  if (p == LabelPrompt::Recover) {
    const auto& offer = *lt.recoveryOffer();
    ImGui::Text("Labels autosaved at %s are newer than the saved ones.", when(offer.written).c_str());
    ImGui::TextDisabled("%s", offer.file.string().c_str());
    // Recover is the default answer: Enter gives it as the button does (ImGui 1.86: keys
    // through the KeyMap).
    if (ImGui::Button("Recover") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false)) {
      lt.acceptRecovery();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      lt.declineRecovery();
      ImGui::CloseCurrentPopup();
    }
  } else {
    ImGui::Text("The hand labels have unsaved changes.");
    if (ImGui::Button("Save")) {
      const bool saved = lt.save();
      ImGui::CloseCurrentPopup();
      if (auto what = lt.answerLeaving(saved)) resume(ctx, *what);
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) {
      ImGui::CloseCurrentPopup();
      if (auto what = lt.answerLeaving(true)) resume(ctx, *what);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      lt.answerLeaving(false);
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::EndPopup();
}

}  // namespace ghostlab::ui
