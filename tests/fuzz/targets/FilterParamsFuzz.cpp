// Filter parameter JSON (`filter --filter FILE`, the Filters tab's load): a filter, a
// pipeline or a union, each with its parameters.
#include "io/FilterParamsReader.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("filter.json", data, size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::readFilterParams(file); });
}
