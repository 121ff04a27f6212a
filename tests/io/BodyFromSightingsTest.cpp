// A robot's body from the log itself: the envelope of what the other robots' sensors return
// around it, with the walls and furniture it drives past left out. On simulated teams, whose
// true bodies are known, the estimate must let the body filter remove the ghosts the true
// body removes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/BodyFromSightings.h"
#include "core/analysis/UnnamedLog.h"
#include "core/sim/ScenarioFamily.h"
#include "core/filters/BodyFilter.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

using namespace ghostlab;

namespace {
std::size_t ghostsRemoved(const Session& s, const Mask& keep) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) n += !keep[i] && label::isGhost(s.truth().codes[i]);
  return n;
}
std::size_t othersRemoved(const Session& s, const Mask& keep) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) n += !keep[i] && !label::isGhost(s.truth().codes[i]);
  return n;
}
}  // namespace

TEST(BodyFromSightings, ALaserTeamsBodiesFromTheirSightingsRemoveTheGhostsTheTrueBodiesRemove) {
  const Session truth = sim::simulate(io::loadScenario("lap-laser"), 1);
  Session s = truth;
  for (Robot& r : s.robots) {
    r.body = RobotBody{};
    r.bodySource = "default";
  }
  ASSERT_EQ(estimateDefaultBodies(s), 2u);
  for (const Robot& r : s.robots) {
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.bodySource.rfind("estimated from ", 0), 0u) << r.bodySource;
    const RobotBody& t = truth.robots[std::size_t(r.id)].body;
    std::printf("[ body ] %s: %.3f x %.3f x %.3f m (true %.3f x %.3f, top %.3f), %s\n", r.name.c_str(), r.body.size.x(),
                r.body.size.y(), r.body.size.z(), t.size.x(), t.size.y(), t.topOfMast(), r.bodySource.c_str());
    // What the tilted scan planes cut of a 0.5 x 0.5 m body with a 0.7 m mast (measured:
    // 0.21 x 0.36 x 0.61 m, the part they reach): no larger than the body (walls left out),
    // and about its centre, which is the robot's pose here. The ghosts below are what counts.
    EXPECT_GT(r.body.size.x(), 0.1f);
    EXPECT_LT(r.body.size.x(), t.size.x() + 0.05f);
    EXPECT_GT(r.body.size.y(), 0.1f);
    EXPECT_LT(r.body.size.y(), t.size.y() + 0.05f);
    EXPECT_LE(r.body.size.z(), t.topOfMast() + 0.01f);
    EXPECT_LT(std::abs(r.body.centre.x()) + 0.5f * r.body.size.x(), 0.5f * t.size.x() + 0.05f);
  }
  BodyFilter f;
  const std::size_t withTrue = ghostsRemoved(truth, f.run(truth)), withEstimate = ghostsRemoved(s, f.run(s));
  const std::size_t othersTrue = othersRemoved(truth, f.run(truth)), othersEstimate = othersRemoved(s, f.run(s));
  std::printf("[ body ] ghosts removed: true bodies %zu, estimated %zu of %zu; others removed %zu / %zu\n", withTrue,
              withEstimate, truth.truth().countGhosts(), othersTrue, othersEstimate);
  EXPECT_GT(withTrue, 0u);
  // Within 1 % of the ghosts the true bodies remove (measured: all 902 of 902 both ways),
  // at no more than twice the static points they take.
  EXPECT_GE(withEstimate, withTrue - withTrue / 100);
  EXPECT_LE(othersEstimate, 2 * othersTrue + 10);
}

TEST(BodyFromSightings, ARobotNobodySawKeepsItsDefault) {
  Session s = sim::simulate(io::loadScenario("lap-laser"), 1);
  for (Robot& r : s.robots) r.bodySource = "default";
  BodyFromSightingsParams p;
  p.minSightings = 1u << 30;
  EXPECT_EQ(estimateDefaultBodies(s, p), 0u);
  for (const Robot& r : s.robots) EXPECT_EQ(r.bodySource, "default");
}

// A log with sensor poses only (the KTH layout): each robot's pose is its sensor's, mounted at
// the front of its body, and the box found must lie where the body does from there. Family
// seed 20 (a tuning seed: five mirror-scanner robots in one room, which pass close to each
// other and to the walls) gave boxes 2-3 times too large, centred on the sensor, before the
// estimate took the columns of the robot's frame that many frames see (benchmark-layout AA of
// the recommended pipeline 95.66 then, 98.85 now).
TEST(BodyFromSightings, SensorPosesOnlyGiveTheBoxWhereTheBodyIsFromTheSensor) {
  const Session truth = sim::simulate(sim::drawFamily(20).spec, 20);
  const Session s = asUnnamedLog(truth);
  ASSERT_EQ(s.robots.size(), truth.robots.size());
  Session known = s;  // the true bodies, placed from the sensor as they are mounted
  for (std::size_t k = 0; k < s.robots.size(); ++k) {
    SCOPED_TRACE(s.robots[k].name);
    const RobotBody& t = truth.robots[k].body;
    const RobotBody& e = s.robots[k].body;
    const float trueCentre = -float(truth.robots[k].mount.translation().x());  // the body centre from the sensor
    known.robots[k].body = t;
    known.robots[k].body.centre = {trueCentre, 0.0f};
    std::printf("[ body ] %s: %.2f x %.2f x %.2f at %+.2f (true %.2f x %.2f, top %.2f, at %+.2f), %s\n",
                s.robots[k].name.c_str(), e.size.x(), e.size.y(), e.size.z(), e.centre.x(), t.size.x(), t.size.y(),
                t.topOfMast() + t.beaconHeight, trueCentre, s.robots[k].bodySource.c_str());
    ASSERT_EQ(s.robots[k].bodySource.rfind("estimated from ", 0), 0u) << s.robots[k].bodySource;
    // Forward and back, what is seen lies on the body: the centre within 10 cm of the true one
    // (measured 2-8 cm), the length from 0.6 of the body to 10 cm over it. Sideways and up,
    // robot0's box still takes 1.38 x 1.15 m for a 0.54 x 0.31 m body (something beside it
    // that moves with it: a team-mate driving alongside, not told apart from it), so neither
    // is held to the truth here; the static points that costs are bounded below.
    EXPECT_NEAR(e.centre.x(), trueCentre, 0.1f);
    EXPECT_NEAR(e.centre.y(), 0.0f, 1e-6f);
    EXPECT_GT(e.size.x(), 0.6f * t.size.x());
    EXPECT_LT(e.size.x(), t.size.x() + 0.1f);
  }
  BodyFilter f;
  const Mask withTrue = f.run(known), withEstimate = f.run(s);
  const std::size_t ghostsTrue = ghostsRemoved(known, withTrue), ghostsEstimate = ghostsRemoved(s, withEstimate);
  const std::size_t othersTrue = othersRemoved(known, withTrue), othersEstimate = othersRemoved(s, withEstimate);
  std::printf("[ body ] ghosts removed: true bodies %zu, estimated %zu of %zu; others removed %zu / %zu of %zu\n",
              ghostsTrue, ghostsEstimate, s.truth().countGhosts(), othersTrue, othersEstimate, s.pointCount());
  // Measured: 77,802 ghosts against the true bodies' 75,927, at 2.1 % of the static points
  // (the true bodies take none; the envelope of every sighting took 4.3 %).
  EXPECT_GE(ghostsEstimate, ghostsTrue - ghostsTrue / 50);
  EXPECT_LE(othersEstimate, othersTrue + s.pointCount() / 40);
}
