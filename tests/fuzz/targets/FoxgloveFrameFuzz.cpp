// Foxglove WebSocket frames as a live server sends them: the first byte says text (JSON:
// serverInfo, advertise, status, ...) or binary (a message data frame); the rest is the frame.
#include <string>

#include "io/ros2/FoxgloveProtocol.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  return ghostlab::fuzz::readOrRefuse([&] {
    if (data[0] & 1) {
      ghostlab::io::ros2::FoxgloveMessageData m;
      ghostlab::io::ros2::parseFoxgloveBinary(data + 1, size - 1, m);
    } else {
      ghostlab::io::ros2::parseFoxgloveText(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
    }
  });
}
