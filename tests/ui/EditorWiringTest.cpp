// The editors wired into the window: a spotlight box face dragged with the mouse (scripted
// events through Viewer::frame on the offscreen backend) moves the box bound by what the
// pointer ray says, and the debounced VFA re-run that follows keeps exactly the points in
// the moved box; the outcome colours and the metrics follow the re-run.
#include <gtest/gtest.h>

#include <algorithm>

#include "GuiTestSession.h"
#include "core/analysis/ParameterSweep.h"
#include "core/filters/FilterRegistry.h"
#include "core/filters/VfaFilter.h"
#include "ui/app/EditorBinding.h"
#include "ui/app/Viewer.h"
#include "ui/jobs/JobRunner.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/SpotlightBoxes.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
ViewerOptions testOptions() { return guitest::teamViewerOptions(); }

const Eigen::AlignedBox3f kStartBox(Eigen::Vector3f(0.5f, 1.0f, -0.1f), Eigen::Vector3f(2.0f, 3.0f, 0.5f));

/// The editor with one explicit box and no colour blocks: the VFA keeps what is in the box.
void editOneBox(EditorBinding& e) {
  e.editor.autoSpotlights = false;
  e.editor.spotlights = SpotlightSet({kStartBox});
  e.editor.autoColourBlocks = false;
  e.editor.colourBlocks = ColourBlockSet();
  e.spotlights.selected = 0;
}

std::size_t insideCount(const Session& s, const Eigen::AlignedBox3f& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.pointCount(); ++i) n += b.contains(s.cloud().point(i));
  return n;
}

/// Where the pick ray under pixel (x, y) meets the plane z = z0 (independent of BoxDrag).
Eigen::Vector3f onPlaneZ(const Eigen::Matrix4d& w2c, int w, int h, double x, double y, float z0) {
  const Ray r = pickRay(w2c, w, h, x, y);
  const float t = (z0 - r.origin.z()) / r.direction.z();
  return r.origin + t * r.direction;
}

struct Drag {
  Eigen::Vector2d from, to;
};

/// Frames: hover the handle, press, move in 6 steps, release, then 8 idle frames (0.1 s each).
void dragInViewer(Viewer& v, const Drag& d) {
  v.frame({InputEvent::move(d.from.x(), d.from.y())}, 0.1);
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, 0.1);
  for (int i = 1; i <= 6; ++i) {
    const Eigen::Vector2d p = d.from + (d.to - d.from) * (i / 6.0);
    v.frame({InputEvent::move(p.x(), p.y())}, 0.1);
  }
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, 0.1);
}
}  // namespace

TEST(EditorWiring, DraggingABoxFaceMovesItsBoundAndTheVfaMaskFollows) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  st.view = "top";
  st.rightTab = RightTab::Spotlights;
  Viewer v(*backend, testOptions(), st);
  v.open("team");
  editOneBox(v.editors());
  v.frame({}, 0.1);
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  ASSERT_EQ(s.pointCount(), 840u);

  // The +x face handle on screen, and a drag 120 px to the right (top view: +x is right).
  const Eigen::Matrix4d w2c = v.worldToClip();
  const Eigen::Vector3f handle = BoxHandle::face(0, true).position(kStartBox);
  const auto px = toPixel(w2c, 1280, 800, handle);
  ASSERT_TRUE(px);
  ASSERT_GT(px->x(), 300);  // in the 3-D view, clear of the panels
  ASSERT_LT(px->x(), 900);
  const Drag d{*px, *px + Eigen::Vector2d(120, 0)};
  dragInViewer(v, d);

  // The face followed the pointer: its new x is where the final ray meets the handle's height.
  const Eigen::AlignedBox3f moved = v.editors().editor.spotlights.box(0);
  const float expectedX = onPlaneZ(w2c, 1280, 800, d.to.x(), d.to.y(), handle.z()).x();
  EXPECT_NEAR(moved.max().x(), expectedX, 0.01f);
  EXPECT_GT(moved.max().x() - kStartBox.max().x(), 0.3f);
  EXPECT_EQ(moved.min(), kStartBox.min());  // nothing else moved
  EXPECT_EQ(moved.max().y(), kStartBox.max().y());
  EXPECT_EQ(moved.max().z(), kStartBox.max().z());

  // Every move postponed the re-run (0.1 s apart, 0.4 s pause): nothing ran during the drag.
  EXPECT_EQ(v.editors().scheduler().started(), 0u);
  EXPECT_TRUE(v.editors().scheduler().pending());
  for (int i = 0; i < 6; ++i) v.frame({}, 0.1);
  EXPECT_EQ(v.editors().scheduler().started(), 1u);
  EXPECT_EQ(v.editors().scheduler().shown(), 1u);

  // The mask of the re-run is the moved box's: by hand and by the filter run directly.
  ASSERT_TRUE(v.editors().lastMask());
  const Mask& keep = *v.editors().lastMask();
  ASSERT_EQ(keep.size(), s.pointCount());
  for (std::size_t i = 0; i < s.pointCount(); ++i)
    ASSERT_EQ(keep[i] != 0, moved.contains(s.cloud().point(i))) << "point " << i;
  EXPECT_EQ(keep, VfaFilter(v.editors().editor.params()).run(s));
  const std::size_t kept = std::size_t(std::count(keep.begin(), keep.end(), std::uint8_t(1)));
  EXPECT_GT(kept, insideCount(s, kStartBox));  // the box grew: more points kept

  // The outcome colours and the metrics followed; the run is in the history.
  EXPECT_EQ(v.state().colourMode, "outcome");
  ASSERT_EQ(v.metrics().size(), 1u);
  EXPECT_EQ(v.metrics()[0].filter, "vfa");
  EXPECT_EQ(v.metrics()[0].eval.counts.points, 840u);
  ASSERT_EQ(v.editors().history.size(), 1u);
  EXPECT_EQ(v.editors().history.runs()[0].filter, "vfa");
}

TEST(EditorWiring, DraggingABoxCornerMovesItsThreeFacesAndTheVfaMaskFollows) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  st.view = "top";
  st.rightTab = RightTab::Spotlights;
  Viewer v(*backend, testOptions(), st);
  v.open("team");
  editOneBox(v.editors());
  v.frame({}, 0.1);
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();

  // The top (+x, +y, +z) corner on screen, dragged right and up.
  const Eigen::Matrix4d w2c = v.worldToClip();
  const BoxHandle corner = BoxHandle::corner(true, true, true);
  const Eigen::Vector3f handle = corner.position(kStartBox);
  ASSERT_EQ(handle, kStartBox.max());
  const auto px = toPixel(w2c, 1280, 800, handle);
  ASSERT_TRUE(px);
  ASSERT_GT(px->x(), 300);
  ASSERT_LT(px->x(), 900);
  const Drag d{*px, *px + Eigen::Vector2d(90, -60)};
  dragInViewer(v, d);

  // The corner follows the pointer on the plane through it facing the viewer (the ray at
  // the press), computed here independently of BoxDrag.
  const Ray grab = pickRay(w2c, 1280, 800, d.from.x(), d.from.y());
  const Ray last = pickRay(w2c, 1280, 800, d.to.x(), d.to.y());
  const Eigen::Vector3f n = grab.direction.normalized();
  const float t = (handle - last.origin).dot(n) / last.direction.dot(n);
  const Eigen::Vector3f want = last.origin + t * last.direction;
  const Eigen::AlignedBox3f moved = v.editors().editor.spotlights.box(0);
  EXPECT_NEAR(moved.max().x(), want.x(), 0.01f);
  EXPECT_NEAR(moved.max().y(), want.y(), 0.01f);
  EXPECT_NEAR(moved.max().z(), want.z(), 0.01f);
  EXPECT_GT(std::abs(moved.max().x() - kStartBox.max().x()), 0.2f);  // two faces moved a lot
  EXPECT_GT(std::abs(moved.max().y() - kStartBox.max().y()), 0.2f);
  EXPECT_EQ(moved.min(), kStartBox.min());  // the opposite corner stays

  for (int i = 0; i < 6; ++i) v.frame({}, 0.1);
  EXPECT_EQ(v.editors().scheduler().started(), 1u);
  ASSERT_TRUE(v.editors().lastMask());
  const Mask& keep = *v.editors().lastMask();
  for (std::size_t i = 0; i < s.pointCount(); ++i)
    ASSERT_EQ(keep[i] != 0, moved.contains(s.cloud().point(i))) << "point " << i;
  EXPECT_NE(insideCount(s, moved), insideCount(s, kStartBox));  // the drag changed what is kept
}

TEST(EditorWiring, APressAwayFromTheHandlesOrbitsTheCameraAndLeavesTheBox) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  st.view = "top";
  st.rightTab = RightTab::Spotlights;
  Viewer v(*backend, testOptions(), st);
  v.open("team");
  editOneBox(v.editors());
  v.frame({}, 0.1);
  const Eigen::Matrix4d before = v.worldToClip();
  const auto far = toPixel(before, 1280, 800, Eigen::Vector3f(3.0f, 1.5f, 0.0f));
  ASSERT_TRUE(far);
  dragInViewer(v, {*far, *far + Eigen::Vector2d(60, 20)});
  EXPECT_TRUE(v.editors().editor.spotlights.box(0).isApprox(kStartBox, 0.0f));
  EXPECT_FALSE(v.editors().scheduler().pending());
  EXPECT_FALSE(v.worldToClip().isApprox(before));  // the camera orbited instead
}

TEST(EditorWiring, BoxesAreGrabbedOnlyWithTheSpotlightsTabOpen) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  st.view = "top";
  st.rightTab = RightTab::Metrics;
  Viewer v(*backend, testOptions(), st);
  v.open("team");
  editOneBox(v.editors());
  v.frame({}, 0.1);
  const Eigen::Matrix4d w2c = v.worldToClip();
  const auto px = toPixel(w2c, 1280, 800, BoxHandle::face(0, true).position(kStartBox));
  ASSERT_TRUE(px);
  dragInViewer(v, {*px, *px + Eigen::Vector2d(120, 0)});
  EXPECT_TRUE(v.editors().editor.spotlights.box(0).isApprox(kStartBox, 0.0f));
}

TEST(EditorWiring, SceneBoxesShowTheSelectedBoxWithItsHandles) {
  SpotlightSet set({kStartBox, Eigen::AlignedBox3f(Eigen::Vector3f(3, 3, 0), Eigen::Vector3f(4, 4, 1))});
  const auto boxes = spotlightSceneBoxes(set, 1, 0.1f);
  ASSERT_EQ(boxes.size(), 2u + widgetHandles().size());
  EXPECT_TRUE(boxes[0].box.isApprox(kStartBox, 0.0f));
  EXPECT_GT(boxes[1].opacity, boxes[0].opacity);  // the selected one stands out
  EXPECT_TRUE(boxes[2].box.contains(BoxHandle::face(0, false).position(set.box(1))));
  EXPECT_NEAR(boxes[2].box.sizes().x(), 0.1f, 1e-6f);
  EXPECT_EQ(spotlightSceneBoxes(set, -1, 0.1f).size(), 2u);
}

TEST(EditorWiring, AColourBlockEditReRunsAfterThePauseAndShowsTheResult) {
  auto session = std::make_shared<Session>(guitest::teamSession());
  EditorBinding b(/*deterministic=*/true);
  editOneBox(b);
  JobRunner jobs;
  LogBook log;
  std::optional<Mask> shown;
  std::optional<MetricsRow> row;
  EditorHost host{jobs, session, log, true, [&](Mask k, std::optional<MetricsRow> r) {
                    shown = std::move(k);
                    row = std::move(r);
                  }};
  b.tabs()->colourBlockEvents.changed = true;  // as the Colour blocks tab reports an edit
  b.afterPanels(0.1, host);
  EXPECT_TRUE(b.scheduler().pending());
  for (int i = 0; i < 3; ++i) b.afterPanels(0.1, host);  // 0.3 s: still inside the pause
  EXPECT_EQ(b.scheduler().started(), 0u);
  b.afterPanels(0.15, host);  // past 0.4 s: the run starts
  EXPECT_EQ(b.scheduler().started(), 1u);
  jobs.waitAll();
  ASSERT_TRUE(shown);
  EXPECT_EQ(*shown, VfaFilter(b.editor.params()).run(*session));
  ASSERT_TRUE(row);
  EXPECT_EQ(row->filter, "vfa");
  EXPECT_EQ(b.history.size(), 1u);
  ASSERT_EQ(b.spotlightsInUse().size(), 1u);
  EXPECT_TRUE(b.spotlightsInUse()[0].isApprox(kStartBox, 0.0f));
}

TEST(EditorWiring, TheRemovedPointsOfTheSelectedBlockAreHighlightedOnlyWithItsTabOpen) {
  EditorBinding b(true);
  b.colourBlocks.highlight = true;
  b.colourBlocks.highlightMask = Mask{0, 1, 0, 1};
  Colouring c;
  c.rgba.assign(16, 10);
  b.overlay(c, /*spotlightsTab=*/false, /*colourTab=*/false);
  EXPECT_EQ(c.rgba, std::vector<std::uint8_t>(16, 10));
  b.overlay(c, false, true);
  const std::vector<std::uint8_t> want{10, 10, 10, 10, 255, 0, 255, 10, 10, 10, 10, 10, 255, 0, 255, 10};
  EXPECT_EQ(c.rgba, want);
  // The view key changes with the mask, so the viewer recolours.
  const auto k1 = b.viewKey(false, true);
  b.colourBlocks.highlightMask = Mask{1, 1, 0, 1};
  b.colourBlocks.highlightCount = 3;
  EXPECT_NE(b.viewKey(false, true), k1);
}

TEST(EditorWiring, TheRunsTabsSweepAndReRunGoThroughJobs) {
  auto session = std::make_shared<Session>(guitest::teamSession());
  EditorBinding b(true);
  JobRunner jobs;
  LogBook log;
  std::size_t shownRuns = 0;
  EditorHost host{jobs, session, log, true, [&](Mask, std::optional<MetricsRow>) { ++shownRuns; }};
  b.runs.sweepFilter = "frequency";
  b.runs.sweepKey = "k";
  b.runs.sweepFrom = 0.5f;
  b.runs.sweepTo = 1.5f;
  b.runs.sweepCount = 3;
  b.tabs()->runEvents.sweepRequested = true;
  b.afterPanels(0.1, host);
  jobs.waitAll();
  const auto direct = sweepParameter(*session, *makeFilter("frequency"), "k", sweepValues(b.runs), session->truth());
  ASSERT_EQ(b.runs.sweep.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(b.runs.sweep[i].value, direct[i].value);
    EXPECT_EQ(b.runs.sweep[i].counts.ghostsRemoved, direct[i].counts.ghostsRemoved);
    EXPECT_EQ(b.runs.sweep[i].counts.othersRemoved, direct[i].counts.othersRemoved);
  }
  // Re-running a run of the history adds a run with the same parameters and result.
  editOneBox(b);
  b.changed();
  b.afterPanels(0.5, host);
  jobs.waitAll();
  ASSERT_EQ(b.history.size(), 1u);
  b.tabs()->runEvents.rerun = b.history.runs()[0].id;
  b.afterPanels(0.1, host);
  jobs.waitAll();
  ASSERT_EQ(b.history.size(), 2u);
  EXPECT_EQ(b.history.runs()[1].filter, "vfa");
  EXPECT_EQ(b.history.runs()[1].eval.counts.ghostsRemoved, b.history.runs()[0].eval.counts.ghostsRemoved);
  EXPECT_EQ(shownRuns, 2u);
}
