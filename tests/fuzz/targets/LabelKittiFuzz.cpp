// SemanticKITTI .label files (one little-endian uint32 per point). The first two bytes
// of the input are the point count the session expects, the rest is the file.
#include "io/LabelFile.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t expected = std::size_t(data[0]) | std::size_t(data[1]) << 8;
  const auto file = ghostlab::fuzz::writeInput("hand.label", data + 2, size - 2);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::readLabelFile(file, expected); });
}
