#include "io/ros2/ChunkDecompressor.h"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <lz4frame.h>
#include <zstd.h>
#include <zstd_errors.h>

namespace ghostlab::io::ros2 {

namespace {

void zstdDecompress(const std::uint8_t* in, std::size_t inSize, std::vector<std::uint8_t>& out) {
  // One shot into the caller's buffer (its size is the chunk's uncompressed_size): no window
  // buffer of zstd's own and no copy out of it. The frames it holds, one or several, must
  // fill the buffer exactly; more is dstSize_tooSmall. One context per thread, kept.
  thread_local std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  if (!ctx) throw std::runtime_error("zstd: out of memory");
  const std::size_t n = ZSTD_decompressDCtx(ctx.get(), out.data(), out.size(), in, inSize);
  if (ZSTD_getErrorCode(n) == ZSTD_error_dstSize_tooSmall)
    throw std::runtime_error("zstd: decompresses to more than uncompressed_size");
  if (ZSTD_getErrorCode(n) == ZSTD_error_srcSize_wrong) throw std::runtime_error("zstd: data ends inside a frame");
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != out.size())
    throw std::runtime_error("zstd: decompresses to " + std::to_string(n) + " bytes, uncompressed_size says " +
                             std::to_string(out.size()));
}

void lz4Decompress(const std::uint8_t* in, std::size_t inSize, std::vector<std::uint8_t>& out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) throw std::runtime_error("lz4: out of memory");
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(raw, &LZ4F_freeDecompressionContext);
  std::size_t inPos = 0, outPos = 0;
  std::uint8_t extra = 0;
  for (;;) {
    const bool full = outPos == out.size();
    std::uint8_t* dst = full ? &extra : out.data() + outPos;
    std::size_t dstSize = full ? 1 : out.size() - outPos, srcSize = inSize - inPos;
    const std::size_t hint = LZ4F_decompress(ctx.get(), dst, &dstSize, in + inPos, &srcSize, nullptr);
    if (LZ4F_isError(hint)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(hint));
    if (full && dstSize > 0) throw std::runtime_error("lz4: decompresses to more than uncompressed_size");
    if (!full) outPos += dstSize;
    inPos += srcSize;
    if (hint == 0 && inPos == inSize) break;  // last frame complete
    if (srcSize == 0 && dstSize == 0) throw std::runtime_error("lz4: data ends inside a frame");
  }
  if (outPos != out.size())
    throw std::runtime_error("lz4: decompresses to " + std::to_string(outPos) + " bytes, uncompressed_size says " +
                             std::to_string(out.size()));
}

}  // namespace

void decompressChunk(const std::string& compression, const std::uint8_t* in, std::size_t inSize,
                     std::uint64_t uncompressedSize, std::vector<std::uint8_t>& out) {
  if (compression.empty()) {
    if (inSize != uncompressedSize)
      throw std::runtime_error("uncompressed chunk of " + std::to_string(inSize) + " bytes, uncompressed_size says " +
                               std::to_string(uncompressedSize));
    out.assign(in, in + inSize);
    return;
  }
  if (compression != "zstd" && compression != "lz4")
    throw std::runtime_error("unknown chunk compression '" + compression + "' (known: zstd, lz4, none)");
  // A compressor cannot expand data by more than a small factor; refuse absurd claims
  // before allocating (zstd's and lz4's best ratio is far below 1:70000).
  if (uncompressedSize / 70000 > inSize + 1)
    throw std::runtime_error("uncompressed_size " + std::to_string(uncompressedSize) + " is implausible for " +
                             std::to_string(inSize) + " compressed bytes");
  out.resize(std::size_t(uncompressedSize));
  if (compression == "zstd") zstdDecompress(in, inSize, out);
  else lz4Decompress(in, inSize, out);
}

std::vector<std::uint8_t> compressZstd(const std::uint8_t* in, std::size_t size, int level) {
  std::vector<std::uint8_t> out(ZSTD_compressBound(size));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), in, size, level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace ghostlab::io::ros2
