#include "io/ros2/ZstdFileCopy.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>
#include <zstd.h>

namespace ghostlab::io::ros2 {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

/// A folder of our own in `dir`, so the copy's name can be the original's.
std::filesystem::path makeFolder(const std::filesystem::path& dir) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path base = dir.empty() ? std::filesystem::temp_directory_path() : dir;
  for (;;) {
    const auto f = base / ("ghostlab-rosbag2-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::error_code ec;
    if (std::filesystem::create_directory(f, ec)) return f;
    if (ec) throw std::runtime_error(base.string() + ": cannot make a temporary folder (" + ec.message() + ")");
  }
}

}  // namespace

ZstdFileCopy::ZstdFileCopy(const std::filesystem::path& compressed, const std::filesystem::path& dir) {
  const std::string where = compressed.string();
  File in(std::fopen(compressed.c_str(), "rb"));
  if (!in) throw std::runtime_error(where + ": cannot open (" + std::strerror(errno) + ")");
  folder_ = makeFolder(dir);
  std::string name = compressed.filename().string();
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".zstd") == 0) name.resize(name.size() - 5);
  path_ = folder_ / name;
  try {
    File out(std::fopen(path_.c_str(), "wb"));
    if (!out) throw std::runtime_error(where + ": cannot write its decompressed copy " + path_.string());
    std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), &ZSTD_freeDCtx);
    std::vector<std::uint8_t> ib(ZSTD_DStreamInSize()), ob(ZSTD_DStreamOutSize());
    std::size_t ret = 0;
    bool any = false;
    for (;;) {
      const std::size_t got = std::fread(ib.data(), 1, ib.size(), in.get());
      if (got == 0) {
        if (std::ferror(in.get())) throw std::runtime_error(where + ": read failed");
        break;
      }
      any = true;
      ZSTD_inBuffer src{ib.data(), got, 0};
      while (src.pos < src.size) {
        ZSTD_outBuffer dst{ob.data(), ob.size(), 0};
        ret = ZSTD_decompressStream(ctx.get(), &dst, &src);
        if (ZSTD_isError(ret))
          throw std::runtime_error(where + ": not zstd data or damaged (" + ZSTD_getErrorName(ret) + ")");
        if (dst.pos > 0 && std::fwrite(ob.data(), 1, dst.pos, out.get()) != dst.pos)
          throw std::runtime_error(where + ": writing its decompressed copy failed (" + std::strerror(errno) +
                                   "): the temporary folder " + folder_.parent_path().string() + " may be full");
        size_ += dst.pos;
      }
    }
    if (!any) throw std::runtime_error(where + ": empty file, not zstd data");
    if (ret != 0) throw std::runtime_error(where + ": zstd data cut short (the last frame is incomplete)");
    if (std::fflush(out.get()) != 0)
      throw std::runtime_error(where + ": writing its decompressed copy failed (" + std::strerror(errno) + ")");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
    throw;
  }
}

ZstdFileCopy::~ZstdFileCopy() {
  std::error_code ec;
  std::filesystem::remove_all(folder_, ec);
}

}  // namespace ghostlab::io::ros2
