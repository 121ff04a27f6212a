#include "io/AssetPaths.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace ghostlab::io {

namespace fs = std::filesystem;

fs::path programFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's folder (/proc/self/exe: " + ec.message() + ")");
  return exe.parent_path();
}

fs::path assetsDir() {
  if (const char* env = std::getenv("GHOSTLAB_ASSETS"); env && *env) return fs::path(env);
  try {
    std::error_code ec;
    const fs::path installed = programFolder().parent_path() / "share" / "ghostlab" / "assets";
    if (fs::is_directory(installed, ec)) return installed;
  } catch (const std::runtime_error&) {  // (no /proc: the source tree's)
  }
  return fs::path(GHOSTLAB_SOURCE_ASSETS);
}

fs::path assetPath(const fs::path& relative) {
  const fs::path p = assetsDir() / relative;
  std::error_code ec;
  if (!fs::exists(p, ec)) throw std::runtime_error(p.string() + ": asset not found");
  return p;
}

}  // namespace ghostlab::io
