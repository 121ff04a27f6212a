// A robot's body from the log itself: the envelope of what the other robots' sensors return
// around it, with the walls and furniture it drives past left out. On simulated teams, whose
// true bodies are known, the estimate must let the body filter remove the ghosts the true
// body removes.
#include <gtest/gtest.h>

#include "core/analysis/BodyFromSightings.h"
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
    // What the tilted scan planes cut of a 0.5 x 0.5 m body with a 0.7 m mast: no larger than
    // the body (walls left out), and not much smaller.
    EXPECT_GT(r.body.size.x(), 0.6f * t.size.x());
    EXPECT_LT(r.body.size.x(), 1.2f * t.size.x());
    EXPECT_GT(r.body.size.y(), 0.6f * t.size.y());
    EXPECT_LT(r.body.size.y(), 1.2f * t.size.y());
    EXPECT_LE(r.body.size.z(), t.topOfMast() + 0.01f);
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
