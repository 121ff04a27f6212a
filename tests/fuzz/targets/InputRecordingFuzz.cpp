// Input recordings (`ghostlab --replay FILE`): the window's events, frame by frame.
#include "tests/fuzz/FuzzSupport.h"
#include "ui/app/InputRecording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return ghostlab::fuzz::readOrRefuse([&] {
    const ghostlab::ui::InputRecording r = ghostlab::ui::parseRecording(text, "recording.json");
    for (std::uint64_t f = 0; f < 8; ++f) (void)r.eventsOf(f);
  });
}
