// The window's logic offscreen (OSMesa): panels, scene, timeline, LOD, jobs, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include <chrono>
#include <future>
#include <thread>
#include <stdexcept>
#include <utility>

#include <imgui.h>
#include <imgui_internal.h>

#include "GuiTestSession.h"
#include "io/SessionSource.h"
#include "ui/app/Viewer.h"
#include "ui/colour/ColourModes.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace gui_viewer_test {

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
ViewerOptions testOptions() {
  ViewerOptions o;
  o.loader = [](const std::string& source, Progress&) -> Session {
    if (source == "team") return guitest::teamSession();
    throw std::runtime_error(source + ": no such file");
  };
  o.synchronousJobs = true;
  o.recentFile = "-";
  return o;
}

std::size_t countColour(const RgbaImage& img, Rgb8 c) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      n += p[0] == c.r && p[1] == c.g && p[2] == c.b;
    }
  return n;
}

void frames(Viewer& v, int n, const std::vector<InputEvent>& first = {}) {
  v.frame(first, 1.0 / 30);
  for (int i = 1; i < n; ++i) v.frame({}, 1.0 / 30);
}
}  // namespace

TEST(GuiViewer, OpensInTheBackgroundAndDrawsEveryPoint) {
  auto backend = makeBackend("osmesa", 800, 600);
  Viewer v(*backend, testOptions());
  EXPECT_EQ(v.session(), nullptr);
  v.open("team");
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->pointCount(), 840u);
  frames(v, 3);
  EXPECT_EQ(v.stats().drawnPoints, 840u);
  EXPECT_FALSE(v.stats().coarse);
  EXPECT_EQ(v.log().errorCount(), 0u);
  // Ghosts are drawn in the colour the truth mode gives the robot they show.
  const Colouring truth = colourByTruthGhosts(*v.session());
  const RgbaImage img = v.capture();
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 600);
  for (const auto& e : truth.legend.entries) {
    if (e.label.find("ghost") != std::string::npos) {
      EXPECT_GT(countColour(img, e.colour), 0u) << e.label;
    }
  }
}

TEST(GuiViewer, AnInteractiveViewerDrawsANewSessionFromTheFrameAfterTheOneShowingIt) {
  auto backend = makeBackend("osmesa", 800, 600);
  ViewerOptions o = testOptions();
  o.synchronousJobs = false;  // interactive: the showing frame and the first image are apart
  Viewer v(*backend, o);
  v.frame({}, 1.0 / 30);
  auto team = std::make_shared<Session>(guitest::teamSession());
  const Colouring truth = colourByTruthGhosts(*team);
  auto staticPixels = [&] {  // (the robots are drawn in their ghosts' colours: not those)
    std::size_t n = 0;
    for (const auto& e : truth.legend.entries)
      if (e.label == "static") n += countColour(v.capture(), e.colour);
    return n;
  };
  v.show(team, "team");
  v.frame({}, 1.0 / 30);  // shows it: coloured, listed, none of it drawn yet
  EXPECT_EQ(staticPixels(), 0u);
  EXPECT_EQ(v.stats().drawnPoints, 0u);  // and the status bar says so
  v.frame({}, 1.0 / 30);
  EXPECT_GT(staticPixels(), 0u);
  EXPECT_EQ(v.stats().drawnPoints, team->pointCount());
}

// showLoaded() makes the session's colours, bounds and blank selection on a job thread,
// then shows it as show() does: the same image (pixel for pixel: colours, clipping range,
// panels; all but the log line, which says the job is done), nothing selected. The interactive viewer keeps drawing
// while the job runs and shows the session from a later frame.
TEST(GuiViewer, ASessionShownFromAJobsPartsLooksAsOneShownAtOnce) {
  auto team = std::make_shared<Session>(guitest::teamSession());
  struct Seen {
    RgbaImage shown, recoloured;
    std::string mode, modeAfter;
    std::size_t drawn = 0, selected = 0;
  };
  auto look = [&](bool loaded) {
    auto backend = makeBackend("osmesa", 800, 600);
    Viewer v(*backend, testOptions());
    if (loaded) v.showLoaded(team, "team");  // (deterministic: the job runs at once)
    else v.show(team, "team");
    Seen seen;
    if (!v.session()) return seen;
    frames(v, 3);
    seen.shown = v.capture();
    seen.mode = v.state().colourMode;
    seen.drawn = v.stats().drawnPoints;
    seen.selected = v.state().selectedPoints.size();
    frames(v, 2, {InputEvent::key('C', input::kPress), InputEvent::key('C', input::kRelease)});
    seen.recoloured = v.capture();
    seen.modeAfter = v.state().colourMode;
    return seen;
  };
  const Seen a = look(false), b = look(true);
  ASSERT_FALSE(b.shown.empty());
  ASSERT_EQ(b.shown.pixels.size(), a.shown.pixels.size());
  auto samePixelsAboveTheLog = [](const RgbaImage& x, const RgbaImage& y) {
    const std::size_t bytes = std::size_t(x.width) * 4 * 550;  // the log line is at y 560-575 of 600
    return std::equal(x.pixels.begin(), x.pixels.begin() + std::ptrdiff_t(bytes), y.pixels.begin());
  };
  EXPECT_TRUE(samePixelsAboveTheLog(b.shown, a.shown));
  EXPECT_EQ(b.mode, a.mode);
  EXPECT_EQ(b.drawn, team->pointCount());
  EXPECT_EQ(b.selected, 0u);
  // Pressing C recolours as in the viewer that coloured the session itself.
  EXPECT_EQ(b.modeAfter, a.modeAfter);
  EXPECT_NE(b.modeAfter, b.mode);
  EXPECT_TRUE(samePixelsAboveTheLog(b.recoloured, a.recoloured));

  auto backend = makeBackend("osmesa", 800, 600);
  ViewerOptions o = testOptions();
  o.synchronousJobs = false;
  Viewer c(*backend, o);
  c.frame({}, 1.0 / 30);
  c.showLoaded(team, "team");
  int waited = 0;
  for (; waited < 2000 && !c.session(); ++waited) {
    c.frame({}, 1.0 / 30);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_NE(c.session(), nullptr);
  EXPECT_EQ(c.session()->pointCount(), team->pointCount());
  frames(c, 3);
  EXPECT_EQ(c.stats().drawnPoints, team->pointCount());
  EXPECT_EQ(c.log().errorCount(), 0u);
}

// An interactive viewer's first frame only sets VTK up and clears the surface: the view,
// between the panels, is the plain backdrop. The next frame draws the session shown
// before the first (its showing frame was the first).
TEST(GuiViewer, AnInteractiveViewersFirstFrameSetsTheSceneUpWithoutDrawingIt) {
  auto backend = makeBackend("osmesa", 800, 600);
  ViewerOptions o = testOptions();
  o.synchronousJobs = false;
  Viewer v(*backend, o);
  v.show(std::make_shared<Session>(guitest::teamSession()), "team");
  // Inside the view, below its toolbar (the left and right panels and the timeline are
  // ImGui's, drawn over the scene in every frame).
  auto notBackdrop = [&] {
    const RgbaImage img = v.capture();
    std::size_t n = 0;
    for (int y = 100; y < 480; ++y)
      for (int x = 280; x < 470; ++x) {
        const auto* p = img.at(x, y);
        n += !(p[0] == 20 && p[1] == 20 && p[2] == 26);
      }
    return n;
  };
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(notBackdrop(), 0u);
  v.frame({}, 1.0 / 30);
  EXPECT_GT(notBackdrop(), 1000u);  // the team's floor and its robots
  EXPECT_EQ(v.stats().drawnPoints, 840u);
}

TEST(GuiViewer, TimelineAndVisibilityChooseTheDrawnPoints) {
  auto backend = makeBackend("osmesa", 640, 480);
  AppState s;
  s.time = 1.0;  // frames at t = 0 and 1: 4 frames of 105
  Viewer v(*backend, testOptions(), s);
  v.open("team");
  frames(v, 2);
  EXPECT_EQ(v.stats().drawnPoints, 420u);
  v.state().robotShown = {1, 0};  // hide blue
  v.state().labelsShown.staticPts = false;
  // Any panel change goes through stateChanged(); a key press is the public way in.
  frames(v, 1, {InputEvent::key(input::kMinus, input::kPress), InputEvent::key(input::kMinus, input::kRelease)});
  EXPECT_EQ(v.stats().drawnPoints, 10u);  // red's 2 frames x 5 ghosts
  EXPECT_EQ(v.state().pointSize, 1.0f);
  // Right arrow: one second on; red's frame at t = 2 adds 5 more ghosts.
  frames(v, 1, {InputEvent::key(input::kRightArrow, input::kPress), InputEvent::key(input::kRightArrow, input::kRelease)});
  EXPECT_DOUBLE_EQ(v.state().time, 2.0);
  EXPECT_EQ(v.stats().drawnPoints, 15u);
}

TEST(GuiViewer, DraggingDrawsTheSubsampleAndRestDrawsAll) {
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  o.targetFrameMs = 30 + 200 * 0.37e-3;  // 200 points a frame: 840 must be subsampled
  o.minLodPoints = 50;
  Viewer v(*backend, o);
  v.open("team");
  frames(v, 2);
  ASSERT_EQ(v.lodBudget(), 200u);
  EXPECT_FALSE(v.stats().coarse);
  // A left drag in the 3-D view orbits the camera: the subsample is drawn while it moves.
  frames(v, 1, {InputEvent::move(320, 240), InputEvent::button(input::kLeft, input::kPress)});
  frames(v, 1, {InputEvent::move(360, 250)});
  EXPECT_TRUE(v.stats().coarse);
  EXPECT_EQ(v.stats().drawnPoints, 200u);
  // Released and still for two frames: every point again.
  frames(v, 1, {InputEvent::button(input::kLeft, input::kRelease)});
  frames(v, 2);
  EXPECT_FALSE(v.stats().coarse);
  EXPECT_EQ(v.stats().drawnPoints, 840u);
}

TEST(GuiViewer, BadFileIsAnErrorInTheLogNotACrash) {
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, testOptions());
  v.open("missing.pcd");
  frames(v, 2);
  EXPECT_EQ(v.session(), nullptr);
  ASSERT_EQ(v.log().errorCount(), 1u);
  EXPECT_EQ(v.log().pendingError(), "open missing.pcd: no such file");
  // Enter acknowledges the message box; the log keeps the error.
  frames(v, 2, {InputEvent::key(input::kEnter, input::kPress)});
  EXPECT_TRUE(v.log().pendingError().empty());
  EXPECT_EQ(v.log().errorCount(), 1u);
}

TEST(GuiViewer, TheStatusCountsTheRendersOfAProgressiveDrawUntilItIsComplete) {
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  o.stepFrameMs = 1e-6;  // every step at the floor: 100 of the 840 points
  o.minLodPoints = 100;
  Viewer v(*backend, o);
  v.open("team");
  std::vector<std::pair<std::size_t, std::size_t>> seen;  // (render, of renders) per frame
  for (int i = 0; i < 40 && (i == 0 || !v.converged()); ++i) {
    frames(v, 1);
    seen.emplace_back(v.stats().fillStep, v.stats().fillSteps);
  }
  ASSERT_TRUE(v.converged());
  ASSERT_GE(seen.size(), 3u);
  // Counted while filling in: the render number climbs by one a frame up to the total ...
  std::size_t last = 0;
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) {
    if (seen[i].second == 0) continue;
    EXPECT_LE(seen[i].first, seen[i].second);
    EXPECT_GT(seen[i].first, last);
    last = seen[i].first;
  }
  EXPECT_GE(last, 8u);  // 840 points in steps of about 100
  // ... and gone once the image is complete.
  frames(v, 1);
  EXPECT_EQ(v.stats().fillSteps, 0u);
  EXPECT_EQ(v.stats().fillStep, 0u);
  EXPECT_EQ(v.stats().drawnPoints, 840u);
}

// While a session opens, its progress bar (with Cancel) sits under the tool strip, not over
// its hint line.
TEST(GuiViewer, AnOpeningSessionsProgressSitsUnderTheToolStrip) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = testOptions();
  o.synchronousJobs = false;
  std::promise<void> loadMayFinish;
  std::shared_future<void> mayFinish = loadMayFinish.get_future().share();
  o.loader = [mayFinish](const std::string&, Progress& p) -> Session {
    p.set(0.37);
    mayFinish.wait();
    return guitest::teamSession();
  };
  Viewer v(*backend, o);
  struct Release {  // after the viewer: the load finishes before it goes, whatever fails first
    std::promise<void>& promise;
    bool done = false;
    void operator()() {
      if (!std::exchange(done, true)) promise.set_value();
    }
    ~Release() { (*this)(); }
  } release{loadMayFinish};
  v.open("runs/stereo");
  frames(v, 4);
  const ImGuiWindow* tools = ImGui::FindWindowByName("##tools");
  const ImGuiWindow* jobs = ImGui::FindWindowByName("##jobs");
  ASSERT_NE(tools, nullptr);
  ASSERT_NE(jobs, nullptr);
  EXPECT_TRUE(jobs->Active);
  EXPECT_GE(jobs->Pos.y, tools->Pos.y + tools->Size.y);
  EXPECT_GT(tools->Size.y, 40.0f);  // (both lines of the strip)
  release();
  v.waitForJobs();
  v.frame({}, 1.0 / 30);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->pointCount(), 840u);
}

TEST(GuiViewer, ARobotsViewRidesAlongWithTheTimelineUntilTheCameraIsMoved) {
  auto backend = makeBackend("osmesa", 800, 600);
  AppState s;
  s.time = 0;
  Viewer v(*backend, testOptions(), s);
  v.open("team");
  frames(v, 2);
  ASSERT_NE(v.session(), nullptr);
  frames(v, 1, {InputEvent::key(input::letter('v'), input::kPress), InputEvent::key(input::letter('v'), input::kRelease)});
  ASSERT_EQ(v.state().view.rfind("robot:", 0), 0u) << v.state().view;
  const Eigen::Matrix4d atStart = v.worldToClip();
  // Stepping the timeline moves the camera with the robot, and the state says where.
  frames(v, 1, {InputEvent::key(input::kRightArrow, input::kPress), InputEvent::key(input::kRightArrow, input::kRelease)});
  EXPECT_GT(v.state().time, 0.5);
  EXPECT_FALSE(v.worldToClip().isApprox(atStart, 1e-9)) << "the camera stayed where the robot was";
  EXPECT_EQ(v.state().view, "robot:0@1") << "the state names the view it shows";
  // Once zoomed, the camera is the user's: the timeline no longer moves it.
  frames(v, 1, {InputEvent::move(400, 300)});
  frames(v, 1, {InputEvent::scroll(0, 1)});
  const Eigen::Matrix4d zoomed = v.worldToClip();
  frames(v, 1, {InputEvent::key(input::kRightArrow, input::kPress), InputEvent::key(input::kRightArrow, input::kRelease)});
  EXPECT_GT(v.state().time, 1.5);
  EXPECT_TRUE(v.worldToClip().isApprox(zoomed, 1e-12));
}

TEST(GuiViewer, AWaitForInputReadsAsAtRestNotAsAFrameRate) {
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  o.synchronousJobs = false;  // the window's clock: intervals are wall time
  Viewer v(*backend, o);
  v.open("team");
  v.waitForJobs();
  frames(v, 3);
  EXPECT_FALSE(v.stats().idle);  // frames back to back: a rate
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // the window waiting for input
  v.frame({}, 1.0 / 30);
  EXPECT_TRUE(v.stats().idle);
  EXPECT_LT(v.stats().workMs, v.stats().frameMs);
  v.frame({}, 1.0 / 30);
  EXPECT_FALSE(v.stats().idle);
}

TEST(GuiViewer, TheFloorPlaneShownBeforeAnyFilterIsFittedInTheBackground) {
  auto backend = makeBackend("osmesa", 640, 480);
  AppState s;
  s.showFloorPlane = true;
  ViewerOptions o = testOptions();
  o.loader = [](const std::string& source, Progress& p) { return io::loadSession(source, &p); };
  Viewer v(*backend, o, s);
  v.open("sim:lap-laser:1");
  frames(v, 3);
  bool fitted = false;
  for (const auto& e : v.log().entries()) fitted |= e.text.rfind("floor plane: ", 0) == 0 && e.level == LogLevel::Info;
  EXPECT_TRUE(fitted) << "no floor plane fitted";
  const std::size_t logged = v.log().entries().size();
  frames(v, 3);  // one fit a session, not one a frame
  EXPECT_EQ(v.log().entries().size(), logged);
}

TEST(GuiViewer, AtRestTheWindowSleepsUntilAnEventOrItsNextDeadline) {
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  o.autosaveSeconds = 30;
  Viewer v(*backend, std::move(o));
  v.open("team");
  frames(v, 2);
  EXPECT_TRUE(std::isinf(v.idleWaitSeconds()));  // nothing due: only an event wakes it
  v.state().panels.fileBrowser = true;  // its listing is re-read now and then
  EXPECT_DOUBLE_EQ(v.idleWaitSeconds(), 0.25);
  v.state().panels.fileBrowser = false;
  ASSERT_NE(v.labeling(), nullptr);
  v.labeling()->selectInBox(Eigen::AlignedBox3f(Eigen::Vector3f(-10, -10, -10), Eigen::Vector3f(10, 10, 10)),
                            select::SelectMode::Replace, v.state());
  ASSERT_TRUE(v.labeling()->assign(label::kStatic));  // unsaved labels: it wakes for the autosave
  const double wait = v.idleWaitSeconds();
  EXPECT_GT(wait, 0.0);
  EXPECT_LE(wait, 30.0);
}

TEST(GuiViewer, ALoneCamerasCloudOpensInItsColoursFromItsSensorAndTheStatesUpOverridesItsOwn) {
  auto cameraCloud = [](const std::string&, Progress&) -> Session {
    Session s;
    Robot r;
    r.name = "sensor";
    r.hasBody = false;
    s.robots.push_back(r);
    FrameData fd;
    fd.points.xyz = {0, 0.5f, 2, 1, -0.5f, 3, -1, 0.2f, 2.5f};
    fd.points.rgb = {200, 0, 0, 0, 200, 0, 0, 0, 200};
    s.append(std::move(fd), PoseSource::AsGiven);
    s.up = UpConvention::Optical;  // as io finds it for a depth camera's organized cloud
    return s;
  };
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  o.loader = cameraCloud;
  Viewer v(*backend, o);
  v.open("camera.pcd");
  frames(v, 2);
  EXPECT_EQ(v.state().colourMode, "rgb");
  EXPECT_EQ(v.state().view, "front");
  EXPECT_EQ(v.session()->up, UpConvention::Optical);
  AppState zUp;
  zUp.up = "z";  // --up z, or View > Up
  Viewer w(*backend, o, zUp);
  w.open("camera.pcd");
  frames(w, 2);
  EXPECT_EQ(w.session()->up, UpConvention::ZUp);
  EXPECT_EQ(w.state().view, "iso");
}

TEST(GuiViewer, AFinishedJobWakesTheWindow) {
  auto backend = makeBackend("osmesa", 640, 480);
  ViewerOptions o = testOptions();
  std::atomic<int> wakes{0};
  o.wake = [&wakes] { ++wakes; };
  Viewer v(*backend, std::move(o));
  v.open("team");  // the load is a job: its end wakes the window
  v.waitForJobs();
  EXPECT_GE(wakes.load(), 1);
}

}  // namespace gui_viewer_test
