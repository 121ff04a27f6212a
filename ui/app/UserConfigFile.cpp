#include "ui/app/UserConfigFile.h"

#include <cstdlib>
#include <filesystem>

namespace ghostlab::ui {

std::string userConfigFile(const char* name) {
  namespace fs = std::filesystem;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return (fs::path(x) / "ghostlab" / name).string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".config" / "ghostlab" / name).string();
  return {};
}

}  // namespace ghostlab::ui
