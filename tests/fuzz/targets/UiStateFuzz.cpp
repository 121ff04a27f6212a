// UI state JSON (`render --ui-state FILE`, `ghostlab --ui-state FILE`, recordings' start state).
#include "tests/fuzz/FuzzSupport.h"
#include "ui/state/AppState.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::ui::appStateFromJson(text, "state.json"); });
}
