// Label sidecars (<labels>.json): annotator, times, and a merged file's review state.
#include "io/LabelSidecar.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("hand.label.json", data, size);
  return ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::readLabelSidecar(file.parent_path() / file.stem());  // the sidecar of hand.label
  });
}
