#include "ui/app/RecentFiles.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/AtomicFile.h"
#include "ui/app/UserConfigFile.h"

namespace ghostlab::ui {

std::string RecentFiles::defaultFile() { return userConfigFile("recent.json"); }

RecentFiles::RecentFiles(std::string file) : file_(file == "-" ? "" : file.empty() ? defaultFile() : std::move(file)) {
  if (file_.empty() || !std::filesystem::exists(file_)) return;
  try {
    std::ifstream f(file_);
    std::stringstream s;
    s << f.rdbuf();
    items_ = nlohmann::json::parse(s.str()).at("recent").get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    loadError_ = file_ + ": recent files not read: " + e.what();
    items_.clear();
  }
}

std::string RecentFiles::add(const std::string& source) {
  if (source.empty()) return {};
  items_.erase(std::remove(items_.begin(), items_.end(), source), items_.end());
  items_.insert(items_.begin(), source);
  if (items_.size() > 12) items_.resize(12);
  if (file_.empty()) return {};
  try {
    std::filesystem::create_directories(std::filesystem::path(file_).parent_path());
    io::writeFileAtomically(file_, nlohmann::json{{"recent", items_}}.dump(2));
  } catch (const std::exception& e) {
    return file_ + ": recent files not saved: " + e.what();
  }
  return {};
}

}  // namespace ghostlab::ui
