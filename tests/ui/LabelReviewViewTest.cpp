// The review mode through the real Viewer: two labelers made from a simulated team's truth
// with seeded mistakes (B misses a band of ghosts and calls a corner's static points ghosts
// of robot 1), reviewed with the review keys (2 takes B, Ctrl+0 gives the class static,
// 1 takes A, N steps, Ctrl+Z / Ctrl+Y undo and redo a decision); the review stops (Ctrl+S,
// a new window) and resumes where it was, settles every cluster, and the merged file it
// saves equals the labels the decisions give.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "LabelingTestSupport.h"
#include "ViewerClicks.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace label_review_view_test {

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {

/// The laser team's points lie centimetres to decimetres apart: a 20 cm radius makes a few
/// dozen pieces of the two mistakes (its sparse ghosts apart, the corner in few).
constexpr float kRadius = 0.2f;

/// A key pressed in one frame and released in the next (ImGui sees one state a frame).
void press(Viewer& v, int key, int mods = 0) {
  v.frame({InputEvent::key(key, input::kPress, mods)}, 0.05);
  v.frame({InputEvent::key(key, input::kRelease, 0)}, 0.05);
}

/// Where a world point lands in the window (pixels, top row 0), through the view as drawn.
Eigen::Vector2f pixelOf(Viewer& v, const Eigen::Vector3f& p, int w, int h) {
  const Eigen::Vector4d c = v.worldToClip() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return {float((c.x() / c.w() + 1) * 0.5 * w), float((1 - c.y() / c.w()) * 0.5 * h)};
}

struct Labelers {
  LabelLayer a, b;
};

/// A is the truth; B misses the ghosts between 0.25 and 0.45 m high (labels them static)
/// and calls the static points of the corner x, y < 0.6 m ghosts of robot 1.
Labelers labelers(const Session& s) {
  Labelers l{s.truth(), s.truth()};
  for (std::size_t i = 0; i < s.pointCount(); ++i) {
    const Eigen::Vector3f p = s.cloud().point(i);
    LabelCode& c = l.b.codes[i];
    if (label::isGhost(c) && p.z() >= 0.25f && p.z() < 0.45f) c = label::kStatic;
    else if (c == label::kStatic && p.x() < 0.6f && p.y() < 0.6f) c = label::ghostOf(1);
  }
  return l;
}


/// The ids an item `label` of the Labels tab has (under each tab's id; a collapsing header
/// pushes none, so the Review section's buttons sit there too).
std::vector<ImGuiID> idsInTabs(const char* label) { return clicks::buttonIdsInTabs(label); }

/// Scrolls the right panel to its end (the Review section is the Labels tab's last), then
/// moves the pointer up it at x = its left edge + `dx` until ImGui hovers one of `ids`;
/// returns the row, or -1.
float rowOf(Viewer& v, const std::vector<ImGuiID>& ids, float dx = 30) {
  const ImGuiWindow* right = ImGui::FindWindowByName("##right");
  if (!right) return -1;
  const float x = right->Pos.x + dx;
  v.frame({InputEvent::move(x, right->Pos.y + 0.5f * right->Size.y)}, clicks::kDt);
  v.frame({InputEvent::scroll(0, -50)}, clicks::kDt);
  v.frame({}, clicks::kDt);
  for (float y = right->Pos.y + right->Size.y - 4; y > right->Pos.y; y -= 5) {  // (a row is ~20 px)
    v.frame({InputEvent::move(x, y)}, clicks::kDt);
    if (std::find(ids.begin(), ids.end(), GImGui->HoveredId) != ids.end()) return y;
  }
  return -1;
}

/// Clicks the item `label` of the Labels tab: its row found by rowOf at the row's first item
/// `rowFirst` (the item itself when empty), then the pointer swept along the row to it.
bool clickInLabelsTab(Viewer& v, const char* label, const char* rowFirst = nullptr) {
  const float y = rowOf(v, idsInTabs(rowFirst ? rowFirst : label));
  const ImGuiWindow* right = ImGui::FindWindowByName("##right");
  return y > 0 && right && clicks::clickHovered(v, *right, idsInTabs(label), y, {0.0f}, 5.0f);
}

}  // namespace

TEST(LabelReviewView, SettlesEveryClusterWithTheKeysStopsResumesAndSavesTheExpectedMergedFile) {
  const fs::path dir = labeltest::freshDir("review");
  auto backend = makeBackend("osmesa", 640, 480);
  auto v = std::make_unique<Viewer>(*backend, labeltest::options(dir), labeltest::topDown());
  v->open("sim:lap-laser:1");
  ASSERT_NE(v->session(), nullptr);
  ASSERT_TRUE(v->session()->hasTruth());
  const Labelers l = labelers(*v->session());
  const std::size_t points = v->session()->pointCount();
  io::writeLabelFile(dir / "a.label", l.a);
  io::writeLabelFile(dir / "b.label", l.b);
  const fs::path merged = dir / "merged.label";

  LabelingTools* lt = v->labeling();
  lt->reviewRadius() = kRadius;
  ASSERT_TRUE(lt->openReview(dir / "a.label", dir / "b.label", merged));
  const labels::LabelReview* r = lt->review();
  ASSERT_NE(r, nullptr);
  const std::size_t clusters = r->clusters().size();
  ASSERT_GE(clusters, 4u);
  std::size_t disputed = 0;
  for (std::size_t i = 0; i < points; ++i) disputed += l.a.codes[i] != l.b.codes[i];
  EXPECT_EQ(r->disputedCount(), disputed);  // the truth knows every point: each difference is a dispute
  for (std::size_t c = 1; c < clusters; ++c)
    EXPECT_GE(r->clusters()[c - 1].members.size(), r->clusters()[c].members.size()) << "largest first";
  EXPECT_EQ(lt->reviewProgress(), "cluster 1 of " + std::to_string(clusters) + ", 0 % of disputed points settled");

  // Each step frames its cluster in the frame of the key: the centre of the cluster's box at
  // the centre of the 3-D view (within 2 % of its size).
  v->frame({}, 0.05);
  const labeltest::ViewRegion view = labeltest::viewRegion(640, 480, v->state().panels);
  const auto centred = [&](std::size_t c) {
    const Eigen::Vector2f off = pixelOf(*v, r->clusters()[c].box.center(), 640, 480) - view.centre();
    return std::abs(off.x()) < 0.02f * float(view.w) && std::abs(off.y()) < 0.02f * float(view.h);
  };
  EXPECT_TRUE(centred(0));
  v->frame({InputEvent::key(input::letter('n'), input::kPress)}, 0.05);
  EXPECT_EQ(r->current(), 1u);
  EXPECT_TRUE(centred(1));
  v->frame({InputEvent::key(input::letter('n'), input::kRelease)}, 0.05);
  press(*v, input::letter('n'), input::kShift);
  EXPECT_EQ(r->current(), 0u);

  // The expected merged labels: A where the two agree; cluster 1 B's, cluster 2 static, the rest A's.
  LabelLayer expected = l.a;
  for (std::uint32_t i : r->pointsOf(0)) expected.codes[i] = l.b.codes[i];
  for (std::uint32_t i : r->pointsOf(1)) expected.codes[i] = label::kStatic;

  // T shows A's labels, B's, then the labels under review again.
  press(*v, input::letter('t'));
  EXPECT_EQ(lt->reviewShown(), 0);
  press(*v, input::letter('t'));
  EXPECT_EQ(lt->reviewShown(), 1);
  press(*v, input::letter('t'));
  EXPECT_EQ(lt->reviewShown(), -1);

  press(*v, input::k2);  // cluster 1 takes B; on to cluster 2
  const std::size_t first = r->clusters()[0].members.size();
  EXPECT_EQ(r->settledCount(), first);
  EXPECT_EQ(r->current(), 1u);
  press(*v, input::k0, input::kCtrl);  // nothing selected: the class key labels the cluster
  const std::size_t second = r->clusters()[1].members.size();
  EXPECT_EQ(r->settledCount(), first + second);
  EXPECT_EQ(r->current(), 2u);
  // The decision is a label edit like any: undone, its points are unsettled again; redone, settled.
  press(*v, input::letter('z'), input::kCtrl);
  EXPECT_EQ(r->settledCount(), first);
  for (std::uint32_t i : r->pointsOf(1)) ASSERT_EQ(v->session()->handLabels().codes[i], label::kUnknown);
  press(*v, input::letter('y'), input::kCtrl);
  EXPECT_EQ(r->settledCount(), first + second);
  press(*v, input::k1);  // cluster 3 takes A
  const std::size_t settledAtStop = r->settledCount();
  const std::size_t clusterAtStop = r->current();
  EXPECT_EQ(clusterAtStop, 3u);
  const std::vector<std::uint32_t> pointsAtStop = r->pointsOf(clusterAtStop);

  // Stop: save, close the window; the merged file's sidecar keeps the progress.
  press(*v, input::letter('s'), input::kCtrl);
  ASSERT_TRUE(fs::exists(merged));
  {
    const auto sc = io::readLabelSidecar(merged);
    ASSERT_TRUE(sc && sc->review);
    EXPECT_EQ(sc->review->cluster, clusterAtStop);
    EXPECT_EQ(sc->review->settledCount(), settledAtStop);
    EXPECT_EQ(sc->review->radius, kRadius);
  }
  v.reset();

  // Resume in a new window whose cluster radius is the default 5 cm (a quarter of the
  // review's): the review keeps the radius it was started with, so the same clusters, the
  // same cluster and progress.
  v = std::make_unique<Viewer>(*backend, labeltest::options(dir), labeltest::topDown());
  v->open("sim:lap-laser:1");
  lt = v->labeling();
  ASSERT_NE(lt->reviewRadius(), kRadius);
  ASSERT_TRUE(lt->openReview(merged));
  r = lt->review();
  EXPECT_EQ(r->radius(), kRadius);
  EXPECT_EQ(r->clusters().size(), clusters);
  EXPECT_EQ(r->current(), clusterAtStop);
  EXPECT_EQ(r->pointsOf(r->current()), pointsAtStop);
  EXPECT_EQ(r->settledCount(), settledAtStop);
  {  // the check that the radius matters here: made with the window's 5 cm, the clusters differ
    labels::ReviewState without = r->state();
    without.radius = 0;
    EXPECT_NE(labels::LabelReview(without, v->session()->cloud(), lt->reviewRadius()).clusters().size(), clusters);
  }
  // The rest take A, one key a cluster.
  for (std::size_t k = 0; k < clusters && r->settledCount() < r->disputedCount(); ++k) press(*v, input::k1);
  EXPECT_EQ(r->settledCount(), r->disputedCount());
  EXPECT_EQ(lt->reviewProgress().substr(lt->reviewProgress().find(", ")), ", 100 % of disputed points settled");
  press(*v, input::letter('s'), input::kCtrl);

  const LabelLayer saved = io::importLabels(merged, points);
  EXPECT_EQ(saved.codes, expected.codes);
  const auto sc = io::readLabelSidecar(merged);
  ASSERT_TRUE(sc && sc->review);
  EXPECT_EQ(sc->review->settledCount(), disputed);
  EXPECT_EQ(sc->review->sources, (std::vector<std::string>{(dir / "a.label").string(), (dir / "b.label").string()}));
}

TEST(LabelReviewView, AFileWithNoReviewIsRefusedWithTheCommandThatMakesOne) {
  const fs::path dir = labeltest::freshDir("review-refused");
  auto backend = makeBackend("osmesa", 320, 240);
  Viewer v(*backend, labeltest::options(dir));
  v.open("sim:lap-laser:1");
  io::writeLabelFile(dir / "plain.label", v.session()->truth());
  EXPECT_FALSE(v.labeling()->openReview(dir / "plain.label"));
  EXPECT_EQ(v.labeling()->review(), nullptr);
  bool named = false;
  for (const auto& e : v.log().entries())
    if (e.text.find("holds no review") != std::string::npos && e.text.find("--policy review") != std::string::npos) named = true;
  EXPECT_TRUE(named);
  // The review keys do nothing without a review (N is free for other uses then).
  press(v, input::letter('n'));
  EXPECT_EQ(v.labeling()->review(), nullptr);
}

// The Review section's buttons clicked as a user does (the pointer moved onto each, found by
// ImGui's own hover test; ViewerClicks.h): "Review A against B" opens a review of the two
// files named in its fields, "Next >" steps to cluster 2, "Take A (1)" gives that cluster
// A's labels and moves on to the next unsettled cluster.
TEST(LabelReviewView, ThePanelsButtonsOpenAReviewStepAndTakeA) {
  const fs::path dir = labeltest::freshDir("review-click");
  auto backend = makeBackend("osmesa", 800, 600);
  AppState st = labeltest::topDown();
  st.panels.right = true;
  st.rightTab = RightTab::Labels;
  Viewer v(*backend, labeltest::options(dir), st);
  v.open("sim:lap-laser:1");
  ASSERT_NE(v.session(), nullptr);
  const Labelers l = labelers(*v.session());
  io::writeLabelFile(dir / "a.label", l.a);
  io::writeLabelFile(dir / "b.label", l.b);
  LabelingTools* lt = v.labeling();
  // The section's fields, as typed (the typing itself is LabelsBoxFields' subject).
  lt->reviewPath() = (dir / "merged.label").string();
  lt->reviewPathA() = (dir / "a.label").string();
  lt->reviewPathB() = (dir / "b.label").string();
  lt->reviewRadius() = kRadius;
  // The Agreement section's figures, computed on the hand labels as they are now.
  ASSERT_TRUE(lt->compareWith(dir / "b.label"));
  EXPECT_TRUE(lt->agreementCurrent());
  for (int i = 0; i < 3; ++i) v.frame({}, clicks::kDt);

  ASSERT_TRUE(clickInLabelsTab(v, "Review")) << "no Review header in the Labels tab";
  ASSERT_EQ(lt->review(), nullptr);
  ASSERT_TRUE(clickInLabelsTab(v, "Review A against B")) << "no 'Review A against B' button";
  const labels::LabelReview* r = lt->review();
  ASSERT_NE(r, nullptr) << "the button opened no review";
  EXPECT_EQ(lt->reviewFile(), dir / "merged.label");
  EXPECT_EQ(r->state().sources, (std::vector<std::string>{(dir / "a.label").string(), (dir / "b.label").string()}));
  const std::size_t clusters = r->clusters().size();
  ASSERT_GE(clusters, 4u);
  EXPECT_EQ(r->current(), 0u);
  EXPECT_EQ(r->settledCount(), 0u);

  ASSERT_TRUE(clickInLabelsTab(v, "Next >", "< Previous")) << "no 'Next >' button";
  EXPECT_EQ(r->current(), 1u);
  EXPECT_EQ(lt->reviewProgress(), "cluster 2 of " + std::to_string(clusters) + ", 0 % of disputed points settled");

  const std::vector<std::uint32_t> second = r->pointsOf(1);
  ASSERT_TRUE(clickInLabelsTab(v, "Take A (1)")) << "no 'Take A (1)' button";
  EXPECT_EQ(r->settledCount(), second.size());
  EXPECT_TRUE(r->clusterSettled(1));
  EXPECT_FALSE(r->clusterSettled(0));
  EXPECT_EQ(r->current(), 2u) << "on to the next unsettled cluster";
  const LabelLayer& hand = v.session()->handLabels();
  std::size_t asA = 0;
  for (std::uint32_t i : second) asA += hand.codes[i] == l.a.codes[i];
  EXPECT_EQ(asA, second.size());
  // One undoable edit, named for the button's decision.
  EXPECT_EQ(lt->labeling().history().undoDescription(), "review: cluster 2 takes A (a.label)");
  // The labels changed since the comparison: the Agreement section says its figures are old.
  EXPECT_FALSE(lt->agreementCurrent());
  ASSERT_TRUE(lt->compareWith(dir / "b.label"));
  EXPECT_TRUE(lt->agreementCurrent());
}

// Not a check: with GHOSTLAB_REVIEW_SHOTS=DIR, the review mode and the Labels tab's
// Agreement and Review sections on lap-stereo (dense points: the default 5 cm radius) are
// written to DIR as PNGs for a person to look at. Skipped otherwise.
TEST(LabelReviewView, ScreenshotsForAPersonToLookAt) {
  const char* out = std::getenv("GHOSTLAB_REVIEW_SHOTS");
  if (!out || !*out) GTEST_SKIP() << "set GHOSTLAB_REVIEW_SHOTS=DIR to write the screenshots";
  const fs::path dir = labeltest::freshDir("review-shots");
  auto backend = makeBackend("osmesa", 1280, 900);
  AppState st;
  st.panels.right = true;
  st.rightTab = RightTab::Labels;
  Viewer v(*backend, labeltest::options(dir), st);
  v.open("sim:lap-stereo:1");
  ASSERT_NE(v.session(), nullptr);
  const Labelers l = labelers(*v.session());
  io::writeLabelFile(dir / "a.label", l.a);
  io::writeLabelFile(dir / "b.label", l.b);
  LabelingTools* lt = v.labeling();
  ASSERT_TRUE(lt->importLabels(dir / "a.label"));
  ASSERT_TRUE(lt->compareWith(dir / "b.label"));
  auto shot = [&](const char* name) {
    for (int i = 0; i < 4; ++i) v.frame({}, 0.05);
    for (int i = 0; i < 100 && (v.coarse() || !v.converged()); ++i) v.frame({}, 0.05);
    writePng(fs::path(out) / name, v.capture());
  };
  // The Agreement section sits below the fold: the wheel over the Labels tab scrolls to it.
  v.frame({InputEvent::move(1100, 500)}, 0.05);
  for (int i = 0; i < 6; ++i) v.frame({InputEvent::scroll(0, -10)}, 0.05);
  shot("p21-agreement.png");
  {  // A third labeler who also calls points "dynamic, not a robot" and "sensor noise": five
     // classes in the matrix (wider than the panel), and the Data panel's long class name
     // beside a count of thousands (its labels imported as the hand labels).
    LabelLayer c = l.b;
    const auto others = v.session()->classes().others();
    for (std::size_t i = 0; i < v.session()->pointCount(); ++i) {
      const Eigen::Vector3f p = v.session()->cloud().point(i);
      if (c.codes[i] != label::kStatic) continue;
      if (p.x() > 3.6f) c.codes[i] = others.at(0)->code;
      else if (p.y() > 3.6f) c.codes[i] = others.at(1)->code;
    }
    io::writeLabelFile(dir / "c.label", c, v.session()->classes());
    ASSERT_TRUE(lt->importLabels(dir / "c.label"));
    v.state().labelsFromHand = true;
    ASSERT_TRUE(lt->compareWith(dir / "a.label"));
    for (int i = 0; i < 6; ++i) v.frame({InputEvent::scroll(0, -10)}, 0.05);  // down to the matrix
    shot("p21-agreement-5-classes.png");
    ASSERT_TRUE(lt->importLabels(dir / "a.label"));
  }
  ASSERT_TRUE(lt->openReview(dir / "a.label", dir / "b.label", dir / "merged.label"));
  v.state().colourMode = "labels";
  for (int i = 0; i < 6; ++i) v.frame({InputEvent::scroll(0, -10)}, 0.05);  // down to the Review section
  shot("p21-review-cluster1.png");
  press(v, input::letter('t'));
  shot("p21-review-cluster1-A.png");
  press(v, input::letter('t'));
  shot("p21-review-cluster1-B.png");
  press(v, input::letter('t'));
  press(v, input::k2);
  press(v, input::letter('n'));
  shot("p21-review-cluster3.png");
  v.state().panels.help = true;
  shot("p21-help.png");
}

}  // namespace label_review_view_test
