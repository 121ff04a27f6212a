#pragma once
// What the MCAP reader and writer share from the specification: the magic bytes that open and
// close a file, and the CRC-32 its records carry (zlib's, fed in pieces: zlib takes a uInt
// length).
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <zlib.h>

namespace ghostlab::io::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

/// The CRC-32 of `crc` continued over n bytes at p.
inline std::uint32_t crcOf(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const std::size_t step = std::min<std::size_t>(n, 1u << 30);
    crc = std::uint32_t(::crc32(crc, p, uInt(step)));
    p += step;
    n -= step;
  }
  return crc;
}

}  // namespace ghostlab::io::mcap
