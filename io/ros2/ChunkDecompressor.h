#pragma once
// Decompresses an MCAP chunk's records: zstd (a zstd frame), lz4 (an LZ4 frame) or none ("").
// The output size is the chunk's uncompressed_size, checked against what the codec yields.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ghostlab::io::ros2 {

/// Fills `out` (resized to `uncompressedSize`) from `in`. Throws std::runtime_error with the
/// problem (unknown compression, corrupt data, size mismatch) but no file name: the caller
/// names the file and the chunk.
void decompressChunk(const std::string& compression, const std::uint8_t* in, std::size_t inSize,
                     std::uint64_t uncompressedSize, std::vector<std::uint8_t>& out);

/// zstd-compresses `in` (one frame) at `level`.
std::vector<std::uint8_t> compressZstd(const std::uint8_t* in, std::size_t size, int level = 3);

}  // namespace ghostlab::io::ros2
