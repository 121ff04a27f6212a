// Hand labels exchanged as a PCD (x y z label): `ghostlab labels import`. The first two
// bytes of the input are the point count of the session they are imported into.
#include "io/LabelExchange.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t expected = std::size_t(data[0]) | std::size_t(data[1]) << 8;
  const auto file = ghostlab::fuzz::writeInput("labels.pcd", data + 2, size - 2);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::importLabels(file, expected); });
}
