// rosbag2 folders: SQLite storage written by Python's sqlite3 in rosbag2's own schema (one
// file, split in three, compression_mode MESSAGE), a lone .db3, and a folder of two MCAP
// files written by @mcap/core; each read with the same counts, points and poses as the
// reference reader finds in one MCAP of the same messages. Bad folders refused in one line.
#include <gtest/gtest.h>

#include <fstream>

#include <sys/resource.h>

#include "io/ros2/Db3Log.h"
#include "io/ros2/Ros2Log.h"
#include "io/ros2/Rosbag2Log.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;
using ghostlab::test::TempDir;

namespace {

/// The team as one MCAP (for the expectation) and as JSON lines of CDR messages.
nlohmann::json writeTeamMessages(const TempDir& d) {
  return test::writeNodeMcap(d / "team.mcap", "--compression zstd --summary full --jsonl " + (d / "team.jsonl").string());
}

TEST(Rosbag2Db3, OneStorageFileFolderAndLoneDb3) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "bag").string());
  const auto folder = io::openRos2Log(d / "bag");
  ASSERT_NE(dynamic_cast<io::ros2::Rosbag2Log*>(folder.get()), nullptr);
  test::expectLogMatches(*folder, ex);
  EXPECT_EQ(test::pointsByRobot(ex), test::team().pointsPerRobot);
  const auto lone = io::openRos2Log(d / "bag" / "bag_0.db3");
  ASSERT_NE(dynamic_cast<io::ros2::Db3Log*>(lone.get()), nullptr);
  test::expectLogMatches(*lone, ex);
  EXPECT_TRUE(folder->warnings().empty());
}

TEST(Rosbag2Db3, SplitIntoThreeStorageFiles) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "split").string() + " --files 3");
  io::ros2::Rosbag2Log log(d / "split");
  EXPECT_EQ(log.files().size(), 3u);
  test::expectLogMatches(log, ex);
  // Each file alone holds only its part.
  std::size_t sum = 0;
  for (const auto& f : log.files()) sum += f->messageCount("/tf");
  EXPECT_EQ(sum, log.messageCount("/tf"));
  EXPECT_LT(log.files()[0]->messageCount("/tf"), log.messageCount("/tf"));
}

TEST(Rosbag2Db3, ZstdCompressedMessages) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "z").string() + " --compress-messages");
  test::expectLogMatches(*io::openRos2Log(d / "z"), ex);
}

TEST(Rosbag2Db3, ZstdCompressedFiles) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  // compression_mode FILE: each .db3 compressed whole by the zstd command.
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "zf").string() + " --files 2 --compress-files");
  ASSERT_TRUE(std::filesystem::exists(d / "zf" / "zf_0.db3.zstd"));
  std::set<std::filesystem::path> copies;
  {
    io::ros2::Rosbag2Log log(d / "zf");
    test::expectLogMatches(log, ex);
    const auto w = log.warnings();
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[0].find("zf_0.db3.zstd: zstd-compressed whole (compression_mode FILE): read from a decompressed copy"),
              std::string::npos) << w[0];
    for (const auto& f : log.files()) copies.insert(f->path());
  }
  ASSERT_EQ(copies.size(), 2u);
  for (const auto& c : copies) EXPECT_FALSE(std::filesystem::exists(c)) << c << " outlived the log";
}

TEST(Rosbag2Mcap, ZstdCompressedMcapFile) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  std::filesystem::create_directories(d / "mz");
  test::writeNodeMcap(d / "mz" / "mz_0.mcap", "--compression none --summary full");
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "mz").string() + " --compress-files --mcap " +
                           (d / "mz" / "mz_0.mcap").string());
  test::expectLogMatches(*io::openRos2Log(d / "mz"), ex);
}

TEST(Rosbag2Errors, ACompressedStorageFileThatIsNotZstd) {
  TempDir d;
  std::filesystem::create_directories(d / "bad");
  std::ofstream(d / "bad" / "bad_0.db3.zstd") << "not zstd at all";
  std::ofstream(d / "bad" / "metadata.yaml")
      << "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: sqlite3\n  compression_format: zstd\n"
         "  compression_mode: FILE\n  relative_file_paths:\n    - bad_0.db3.zstd\n";
  const std::string e = test::errorOf([&] { io::openRos2Log(d / "bad"); });
  EXPECT_NE(e.find("bad_0.db3.zstd: not zstd data or damaged"), std::string::npos) << e;
}

TEST(Rosbag2Errors, AZstdMessageClaimingGigabytesIsRefusedWithoutAllocatingThem) {
  // compression_mode MESSAGE: a PointCloud2 row holding a zstd frame whose header says 3 GB
  // and whose one block gives 5 bytes. Written with Python's sqlite3 in rosbag2's schema.
  TempDir d;
  std::filesystem::create_directories(d / "bag");
  std::ofstream(d / "write.py") << R"py(import sqlite3, struct, sys
db = sqlite3.connect(sys.argv[1])
db.executescript("""CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
  serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);
CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, data BLOB NOT NULL);""")
db.execute("INSERT INTO topics VALUES (1, '/alpha/points', 'sensor_msgs/msg/PointCloud2', 'cdr', '')")
frame = b'\x28\xb5\x2f\xfd' + bytes([0x80, 0x00]) + struct.pack('<I', 3000000000) + bytes([0x29, 0, 0]) + b'hello'
db.execute("INSERT INTO messages (topic_id, timestamp, data) VALUES (1, 1000, ?)", (frame,))
db.commit()
)py";
  std::string log;
  ASSERT_EQ(test::runCommand(test::debianPython() + " " + (d / "write.py").string() + " " + (d / "bag" / "bag_0.db3").string(), &log), 0) << log;
  std::ofstream(d / "bag" / "metadata.yaml")
      << "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: sqlite3\n  compression_format: zstd\n"
         "  compression_mode: MESSAGE\n  relative_file_paths:\n    - bag_0.db3\n";
  rusage before{};
  getrusage(RUSAGE_SELF, &before);
  const std::string e = test::errorOf([&] { test::readAll(*io::openRos2Log(d / "bag")); });
  rusage after{};
  getrusage(RUSAGE_SELF, &after);
  EXPECT_NE(e.find("bag_0.db3: /alpha/points message 0 (sensor_msgs/PointCloud2): zstd: "), std::string::npos) << e;
  // The claim was never allocated (the reader used to allocate and zero-fill it: 3 GB).
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 100 * 1024) << "peak resident grew by " << (after.ru_maxrss - before.ru_maxrss) << " KB";
}

TEST(Rosbag2Mcap, SplitIntoTwoMcapFiles) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const nlohmann::json ex = writeTeamMessages(d);
  std::filesystem::create_directories(d / "m");
  test::writeNodeMcap(d / "m" / "m_0.mcap", "--compression lz4 --summary full --part 0/2");
  test::writeNodeMcap(d / "m" / "m_1.mcap", "--compression zstd --summary none --part 1/2");
  test::writePythonRosbag2((d / "team.jsonl").string() + " " + (d / "m").string() + " --mcap " +
                           (d / "m" / "m_0.mcap").string() + " " + (d / "m" / "m_1.mcap").string());
  io::ros2::Rosbag2Log log(d / "m");
  EXPECT_EQ(log.files().size(), 2u);
  test::expectLogMatches(log, ex);
}

TEST(Rosbag2Errors, OneLineNamingThePathAndProblem) {
  TempDir d;
  std::filesystem::create_directories(d / "empty");
  std::string e = test::errorOf([&] { io::openRos2Log(d / "empty"); });
  EXPECT_NE(e.find((d / "empty").string() + ": not a rosbag2 folder (no metadata.yaml)"), std::string::npos) << e;

  std::filesystem::create_directories(d / "missing");
  std::ofstream(d / "missing" / "metadata.yaml")
      << "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: sqlite3\n  relative_file_paths:\n    - gone_0.db3\n";
  e = test::errorOf([&] { io::openRos2Log(d / "missing"); });
  EXPECT_NE(e.find("metadata.yaml: storage file 'gone_0.db3' does not exist"), std::string::npos) << e;

  std::filesystem::create_directories(d / "nokey");
  std::ofstream(d / "nokey" / "metadata.yaml") << "something_else: 1\n";
  e = test::errorOf([&] { io::openRos2Log(d / "nokey"); });
  EXPECT_NE(e.find("key 'rosbag2_bagfile_information' is missing"), std::string::npos) << e;

  std::ofstream(d / "text.db3") << "this is not a database, it is text long enough to have a header page......";
  e = test::errorOf([&] { io::openRos2Log(d / "text.db3"); });
  EXPECT_NE(e.find((d / "text.db3").string() + ": not a rosbag2 database"), std::string::npos) << e;

  std::ofstream(d / "notes.txt") << "x";
  e = test::errorOf([&] { io::openRos2Log(d / "notes.txt"); });
  EXPECT_NE(e.find("not a ROS 2 log"), std::string::npos) << e;
}

}  // namespace
