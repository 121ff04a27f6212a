// The KTH layout names no robots: reading infers them from pose continuity (or takes them
// from robot_ids.txt), and the robot-based filters work again.
#include <gtest/gtest.h>

#include <fstream>

#include "TempDir.h"
#include "core/analysis/UnnamedLog.h"
#include "core/filters/BodyFilter.h"
#include "core/metrics/GhostCounts.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"
#include "io/KthLayout.h"
#include "io/PathOpener.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

Session familyMember(std::uint64_t seed) { return sim::simulate(sim::drawFamily(seed).spec, seed); }

TEST(KthRobotInference, ReadingInfersTheTeamAsTheInMemoryLogDoes) {
  TempDir d;
  const Session s = familyMember(12);  // a laser team of 4
  writeKth(s, d / "kth");
  EXPECT_FALSE(fs::exists(d / "kth" / kKthRobotIdsFile));
  const Session back = openPath(d / "kth");
  ASSERT_EQ(back.robots.size(), 4u);
  EXPECT_GE(trackAgreement(robotOfFrames(back), robotOfFrames(s)), 0.99);
  ScanTracks tracks;
  const Session unnamed = asUnnamedLog(s, &tracks);
  EXPECT_EQ(robotOfFrames(back), tracks.robotOfScan);
  // Bodies estimated from sightings, so the body filter works on the layout.
  for (const Robot& r : back.robots) EXPECT_NE(r.bodySource, "default") << r.name;
  const GhostCounts c = countGhosts(back.truth(), BodyFilter().run(back));
  EXPECT_GT(c.aa(), 95.0);
}

TEST(KthRobotInference, RobotIdsFileRoundTripsAndWins) {
  TempDir d;
  const Session s = familyMember(12);
  writeKth(s, d / "kth", nullptr, true);
  ASSERT_TRUE(fs::exists(d / "kth" / kKthRobotIdsFile));
  const Session back = openPath(d / "kth");
  EXPECT_EQ(robotOfFrames(back), robotOfFrames(s));
  // A user's correction: every scan to robot 0 but the last, to robot 7.
  {
    std::ofstream out(d / "kth" / kKthRobotIdsFile);
    out << "# corrected\n";
    for (std::size_t i = 0; i < s.frames().size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%06zu", i);
      out << name << ' ' << (i + 1 == s.frames().size() ? 7 : 0) << '\n';
    }
  }
  const Session corrected = openPath(d / "kth");
  EXPECT_EQ(corrected.robots.size(), 8u);
  EXPECT_EQ(corrected.frames().back().meta.robot, 7);
  EXPECT_EQ(corrected.frames().front().meta.robot, 0);
}

TEST(KthRobotInference, BadRobotIdsFileIsRefusedWithItsLine) {
  TempDir d;
  writeKth(familyMember(12), d / "kth");
  {
    std::ofstream out(d / "kth" / kKthRobotIdsFile);
    out << "000000 0\n000002 1\n";
  }
  try {
    openPath(d / "kth");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("robot_ids.txt: line 2: scan '000002' where '000001' was expected"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ghostlab::io
