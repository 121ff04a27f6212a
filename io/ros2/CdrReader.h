#pragma once
// Reads a ROS 2 message serialized as classic little-endian CDR (XCDR1, encapsulation
// `00 01 00 00`, what rmw_fastrtps / rmw_cyclonedds write): primitives aligned to their own
// size (8 for float64) counted from the end of the 4-byte encapsulation header, strings as
// uint32 length (with the NUL) + bytes, sequences as uint32 count + elements.
// Throws CdrError when the bytes end before a field or the encapsulation is not CDR_LE.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ghostlab::io::ros2 {

struct CdrError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CdrReader {
 public:
  /// Checks the encapsulation header; throws CdrError for big-endian or unknown kinds.
  CdrReader(const std::uint8_t* data, std::size_t size);

  std::uint8_t u8() { return prim<std::uint8_t>(); }
  bool boolean() { return prim<std::uint8_t>() != 0; }
  std::uint32_t u32() { return prim<std::uint32_t>(); }
  std::int32_t i32() { return prim<std::int32_t>(); }
  float f32() { return prim<float>(); }
  double f64() { return prim<double>(); }
  std::string string();
  /// A sequence's element count, checked against the bytes left at `elementSize` each.
  std::uint32_t sequenceLength(std::size_t elementSize);
  /// `n` raw bytes (a uint8[] payload) without copying; the pointer is into the message.
  const std::uint8_t* bytes(std::size_t n);
  void align(std::size_t n);
  std::size_t remaining() const { return size_ - pos_; }
  /// Where the reader is, counted from the start of the message (header included).
  std::size_t offset() const { return pos_; }

 private:
  template <class T>
  T prim() {
    align(sizeof(T));
    need(sizeof(T), "a field");
    T v;
    std::memcpy(&v, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::size_t n, const char* what) const;

  const std::uint8_t* data_;
  std::size_t size_, pos_ = 4;
};

}  // namespace ghostlab::io::ros2
