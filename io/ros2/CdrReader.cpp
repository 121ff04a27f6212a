#include "io/ros2/CdrReader.h"

#include <cstdio>

namespace ghostlab::io::ros2 {

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE 754 floats expected");

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
  if (size < 4) throw CdrError("CDR message of " + std::to_string(size) + " bytes has no encapsulation header");
  // Byte 0 is 0 for the plain and parameter-list kinds; byte 1's low bit is the byte order.
  const unsigned kind = unsigned(data[0]) << 8 | data[1];
  if (kind == 0x0000 || kind == 0x0002)
    throw CdrError("big-endian CDR (encapsulation " + std::to_string(kind) + "), only little-endian CDR is read");
  if (kind != 0x0001) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%04x", kind);
    throw CdrError(std::string("unsupported CDR encapsulation 0x") + hex + " (only CDR_LE 0x0001 is read)");
  }
}

void CdrReader::need(std::size_t n, const char* what) const {
  if (n > size_ - pos_)
    throw CdrError("CDR ends at byte " + std::to_string(size_) + ", " + what + " of " + std::to_string(n) +
                   " bytes at byte " + std::to_string(pos_) + " does not fit (message shorter than its fields)");
}

void CdrReader::align(std::size_t n) {
  const std::size_t rel = pos_ - 4;
  const std::size_t pad = (n - rel % n) % n;
  if (pad > size_ - pos_) need(pad + 1, "alignment padding");
  pos_ += pad;
}

std::string CdrReader::string() {
  const std::uint32_t n = u32();
  need(n, "a string");
  if (n == 0) return {};
  std::string s(reinterpret_cast<const char*>(data_ + pos_), n - 1);  // drop the NUL
  pos_ += n;
  return s;
}

std::uint32_t CdrReader::sequenceLength(std::size_t elementSize) {
  const std::uint32_t n = u32();
  if (elementSize > 0 && n > remaining() / elementSize)
    throw CdrError("CDR sequence of " + std::to_string(n) + " elements at byte " + std::to_string(pos_) +
                   " is longer than the " + std::to_string(remaining()) + " bytes left (message shorter than its fields)");
  return n;
}

const std::uint8_t* CdrReader::bytes(std::size_t n) {
  need(n, "a byte array");
  const std::uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

}  // namespace ghostlab::io::ros2
