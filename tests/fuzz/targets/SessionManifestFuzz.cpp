// A session's manifest.json (robots, room, frames, label files).
#include "io/SessionManifest.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("manifest.json", data, size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::readManifest(file); });
}
