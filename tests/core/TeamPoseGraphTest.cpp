// The team pose graph on hand-built graphs whose optimum is known: three robots, four stops
// each, every constraint computed from the true poses (so the truth has zero residual and
// is the unique optimum once the anchor fixes the gauge), started from a perturbed guess.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mapping/TeamPoseGraph.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace team_pose_graph_test {

using namespace ghostlab;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Team {
  std::vector<Pose2> truth;  // node r * 4 + k: robot r, stop k
  TeamPoseGraph graph;
};

Eigen::Matrix3d info(double sxy, double sth) {
  return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (sth * sth)).asDiagonal();
}

Eigen::Vector2d seenFrom(const Pose2& a, const Pose2& b) {
  const Pose2 d = a.between(b);
  return {d.x, d.y};
}

PoseConstraint sighting(const Team& t, std::size_t a, std::size_t b, ConstraintKind kind = ConstraintKind::Sighting) {
  PoseConstraint c;
  c.kind = kind;
  c.a = a;
  c.b = b;
  c.seen = seenFrom(t.truth[a], t.truth[b]);
  const double range = c.seen.norm(), bearing = std::atan2(c.seen.y(), c.seen.x());
  c.information.setIdentity();
  c.information.topLeftCorner<2, 2>() = sightingInformation(range, bearing, 0.03, 1.0 * kDeg);
  return c;
}

/// Robot 0 (the anchored observer) edges along x; robots 1 and 2 drive away from it.
Team consistentTeam() {
  Team t;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) {
      const Pose2 p = r == 0 ? Pose2{1.0 + 0.2 * k, 2.0, 0.05 * k}
                             : (r == 1 ? Pose2{3.0 + 1.2 * k, 3.5 + 0.3 * k, -0.4 + 0.1 * k}
                                       : Pose2{2.5 + 0.9 * k, 0.5 - 0.2 * k, 0.8 - 0.15 * k});
      t.truth.push_back(p);
      // Start away from the truth (not the anchor): up to 0.3 m and 6 degrees.
      const double e = r == 0 && k == 0 ? 0.0 : 1.0;
      t.graph.add({p.x + e * 0.3 * std::sin(1.7 * r + k), p.y - e * 0.25 * std::cos(2.3 * k + r),
                   p.theta + e * 6 * kDeg * std::sin(3.1 * k + 2 * r)},
                  r == 0 && k == 0);
    }
  auto node = [](int r, int k) { return std::size_t(r * 4 + k); };
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k + 1 < 4; ++k) {
      PoseConstraint c;
      c.kind = ConstraintKind::Odometry;
      c.a = node(r, k);
      c.b = node(r, k + 1);
      c.relative = t.truth[c.a].between(t.truth[c.b]);
      c.information = info(0.05, 2 * kDeg);
      t.graph.constraints.push_back(c);
    }
  for (int k = 0; k < 4; ++k) {
    // The observer and robot 1 see each other at every stop; the observer sees robot 2.
    t.graph.constraints.push_back(sighting(t, node(0, k), node(1, k), ConstraintKind::Mutual));
    t.graph.constraints.push_back(sighting(t, node(1, k), node(0, k), ConstraintKind::Mutual));
    t.graph.constraints.push_back(sighting(t, node(0, k), node(2, k)));
    // Robot 2 sees robot 1 (a seeing constraint for robot 2's heading).
    t.graph.constraints.push_back(sighting(t, node(2, k), node(1, k)));
  }
  // Scan matches on the map for the observer's later stops, and one loop closure: robot 2's
  // last stop matched on robot 1's first scan.
  for (int k = 1; k < 4; ++k) {
    PoseConstraint c;
    c.kind = ConstraintKind::ScanMatch;
    c.a = c.b = node(0, k);  // unary: the pose in the map
    c.relative = t.truth[c.a];
    c.information = info(0.05, 1 * kDeg);
    t.graph.constraints.push_back(c);
  }
  PoseConstraint loop;
  loop.kind = ConstraintKind::LoopClosure;
  loop.a = node(1, 0);
  loop.b = node(2, 3);
  loop.relative = t.truth[loop.a].between(t.truth[loop.b]);
  loop.information = info(0.05, 1 * kDeg);
  t.graph.constraints.push_back(loop);
  return t;
}

double worstError(const std::vector<Pose2>& got, const std::vector<Pose2>& truth) {
  double worst = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) worst = std::max(worst, got[i].distanceTo(truth[i]));
  return worst;
}

double worstHeading(const std::vector<Pose2>& got, const std::vector<Pose2>& truth) {
  double worst = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, std::abs(Pose2::wrapAngle(got[i].theta - truth[i].theta)));
  return worst;
}

/// A false sighting: robot 2's second stop claims to see robot 1's at a point 1.5 m off.
PoseConstraint falseSighting(const Team& t) {
  PoseConstraint c = sighting(t, 2 * 4 + 1, 1 * 4 + 1);
  c.seen += Eigen::Vector2d(1.2, -0.9);
  return c;
}

}  // namespace

TEST(TeamPoseGraph, ConsistentThreeRobotGraphIsRecoveredToAMillimetre) {
  const Team t = consistentTeam();
  ASSERT_GT(worstError(t.graph.poses, t.truth), 0.2);  // the guess is well off
  const GraphSolveResult r = solve(t.graph);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(worstError(r.poses, t.truth), 1e-3);
  EXPECT_LT(worstHeading(r.poses, t.truth), 1e-3);  // 1 mrad
  // The anchor did not move, and every constraint is met (whitened residuals ~ 0).
  EXPECT_DOUBLE_EQ(r.poses[0].x, t.truth[0].x);
  for (double res : r.residual) EXPECT_LT(res, 1e-3);
  EXPECT_LT(r.finalCost, 1e-8);
}

TEST(TeamPoseGraph, OneFalseSightingIsRejectedByTheRobustLoss) {
  Team t = consistentTeam();
  t.graph.constraints.push_back(falseSighting(t));
  const std::size_t bad = t.graph.constraints.size() - 1;

  const GraphSolveResult robust = solve(t.graph);
  EXPECT_LT(worstError(robust.poses, t.truth), 5e-3);
  EXPECT_GT(robust.residual[bad], 20.0);  // left unmet, tens of sigmas
  EXPECT_LT(robust.weight[bad], 0.02);    // and nearly weightless
  for (std::size_t k = 0; k < bad; ++k) EXPECT_GT(robust.weight[k], 0.9) << toString(t.graph.constraints[k].kind);

  // Without the robust loss the same sighting drags the team by centimetres or more.
  GraphSolveOptions plain;
  plain.robust = false;
  const GraphSolveResult pulled = solve(t.graph, plain);
  EXPECT_GT(worstError(pulled.poses, t.truth), 0.05);

  // Switched off (as the Map tab's click does), the optimum is exact again.
  t.graph.constraints[bad].enabled = false;
  const GraphSolveResult off = solve(t.graph);
  EXPECT_LT(worstError(off.poses, t.truth), 1e-3);
  EXPECT_EQ(off.residual[bad], 0.0);
}

TEST(TeamPoseGraph, ConstraintOutOfRangeIsAnError) {
  Team t = consistentTeam();
  PoseConstraint c;
  c.a = 0;
  c.b = 99;
  t.graph.constraints.push_back(c);
  EXPECT_THROW(solve(t.graph), std::invalid_argument);
}

}  // namespace team_pose_graph_test
