// The cloud drawn in blocks (ui/scene/CloudBlocks): on a cloud of several blocks, every way
// of drawing it gives the image a fresh one-pass render gives - a progression whose steps
// cross block boundaries, a small drawn set from the subset copy, a session that grew
// across a block boundary, another session shown in the same scene, points moved in place,
// colours changed in place;
// and an empty scene stays background while it compiles the cloud's shader.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tests/ui/SnapshotCompare.h"
#include "tests/ui/RenderTestSession.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/CloudBlocks.h"
#include "ui/scene/Scene.h"

namespace ghostlab::ui {
namespace {

using snapshot::differingPixels;

constexpr std::size_t kBlock = CloudBlocks::kBlockPoints;

/// `n` points spread through the room (deterministic), alternately robot 0's and 1's,
/// with every fifth one a ghost of the other robot.
std::vector<testdata::PlacedPoint> spreadPoints(std::size_t n, std::uint32_t seed) {
  std::vector<testdata::PlacedPoint> out(n);
  std::uint32_t x = seed;
  auto next = [&] {
    x = x * 1664525u + 1013904223u;
    return float(x >> 8) / float(1u << 24);
  };
  for (std::size_t i = 0; i < n; ++i) {
    out[i].xyz = {0.2f + 3.6f * next(), 0.2f + 3.6f * next(), 0.05f + 2.0f * next()};
    out[i].robot = int(i % 2);
    out[i].truth = i % 5 == 0 ? label::ghostOf(1 - int(i % 2)) : label::kStatic;
  }
  return out;
}

std::vector<std::uint32_t> everyNth(std::size_t count, std::size_t n) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < count; i += n) out.push_back(std::uint32_t(i));
  return out;
}

/// A fresh scene's one-pass image of `s` (truth colours, iso view).
RgbaImage freshImage(const Session& s, RenderBackend& backend) {
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(backend);
  return backend.readPixels();
}

/// Renders until the progression is complete (at most `limit` renders).
void converge(Scene& scene, RenderBackend& backend, int limit = 200) {
  for (int i = 0; i < limit && !scene.converged(); ++i) scene.render(backend);
}

class CloudBlocksTest : public ::testing::TestWithParam<const char*> {};

TEST_P(CloudBlocksTest, AProgressionAcrossBlocksEndsOnTheOnePassImage) {
  const Session s = testdata::placedSession(spreadPoints(3 * kBlock + 20000, 7));
  ASSERT_GT(s.pointCount(), 3 * kBlock);
  auto backend = makeBackend(GetParam(), 320, 240);
  const RgbaImage onePass = freshImage(s, *backend);

  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  const std::size_t step = 50000;  // not a divisor of the block: steps straddle block ends
  scene.setProgressive(step, everyNth(s.pointCount(), 11));
  std::size_t renders = 0;
  while (!scene.converged() && renders < 100) {
    scene.render(*backend);
    if (!scene.lastRenderWasPreview()) {
      EXPECT_LE(scene.pointsDrawnLastRender(), step);
    }
    ++renders;
  }
  EXPECT_EQ(renders, 1 + (s.pointCount() + step - 1) / step);  // the preview and every step
  EXPECT_EQ(differingPixels(backend->readPixels(), onePass), 0u);
}

TEST_P(CloudBlocksTest, ASmallDrawnSetLooksTheSameFromItsCopyAsFromTheBlocks) {
  const Session s = testdata::placedSession(spreadPoints(3 * kBlock, 11));
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.setDrawnPoints(everyNth(s.pointCount(), 3));  // 131 K points: drawn from the copy
  scene.render(*backend);
  EXPECT_EQ(scene.pointsDrawnLastRender(), (s.pointCount() + 2) / 3);
  const RgbaImage fromCopy = backend->readPixels();

  scene.setProgressive(20000, {});  // the same set through the blocks, step by step
  converge(scene, *backend);
  ASSERT_TRUE(scene.converged());
  EXPECT_EQ(differingPixels(backend->readPixels(), fromCopy), 0u);
  EXPECT_GT(differingPixels(fromCopy, freshImage(s, *backend)), 100u);  // two thirds are missing
}

// A recolour rewrites the blocks' colour buffers in place (same memory, new colours): every
// block shows the new colours, as a fresh scene in that mode does.
TEST_P(CloudBlocksTest, ARecolourInPlaceReachesEveryBlock) {
  const Session s = testdata::placedSession(spreadPoints(3 * kBlock + 20000, 17));
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.setProgressive(60000, {});
  converge(scene, *backend);
  ASSERT_TRUE(scene.converged());
  const RgbaImage truth = backend->readPixels();
  scene.recolour(ColourMode::Robot);
  converge(scene, *backend);
  ASSERT_TRUE(scene.converged());
  const RgbaImage byRobot = backend->readPixels();

  Scene fresh(s);
  fresh.recolour(ColourMode::Robot);
  fresh.setView(parseViewSpec("iso"));
  fresh.render(*backend);
  EXPECT_GT(differingPixels(byRobot, truth), 100u);
  EXPECT_EQ(differingPixels(byRobot, backend->readPixels()), 0u);
}

TEST_P(CloudBlocksTest, ASessionThatGrewAcrossABlockEndIsDrawnWhole) {
  const std::vector<testdata::PlacedPoint> all = spreadPoints(2 * kBlock + 30000, 3);
  Session s = testdata::placedSession({all.begin(), all.begin() + 100000});
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);  // uploads the first block

  FrameData more;  // the rest in one frame of robot 0, as a live source appends it
  more.meta.robot = 0;
  more.meta.stamp = 2.0;
  more.meta.estimate = Pose2{1.0, 1.0, 0.0};
  for (auto it = all.begin() + 100000; it != all.end(); ++it) {
    more.points.xyz.insert(more.points.xyz.end(), {it->xyz.x(), it->xyz.y(), it->xyz.z()});
    more.points.rgb.insert(more.points.rgb.end(), {200, 100, 50});
    more.truth.push_back(it->truth);
  }
  s.append(std::move(more), PoseSource::AsGiven);
  ASSERT_EQ(s.pointCount(), all.size());
  scene.refreshPoints();
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  EXPECT_EQ(scene.pointsDrawnLastRender(), s.pointCount());
  EXPECT_EQ(differingPixels(backend->readPixels(), freshImage(s, *backend)), 0u);
}

TEST_P(CloudBlocksTest, AnotherSessionInTheSameSceneLooksAsInAFreshScene) {
  const Session a = testdata::placedSession(spreadPoints(2 * kBlock + 5000, 5));
  const Session b = testdata::placedSession(spreadPoints(kBlock + 777, 9));
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(a);
  scene.recolour(ColourMode::TruthGhosts);
  scene.showRobotsAt(0.5);
  scene.render(*backend);
  scene.setSession(b);
  EXPECT_EQ(&scene.session(), &b);
  EXPECT_EQ(scene.drawnPointCount(), b.pointCount());
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  EXPECT_EQ(differingPixels(backend->readPixels(), freshImage(b, *backend)), 0u);  // robots gone too
}

TEST_P(CloudBlocksTest, PointsMovedInPlaceAreDrawnWhereTheyAreNow) {
  Session s = testdata::placedSession(spreadPoints(2 * kBlock, 13));
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  const RgbaImage before = backend->readPixels();
  s.setFramePose(0, Pose2{1.4, 0.6, 0.5}, Eigen::Matrix3d::Identity() * 0.01);  // robot 0's points turn
  scene.pointsMoved();
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  const RgbaImage after = backend->readPixels();
  EXPECT_GT(differingPixels(after, before), 100u);
  EXPECT_EQ(differingPixels(after, freshImage(s, *backend)), 0u);
  // The clipping range follows the moved points (the blocks' bounds are scanned again):
  // the projection equals a fresh scene's, with the same camera.
  s.setFramePose(0, Pose2{9.0, 0.6, 0.5}, Eigen::Matrix3d::Identity() * 0.01);  // 8 m further
  scene.pointsMoved();
  Scene fresh(s);
  fresh.setCamera(scene.camera());
  EXPECT_TRUE(scene.eyeToClip(320, 240).isApprox(fresh.eyeToClip(320, 240), 1e-9))
      << scene.eyeToClip(320, 240) << "\nvs fresh\n" << fresh.eyeToClip(320, 240);
}

// The renders of an empty scene warm up, unseen: the cloud's point shader (a point in the
// background's colour), the progressive draw's buffers, the context's shaders (a degenerate
// robot body and lines). Every one of them is background only.
TEST_P(CloudBlocksTest, AnEmptySceneIsOnlyBackgroundWhileItWarmsUp) {
  const Session empty;
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(empty);
  scene.setBackground({40, 50, 60});
  scene.render(*backend);  // the window's own set-up
  for (int k = 0; k < 4; ++k) {
    scene.render(*backend);
    EXPECT_EQ(scene.pointsDrawnLastRender(), 0u);
    const RgbaImage img = backend->readPixels();
    std::size_t other = 0;
    for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4)
      if (img.pixels[i] != 40 || img.pixels[i + 1] != 50 || img.pixels[i + 2] != 60) ++other;
    EXPECT_EQ(other, 0u) << "render " << k + 2;
  }
}

// A session shown with what prepareScene made for it (on a job thread, in the window)
// draws the image a scene colouring it itself draws, pixel for pixel, with the same
// legend; made for another point count it is left and the session coloured by robot.
TEST_P(CloudBlocksTest, APreparedSceneDrawsWhatTheSceneColouringItselfDraws) {
  const Session s = testdata::placedSession(spreadPoints(2 * kBlock + 777, 5));
  auto backend = makeBackend(GetParam(), 320, 240);
  const RgbaImage coloured = freshImage(s, *backend);
  Legend legend;
  {
    Scene scene(s);
    scene.recolour(ColourMode::TruthGhosts);
    legend = scene.legend();
  }
  PreparedScene prepared = prepareScene(s, ColourMode::TruthGhosts);
  EXPECT_EQ(prepared.points, s.pointCount());
  EXPECT_EQ(prepared.colouring.rgba.size(), 4 * s.pointCount());
  EXPECT_EQ(prepared.bounds.cast<double>().min(), s.cloud().bounds().cast<double>().min());
  EXPECT_EQ(prepared.bounds.cast<double>().max(), s.cloud().bounds().cast<double>().max());

  const Session other = testdata::placedSession(spreadPoints(1000, 3));
  Scene scene(other);
  scene.setSession(s, std::move(prepared));  // (into a scene that showed another)
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  EXPECT_EQ(differingPixels(backend->readPixels(), coloured), 0u);
  EXPECT_EQ(scene.legend().title, legend.title);
  EXPECT_EQ(scene.legend().entries, legend.entries);
  // Recoloured and the points grown afterwards, it is an ordinary scene.
  scene.recolour(ColourMode::Robot);
  scene.render(*backend);
  const RgbaImage byRobot = backend->readPixels();
  Scene plain(s);
  plain.setView(parseViewSpec("iso"));
  plain.render(*backend);
  EXPECT_EQ(differingPixels(backend->readPixels(), byRobot), 0u);

  PreparedScene stale = prepareScene(other, ColourMode::TruthGhosts);  // 1000 points, not s's
  Scene given(other);
  given.setSession(s, std::move(stale));
  given.setView(parseViewSpec("iso"));
  given.render(*backend);
  EXPECT_EQ(differingPixels(backend->readPixels(), byRobot), 0u);
  EXPECT_EQ(given.legend().title, plain.legend().title);
}

// setSession's first mode colours the session as setSession then recolour do.
TEST_P(CloudBlocksTest, ASessionShownInAModeIsColouredAsARecolourColoursIt) {
  const Session s = testdata::placedSession(spreadPoints(kBlock + 300, 9));
  auto backend = makeBackend(GetParam(), 320, 240);
  const RgbaImage coloured = freshImage(s, *backend);
  const Session other = testdata::placedSession(spreadPoints(500, 1));
  Scene scene(other);
  scene.setSession(s, ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.render(*backend);
  EXPECT_EQ(differingPixels(backend->readPixels(), coloured), 0u);
  // A mode the session cannot be shown in (an outcome, with no filter result): coloured by
  // robot, and the error says why.
  EXPECT_THROW(scene.setSession(s, ColourMode::FilterOutcome), std::invalid_argument);
  EXPECT_EQ(scene.legend().title, "Robot");
}

INSTANTIATE_TEST_SUITE_P(Backends, CloudBlocksTest, ::testing::Values("osmesa", "egl"));

}  // namespace
}  // namespace ghostlab::ui
