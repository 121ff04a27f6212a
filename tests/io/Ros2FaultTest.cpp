// Damaged ROS 2 logs, each written by @mcap/core and then damaged the way a disk, a recorder
// or a foreign tool would: a flipped byte (chunk CRC), a channel with no schema, a message
// whose CDR is shorter than its fields, a big-endian CDR message, a file that is not MCAP.
// Each is one line naming the file (and for a message, its topic and index).
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "io/ros2/McapReader.h"
#include "io/ros2/Ros2Log.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;
using ghostlab::test::TempDir;

namespace {

void flipByteAt(const std::filesystem::path& file, double fraction) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(0, std::ios::end);
  const auto pos = std::streamoff(double(f.tellg()) * fraction);
  f.seekg(pos);
  char c = 0;
  f.read(&c, 1);
  c = char(c ^ 0x5a);
  f.seekp(pos);
  f.write(&c, 1);
}

/// The log opens and reads with one damaged chunk skipped: one warning naming the file, the
/// chunk and its topics, and fewer messages than the whole log (but most of them).
void expectOneChunkSkipped(const io::RecordedLog& log, const std::filesystem::path& file, std::size_t whole,
                           const std::string& problem, bool indexed = true) {
  std::size_t read = 0;
  EXPECT_NO_THROW(read = test::readAll(log));
  const auto w = log.warnings();
  ASSERT_EQ(w.size(), 1u);
  std::cout << "[fault] " << w[0] << "\n";
  EXPECT_EQ(w[0].rfind(file.string() + ": chunk at byte ", 0), 0u) << w[0];
  EXPECT_NE(w[0].find(indexed ? "/points" : "(topics unknown: the log has no index)"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find(problem), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("its messages are skipped, the rest of the log is read"), std::string::npos) << w[0];
  EXPECT_LT(read, whole);
  EXPECT_GT(read, whole / 2);
}

TEST(Ros2Faults, ChunkCrcMismatchIndexedSkipsTheChunk) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "crc.mcap";
  test::writeNodeMcap(file, "--compression none --summary full");
  const std::size_t whole = test::readAll(*io::openRos2Log(file));
  flipByteAt(file, 0.4);  // inside a chunk's records (uncompressed: point bytes)
  const auto log = io::openRos2Log(file);  // the summary is intact: opens
  expectOneChunkSkipped(*log, file, whole, "CRC mismatch");
}

TEST(Ros2Faults, ChunkCrcMismatchScannedSkipsTheChunk) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "crc.mcap";
  test::writeNodeMcap(file, "--compression none --summary none");
  const std::size_t whole = test::readAll(*io::openRos2Log(file));
  flipByteAt(file, 0.4);
  const auto log = io::openRos2Log(file);  // scanned: the chunk is found damaged at open
  expectOneChunkSkipped(*log, file, whole, "CRC mismatch", false);
}

TEST(Ros2Faults, DataSectionCrcMismatchScanned) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "data.mcap";
  test::writeNodeMcap(file, "--unchunked --summary none");
  flipByteAt(file, 0.5);  // inside a Message record's point bytes
  const std::string e = test::errorOf([&] { io::openRos2Log(file); });
  std::cout << "[fault] " << e << "\n";
  EXPECT_NE(e.find(file.string() + ": data section CRC mismatch (Data End says "), std::string::npos) << e;
}

TEST(Ros2Faults, DamagedZstdChunk) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "z.mcap";
  test::writeNodeMcap(file, "--compression zstd --summary full");
  const std::size_t whole = test::readAll(*io::openRos2Log(file));
  flipByteAt(file, 0.3);
  const auto log = io::openRos2Log(file);
  // A flipped byte in zstd data: the frame does not decode, or decodes to bytes the CRC refuses.
  const auto w = [&] {
    test::readAll(*log);
    return log->warnings();
  }();
  ASSERT_EQ(w.size(), 1u);
  const std::string problem = w[0].find("zstd:") != std::string::npos ? "zstd:" : "CRC mismatch";
  expectOneChunkSkipped(*log, file, whole, problem);
}

TEST(Ros2Faults, ChannelWithoutSchemaIsSkippedWithAWarning) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "orphan.mcap";
  const nlohmann::json ex = test::writeNodeMcap(file, "--unchunked --summary none --fault orphan-channel");
  EXPECT_EQ(ex["skipped"], 3);  // the reference reader skips them too
  const auto log = io::openRos2Log(file);
  const auto w = log->warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find(file.string() + ": channel "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("(/ghost9/points) refers to schema 999, which the file does not define: its 2 messages are skipped"),
            std::string::npos) << w[0];
  // The rest of the log reads in full; a type GhostLab does not read is listed and skipped.
  test::expectLogMatches(*log, ex);
  bool blob = false;
  for (const io::TopicInfo& t : log->topics()) {
    EXPECT_NE(t.topic, "/ghost9/points");
    if (t.topic == "/custom/blob") {
      blob = true;
      EXPECT_EQ(t.datatype, "custom_msgs/Blob");
    }
  }
  EXPECT_TRUE(blob);
  auto c = log->read({"/custom/blob"});
  io::LogMessage m;
  ASSERT_TRUE(c->next(m));
  EXPECT_EQ(m.kind, io::LogMessageKind::Other);
  EXPECT_FALSE(c->next(m));
}

TEST(Ros2Faults, CdrShorterThanItsFields) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "short.mcap";
  const nlohmann::json ex = test::writeNodeMcap(file, "--compression lz4 --summary full --fault short-cdr");
  ASSERT_EQ(ex["undecodable"].size(), 1u);  // the reference reader refuses it as well
  const std::string topic = ex["undecodable"][0].get<std::string>().substr(0, ex["undecodable"][0].get<std::string>().find(':'));
  const auto log = io::openRos2Log(file);
  const std::string e = test::errorOf([&] { test::readAll(*log); });
  std::cout << "[fault] " << e << "\n";
  EXPECT_NE(e.find(file.string() + ": " + topic + " message 2 (nav_msgs/Odometry): CDR ends at byte 60"), std::string::npos) << e;
  EXPECT_NE(e.find("message shorter than its fields"), std::string::npos) << e;
}

TEST(Ros2Faults, BigEndianCdr) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const auto file = d / "be.mcap";
  const nlohmann::json ex = test::writeNodeMcap(file, "--compression none --summary none --fault big-endian");
  ASSERT_EQ(ex["undecodable"].size(), 1u);
  const std::string u = ex["undecodable"][0].get<std::string>();
  const std::string topic = u.substr(0, u.find(':'));
  const auto log = io::openRos2Log(file);
  const std::string e = test::errorOf([&] { test::readAll(*log); });
  std::cout << "[fault] " << e << "\n";
  EXPECT_NE(e.find(file.string() + ": " + topic + " message 2 (geometry_msgs/PoseWithCovarianceStamped): big-endian CDR"),
            std::string::npos) << e;
}

TEST(Ros2Faults, NotAnMcapFile) {
  TempDir d;
  std::ofstream(d / "fake.mcap") << "PK\x03\x04 this is a zip, not MCAP";
  std::string e = test::errorOf([&] { io::openRos2Log(d / "fake.mcap"); });
  std::cout << "[fault] " << e << "\n";
  EXPECT_EQ(e, (d / "fake.mcap").string() + ": not an MCAP file (no MCAP magic at the start)");
  std::ofstream(d / "tiny.mcap") << "\x89MC";
  e = test::errorOf([&] { io::openRos2Log(d / "tiny.mcap"); });
  EXPECT_NE(e.find("not an MCAP file"), std::string::npos) << e;
}

TEST(Ros2Datatype, Ros2NamesInRos1Spelling) {
  EXPECT_EQ(io::rosDatatype("sensor_msgs/msg/PointCloud2"), "sensor_msgs/PointCloud2");
  EXPECT_EQ(io::rosDatatype("tf2_msgs/msg/TFMessage"), "tf2_msgs/TFMessage");
  EXPECT_EQ(io::rosDatatype("sensor_msgs/PointCloud2"), "sensor_msgs/PointCloud2");
  EXPECT_EQ(io::rosDatatype("example_interfaces/srv/AddTwoInts"), "example_interfaces/srv/AddTwoInts");
  EXPECT_EQ(io::rosDatatype(""), "");
}

}  // namespace
