#pragma once
// Writes a ROS 2 message as little-endian classic CDR (XCDR1): the encapsulation header
// `00 01 00 00`, then primitives aligned to their size counted from after the header,
// strings as uint32 length (with the NUL) + bytes + NUL, sequences as uint32 count + elements.
// The inverse of CdrReader.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace ghostlab::io::ros2 {

class CdrWriter {
 public:
  CdrWriter() { buf_ = {0x00, 0x01, 0x00, 0x00}; }
  void u8(std::uint8_t v) { prim(v); }
  void boolean(bool v) { prim(std::uint8_t(v ? 1 : 0)); }
  void u32(std::uint32_t v) { prim(v); }
  void i32(std::int32_t v) { prim(v); }
  void f32(float v) { prim(v); }
  void f64(double v) { prim(v); }
  void string(const std::string& s) {
    u32(std::uint32_t(s.size() + 1));
    buf_.insert(buf_.end(), s.begin(), s.end());
    buf_.push_back(0);
  }
  void sequenceLength(std::size_t n) { u32(std::uint32_t(n)); }
  void bytes(const std::uint8_t* p, std::size_t n) { buf_.insert(buf_.end(), p, p + n); }
  /// Room for `n` raw bytes at the end, returned for the caller to fill.
  std::uint8_t* reserve(std::size_t n) {
    const std::size_t at = buf_.size();
    buf_.resize(at + n);
    return buf_.data() + at;
  }
  const std::vector<std::uint8_t>& data() const { return buf_; }

 private:
  template <class T>
  void prim(T v) {
    const std::size_t rel = buf_.size() - 4;
    buf_.insert(buf_.end(), (sizeof(T) - rel % sizeof(T)) % sizeof(T), std::uint8_t(0));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    buf_.insert(buf_.end(), raw, raw + sizeof(T));
  }
  std::vector<std::uint8_t> buf_;
};

}  // namespace ghostlab::io::ros2
