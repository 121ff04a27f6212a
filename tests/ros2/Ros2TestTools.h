#pragma once
// Test helpers for ROS 2 logs: a simulated team written as a GhostLab session once per test
// run, ROS 2 logs written from it by the reference implementations (Node: @mcap/core and
// @foxglove/rosmsg2-serialization, installed by `npm ci` in tests/node; Python's sqlite3 in
// rosbag2's schema), and the comparison of what GhostLab reads with what they wrote.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"
#include "io/ros/RecordedLog.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

namespace ghostlab::test {

inline std::string nodeFolder() { return GHOSTLAB_TEST_DATA "/node"; }

/// The reference packages must be installed (the README's test command runs `npm ci`):
/// their absence fails the test, it never skips it.
inline bool nodeModulesPresent() {
  return std::filesystem::exists(nodeFolder() + "/node_modules/@mcap/core/package.json") &&
         std::filesystem::exists(nodeFolder() + "/node_modules/@foxglove/rosmsg2-serialization/package.json");
}
#define GHOSTLAB_REQUIRE_NODE_MODULES()                                                                   \
  ASSERT_TRUE(::ghostlab::test::nodeModulesPresent())                                                     \
      << "tests/node/node_modules is missing: run `npm ci` in tests/node (the README's test command does)"

/// fig8-laser, seed 1, written once as a session directory for the whole test run.
struct TeamFixture {
  TempDir dir;
  std::filesystem::path session;
  Session team;
  std::map<std::string, std::size_t> pointsPerRobot;  // by robot name
  std::map<std::string, std::size_t> framesPerRobot;
};

inline TeamFixture& team() {
  static const std::unique_ptr<TeamFixture> t = [] {
    auto f = std::make_unique<TeamFixture>();
    f->team = sim::simulate(io::loadScenario("fig8-laser"), 1);
    f->session = f->dir / "fig8-laser";
    io::writeSession(f->team, f->session);
    for (const Frame& fr : f->team.frames()) {
      const std::string& name = f->team.robots[std::size_t(fr.meta.robot)].name;
      f->pointsPerRobot[name] += fr.count;
      ++f->framesPerRobot[name];
    }
    return f;
  }();
  return *t;
}

/// Runs write_team_mcap.mjs on the team; `out` gets the log, `out`.json what the reference
/// reader finds in it. Returns that expectation.
inline nlohmann::json writeNodeMcap(const std::filesystem::path& out, const std::string& options) {
  const std::string cmd = "cd " + nodeFolder() + " && node write_team_mcap.mjs " + team().session.string() + " " +
                          out.string() + " " + options + " --expect " + out.string() + ".json";
  std::string log;
  const int rc = runCommand(cmd, &log);
  EXPECT_EQ(rc, 0) << cmd << "\n" << log;
  std::ifstream in(out.string() + ".json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

/// Reads the expectation's topics from `log` and compares it with the reference reader's expectation:
/// message counts, points and the sum of x per cloud topic, every pose, transform, text
/// and scan; messages must come in log-time order.
inline void expectLogMatches(const io::RecordedLog& log, const nlohmann::json& ex, bool countsFromLog = true) {
  using nlohmann::json;
  std::vector<std::string> listed, topics;
  for (const io::TopicInfo& t : log.topics()) listed.push_back(t.topic);
  for (const auto& [topic, e] : ex["topics"].items()) {
    topics.push_back(topic);
    ASSERT_NE(std::find(listed.begin(), listed.end(), topic), listed.end()) << topic << " not listed";
    if (countsFromLog) {
      EXPECT_EQ(log.messageCount(topic), e["count"].get<std::size_t>()) << topic;
    }
  }
  struct Seen {
    std::size_t count = 0, points = 0;
    double xsum = 0;
    std::size_t pose = 0;
    std::vector<std::string> texts;
  };
  std::map<std::string, Seen> seen;
  auto cursor = log.read(topics);
  io::LogMessage m;
  double last = -1;
  std::size_t total = 0;
  while (cursor->next(m)) {
    ++total;
    EXPECT_GE(m.logTime, last) << m.topic << " message " << m.index << " out of log-time order";
    last = m.logTime;
    if (!ex["topics"].contains(m.topic)) {
      ADD_FAILURE() << "unexpected topic " << m.topic;
      continue;
    }
    const json& e = ex["topics"][m.topic];
    Seen& s = seen[m.topic];
    EXPECT_EQ(m.index, s.count) << m.topic;
    ++s.count;
    const json& poses = e["poses"];
    auto nextPose = [&]() -> const json& {
      static const json none = json::array();
      return s.pose < poses.size() ? poses[s.pose++] : none;
    };
    switch (m.kind) {
      case io::LogMessageKind::PointCloud2: {
        const std::size_t n = std::size_t(m.cloud.width) * m.cloud.height;
        s.points += n;
        EXPECT_EQ(m.cloud.dataSize, n * m.cloud.pointStep) << m.topic;
        double xs = 0;
        for (std::size_t i = 0; i < n; ++i) {
          float x;
          std::memcpy(&x, m.cloud.data + i * m.cloud.pointStep, 4);
          xs += x;
        }
        s.xsum += xs;
        const json& p = nextPose();
        ASSERT_EQ(p.size(), 1u) << m.topic;
        EXPECT_NEAR(m.header.stamp, p[0].get<double>(), 1e-6) << m.topic;
        break;
      }
      case io::LogMessageKind::Odometry:
      case io::LogMessageKind::PoseWithCovarianceStamped:
      case io::LogMessageKind::PoseStamped: {
        const json& p = nextPose();
        ASSERT_GE(p.size(), 8u) << m.topic;
        EXPECT_NEAR(m.pose.stamp, p[0].get<double>(), 1e-6) << m.topic;
        EXPECT_EQ(m.pose.translation.x(), p[1].get<double>()) << m.topic;
        EXPECT_EQ(m.pose.translation.y(), p[2].get<double>()) << m.topic;
        EXPECT_EQ(m.pose.translation.z(), p[3].get<double>()) << m.topic;
        EXPECT_NEAR(m.pose.rotation.w(), p[4].get<double>(), 1e-12) << m.topic;
        EXPECT_NEAR(m.pose.rotation.z(), p[7].get<double>(), 1e-12) << m.topic;
        if (p.size() >= 13) {
          EXPECT_EQ(m.pose.covariance(0, 0), p[8].get<double>()) << m.topic;   // cov[0]
          EXPECT_EQ(m.pose.covariance(0, 1), p[9].get<double>()) << m.topic;   // cov[1]
          EXPECT_EQ(m.pose.covariance(0, 2), p[10].get<double>()) << m.topic;  // cov[5]
          EXPECT_EQ(m.pose.covariance(1, 1), p[11].get<double>()) << m.topic;  // cov[7]
          EXPECT_EQ(m.pose.covariance(2, 2), p[12].get<double>()) << m.topic;  // cov[35]
        } else {
          EXPECT_TRUE(m.pose.covariance.isZero()) << m.topic;
        }
        break;
      }
      case io::LogMessageKind::Transforms:
        for (const io::LogTransform& t : m.transforms) {
          const json& p = nextPose();
          ASSERT_EQ(p.size(), 10u) << m.topic;
          EXPECT_NEAR(t.stamp, p[0].get<double>(), 1e-6) << m.topic;
          EXPECT_EQ(t.parentFromChild.translation().x(), p[1].get<double>()) << m.topic;
          EXPECT_EQ(t.parentFromChild.translation().y(), p[2].get<double>()) << m.topic;
          EXPECT_EQ(t.parentFromChild.translation().z(), p[3].get<double>()) << m.topic;
          const Eigen::Quaterniond q(t.parentFromChild.linear());
          const Eigen::Quaterniond w(p[4].get<double>(), p[5].get<double>(), p[6].get<double>(), p[7].get<double>());
          EXPECT_NEAR(std::abs(q.dot(w.normalized())), 1.0, 1e-6) << m.topic;
          EXPECT_EQ(t.parent, p[8].get<std::string>()) << m.topic;
          EXPECT_EQ(t.child, p[9].get<std::string>()) << m.topic;
        }
        break;
      case io::LogMessageKind::String:
        s.texts.push_back(m.text);
        break;
      case io::LogMessageKind::LaserScan: {
        const json& sc = e["scans"][s.count - 1];
        EXPECT_NEAR(m.header.stamp, sc[0].get<double>(), 1e-6);
        EXPECT_EQ(double(m.scan.angleMin), sc[1].get<double>());
        EXPECT_EQ(double(m.scan.angleMax), sc[2].get<double>());
        EXPECT_EQ(double(m.scan.angleIncrement), sc[3].get<double>());
        ASSERT_EQ(m.scan.ranges.size() + 4, sc.size());
        for (std::size_t i = 0; i < m.scan.ranges.size(); ++i)
          EXPECT_EQ(double(m.scan.ranges[i]), std::stod(sc[4 + i].get<std::string>())) << i;
        break;
      }
      case io::LogMessageKind::Other:
        ADD_FAILURE() << m.topic << " (" << m.datatype << ") not decoded";
        break;
    }
  }
  EXPECT_EQ(total, ex["messages"].get<std::size_t>());
  for (const auto& [topic, e] : ex["topics"].items()) {
    const Seen& s = seen[topic];
    EXPECT_EQ(s.count, e["count"].get<std::size_t>()) << topic;
    EXPECT_EQ(s.points, e["points"].get<std::size_t>()) << topic;
    EXPECT_EQ(s.xsum, e["xsum"].get<double>()) << topic;
    EXPECT_EQ(s.pose, e["poses"].size()) << topic;
    EXPECT_EQ(s.texts, e["texts"].get<std::vector<std::string>>()) << topic;
  }
}

/// Runs write_rosbag2.py (Debian's Python, its own sqlite3 module).
inline void writePythonRosbag2(const std::string& args) {
  const std::string cmd = debianPython() + " " GHOSTLAB_TEST_DATA "/ros2/write_rosbag2.py " + args;
  std::string log;
  EXPECT_EQ(runCommand(cmd, &log), 0) << cmd << "\n" << log;
}

/// The message of the exception `f` throws ("" when it throws none), checked to be one line.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    return what;
  }
  return {};
}

/// Reads every message of every topic of `log`.
inline std::size_t readAll(const io::RecordedLog& log) {
  std::vector<std::string> topics;
  for (const io::TopicInfo& t : log.topics()) topics.push_back(t.topic);
  auto c = log.read(topics);
  io::LogMessage m;
  std::size_t n = 0;
  while (c->next(m)) ++n;
  return n;
}

/// Points per robot namespace in an expectation ("/robot1/points" -> robot1).
inline std::map<std::string, std::size_t> pointsByRobot(const nlohmann::json& ex) {
  std::map<std::string, std::size_t> out;
  for (const auto& [topic, e] : ex["topics"].items())
    if (e["type"] == "sensor_msgs/msg/PointCloud2") out[topic.substr(1, topic.find('/', 1) - 1)] += e["points"].get<std::size_t>();
  return out;
}

}  // namespace ghostlab::test
