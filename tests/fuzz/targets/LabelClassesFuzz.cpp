// Label class files (`ghostlab --classes FILE`): names, roles, ids, colours and keys.
#include "io/LabelClassFile.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("classes.json", data, size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::readLabelClasses(file); });
}
