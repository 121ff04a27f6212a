// GhostLab's ROS 2 export (io/ros2/Ros2LogWriter: its own MCAP writer) read back by the
// reference implementations: @mcap/core's indexed reader (through GhostLab's summary, chunk
// and message indexes) and stream reader (CRCs), messages decoded by
// @foxglove/rosmsg2-serialization from the ros2msg schemas in the file. Same points, stamps,
// labels and poses as the session; the rosbag2 folder's metadata.yaml read by GhostLab.
#include <gtest/gtest.h>

#include <cstring>

#include "io/ros2/Ros2Log.h"
#include "io/ros/RobotNamespaces.h"
#include "io/ros2/Ros2LogWriter.h"
#include "io/ros2/Rosbag2Log.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;
using ghostlab::test::TempDir;

namespace {

nlohmann::json readWithNode(const std::filesystem::path& file) {
  std::string out;
  const std::string cmd = "cd " + test::nodeFolder() + " && node read_mcap.mjs " + file.string();
  EXPECT_EQ(test::runCommand(cmd + " 2>/dev/null", &out), 0) << cmd << "\n" << out;
  try {
    return nlohmann::json::parse(out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "read_mcap.mjs printed no JSON: " << out;
    return nlohmann::json::object();
  }
}

/// Compares the reference reader's view of an exported log with the session.
void expectSessionInLog(const Session& s, const nlohmann::json& j) {
  ASSERT_TRUE(j.contains("topics"));
  EXPECT_EQ(j["profile"], "ros2");
  EXPECT_EQ(j["compression"], nlohmann::json::array({"zstd"}));
  EXPECT_GT(j["chunks"].get<int>(), 0);
  EXPECT_EQ(j["statistics"], j["messages"]);
  EXPECT_EQ(j["streamed"], j["messages"]);
  const std::vector<std::string> ns = io::robotNamespaces(s);
  const double origin = io::kDefaultRos2StampOrigin;
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const nlohmann::json& pts = j["topics"]["/" + ns[r] + "/points"];
    const nlohmann::json& pose = j["topics"]["/" + ns[r] + "/pose"];
    std::size_t points = 0, frames = 0;
    double xsum = 0;
    std::map<std::string, std::size_t> labels;
    for (const Frame& f : s.frames()) {
      if (std::size_t(f.meta.robot) != r) continue;
      ASSERT_LT(frames, pts["stamps"].size());
      EXPECT_NEAR(pts["stamps"][frames].get<double>(), origin + f.meta.stamp, 1e-6) << ns[r] << " frame " << frames;
      const Eigen::Isometry3d body = f.meta.sensorPose * s.robots[r].mount.inverse();
      const nlohmann::json& p = pose["poses"][frames];
      EXPECT_NEAR(p[1].get<double>(), body.translation().x(), 1e-12);
      EXPECT_NEAR(p[2].get<double>(), body.translation().y(), 1e-12);
      EXPECT_EQ(p[8].get<double>(), f.meta.covariance(0, 0));
      EXPECT_EQ(p[9].get<double>(), f.meta.covariance(1, 1));
      EXPECT_EQ(p[10].get<double>(), f.meta.covariance(2, 2));
      double xs = 0;
      for (std::size_t k = 0; k < f.count; ++k) {
        xs += f.localXyz[3 * k];
        ++labels[std::to_string(int(s.truth().codes[f.offset + k]))];
      }
      xsum += xs;
      points += f.count;
      ++frames;
    }
    EXPECT_EQ(pts["count"].get<std::size_t>(), frames) << ns[r];
    EXPECT_EQ(pts["points"].get<std::size_t>(), points) << ns[r];
    EXPECT_EQ(pts["xsum"].get<double>(), xsum) << ns[r];
    using Counts = std::map<std::string, std::size_t>;
    EXPECT_EQ(pts["labels"].get<Counts>(), labels) << ns[r];
    EXPECT_EQ(pts["fields"], "x:0:7 y:4:7 z:8:7 rgb:12:7 intensity:16:7 label:20:2");
    EXPECT_EQ(j["topics"]["/" + ns[r] + "/odom"]["count"].get<std::size_t>(), frames);
    EXPECT_EQ(j["topics"]["/" + ns[r] + "/ground_truth"]["count"].get<std::size_t>(), frames);
  }
  EXPECT_EQ(j["topics"]["/tf"]["count"].get<std::size_t>(), s.frames().size());  // the mount with every frame
  const nlohmann::json& mounts = j["topics"]["/tf_static"]["poses"];
  ASSERT_EQ(mounts.size(), s.robots.size());
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    EXPECT_EQ(mounts[r][8], ns[r] + "/base_link");
    EXPECT_EQ(mounts[r][9], ns[r] + "/sensor");
    EXPECT_NEAR(mounts[r][3].get<double>(), s.robots[r].mount.translation().z(), 1e-12);
  }
  ASSERT_EQ(j["topics"]["/ghostlab/session"]["texts"].size(), 1u);
  EXPECT_NE(j["topics"]["/ghostlab/session"]["texts"][0].get<std::string>().find(s.robots[0].name), std::string::npos);
}

TEST(Ros2Export, McapReadByTheReferenceReader) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const Session& s = test::team().team;
  ASSERT_TRUE(s.hasTruth());
  const auto file = d / "team.mcap";
  io::writeMcapLog(s, file);
  const nlohmann::json j = readWithNode(file);
  expectSessionInLog(s, j);
  // GhostLab's own reader agrees on every topic's count.
  const auto log = io::openRos2Log(file);
  for (const auto& [topic, t] : j["topics"].items()) EXPECT_EQ(log->messageCount(topic), t["count"].get<std::size_t>());
  EXPECT_EQ(test::readAll(*log), j["messages"].get<std::size_t>());
}

TEST(Ros2Export, Rosbag2FolderWithMetadata) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  TempDir d;
  const Session& s = test::team().team;
  io::writeRosbag2Log(s, d / "team_bag");
  ASSERT_TRUE(std::filesystem::exists(d / "team_bag" / "metadata.yaml"));
  const nlohmann::json j = readWithNode(d / "team_bag" / "team_bag_0.mcap");
  expectSessionInLog(s, j);
  io::ros2::Rosbag2Log log(d / "team_bag");
  ASSERT_EQ(log.files().size(), 1u);
  EXPECT_EQ(test::readAll(log), j["messages"].get<std::size_t>());
  // Writing again replaces the folder whole.
  io::writeRosbag2Log(s, d / "team_bag");
  EXPECT_EQ(test::readAll(io::ros2::Rosbag2Log(d / "team_bag")), j["messages"].get<std::size_t>());
}

}  // namespace
