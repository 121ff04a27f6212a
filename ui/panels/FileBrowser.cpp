// File browser: a path field, the entries of the current folder (folders first; .pcd, .ply,
// .bag and session/benchmark folders), and the recent files. "Open" opens the selected file
// or the current folder (a session or benchmark layout).
#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels/Panels.h"

namespace ghostlab::ui {

namespace fs = std::filesystem;

namespace {
struct BrowserState {
  std::string folder;
  std::string path;  // the text field
  std::string error;
};
BrowserState& browser() {  // one browser a process: it is a modal panel of the one window
  static BrowserState b;
  return b;
}

bool openable(const fs::directory_entry& e) {
  if (e.is_directory()) return true;
  std::string ext = e.path().extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".pcd" || ext == ".ply" || ext == ".bag" || ext == ".json";
}
}  // namespace

void drawFileBrowser(PanelContext& ctx) {
  if (!ctx.state.panels.fileBrowser) return;
  BrowserState& b = browser();
  if (b.folder.empty()) {
    std::error_code ec;
    b.folder = fs::current_path(ec).string();
    b.path = b.folder;
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(620, 440), ImGuiCond_Appearing);
  if (!ImGui::Begin("Open", &ctx.state.panels.fileBrowser, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  ImGui::SetNextItemWidth(-70);
  const bool enter = ImGui::InputText("##path", &b.path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  auto openPath = [&](const std::string& p) {
    ctx.commands.open(p);
    ctx.state.panels.fileBrowser = false;
  };
  if (ImGui::Button("Open", ImVec2(-1, 0)) || enter) {
    std::error_code ec;
    if (fs::is_directory(b.path, ec) && fs::path(b.path) != fs::path(b.folder)) b.folder = b.path;  // navigate
    else openPath(b.path);
  }
  ImGui::BeginChild("entries", ImVec2(ImGui::GetContentRegionAvail().x * 0.62f, 0), true);
  if (ImGui::Selectable("..")) {
    b.folder = fs::path(b.folder).parent_path().string();
    b.path = b.folder;
  }
  std::error_code ec;
  std::vector<fs::directory_entry> entries;
  for (fs::directory_iterator it(b.folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec))
    if (openable(*it) && it->path().filename().string()[0] != '.') entries.push_back(*it);
  if (ec) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s: %s", b.folder.c_str(), ec.message().c_str());
  std::sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) {
    if (x.is_directory() != y.is_directory()) return x.is_directory();
    return x.path().filename() < y.path().filename();
  });
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string() + (e.is_directory() ? "/" : "");
    if (ImGui::Selectable(name.c_str(), b.path == e.path().string(), ImGuiSelectableFlags_AllowDoubleClick)) {
      b.path = e.path().string();
      if (ImGui::IsMouseDoubleClicked(0)) {
        if (e.is_directory()) b.folder = b.path;
        else openPath(b.path);
      }
    }
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("recent", ImVec2(0, 0), true);
  ImGui::TextDisabled("Recent");
  for (const auto& r : ctx.recent)
    if (ImGui::Selectable(r.c_str())) openPath(r);
  if (ctx.recent.empty()) ImGui::TextDisabled("(none yet)");
  ImGui::Separator();
  ImGui::TextDisabled("Simulated teams: type sim:NAME[:SEED]");
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace ghostlab::ui
