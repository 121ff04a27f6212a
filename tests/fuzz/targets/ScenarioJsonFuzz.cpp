// Scenario JSON (`simulate --scenario FILE`, `sim:FILE` paths).
#include "io/ScenarioReader.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::parseScenario(text, "scenario.json"); });
}
