// Progressive drawing of the scene (the window at rest on a large cloud): the cloud drawn
// over several renders, a preview first, converges to the one-pass image on every
// offscreen backend; a camera move or a recolour starts it over; the context (boxes,
// robots) is drawn over the partial cloud on every frame.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <vector>

#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "tests/ui/SnapshotCompare.h"
#include "ui/render/RenderBackend.h"
#include "ui/render/PngFile.h"
#include "ui/scene/Scene.h"

namespace ghostlab::ui {
namespace progressive_scene_test {

using snapshot::differingPixels;

const Session& laserTeam() {
  static const Session s = sim::simulate(io::loadScenario("lap-laser"), 1);
  return s;
}

std::vector<std::uint32_t> everyNth(std::size_t count, std::size_t n) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < count; i += n) out.push_back(std::uint32_t(i));
  return out;
}

class ProgressiveSceneTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ProgressiveSceneTest, ConvergesToTheOnePassImageWithTheContextOnTop) {
  const Session& s = laserTeam();
  auto backend = makeBackend(GetParam(), 400, 300);
  Scene scene(s);
  scene.recolour(ColourMode::TruthGhosts);
  scene.setView(parseViewSpec("iso"));
  scene.setViewport({60, 20, 300, 260});  // a view rect inside the surface, as the window's
  scene.showRobotsAt(5.0);
  const Eigen::AlignedBox3f box(Eigen::Vector3f(0.5f, 0.5f, 0.0f), Eigen::Vector3f(2.0f, 2.0f, 1.0f));
  scene.setBoxes({SceneBox{box}});
  scene.render(*backend);
  const RgbaImage onePass = backend->readPixels();
  EXPECT_TRUE(scene.converged());

  const std::size_t step = 9000;
  scene.setProgressive(step, everyNth(s.pointCount(), 7));
  EXPECT_FALSE(scene.converged());
  const std::size_t steps = 1 + (s.pointCount() + step - 1) / step;
  EXPECT_EQ(scene.progressSteps(), steps);
  RgbaImage middle;
  for (std::size_t i = 0; i < steps; ++i) {
    EXPECT_FALSE(scene.converged()) << i;
    scene.render(*backend);
    EXPECT_EQ(scene.progressDone(), i + 1);
    EXPECT_LE(scene.pointsDrawnLastRender(), i == 0 ? s.pointCount() / 7 + 1 : step);
    if (i == steps / 2) middle = backend->readPixels();
  }
  EXPECT_TRUE(scene.converged());
  const RgbaImage done = backend->readPixels();
  EXPECT_EQ(differingPixels(done, onePass), 0u);
  if (const char* out = std::getenv("GHOSTLAB_TEST_OUTPUT")) {  // to look at, as the other UI tests
    writePng(std::filesystem::path(out) / (std::string("progressive-middle-") + GetParam() + ".png"), middle);
    writePng(std::filesystem::path(out) / (std::string("progressive-done-") + GetParam() + ".png"), done);
  }
  EXPECT_GT(differingPixels(middle, onePass), 100u);  // half the cloud is not in yet
  // Further renders composite the finished image: nothing more is drawn, nothing changes.
  scene.render(*backend);
  EXPECT_EQ(scene.pointsDrawnLastRender(), 0u);
  EXPECT_EQ(differingPixels(backend->readPixels(), onePass), 0u);
}

TEST_P(ProgressiveSceneTest, ACameraMoveOrARecolourStartsOver) {
  const Session& s = laserTeam();
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.setProgressive(20000, {});
  const std::size_t steps = (s.pointCount() + 19999) / 20000;
  for (std::size_t i = 0; i < steps; ++i) scene.render(*backend);
  EXPECT_TRUE(scene.converged());
  scene.orbit(10, 0);
  scene.render(*backend);
  EXPECT_EQ(scene.progressDone(), 1u);
  EXPECT_EQ(scene.pointsDrawnLastRender(), 20000u);
  for (std::size_t i = 1; i < steps; ++i) scene.render(*backend);
  EXPECT_TRUE(scene.converged());
  scene.recolour(ColourMode::Height);
  EXPECT_FALSE(scene.converged());
  scene.render(*backend);
  EXPECT_EQ(scene.progressDone(), 1u);
  // Off again: one pass, every point.
  scene.setProgressive(0, {});
  scene.render(*backend);
  EXPECT_TRUE(scene.converged());
  EXPECT_EQ(scene.pointsDrawnLastRender(), s.pointCount());
}

TEST_P(ProgressiveSceneTest, ANewStepSizeGoesOnWithTheSameImage) {
  const Session& s = laserTeam();
  auto backend = makeBackend(GetParam(), 320, 240);
  Scene scene(s);
  scene.render(*backend);
  const RgbaImage onePass = backend->readPixels();
  const std::vector<std::uint32_t> preview = everyNth(s.pointCount(), 9);
  scene.setProgressive(5000, preview);
  scene.render(*backend);  // the preview
  scene.render(*backend);  // points [0, 5000)
  EXPECT_EQ(scene.progressDone(), 2u);
  scene.setProgressive(12000, preview);  // same preview, larger steps: no restart
  EXPECT_FALSE(scene.converged());
  EXPECT_EQ(scene.progressSteps(), 2 + (s.pointCount() - 5000 + 11999) / 12000);
  scene.render(*backend);
  EXPECT_EQ(scene.progressDone(), 3u);
  EXPECT_EQ(scene.pointsDrawnLastRender(), std::min<std::size_t>(12000, s.pointCount() - 5000));
  for (int guard = 0; guard < 1000 && !scene.converged(); ++guard) scene.render(*backend);
  EXPECT_TRUE(scene.converged());
  EXPECT_EQ(differingPixels(backend->readPixels(), onePass), 0u);
}

// A viewer whose session is loading asks the scene to make the progressive draw's
// accumulation buffer beforehand (prepareProgressive), in a render that draws no cloud:
// that render looks as one without it (the backdrop), and the session's progressive draw
// afterwards gives the same frames (the preview, a middle step, the finished image) as
// in a scene that made the buffer on its first progressive frame.
TEST_P(ProgressiveSceneTest, TheBufferMadeWhileASessionLoadsChangesNoFrame) {
  const Session& s = laserTeam();
  const Session loading;  // the viewer's placeholder while the job runs
  auto frames = [&](bool prepared) {
    std::vector<RgbaImage> out;
    auto backend = makeBackend(GetParam(), 320, 240);
    Scene scene(loading);
    for (int i = 0; i < 4; ++i) scene.render(*backend);  // the window set up, its shaders warmed
    if (prepared) scene.prepareProgressive();
    scene.render(*backend);
    out.push_back(backend->readPixels());  // the frame that made the buffer (or not)
    scene.setSession(s, ColourMode::TruthGhosts);
    scene.setView(parseViewSpec("iso"));
    scene.setProgressive(6000, everyNth(s.pointCount(), 9));
    for (int guard = 0; guard < 1000 && !scene.converged(); ++guard) {
      scene.render(*backend);
      if (scene.progressDone() <= 3 || scene.converged()) out.push_back(backend->readPixels());
    }
    return out;
  };
  const std::vector<RgbaImage> plain = frames(false), prepared = frames(true);
  ASSERT_EQ(prepared.size(), plain.size());
  ASSERT_EQ(plain.size(), 5u);  // the idle frame, the preview, two steps, the finished image
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(differingPixels(prepared[i], plain[i]), 0u) << "frame " << i;
  EXPECT_GT(differingPixels(prepared[2], prepared[4]), 100u);  // a partial frame is partial
  if (const char* out = std::getenv("GHOSTLAB_TEST_OUTPUT")) {
    const char* names[] = {"idle", "preview", "step1", "step2", "done"};
    for (std::size_t i = 0; i < prepared.size(); ++i)
      writePng(std::filesystem::path(out) / (std::string("prepared-") + names[i] + "-" + GetParam() + ".png"), prepared[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Offscreen, ProgressiveSceneTest, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace progressive_scene_test
}  // namespace ghostlab::ui
