#include "ui/tools/LabelFiles.h"


#include "io/AtomicFile.h"
#include "io/LabelFile.h"
#include "io/SessionManifest.h"

namespace ghostlab::ui {

namespace fs = std::filesystem;

namespace {
constexpr const char* kSessionLabels = "labels/hand.label";

std::string fileSafe(std::string s) {
  for (char& c : s)
    if (c == ':' || c == '/' || c == '\\' || c == ' ') c = '-';
  return s;
}
}  // namespace

LabelPaths labelPathsFor(const std::string& source, const fs::path& scratchDir) {
  LabelPaths p;
  std::error_code ec;
  if (source.rfind("sim:", 0) == 0 || source.empty()) {
    if (scratchDir.empty()) return p;
    p.home = scratchDir / fileSafe(source.empty() ? "demo" : source);
  } else {
    p.home = fs::path(source);
    while (p.home.has_parent_path() && p.home.filename().empty()) p.home = p.home.parent_path();  // "dir/"
    p.sessionDirectory = fs::is_regular_file(p.home / "manifest.json", ec);
  }
  p.saved = p.sessionDirectory ? p.home / kSessionLabels : fs::path(p.home.string() + ".hand.label");
  return p;
}

void saveHandLabels(const LabelPaths& paths, const LabelLayer& labels, const LabelClasses& classes) {
  if (paths.sessionDirectory) {
    fs::create_directories(paths.saved.parent_path());
    io::writeLabelFile(paths.saved, labels, classes);
    const fs::path manifest = paths.home / "manifest.json";
    io::SessionManifest m = io::readManifest(manifest);
    if (m.handLabels != kSessionLabels) {
      m.handLabels = kSessionLabels;
      io::writeFileAtomically(manifest, io::formatManifest(m));
    }
    return;
  }
  if (paths.saved.has_parent_path()) fs::create_directories(paths.saved.parent_path());
  io::writeLabelFile(paths.saved, labels, classes);
}

std::optional<LabelLayer> readSavedLabels(const LabelPaths& paths, std::size_t points, const LabelClasses& classes) {
  std::error_code ec;
  if (paths.sessionDirectory || !fs::is_regular_file(paths.saved, ec)) return std::nullopt;
  return io::readLabelFile(paths.saved, points, classes);
}

}  // namespace ghostlab::ui
