#include "io/AssetPaths.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace ghostlab::io {

namespace fs = std::filesystem;

fs::path assetsDir() {
  if (const char* env = std::getenv("GHOSTLAB_ASSETS"); env && *env) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "ghostlab" / "assets";
    if (fs::is_directory(installed, ec)) return installed;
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
