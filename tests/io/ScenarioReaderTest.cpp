// Named scenarios and scenario files: every named scenario loads, has the paper's shape
// (points, ghost share), and its Kalman-filtered poses beat raw odometry; bad files get one
// message naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace scenario_reader_test {

using namespace ghostlab;

namespace {

double meanPositionError(const Session& s, bool filtered) {
  double e = 0;
  for (const Frame& f : s.frames()) e += (filtered ? f.meta.estimate : f.meta.odometry).distanceTo(*f.meta.truth);
  return e / double(s.frames().size());
}

std::string errorOf(const std::string& json) {
  try {
    io::parseScenario(json, "team.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"({"robots": [{"sensor": {"kind": "down-laser"}}]})";

}  // namespace

TEST(ScenarioReader, ListsTheNamedScenarios) {
  const std::vector<std::string> names = io::scenarioNames();
  for (const char* n : {"fig8-laser", "lap-laser", "lap-stereo", "lap-stereo-large", "mirror-team", "mirror-team-hall"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(ScenarioReader, EveryNamedScenarioFiltersBetterThanOdometry) {
  for (const std::string& name : io::scenarioNames()) {
    sim::ScenarioSpec spec = io::loadScenario(name);
    EXPECT_EQ(spec.name, name);
    // The poses do not depend on the sensors: thin them out to keep this cheap.
    for (sim::RobotSpec& r : spec.robots) {
      r.sensor.stereo.columns = 8;
      r.sensor.stereo.rows = 6;
      r.sensor.laser.stepDeg = 30;
      r.sensor.mirror.stepDeg = r.sensor.mirror.mirrorStepDeg = 30;
    }
    const Session s = sim::simulate(spec, 1);
    const double odo = meanPositionError(s, false), filt = meanPositionError(s, true);
    EXPECT_LT(filt, odo) << name;
    EXPECT_GT(odo, 0.05) << name << ": odometry should drift";
  }
}

TEST(ScenarioReader, LaserScenariosHaveThePapersShape) {
  for (const char* name : {"lap-laser", "fig8-laser"}) {
    const Session s = sim::simulate(io::loadScenario(name), 1);
    ASSERT_EQ(s.robots.size(), 2u);
    EXPECT_EQ(s.robots[0].sensor, SensorKind::UpLaser);
    EXPECT_EQ(s.robots[1].sensor, SensorKind::DownLaser);
    EXPECT_GT(s.pointCount(), 60000u) << name;
    EXPECT_LT(s.pointCount(), 80000u) << name;
    const double share = double(s.truth().countGhosts()) / double(s.pointCount());
    EXPECT_GT(share, 0.01) << name;
    EXPECT_LT(share, 0.025) << name;
  }
}

TEST(ScenarioReader, StereoScenariosHaveThePapersShape) {
  struct Want {
    const char* name;
    std::size_t minPoints, maxPoints;
    double minShare, maxShare;
  };
  for (const Want& w : {Want{"lap-stereo", 1500000, 1700000, 0.02, 0.03},
                        Want{"lap-stereo-large", 2200000, 2400000, 0.007, 0.013}}) {
    const Session s = sim::simulate(io::loadScenario(w.name), 1);
    EXPECT_GE(s.pointCount(), w.minPoints) << w.name;
    EXPECT_LE(s.pointCount(), w.maxPoints) << w.name;
    const double share = double(s.truth().countGhosts()) / double(s.pointCount());
    EXPECT_GT(share, w.minShare) << w.name;
    EXPECT_LT(share, w.maxShare) << w.name;
    EXPECT_EQ(s.cloud().rgb.size(), 3 * s.pointCount());
  }
}

TEST(ScenarioReader, MirrorTeamIsFourScannersStoppingTwentyTimes) {
  sim::ScenarioSpec spec = io::loadScenario("mirror-team");
  ASSERT_EQ(spec.robots.size(), 4u);
  for (const sim::RobotSpec& r : spec.robots) EXPECT_EQ(r.sensor.kind, SensorKind::MirrorLaser);
  EXPECT_TRUE(spec.track.stopAndScan);
  EXPECT_EQ(spec.track.scans, 20);
  for (sim::RobotSpec& r : spec.robots) r.sensor.mirror.mirrorStepDeg = 10;  // cheaper scans
  const Session s = sim::simulate(spec, 1);
  EXPECT_EQ(s.frames().size(), 80u);
  // Beacons are seen: some returns have full intensity, and those are ghosts.
  std::size_t bright = 0;
  for (std::size_t i = 0; i < s.pointCount(); ++i)
    if (s.cloud().intensity[i] == 1.0f) {
      ++bright;
      EXPECT_TRUE(label::isGhost(s.truth().codes[i]));
    }
  EXPECT_GT(bright, 0u);
}

TEST(ScenarioReader, MirrorTeamHallRobotsDriveClearOfTheWallsAndOfEachOther) {
  const sim::ScenarioSpec spec = io::loadScenario("mirror-team-hall");
  ASSERT_EQ(spec.robots.size(), 4u);
  ASSERT_EQ(spec.track.kind, sim::TrackKind::Waypoints);
  // Anything lower than the robot (beacon top 0.8 m) is in its way; lintels over doors are not.
  const float reach = 0.36f;  // half the 0.5 m body's diagonal
  for (const sim::RobotSpec& r : spec.robots) {
    ASSERT_EQ(r.waypoints.size(), 20u) << r.name;
    for (std::size_t k = 1; k < r.waypoints.size(); ++k)
      for (int i = 0; i <= 20; ++i) {
        const Eigen::Vector2d p = r.waypoints[k - 1] + (r.waypoints[k] - r.waypoints[k - 1]) * (i / 20.0);
        EXPECT_TRUE(p.x() > reach && p.y() > reach && p.x() < spec.room.size.x() - reach &&
                    p.y() < spec.room.size.y() - reach) << r.name << " leg " << k;
        for (const sim::ObstacleSpec& o : spec.room.obstacles) {
          if (o.box.min().z() > 0.8f) continue;
          const Eigen::Vector2f q = p.cast<float>();
          const Eigen::Vector2f lo = o.box.min().head<2>(), hi = o.box.max().head<2>();
          const Eigen::Vector2f d = (lo - q).cwiseMax(q - hi).cwiseMax(Eigen::Vector2f::Zero());
          EXPECT_GT(d.norm(), reach) << r.name << " leg " << k << " hits " << o.name;
        }
      }
  }
  // At every stop the robots stand a metre or more apart.
  for (std::size_t k = 0; k < 20; ++k)
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = a + 1; b < 4; ++b)
        EXPECT_GE((spec.robots[a].waypoints[k] - spec.robots[b].waypoints[k]).norm(), 1.0) << "stop " << k;
}

TEST(ScenarioReader, UnknownNameListsTheKnownOnes) {
  try {
    io::loadScenario("no-such-team");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown scenario 'no-such-team'"), std::string::npos) << m;
    EXPECT_NE(m.find("lap-laser"), std::string::npos) << m;
    EXPECT_NE(m.find("mirror-team"), std::string::npos) << m;
  }
}

TEST(ScenarioReader, ReadsAFileByPathWithDefaults) {
  const auto dir = std::filesystem::temp_directory_path() / ("ghostlab-scenario-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "team.json";
  std::ofstream(file) << R"({"name": "mine", "robots": [{"sensor": {"kind": "stereo", "yaw_deg": 30}},
    {"name": "b", "sensor": {"kind": "mirror-laser", "mirror_offset_m": 0.2}}],
    "track": {"kind": "figure8", "laps": 1}, "frame_rate": 3})";
  const sim::ScenarioSpec s = io::loadScenario(file.string());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(s.name, "mine");
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].sensor.kind, SensorKind::Stereo);
  EXPECT_DOUBLE_EQ(s.robots[0].sensor.yawDeg, 30.0);
  EXPECT_DOUBLE_EQ(s.robots[1].sensor.mirror.mirrorOffset, 0.2);
  EXPECT_EQ(s.robots[1].name, "b");
  EXPECT_EQ(s.track.kind, sim::TrackKind::Figure8);
  EXPECT_DOUBLE_EQ(s.track.laps, 1.0);
  EXPECT_DOUBLE_EQ(s.frameRate, 3.0);
  EXPECT_EQ(s.room.obstacles.size(), sim::defaultRoom().obstacles.size());  // default room
}

TEST(ScenarioReader, MalformedFilesNameTheFileAndTheKey) {
  EXPECT_EQ(errorOf(kMinimal), "");
  EXPECT_NE(errorOf("{").find("team.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("[]").find("team.json: the file must hold a JSON object"), std::string::npos);
  EXPECT_NE(errorOf("{}").find("team.json: key 'robots'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "sonar"}}]})").find("key 'robots[0].sensor.kind'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser", "pich_deg": 3}}]})")
                .find("team.json: key 'robots[0].sensor.pich_deg': unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}}], "track": {"speed": "fast"}})")
                .find("team.json: key 'track.speed': expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}}], "room": {"size": [4, 4]}})")
                .find("key 'room.size': expected an array of 3 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}}], "track": {"speed": 0}})")
                .find("team.json: track.speed must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}, "body": {"colours": {"front": [300, 0, 0]}}}]})")
                .find("key 'robots[0].body.colours.front'"),
            std::string::npos);
  // Integers wider than an int, or than a colour channel, are refused: they were once cut to
  // their low bits (2^32 + 1 scans read as 1 scan, a red of 2^32 as 0).
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}}], "track": {"scans": 4294967297}})")
                .find("team.json: key 'track.scans': expected an integer, found 4294967297, outside the range of an int"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}, "body": {"colours": {"front": [4294967296, 0, 0]}}}]})")
                .find("key 'robots[0].body.colours.front': expected [r, g, b] with integers 0 to 255"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"robots": [{"sensor": {"kind": "up-laser"}}], "track": {"kind": "waypoints"}})")
                .find("team.json: robots[0].waypoints"),
            std::string::npos);
  try {
    io::loadScenario("/nonexistent/dir/team.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/team.json: cannot open"), std::string::npos);
  }
}

}  // namespace scenario_reader_test
