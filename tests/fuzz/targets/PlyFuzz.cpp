// PLY files (ascii and both binary byte orders), read as `ghostlab open` reads a lone cloud.
#include "io/CloudFileReader.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("cloud.ply", data, size);
  return ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::CloudFileReader reader(file);
    ghostlab::FrameData frame;
    ghostlab::PoseSource how;
    while (reader.next(frame, how)) {}
  });
}
