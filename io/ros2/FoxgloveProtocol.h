#pragma once
// The Foxglove WebSocket protocol (v1; what foxglove_bridge serves), the client's side: the
// server's JSON messages (serverInfo, status, advertise, unadvertise), its binary Message
// Data frames (opcode 1: uint32 subscription id, uint64 receive time in ns, payload), and the
// client's subscribe/unsubscribe. Plain C++17 (the websocket client is built as C++17).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ghostlab::io::ros2 {

/// Subprotocols offered, newest first: newer bridges announce the SDK's name.
inline const std::vector<std::string>& foxgloveSubprotocols() {
  static const std::vector<std::string> p{"foxglove.sdk.v1", "foxglove.websocket.v1"};
  return p;
}

struct FoxgloveProtocolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FoxgloveChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schemaName, schema, schemaEncoding;
};

struct FoxgloveServerText {
  enum class Op { ServerInfo, Status, Advertise, Unadvertise, Other } op = Op::Other;
  std::string name;                       // serverInfo: the server's name; Other: the op
  std::string statusMessage;              // status
  int statusLevel = 0;                    // 0 info, 1 warning, 2 error
  std::vector<FoxgloveChannel> channels;  // advertise
  std::vector<std::uint32_t> channelIds;  // unadvertise
};

/// Parses a server text frame. Throws FoxgloveProtocolError for bad JSON or a known op with
/// missing or mistyped fields (one line, no file: the caller names the server).
FoxgloveServerText parseFoxgloveText(const std::string& text);

struct FoxgloveMessageData {
  std::uint32_t subscription = 0;
  std::uint64_t receiveTime = 0;  // ns
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

/// Parses a server binary frame: true and `out` filled for Message Data, false for the other
/// opcodes (time, service responses, ...). Throws FoxgloveProtocolError when it is truncated
/// or empty.
bool parseFoxgloveBinary(const std::uint8_t* data, std::size_t size, FoxgloveMessageData& out);

/// {"op":"subscribe","subscriptions":[{"id":..,"channelId":..}]}, pairs of (id, channel).
std::string foxgloveSubscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subscriptions);
std::string foxgloveUnsubscribe(const std::vector<std::uint32_t>& subscriptionIds);

}  // namespace ghostlab::io::ros2
