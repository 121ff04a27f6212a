// The scenario family: deterministic draws, the spread of what it draws over the tuning
// seeds, new sensor and body models, and exact counts of a few members (regression).
#include <gtest/gtest.h>

#include <set>

#include "core/sim/DepthCamera.h"
#include "core/sim/RayScene.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"

namespace ghostlab::sim {
namespace {

TEST(SimFamily, SameSeedSameDrawAndOthersDiffer) {
  const FamilyDraw a = drawFamily(17), b = drawFamily(17), c = drawFamily(18);
  EXPECT_EQ(a.summary, b.summary);
  EXPECT_EQ(a.spec.robots.size(), b.spec.robots.size());
  EXPECT_EQ(a.spec.robots[0].schedule, b.spec.robots[0].schedule);
  EXPECT_NE(a.summary, c.summary);
  EXPECT_EQ(a.spec.name, "family:17");
}

TEST(SimFamily, TuningSeedsDrawEveryTeamKindRoomShapeAndBody) {
  std::set<int> teams, robots;
  bool l = false, corridor = false, cylinder = false, box = false, mastless = false, pan = false, nod = false;
  double minPitch = 0, maxPitch = 0;
  for (std::uint64_t s = 1; s <= 99; ++s) {
    const FamilyDraw d = drawFamily(s);
    validate(d.spec);  // every member can be simulated
    teams.insert(int(d.team));
    robots.insert(int(d.spec.robots.size()));
    l |= d.summary[1].find("L-shape") != std::string::npos;
    corridor |= d.summary[1].find("corridor") != std::string::npos;
    for (const RobotSpec& r : d.spec.robots) {
      cylinder |= r.cylinderBody;
      box |= !r.cylinderBody;
      mastless |= r.body.mastSize.z() == 0.0f;
      if (r.sensor.kind == SensorKind::Laser2D) {
        minPitch = std::min(minPitch, r.sensor.pitchDeg);
        maxPitch = std::max(maxPitch, r.sensor.pitchDeg);
        EXPECT_LE(std::abs(r.sensor.pitchDeg), 30.0);
      }
      if (r.sensor.kind == SensorKind::DepthCamera) {
        EXPECT_GE(r.sensor.depth.hfovDeg, 55.0);
        EXPECT_LE(r.sensor.depth.hfovDeg, 90.0);
        pan |= r.sensor.depth.motion == DepthSpec::Motion::Pan;
        nod |= r.sensor.depth.motion == DepthSpec::Motion::Nod;
      }
    }
  }
  EXPECT_EQ(teams.size(), std::size_t(kFamilyTeamCount));
  EXPECT_EQ(robots, (std::set<int>{2, 3, 4, 5}));
  EXPECT_TRUE(l && corridor && cylinder && box && mastless && pan && nod);
  EXPECT_LT(minPitch, -20.0);
  EXPECT_GT(maxPitch, 20.0);
}

TEST(SimFamily, RobotsNeverOverlap) {
  for (std::uint64_t s : {3u, 7u, 12u}) {
    const FamilyDraw d = drawFamily(s);
    const Session session = simulate(d.spec, s);
    const std::size_t n = session.robots.size();
    for (std::size_t f = 0; f + n <= session.frames().size(); f += n)
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b) {
          const Pose2 pa = *session.frames()[f + a].meta.truth, pb = *session.frames()[f + b].meta.truth;
          const double need = session.robots[a].body.footprintRadius() + session.robots[b].body.footprintRadius();
          ASSERT_GE(std::hypot(pa.x - pb.x, pa.y - pb.y), need) << "seed " << s << " frame " << f;
        }
  }
}

TEST(SimFamily, DepthCameraNodsAboutItsMount) {
  DepthSpec c;
  c.motion = DepthSpec::Motion::Nod;
  c.amplitudeDeg = 30.0;
  c.periodSeconds = 4.0;
  const Eigen::Vector3d up = depthSwing(c, 1.0) * Eigen::Vector3d::UnitX();  // a quarter period: full swing
  EXPECT_NEAR(std::atan2(up.z(), up.x()) * 180.0 / M_PI, 30.0, 1e-9);
  c.motion = DepthSpec::Motion::Pan;
  const Eigen::Vector3d left = depthSwing(c, 1.0) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(left.y(), left.x()) * 180.0 / M_PI, 30.0, 1e-9);
  EXPECT_NEAR(left.z(), 0.0, 1e-12);
}

TEST(SimFamily, CylinderBodyIsHitOnItsRoundSide) {
  RoomSpec room = defaultRoom();
  room.obstacles.clear();
  RobotSpec r = teamRobot(0, SensorKind::DownLaser);
  r.cylinderBody = true;
  r.body.size = {0.4f, 0.4f, 0.3f};
  r.body.wheelClearance = 0.0f;
  const RayScene scene(room, {r, teamRobot(1, SensorKind::DownLaser)});
  const RobotPlacement placed[2] = {RobotPlacement::of({2.0, 2.0, 0.0}), RobotPlacement::of({0.5, 0.5, 0.0})};
  // A ray 0.15 m beside the axis meets the circle at sqrt(0.2^2 - 0.15^2) before the axis;
  // the box would have been hit at 0.2.
  const RayHit h = scene.cast({1.0, 2.15, 0.1}, {1, 0, 0}, 5.0, placed, 1);
  ASSERT_EQ(h.kind, HitKind::Body);
  EXPECT_NEAR(h.distance, 1.0 - std::sqrt(0.04 - 0.0225), 1e-7);  // float room geometry
  // The corner region of the box is empty space for a cylinder.
  const RayHit miss = scene.cast({1.0, 2.19, 0.1}, {1, 0, 0}, 5.0, placed, 1);
  EXPECT_NEAR(miss.distance, 1.0 - std::sqrt(0.04 - 0.19 * 0.19), 1e-7);
  // A diagonal ray 0.21 m from the axis crosses the box's corner (half-diagonal 0.28 m) but
  // misses the cylinder (radius 0.2 m).
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d side = Eigen::Vector3d(1, -1, 0).normalized();
  const RayHit corner = scene.cast(Eigen::Vector3d(2, 2, 0.1) - dir + 0.21 * side, dir, 5.0, placed, 1);
  EXPECT_NE(corner.kind, HitKind::Body);
}

// Exact counts of family members (regression: a change to the family or the sensor models
// changes them; say why in the commit).
TEST(SimFamily, MembersHaveTheirCounts) {
  const Session laser = simulate(drawFamily(12).spec, 12);
  EXPECT_EQ(laser.robots.size(), 4u);
  EXPECT_EQ(laser.pointCount(), 144600u);
  EXPECT_EQ(laser.truth().countGhosts(), 9215u);
  const Session stereo = simulate(drawFamily(11).spec, 11);
  EXPECT_EQ(stereo.pointCount(), 686523u);
  EXPECT_EQ(stereo.truth().countGhosts(), 161992u);
}

}  // namespace
}  // namespace ghostlab::sim
