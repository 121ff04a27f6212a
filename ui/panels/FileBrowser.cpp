// File browser: a path field (focused when the browser opens, its text selected, so a path
// can be typed at once), the entries of the current folder (folders first, session and
// benchmark folders marked; .pcd, .ply, .bag, .json), and the recent files. "Open" or Enter
// opens the path: a file, a session or benchmark folder; any other folder is entered.
// Double-click opens a file or a session/benchmark folder and enters any other folder.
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
  // The folder's entries as last read (a folder of 10,000 frame files is not re-read and
  // sorted on every frame): read again when the folder changes or kRelistSeconds pass.
  struct Entry {
    fs::directory_entry entry;
    const char* kind = nullptr;  // folderKind of a folder
  };
  std::string listed;
  double listedAt = -1e9;
  std::vector<Entry> entries;
  std::string listError;
};
constexpr double kRelistSeconds = 2.0;
BrowserState& browser() {  // one browser a process: it is a modal panel of the one window
  static BrowserState b;
  return b;
}

bool openable(const fs::directory_entry& e) {
  if (e.is_directory()) return true;
  std::string ext = e.path().extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".pcd" || ext == ".ply" || ext == ".bag" || ext == ".mcap" || ext == ".db3" || ext == ".json";
}

/// "session" for a GhostLab session folder, "benchmark" for a KTH DynamicMap folder,
/// "rosbag2" for a ROS 2 log folder (the markers io/PathOpener opens them by), else nullptr:
/// a folder to look into.
const char* folderKind(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_regular_file(dir / "manifest.json", ec)) return "session";
  if (fs::is_directory(dir / "pcd", ec)) return "benchmark";
  if (fs::is_regular_file(dir / "metadata.yaml", ec)) return "rosbag2";
  return nullptr;
}

void relist(BrowserState& b) {
  b.entries.clear();
  b.listError.clear();
  std::error_code ec;
  for (fs::directory_iterator it(b.folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec))
    if (openable(*it) && it->path().filename().string()[0] != '.')
      b.entries.push_back({*it, it->is_directory() ? folderKind(it->path()) : nullptr});
  if (ec) b.listError = b.folder + ": " + ec.message();
  std::sort(b.entries.begin(), b.entries.end(), [](const auto& x, const auto& y) {
    if (x.entry.is_directory() != y.entry.is_directory()) return x.entry.is_directory();
    return x.entry.path().filename() < y.entry.path().filename();
  });
  b.listed = b.folder;
  b.listedAt = ImGui::GetTime();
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
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("##path", &b.path, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
  ImGui::SameLine();
  auto openPath = [&](const std::string& p) {
    ctx.commands.open(p);
    ctx.state.panels.fileBrowser = false;
  };
  if (ImGui::Button("Open", ImVec2(-1, 0)) || enter) {
    std::error_code ec;
    if (fs::is_directory(b.path, ec) && !folderKind(b.path) && fs::path(b.path) != fs::path(b.folder))
      b.folder = b.path;  // navigate
    else openPath(b.path);
  }
  ImGui::BeginChild("entries", ImVec2(ImGui::GetContentRegionAvail().x * 0.62f, 0), true);
  if (ImGui::Selectable("..")) {
    b.folder = fs::path(b.folder).parent_path().string();
    b.path = b.folder;
  }
  if (b.listed != b.folder || ImGui::GetTime() - b.listedAt > kRelistSeconds) relist(b);
  if (!b.listError.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", b.listError.c_str());
  std::string enterFolder, openNow;  // acted on after the loop: it reads b.entries
  for (const auto& [e, kind] : b.entries) {
    const std::string name = e.path().filename().string() + (e.is_directory() ? "/" : "") +
                             (kind ? std::string("  (") + kind + ")" : std::string());
    if (ImGui::Selectable(name.c_str(), b.path == e.path().string(), ImGuiSelectableFlags_AllowDoubleClick)) {
      b.path = e.path().string();
      if (ImGui::IsMouseDoubleClicked(0)) (e.is_directory() && !kind ? enterFolder : openNow) = b.path;
    }
  }
  if (!enterFolder.empty()) b.folder = enterFolder;
  if (!openNow.empty()) openPath(openNow);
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
