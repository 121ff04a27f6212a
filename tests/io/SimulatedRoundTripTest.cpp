// A simulated team written and read back in both layouts.
#include <gtest/gtest.h>

#include "SessionFixtures.h"
#include "TempDir.h"
#include "core/sim/TeamSimulator.h"
#include "io/KthLayout.h"
#include "io/PathOpener.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"

namespace ghostlab::io {
namespace {

TEST(SimulatedRoundTrip, LapLaserSessionIsBitForBit) {
  test::TempDir d;
  const Session s = sim::simulate(loadScenario("lap-laser"), 7);
  ASSERT_GT(s.pointCount(), 10000u);
  ASSERT_TRUE(s.hasTruth());
  writeSession(s, d / "lap");
  const Session back = openPath(d / "lap");
  test::expectSameSession(s, back);
}

TEST(SimulatedRoundTrip, LapLaserKthKeepsGhostCount) {
  test::TempDir d;
  const Session s = sim::simulate(loadScenario("lap-laser"), 7);
  writeKth(s, d / "kth");
  const Session back = openPath(d / "kth");
  EXPECT_EQ(back.frames().size(), s.frames().size());
  EXPECT_EQ(back.pointCount(), s.pointCount());
  EXPECT_EQ(back.truth().countGhosts(), s.truth().countGhosts());
  EXPECT_EQ(back.truth().countStatic(), s.pointCount() - s.truth().countGhosts());
}

}  // namespace
}  // namespace ghostlab::io
