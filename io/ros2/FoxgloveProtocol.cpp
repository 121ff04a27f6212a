#include "io/ros2/FoxgloveProtocol.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/JsonReader.h"

namespace ghostlab::io::ros2 {

namespace {

using nlohmann::json;

template <class T>
T field(const json& j, const char* key, const char* op) {
  if (!j.contains(key)) throw FoxgloveProtocolError(std::string(op) + " message without '" + key + "'");
  const json& v = j.at(key);
  // nlohmann converts a float like -3.2 or 1e20 to an integer type unchecked: undefined
  // behaviour (a fuzz finding, regressions/foxglove_frame).
  if (!numbersFit<T>(v)) throw FoxgloveProtocolError(std::string(op) + " message: '" + key + "' is not a whole number in range");
  try {
    return v.get<T>();
  } catch (const json::exception&) {
    throw FoxgloveProtocolError(std::string(op) + " message: '" + key + "' has the wrong type");
  }
}

}  // namespace

FoxgloveServerText parseFoxgloveText(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw FoxgloveProtocolError(std::string("text message is not JSON (") + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("op") || !j["op"].is_string())
    throw FoxgloveProtocolError("text message without an 'op'");
  FoxgloveServerText m;
  const std::string op = j["op"];
  if (op == "serverInfo") {
    m.op = FoxgloveServerText::Op::ServerInfo;
    m.name = j.value("name", std::string());
  } else if (op == "status") {
    m.op = FoxgloveServerText::Op::Status;
    m.statusLevel = field<int>(j, "level", "status");
    m.statusMessage = field<std::string>(j, "message", "status");
  } else if (op == "advertise") {
    m.op = FoxgloveServerText::Op::Advertise;
    const json chans = field<json>(j, "channels", "advertise");
    if (!chans.is_array()) throw FoxgloveProtocolError("advertise message: 'channels' is not a list");
    for (const json& c : chans) {
      FoxgloveChannel ch;
      ch.id = field<std::uint32_t>(c, "id", "advertise");
      ch.topic = field<std::string>(c, "topic", "advertise");
      ch.encoding = field<std::string>(c, "encoding", "advertise");
      ch.schemaName = field<std::string>(c, "schemaName", "advertise");
      ch.schema = c.value("schema", std::string());
      ch.schemaEncoding = c.value("schemaEncoding", std::string());
      m.channels.push_back(std::move(ch));
    }
  } else if (op == "unadvertise") {
    m.op = FoxgloveServerText::Op::Unadvertise;
    m.channelIds = field<std::vector<std::uint32_t>>(j, "channelIds", "unadvertise");
  } else {
    m.name = op;
  }
  return m;
}

bool parseFoxgloveBinary(const std::uint8_t* data, std::size_t size, FoxgloveMessageData& out) {
  if (size == 0) throw FoxgloveProtocolError("empty binary message");
  if (data[0] != 0x01) return false;
  if (size < 13)
    throw FoxgloveProtocolError("Message Data of " + std::to_string(size) + " bytes is shorter than its 13-byte header");
  std::memcpy(&out.subscription, data + 1, 4);
  std::memcpy(&out.receiveTime, data + 5, 8);
  out.data = data + 13;
  out.size = size - 13;
  return true;
}

std::string foxgloveSubscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subscriptions) {
  json subs = json::array();
  for (const auto& [id, channel] : subscriptions) subs.push_back({{"id", id}, {"channelId", channel}});
  return json{{"op", "subscribe"}, {"subscriptions", subs}}.dump();
}

std::string foxgloveUnsubscribe(const std::vector<std::uint32_t>& ids) {
  return json{{"op", "unsubscribe"}, {"subscriptionIds", ids}}.dump();
}

}  // namespace ghostlab::io::ros2
