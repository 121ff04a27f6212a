// The team pose graph in the Map tab (issue 23, part 4), through the real Viewer: a
// hand-built graph on the GUI test team (two robots, four stops each; node i = frame i) is
// drawn over the map, each constraint a line of its kind's colour (faint when the robust
// loss turned it down); a pointer click on the
// line of the good mutual sighting switches it off (drawn dashed), the graph is re-solved in
// a job and the false one-way sighting it outvoted takes over: robot 1 turns 20 degrees
// about robot 0's first pose, exactly where the false sighting and robot 1's own sighting
// of robot 0 agree; "Apply localization" then moves the frames to the re-solved poses.
//
// The graph: frame 0 (robot 0 at (1, 1)) is the anchor; odometry along each robot's four
// stops; a scan match and a loop closure along robot 0's (consistent); the mutual detection
// at t = 0 (0 sees 1 at (2, 0), 1 sees 0 at (-2, 0) in their body frames); a false one-way
// sighting 0 -> 1 at 2 m, 20 degrees to the left. With all on the Cauchy loss leaves the
// false sighting about 20 sigmas off and a weight near 0.01; with the mutual 0 -> 1 off, the
// remaining constraints agree exactly at robot 1's poses rotated 20 degrees about (1, 1).
//
// GHOSTLAB_MAP_GRAPH_PNG=DIR writes this test's window before and after the switch to
// DIR/map-graph-team.png and DIR/map-graph-team-off.png, and renders the Map tab with the graph of mirror-team-hall
// seed 1 (a cooperative localization, some 20 s here) and after switching its strongest
// mutual sighting off, to DIR/map-graph-hall.png and DIR/map-graph-hall-off.png.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "GuiTestSession.h"
#include "ViewerClicks.h"
#include "core/mapping/CooperativeLocalizer.h"
#include "core/mapping/TeamPoseGraph.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "ui/app/MapBinding.h"
#include "ui/app/Viewer.h"
#include "ui/panels/MapPanel.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kFalseAngle = 20.0 * kDeg;

struct HandGraph {
  TeamPoseGraph graph;
  std::size_t goodMutual = 0, falseSighting = 0;
};

Eigen::Matrix3d infoXYT(double sxy, double st) {
  return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (st * st)).asDiagonal();
}

PoseConstraint sighting(ConstraintKind kind, std::size_t a, std::size_t b, Eigen::Vector2d seen) {
  PoseConstraint c;
  c.kind = kind;
  c.a = a;
  c.b = b;
  c.seen = seen;
  c.information = Eigen::Matrix3d::Identity();
  c.information.topLeftCorner<2, 2>() =
      sightingInformation(seen.norm(), std::atan2(seen.y(), seen.x()), 0.05, 1.0 * kDeg);
  return c;
}

/// The graph on the team session's frames (frame 2t + r is robot r's stop t).
HandGraph handGraph(const Session& s) {
  HandGraph h;
  TeamPoseGraph& g = h.graph;
  const auto& frames = s.frames();
  for (std::size_t i = 0; i < frames.size(); ++i) g.add(*frames[i].meta.truth, i == 0);
  auto between = [&](ConstraintKind kind, std::size_t a, std::size_t b, double sxy, double st) {
    PoseConstraint c;
    c.kind = kind;
    c.a = a;
    c.b = b;
    c.relative = frames[a].meta.truth->between(*frames[b].meta.truth);
    c.information = infoXYT(sxy, st);
    g.constraints.push_back(c);
  };
  for (std::size_t i = 0; i + 2 < frames.size(); ++i) between(ConstraintKind::Odometry, i, i + 2, 0.05, 1.0 * kDeg);
  between(ConstraintKind::ScanMatch, 0, 2, 0.02, 0.3 * kDeg);
  between(ConstraintKind::LoopClosure, 0, 6, 0.02, 0.3 * kDeg);
  h.goodMutual = g.constraints.size();
  g.constraints.push_back(sighting(ConstraintKind::Mutual, 0, 1, {2, 0}));
  g.constraints.push_back(sighting(ConstraintKind::Mutual, 1, 0, {-2, 0}));
  h.falseSighting = g.constraints.size();
  g.constraints.push_back(sighting(ConstraintKind::Sighting, 0, 1, 2.0 * Eigen::Vector2d(std::cos(kFalseAngle), std::sin(kFalseAngle))));
  return h;
}

/// A cooperative report whose refinement is the graph's solution; the sequential poses (the
/// graph's initial guess) are the truth moved 5 cm.
LocalizationReport handReport(const Session& s, TeamPoseGraph graph) {
  LocalizationReport r;
  r.mode = LocalizationMode::Cooperative;
  for (std::size_t i = 1; i < graph.poses.size(); ++i) {
    graph.poses[i].x += 0.03;
    graph.poses[i].y -= 0.04;
  }
  const GraphSolveResult sol = solve(graph, LocalizationParams{}.refinement.solver);
  for (std::size_t i = 0; i < s.frames().size(); ++i) {
    ScanLocalization sc;
    sc.frame = i;
    sc.robot = s.frames()[i].meta.robot;
    sc.stamp = s.frames()[i].meta.stamp;
    sc.truth = s.frames()[i].meta.truth;
    sc.odometry = *sc.truth;
    sc.sequential = graph.poses[i];
    sc.pose = sol.poses[i];
    sc.fix = i == 0 ? PoseFix::Anchor : i == 1 ? PoseFix::Mutual : PoseFix::Odometry;
    r.scans.push_back(sc);
  }
  r.refined = true;
  r.refinement.graph = std::move(graph);
  r.refinement.solution = sol;
  r.refinement.poses = sol.poses;
  r.refinement.rounds = 1;
  scoreLocalization(r);
  return r;
}

int colourDistance(const std::uint8_t* px, std::uint32_t c) {
  const int r = int(c & 0xff), g = int((c >> 8) & 0xff), b = int((c >> 16) & 0xff);
  return std::max({std::abs(px[0] - r), std::abs(px[1] - g), std::abs(px[2] - b)});
}

/// Of the pixels under the middle 60 % of a line, sampled every pixel along it, the share
/// within 30 levels of colour c.
double shareOfColourAlong(const RgbaImage& img, const ScreenSegment& s, std::uint32_t c) {
  const float len = (s.b - s.a).norm();
  int n = 0, hit = 0;
  for (float t = 0.2f * len; t <= 0.8f * len; t += 1.0f) {
    const Eigen::Vector2f p = s.a + (s.b - s.a) * (t / len);
    const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
    ++n;
    hit += colourDistance(img.at(x, y), c) <= 30;
  }
  return n ? double(hit) / double(n) : 0.0;
}

Eigen::Vector2f midpoint(const ScreenSegment& s) { return 0.5f * (s.a + s.b); }

void clickAt(Viewer& v, const Eigen::Vector2f& p) {
  v.frame({InputEvent::move(p.x(), p.y())}, clicks::kDt);
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, clicks::kDt);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, clicks::kDt);
}

/// Moves the pointer down the right panel's left column until a button `label` is hovered
/// (the Map tab's buttons start at the left of the panel), then clicks it.
bool clickButtonInColumn(Viewer& v, const char* label) {
  const ImGuiWindow* w = ImGui::FindWindowByName("##right");
  if (!w) return false;
  const auto ids = clicks::buttonIdsInTabs(label);
  float below = w->Pos.y + 40;  // under the map canvas: its lowest line
  for (const ScreenSegment& s : v.map().tab.graphLines) below = std::max({below, s.a.y(), s.b.y()});
  for (float y = below; y < w->Pos.y + w->Size.y; y += 9) {  // buttons are 19 px tall
    v.frame({InputEvent::move(w->Pos.x + 24, y)}, clicks::kDt);
    if (std::find(ids.begin(), ids.end(), GImGui->HoveredId) == ids.end()) continue;
    v.frame({InputEvent::button(input::kLeft, input::kPress)}, clicks::kDt);
    v.frame({InputEvent::button(input::kLeft, input::kRelease)}, clicks::kDt);
    v.frame({}, clicks::kDt);
    return true;
  }
  return false;
}

}  // namespace

TEST(MapPoseGraph, DrawnByKindAClickSwitchesASightingOffAndTheReSolveFollowsTheFalseOne) {
  auto backend = makeBackend("osmesa", 1280, 900);
  ViewerOptions o = guitest::teamViewerOptions();
  AppState st;
  st.rightTab = RightTab::Map;
  Viewer v(*backend, o, st);
  v.open("team");
  v.waitForJobs();
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  ASSERT_EQ(s.frames().size(), 8u);
  const HandGraph h = handGraph(s);
  MapTab& tab = v.map().tab;
  tab.setReport(handReport(s, h.graph));
  ASSERT_TRUE(tab.graph);
  const std::size_t nc = h.graph.constraints.size();
  ASSERT_EQ(nc, 11u);

  // All on: the robust loss outvotes the false sighting; robot 1 stays at its true poses.
  EXPECT_LT(tab.solution.weight[h.falseSighting], 0.05);
  EXPECT_GT(tab.solution.residual[h.falseSighting], 10.0);
  EXPECT_GT(tab.solution.weight[h.goodMutual], 0.95);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_LT(tab.solution.poses[i].distanceTo(*s.frames()[i].meta.truth), 0.02) << i;
  EXPECT_LT(tab.report->meanPositionError, 0.02);

  v.frame({}, 0.1);
  v.frame({}, 0.1);
  ASSERT_EQ(tab.graphLines.size(), nc);
  const RgbaImage drawn = v.capture();
  const char* pngDir = std::getenv("GHOSTLAB_MAP_GRAPH_PNG");
  if (pngDir) writePng(std::string(pngDir) + "/map-graph-team.png", drawn);
  // Every constraint at full weight is drawn in its kind's colour along its line (the false
  // sighting, at weight 0.01, is the 1 px faint one: left out).
  for (std::size_t k = 0; k < nc; ++k) {
    const PoseConstraint& c = h.graph.constraints[k];
    const double share = shareOfColourAlong(drawn, tab.graphLines[k], constraintColour(c.kind));
    std::printf("constraint %zu (%s): width %.1f px, %.0f %% of its line in its colour\n", k, toString(c.kind),
                constraintWidth(constraintStrength(c, tab.solution.weight[k])), 100 * share);
    // Left out: the false sighting, and robot 0's odometry 2 -> 4 and 4 -> 6, which lie on
    // the loop closure 0 -> 6 (robot 0 drives a straight line) drawn after them.
    // The loop closure passes under the nodes 2 and 4 (drawn on top): 76 % here.
    if (k != h.falseSighting && k != 2 && k != 4) {
      EXPECT_GT(share, k == 7 ? 0.65 : 0.9) << k << " " << toString(c.kind);
    }
  }
  // The outvoted false sighting is drawn faint (30 % opacity at weight 0, 1 px).
  EXPECT_LT(shareOfColourAlong(drawn, tab.graphLines[h.falseSighting], constraintColour(ConstraintKind::Sighting)), 0.1);
  // Thicker for the stronger: scan match and loop closure (2 cm) over odometry (5 cm) over
  // the outvoted false sighting.
  const float odo = constraintWidth(constraintStrength(h.graph.constraints[0], 1.0));
  EXPECT_GT(constraintWidth(constraintStrength(h.graph.constraints[6], 1.0)), odo + 0.5f);
  EXPECT_GT(odo, constraintWidth(constraintStrength(h.graph.constraints[h.falseSighting],
                                                    tab.solution.weight[h.falseSighting])));

  // The pointer over the good mutual sighting's line picks it (the other mutual sighting's
  // line runs 5 px beside it, the false one's 10 px); the click switches it off.
  const ScreenSegment goodLine = tab.graphLines[h.goodMutual];
  v.frame({InputEvent::move(midpoint(goodLine).x(), midpoint(goodLine).y())}, clicks::kDt);
  EXPECT_EQ(tab.hoveredConstraint, int(h.goodMutual));
  clickAt(v, midpoint(goodLine));
  v.waitForJobs();
  v.frame({InputEvent::move(5, 5)}, clicks::kDt);  // the pointer away (no tooltip, no highlight)
  v.frame({}, clicks::kDt);
  EXPECT_FALSE(tab.graph->constraints[h.goodMutual].enabled);
  for (std::size_t k = 0; k < nc; ++k)
    if (k != h.goodMutual) {
      EXPECT_TRUE(tab.graph->constraints[k].enabled) << k;
    }
  ASSERT_TRUE(tab.resolved);
  EXPECT_FALSE(tab.resolving);

  // Re-solved: the false sighting now holds (full weight, no residual), robot 1 turned 20
  // degrees about (1, 1) with its odometry intact; robot 0 did not move.
  EXPECT_GT(tab.solution.weight[h.falseSighting], 0.99);
  EXPECT_LT(tab.solution.residual[h.falseSighting], 0.05);
  EXPECT_EQ(tab.solution.residual[h.goodMutual], 0.0);  // left out of the solve
  const Eigen::Rotation2Dd turn(kFalseAngle);
  for (std::size_t i = 0; i < 8; ++i) {
    const Pose2& t = *s.frames()[i].meta.truth;
    const Pose2& p = tab.solution.poses[i];
    Pose2 want = t;
    if (i % 2 == 1) {
      const Eigen::Vector2d q = Eigen::Vector2d(1, 1) + turn * Eigen::Vector2d(t.x - 1, t.y - 1);
      want = {q.x(), q.y(), t.theta + kFalseAngle};
    }
    EXPECT_NEAR(p.x, want.x, 1e-3) << i;
    EXPECT_NEAR(p.y, want.y, 1e-3) << i;
    EXPECT_NEAR(Pose2::wrapAngle(p.theta - want.theta), 0.0, 1e-4) << i;
    EXPECT_DOUBLE_EQ(tab.report->scans[i].pose.x, p.x);
  }
  // The error line follows: robot 1's scans are now 0.35-0.85 m off (2 sin 10 deg times
  // their distance from (1, 1)); 4 of the 7 scored scans.
  std::printf("mean position error: %.3f m after the re-solve\n", tab.report->meanPositionError);
  EXPECT_GT(tab.report->meanPositionError, 0.25);

  // The switched-off line is drawn dashed and faded: little of it in the full colour.
  const RgbaImage off = v.capture();
  if (pngDir) writePng(std::string(pngDir) + "/map-graph-team-off.png", off);
  const double offShare = shareOfColourAlong(off, tab.graphLines[h.goodMutual], constraintColour(ConstraintKind::Mutual));
  std::printf("switched-off mutual sighting: %.0f %% of its line in full colour\n", 100 * offShare);
  EXPECT_LT(offShare, 0.1);
  // The false sighting, at full weight now, is drawn in its colour.
  EXPECT_GT(shareOfColourAlong(off, tab.graphLines[h.falseSighting], constraintColour(ConstraintKind::Sighting)), 0.9);

  // "Apply localization" applies the re-solved poses to the session's frames.
  ASSERT_TRUE(clickButtonInColumn(v, "Apply localization"));
  v.waitForJobs();
  v.frame({}, clicks::kDt);
  EXPECT_EQ(tab.message.rfind("re-solved poses applied to 8 scans (1 constraints off)", 0), 0u) << tab.message;
  EXPECT_FALSE(tab.resolved);
  ASSERT_TRUE(tab.graph);  // the switches stay
  EXPECT_FALSE(tab.graph->constraints[h.goodMutual].enabled);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(s.frames()[i].meta.estimate.x, tab.solution.poses[i].x) << i;
    EXPECT_DOUBLE_EQ(s.frames()[i].meta.estimate.y, tab.solution.poses[i].y) << i;
  }

  // Clicking the dashed line switches it on again and the first solution comes back.
  v.frame({}, clicks::kDt);
  clickAt(v, midpoint(tab.graphLines[h.goodMutual]));
  v.waitForJobs();
  v.frame({}, clicks::kDt);
  EXPECT_TRUE(tab.graph->constraints[h.goodMutual].enabled);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_LT(tab.solution.poses[i].distanceTo(*s.frames()[i].meta.truth), 0.02) << i;
}

// Renders the Map tab with the graph of mirror-team-hall seed 1 (see the header); skipped
// unless GHOSTLAB_MAP_GRAPH_PNG names a directory.
TEST(MapPoseGraph, HallScreenshots) {
  const char* dir = std::getenv("GHOSTLAB_MAP_GRAPH_PNG");
  if (!dir) GTEST_SKIP() << "set GHOSTLAB_MAP_GRAPH_PNG=DIR to render the hall's graph";
  auto backend = makeBackend("osmesa", 1600, 1000);
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return sim::simulate(io::loadScenario("mirror-team-hall"), 1); };
  o.recentFile = "-";
  o.synchronousJobs = true;
  AppState st;
  st.rightTab = RightTab::Map;
  st.panels.rightWidth = 760;
  Viewer v(*backend, o, st);
  v.open("mirror-team-hall");
  v.waitForJobs();
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  LocalizationParams p;
  const LocalizationReport rep = localize(*v.session(), p);
  ASSERT_TRUE(rep.refined);
  MapTab& tab = v.map().tab;
  tab.showDepth = false;
  tab.setReport(rep);
  for (int i = 0; i < 3; ++i) v.frame({}, 0.1);
  writePng(std::string(dir) + "/map-graph-hall.png", v.capture());
  std::printf("hall seed 1: %zu constraints, %.3f m before, %.3f m after, heading %.2f -> %.2f deg\n",
              tab.graph->constraints.size(), tab.report->meanSequentialError, tab.report->meanPositionError,
              tab.report->meanSequentialHeadingError / kDeg, tab.report->meanHeadingError / kDeg);
  // The strongest mutual sighting whose line is the one picked at its middle (lines crowd
  // in the corridor), switched off by a click there.
  std::size_t best = tab.graph->constraints.size();
  double strongest = 0;
  for (std::size_t k = 0; k < tab.graph->constraints.size(); ++k) {
    const PoseConstraint& c = tab.graph->constraints[k];
    const double sg = constraintStrength(c, tab.solution.weight[k]);
    bool alone = true;  // no other line within 2.5 px of its middle
    for (std::size_t j = 0; j < tab.graphLines.size() && alone; ++j)
      alone = j == k || distanceToSegment(midpoint(tab.graphLines[k]), tab.graphLines[j]) > 2.5f;
    if (c.kind == ConstraintKind::Mutual && sg > strongest && alone) {
      strongest = sg;
      best = k;
    }
  }
  ASSERT_LT(best, tab.graph->constraints.size());
  const PoseConstraint& c = tab.graph->constraints[best];
  v.frame({InputEvent::move(midpoint(tab.graphLines[best]).x(), midpoint(tab.graphLines[best]).y())}, clicks::kDt);
  EXPECT_EQ(tab.hoveredConstraint, int(best));
  clickAt(v, midpoint(tab.graphLines[best]));
  v.waitForJobs();
  v.frame({InputEvent::move(midpoint(tab.graphLines[best]).x(), midpoint(tab.graphLines[best]).y())}, clicks::kDt);
  v.frame({}, clicks::kDt);
  EXPECT_FALSE(tab.graph->constraints[best].enabled);
  writePng(std::string(dir) + "/map-graph-hall-off.png", v.capture());
  std::printf("switched off %s %zu -> %zu: %.3f m after the re-solve, heading %.2f deg\n", toString(c.kind), c.a, c.b,
              tab.report->meanPositionError, tab.report->meanHeadingError / kDeg);
}
