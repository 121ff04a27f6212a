// sensor_msgs/PointCloud2 decoding, the part every ROS reader (bags, MCAP, live topics)
// shares. The input lays out the message's header fields, its field list and its data:
//   u32 height, u32 width, u32 point_step, u32 row_step, u8 big_endian, u8 field count,
//   per field: u8 name length, name, u32 offset, u8 datatype, u32 count; then the data.
#include <cstring>

#include "io/ros/PointCloudDecoder.h"
#include "tests/fuzz/FuzzSupport.h"

namespace {
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool take(void* out, std::size_t k) {
    if (n < k) return false;
    std::memcpy(out, p, k);
    p += k;
    n -= k;
    return true;
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  ghostlab::io::CloudView c;
  std::uint8_t bigEndian = 0, fieldCount = 0;
  if (!in.take(&c.height, 4) || !in.take(&c.width, 4) || !in.take(&c.pointStep, 4) || !in.take(&c.rowStep, 4) ||
      !in.take(&bigEndian, 1) || !in.take(&fieldCount, 1))
    return 0;
  c.bigEndian = bigEndian & 1;
  for (int i = 0; i < fieldCount; ++i) {
    ghostlab::io::CloudField f;
    std::uint8_t len = 0;
    if (!in.take(&len, 1) || in.n < len) return 0;
    f.name.assign(reinterpret_cast<const char*>(in.p), len);
    in.p += len;
    in.n -= len;
    if (!in.take(&f.offset, 4) || !in.take(&f.datatype, 1) || !in.take(&f.count, 4)) return 0;
    c.fields.push_back(std::move(f));
  }
  c.data = in.p;
  c.dataSize = in.n;
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::decodePointCloud(c); });
}
