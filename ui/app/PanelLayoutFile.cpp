#include "ui/app/PanelLayoutFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/AtomicFile.h"
#include "ui/app/UserConfigFile.h"

namespace ghostlab::ui {

std::string defaultPanelLayoutFile() { return userConfigFile("layout.json"); }

std::optional<PanelsOpen> readPanelLayout(const std::string& file, std::string& error) {
  error.clear();
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return std::nullopt;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) {
    error = file + ": panel layout not read: cannot read the file";
    return std::nullopt;
  }
  try {
    return panelsFromJson(text.str(), file);
  } catch (const std::exception& e) {
    error = std::string(e.what()) + " (the default layout is used; the file is rewritten on exit)";
    return std::nullopt;
  }
}

std::string writePanelLayout(const std::string& file, const PanelsOpen& panels) {
  if (file.empty()) return {};
  try {
    std::filesystem::create_directories(std::filesystem::path(file).parent_path());
    io::writeFileAtomically(file, panelsToJson(panels) + "\n");
  } catch (const std::exception& e) {
    return file + ": panel layout not saved: " + e.what();
  }
  return {};
}

}  // namespace ghostlab::ui
