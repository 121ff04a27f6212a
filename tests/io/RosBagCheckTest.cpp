// The check of a bag's records before rosbag opens it (io/ros/RosBagCheck.h), on bags with
// compressed chunks as ROS's own rosbag writes them (`rosbag record --lz4` / `--bz2`):
// they read like the uncompressed bag, and a damaged index or size inside one is refused
// with a message, where rosbag itself read past its buffer.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/model/Session.h"
#include "core/sim/TeamSimulator.h"
#include "io/PathOpener.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

using namespace ghostlab;
using ghostlab::test::TempDir;

namespace {

bool skipWithoutRosbag() { return !test::pythonHasRosbag() || std::system("/usr/bin/python3 -c 'import numpy, roslz4' 2>/dev/null") != 0; }

/// The team as ROS's rosbag records it, its chunks compressed as `compression` says.
std::string writeTeamBag(const TempDir& dir, const std::string& compression) {
  const auto session = dir / "team-session";
  if (!std::filesystem::exists(session / "manifest.json")) {
    sim::ScenarioSpec spec = io::loadScenario("lap-laser");
    spec.maxFramesPerRobot = 6;
    io::writeSession(sim::simulate(spec, 1), session);
  }
  const std::string bag = (dir / ("team-" + compression + ".bag")).string();
  std::string out;
  const int rc = test::runCommand(test::debianPython() + " " GHOSTLAB_TEST_DATA "/ros/write_team_bag.py " + session.string() +
                                      " " + bag + " --laserscan all --urdf --compression " + compression,
                                  &out);
  EXPECT_EQ(rc, 0) << out;
  return bag;
}

std::string bytesOf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

/// One record of a bag file: its op code, where its data begins, and where each header
/// field's value begins (all byte positions in the file).
struct Record {
  char op = 0;
  std::size_t dataAt = 0, dataSize = 0;
  std::vector<std::pair<std::string, std::size_t>> valueAt;
};

std::uint32_t u32At(const std::string& b, std::size_t at) {
  std::uint32_t x;
  std::memcpy(&x, b.data() + at, 4);
  return x;
}

std::vector<Record> recordsOf(const std::string& b) {
  std::vector<Record> out;
  for (std::size_t at = b.find('\n') + 1; at < b.size();) {
    Record r;
    const std::size_t hlen = u32At(b, at), header = at + 4;
    for (std::size_t p = header; p < header + hlen;) {
      const std::size_t flen = u32At(b, p), eq = b.find('=', p + 4);
      r.valueAt.emplace_back(b.substr(p + 4, eq - p - 4), eq + 1);
      if (r.valueAt.back().first == "op") r.op = b[eq + 1];
      p += 4 + flen;
    }
    r.dataAt = header + hlen + 4;
    r.dataSize = u32At(b, header + hlen);
    out.push_back(r);
    at = r.dataAt + r.dataSize;
  }
  return out;
}

const Record& first(const std::vector<Record>& records, char op) {
  for (const Record& r : records)
    if (r.op == op) return r;
  throw std::runtime_error("no record of that op");
}

std::size_t valueAt(const Record& r, const std::string& name) {
  for (const auto& [n, at] : r.valueAt)
    if (n == name) return at;
  throw std::runtime_error("no field " + name);
}

std::string refusalOf(const std::string& path) {
  try {
    io::openPath(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

class CompressedBag : public testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(CompressedBag, ReadsLikeTheUncompressedBag) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag, roslz4 or numpy is not installed";
  TempDir dir;
  const std::string plainBag = writeTeamBag(dir, "none"), bag = writeTeamBag(dir, GetParam());
  const auto records = recordsOf(bytesOf(bag));
  ASSERT_EQ(bytesOf(bag).substr(valueAt(first(records, '\x05'), "compression"), GetParam().size()), GetParam());
  const Session plain = io::openPath(plainBag), compressed = io::openPath(bag);
  ASSERT_EQ(compressed.frames().size(), plain.frames().size());
  ASSERT_GT(plain.frames().size(), 0u);
  EXPECT_EQ(compressed.cloud().xyz, plain.cloud().xyz);
  EXPECT_EQ(compressed.robots.size(), plain.robots.size());
}

TEST_P(CompressedBag, AnIndexEntryBetweenItsRecordsIsRefused) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag, roslz4 or numpy is not installed";
  TempDir dir;
  const std::string bag = writeTeamBag(dir, GetParam());
  std::string b = bytesOf(bag);
  // The first index entry (time, offset) moved 40 bytes into its message's record: rosbag
  // read a header length there and ran past its buffer (ASan: heap-buffer-overflow in
  // ros::Header::parse, under Bag::readMessageDataSize).
  const std::size_t entry = first(recordsOf(b), '\x04').dataAt + 8;
  const std::uint32_t offset = u32At(b, entry) + 40;
  std::memcpy(b.data() + entry, &offset, 4);
  const std::string damaged = (dir / "damaged.bag").string();
  write(damaged, b);
  const std::string msg = refusalOf(damaged);
  EXPECT_EQ(msg.rfind(damaged + ": not a readable ROS bag (an index entry at byte " + std::to_string(offset) + " of a chunk of ", 0), 0u)
      << msg;
  EXPECT_NE(msg.find("not at one of its records"), std::string::npos) << msg;
}

TEST_P(CompressedBag, AChunkClaimingMoreThanItsDataGivesIsRefused) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag, roslz4 or numpy is not installed";
  TempDir dir;
  const std::string bag = writeTeamBag(dir, GetParam());
  std::string b = bytesOf(bag);
  const std::vector<Record> records = recordsOf(b);
  const Record& chunk = first(records, '\x05');
  // 2 GB of records claimed by a chunk of a few KB: rosbag allocates what the header says.
  const std::uint32_t claim = 0x7fffffff;
  std::memcpy(b.data() + valueAt(chunk, "size"), &claim, 4);
  const std::string damaged = (dir / "damaged.bag").string();
  write(damaged, b);
  const std::string msg = refusalOf(damaged);
  EXPECT_EQ(msg.rfind(damaged + ": not a readable ROS bag (", 0), 0u) << msg;
  if (GetParam() == "lz4")
    EXPECT_NE(msg.find("claiming 2147483647 bytes of records, more than lz4 can hold in it"), std::string::npos) << msg;
  else
    EXPECT_NE(msg.find("does not decompress to the 2147483647 bytes its header gives"), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(Compressions, CompressedBag, testing::Values("lz4", "bz2"),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param == "lz4" ? "Lz4" : "Bz2"; });

#endif
