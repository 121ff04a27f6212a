// Robots told apart without ids: the scans of family members, stripped of their robot,
// go back to their robots by pose continuity.
#include <gtest/gtest.h>

#include "core/analysis/UnnamedLog.h"
#include "core/fusion/ScanTracks.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"

namespace ghostlab {
namespace {

TEST(ScanTracks, AgreementMatchesOneToOne) {
  EXPECT_DOUBLE_EQ(trackAgreement({0, 1, 0, 1}, {5, 6, 5, 6}), 1.0);
  EXPECT_DOUBLE_EQ(trackAgreement({0, 0, 0, 0}, {5, 6, 5, 6}), 0.5);  // two robots read as one
  EXPECT_DOUBLE_EQ(trackAgreement({0, 1, 2, 3}, {5, 5, 5, 5}), 0.25);  // one robot split in four
}

TEST(ScanTracks, InterleavedRobotsOnCrossingLinesAreKeptApart) {
  // Two robots at the same height and tilt driving towards each other along x, 0.6 m apart
  // in y, their scans interleaved.
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> truth;
  for (int k = 0; k < 40; ++k)
    for (int r = 0; r < 2; ++r) {
      Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
      p.translation() = Eigen::Vector3d(r == 0 ? 0.05 * k : 2.0 - 0.05 * k, 0.6 * r, 0.4);
      if (r == 1) p.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      poses.push_back(p);
      truth.push_back(r);
    }
  const ScanTracks t = inferScanTracks(poses);
  EXPECT_EQ(t.robots, 2);
  EXPECT_DOUBLE_EQ(trackAgreement(t.robotOfScan, truth), 1.0);
}

TEST(ScanTracks, AReassignmentMovesOneRobotsScansInTheRangeAndKeepsIdsDense) {
  const std::vector<int> robots{0, 1, 0, 1, 0, 1, 2, 2};
  // Robot 1's scans 2-5 to robot 0: only scans 3 and 5 move.
  EXPECT_EQ(reassignScans(robots, 1, 2, 5, 0), (std::vector<int>{0, 1, 0, 0, 0, 0, 2, 2}));
  // All of robot 1 to robot 2: robot 2 becomes robot 1 (numbered by first scan).
  EXPECT_EQ(reassignScans(robots, 1, 0, 100, 2), (std::vector<int>{0, 1, 0, 1, 0, 1, 1, 1}));
  // Part of robot 0 to a new robot (3), which is numbered where its first scan is.
  EXPECT_EQ(reassignScans(robots, 0, 0, 0, 3), (std::vector<int>{0, 1, 2, 1, 2, 1, 3, 3}));
}

// Hand-built teams: sensor poses of robots of one mount (same height, no tilt), their scans
// interleaved in the log as `order` gives them, with a small deterministic pose jitter.
struct HandTeam {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> truth;
  std::uint32_t noise = 12345;
  double jitter() {  // uniform in [-1, 1]
    noise = noise * 1664525u + 1013904223u;
    return double(noise >> 8) / double(1u << 23) - 1.0;
  }
  void add(int robot, double x, double y, double headingRad, double sigma = 0.01) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    const double jy = jitter(), jx = jitter();  // in sequence (as arguments, their order was the compiler's)
    p.translation() = Eigen::Vector3d(x + sigma * jx, y + sigma * jy, 0.4);
    p.linear() = Eigen::AngleAxisd(headingRad + 0.01 * jitter(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    poses.push_back(p);
    truth.push_back(robot);
  }
  double agreement(int* robots = nullptr) const {
    const ScanTracks t = inferScanTracks(poses);
    if (robots) *robots = t.robots;
    return trackAgreement(t.robotOfScan, truth);
  }
};

TEST(ScanTracks, RobotsCrossingCloseAtRightAnglesKeepTheirTracks) {
  // Robot 0 drives along x, robot 1 along y; both pass (2, 2), one scan apart.
  HandTeam h;
  for (int k = 0; k < 60; ++k) {
    h.add(0, 0.5 + 0.05 * k, 2.0, 0.0);
    h.add(1, 2.0, 0.5 + 0.05 * k, M_PI / 2);
  }
  int robots = 0;
  EXPECT_DOUBLE_EQ(h.agreement(&robots), 1.0);
  EXPECT_EQ(robots, 2);
}

TEST(ScanTracks, ARobotStandingStillBesideAPassingOneKeepsItsScans) {
  // Robot 0 waits at (2, 2); robot 1 drives by 0.25 m from it, at 0.06 m per scan.
  HandTeam h;
  for (int k = 0; k < 60; ++k) {
    h.add(0, 2.0, 2.0, 0.3);
    h.add(1, 0.3 + 0.06 * k, 2.25, 0.0);
  }
  int robots = 0;
  EXPECT_DOUBLE_EQ(h.agreement(&robots), 1.0);
  EXPECT_EQ(robots, 2);
}

TEST(ScanTracks, RobotsAbreastAtOneSpeedStayApart) {
  // Three robots in a row abreast, 0.35 m apart, same speed and heading, then turning together:
  // one track stepping sideways would fit them all.
  HandTeam h;
  for (int k = 0; k < 80; ++k) {
    const double a = k < 40 ? 0.0 : 0.02 * (k - 40);
    for (int r = 0; r < 3; ++r) {
      const double along = 0.04 * k, across = 0.35 * r;
      h.add(r, 1.0 + along * std::cos(a) - across * std::sin(a), 1.0 + along * std::sin(a) + across * std::cos(a), a);
    }
  }
  int robots = 0;
  EXPECT_DOUBLE_EQ(h.agreement(&robots), 1.0);
  EXPECT_EQ(robots, 3);
}

TEST(ScanTracks, OneFastRobotIsNotSplit) {
  // 0.2 m between scans, 5 cm of pose noise: far apart at every lag, so no lag is "closer".
  HandTeam h;
  for (int k = 0; k < 200; ++k) h.add(0, 1.0 + 0.2 * k, 1.0, 0.0, 0.05);
  int robots = 0;
  EXPECT_DOUBLE_EQ(h.agreement(&robots), 1.0);
  EXPECT_EQ(robots, 1);
}

TEST(ScanTracks, RobotsScanningAtDifferentRatesAreToldApart) {
  // Robot 0 scans three times while robot 1 scans twice; they meet head on, 0.3 m apart.
  HandTeam h;
  int k0 = 0, k1 = 0;
  for (int step = 0; step < 60; ++step) {
    for (int i = 0; i < 3; ++i, ++k0) h.add(0, 0.5 + 0.03 * k0, 2.0, 0.0);
    for (int i = 0; i < 2; ++i, ++k1) h.add(1, 5.5 - 0.045 * k1, 2.3, M_PI);
  }
  int robots = 0;
  EXPECT_DOUBLE_EQ(h.agreement(&robots), 1.0);
  EXPECT_EQ(robots, 2);
}

// Family members' logs made harder (tuning seeds only): the greedy tracker once split or
// merged robots on each of these. A log as the chosen scans of the team, in log order.
double agreementOn(const Session& s, const std::vector<bool>& keep, bool oneMount) {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> truth;
  for (std::size_t i = 0; i < s.frames().size(); ++i) {
    if (!keep[i]) continue;
    Eigen::Isometry3d p = s.frames()[i].meta.sensorPose;
    if (oneMount) {  // every robot's sensor at one height, level: only the track tells them apart
      const Eigen::Vector3d ax = p.linear().col(0), az = p.linear().col(2);
      const Eigen::Vector3d fwd = std::hypot(ax.x(), ax.y()) > 0.3 ? ax : az;
      p.linear() = Eigen::AngleAxisd(std::atan2(fwd.y(), fwd.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      p.translation().z() = 0.5;
    }
    poses.push_back(p);
    truth.push_back(s.frames()[i].meta.robot);
  }
  return trackAgreement(inferScanTracks(poses).robotOfScan, truth);
}

std::vector<bool> everyNthOfEachRobot(const Session& s, int nth) {
  std::vector<bool> keep;
  std::vector<int> seen(s.robots.size(), 0);
  for (const Frame& f : s.frames()) keep.push_back(seen[std::size_t(f.meta.robot)]++ % nth == 0);
  return keep;
}

TEST(ScanTracks, FamilyLogsWithLongerStepsOrOneMountKeepTheirRobots) {
  // The first 60 frames of each robot (enough for each failure; the suite also runs under
  // ASan, where simulating whole teams took a minute).
  auto team = [](std::uint64_t seed) {
    sim::FamilyDraw d = sim::drawFamily(seed);
    d.spec.maxFramesPerRobot = 60;
    return sim::simulate(d.spec, seed);
  };
  {
    // Seed 7, every 2nd scan: robot 4 stops and goes; the abreast split cut it in four
    // (0.79 before).
    const Session s = team(7);
    EXPECT_DOUBLE_EQ(agreementOn(s, everyNthOfEachRobot(s, 2), false), 1.0);
  }
  {
    // Seed 53, every 3rd scan: robot 2 turns back at 0.4 m a step; the constant-velocity
    // prediction alone missed by 1.25 m and started a new track at every turn (0.85 before).
    const Session s = team(53);
    EXPECT_DOUBLE_EQ(agreementOn(s, everyNthOfEachRobot(s, 3), false), 1.0);
  }
  {
    // Seed 69, every robot of one mount, every 2nd scan: two of three robots were split and
    // merged (0.74 before).
    const Session s = team(69);
    EXPECT_DOUBLE_EQ(agreementOn(s, everyNthOfEachRobot(s, 2), true), 1.0);
  }
}

// The target: >= 99 % of scans get their true robot on family members.
TEST(ScanTracks, FamilyMembersWithoutIdsGetTheirRobotsBack) {
  std::size_t scans = 0;
  double agreeing = 0;
  for (std::uint64_t seed : {3u, 5u, 11u, 12u, 14u, 16u}) {
    const sim::FamilyDraw d = sim::drawFamily(seed);
    const Session s = sim::simulate(d.spec, seed);
    ScanTracks tracks;
    const Session unnamed = asUnnamedLog(s, &tracks);
    const double a = trackAgreement(tracks.robotOfScan, robotOfFrames(s));
    EXPECT_GE(a, 0.99) << "seed " << seed;
    EXPECT_EQ(int(unnamed.robots.size()), tracks.robots);
    EXPECT_EQ(unnamed.pointCount(), s.pointCount());
    EXPECT_EQ(unnamed.truth().countGhosts(), s.truth().countGhosts());
    scans += s.frames().size();
    agreeing += a * double(s.frames().size());
  }
  EXPECT_GE(agreeing / double(scans), 0.99);
}

}  // namespace
}  // namespace ghostlab
