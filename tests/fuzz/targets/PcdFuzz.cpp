// PCD files, header and body, in all three encodings (ascii, binary, binary_compressed),
// read the way `ghostlab open` reads a lone cloud: the table, then its points.
#include "io/CloudFileReader.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("cloud.pcd", data, size);
  return ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::CloudFileReader reader(file);
    ghostlab::FrameData frame;
    ghostlab::PoseSource how;
    while (reader.next(frame, how)) {}
  });
}
