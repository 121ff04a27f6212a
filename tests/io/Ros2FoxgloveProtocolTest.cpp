// The Foxglove WebSocket protocol's frames as GhostLab parses and builds them: the server's
// JSON messages and binary Message Data, the client's subscribe; bad frames refused in one
// line. (The client against a real server: tests/app/Ros2LiveCommandTest.cpp.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/ros2/FoxgloveProtocol.h"

using namespace ghostlab::io::ros2;

namespace {

TEST(FoxgloveProtocol, AdvertiseAndUnadvertise) {
  const FoxgloveServerText a = parseFoxgloveText(
      R"({"op":"advertise","channels":[{"id":7,"topic":"/r1/points","encoding":"cdr",)"
      R"("schemaName":"sensor_msgs/msg/PointCloud2","schema":"uint32 height","schemaEncoding":"ros2msg"}]})");
  ASSERT_EQ(a.op, FoxgloveServerText::Op::Advertise);
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].id, 7u);
  EXPECT_EQ(a.channels[0].topic, "/r1/points");
  EXPECT_EQ(a.channels[0].schemaName, "sensor_msgs/msg/PointCloud2");
  EXPECT_EQ(a.channels[0].schemaEncoding, "ros2msg");
  const FoxgloveServerText u = parseFoxgloveText(R"({"op":"unadvertise","channelIds":[7,9]})");
  EXPECT_EQ(u.op, FoxgloveServerText::Op::Unadvertise);
  EXPECT_EQ(u.channelIds, (std::vector<std::uint32_t>{7, 9}));
  const FoxgloveServerText s = parseFoxgloveText(R"({"op":"status","level":2,"message":"boom"})");
  EXPECT_EQ(s.statusLevel, 2);
  EXPECT_EQ(s.statusMessage, "boom");
  EXPECT_EQ(parseFoxgloveText(R"({"op":"serverInfo","name":"bridge","capabilities":[]})").name, "bridge");
  EXPECT_EQ(parseFoxgloveText(R"({"op":"parameterValues","parameters":[]})").op, FoxgloveServerText::Op::Other);
}

TEST(FoxgloveProtocol, BadTextFramesAreOneLineErrors) {
  auto err = [](const std::string& t) {
    try {
      parseFoxgloveText(t);
    } catch (const FoxgloveProtocolError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err("not json").find("text message is not JSON"), std::string::npos);
  EXPECT_EQ(err(R"({"x":1})"), "text message without an 'op'");
  EXPECT_EQ(err(R"({"op":"advertise","channels":[{"id":1,"topic":"/a","encoding":"cdr"}]})"),
            "advertise message without 'schemaName'");
  EXPECT_EQ(err(R"({"op":"advertise","channels":[{"id":"one","topic":"/a","encoding":"cdr","schemaName":"x"}]})"),
            "advertise message: 'id' has the wrong type");
  // A float or an out-of-range number is no channel id (nlohmann converted -3.2 unchecked:
  // undefined behaviour, a fuzz finding).
  EXPECT_EQ(err(R"({"op":"unadvertise","channelIds":[-3.2]})"), "unadvertise message: 'channelIds' is not a whole number in range");
  EXPECT_EQ(err(R"({"op":"unadvertise","channelIds":[4294967296]})"), "unadvertise message: 'channelIds' is not a whole number in range");
}

TEST(FoxgloveProtocol, BinaryMessageData) {
  std::vector<std::uint8_t> f{1, 0x2a, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 0xaa, 0xbb};
  FoxgloveMessageData d;
  ASSERT_TRUE(parseFoxgloveBinary(f.data(), f.size(), d));
  EXPECT_EQ(d.subscription, 42u);
  EXPECT_EQ(d.receiveTime, 0x0807060504030201ull);
  ASSERT_EQ(d.size, 2u);
  EXPECT_EQ(d.data[0], 0xaa);
  const std::vector<std::uint8_t> time{2, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_FALSE(parseFoxgloveBinary(time.data(), time.size(), d));  // a Time frame: not a message
  const std::vector<std::uint8_t> cut{1, 0, 0};
  EXPECT_THROW(parseFoxgloveBinary(cut.data(), cut.size(), d), FoxgloveProtocolError);
  EXPECT_THROW(parseFoxgloveBinary(cut.data(), 0, d), FoxgloveProtocolError);
}

TEST(FoxgloveProtocol, Subscribe) {
  const auto j = nlohmann::json::parse(foxgloveSubscribe({{1, 7}, {2, 9}}));
  EXPECT_EQ(j["op"], "subscribe");
  EXPECT_EQ(j["subscriptions"][1]["id"], 2);
  EXPECT_EQ(j["subscriptions"][1]["channelId"], 9);
  EXPECT_EQ(nlohmann::json::parse(foxgloveUnsubscribe({3}))["subscriptionIds"][0], 3);
  EXPECT_EQ(foxgloveSubprotocols().front(), "foxglove.sdk.v1");
  EXPECT_EQ(foxgloveSubprotocols().back(), "foxglove.websocket.v1");
}

}  // namespace
