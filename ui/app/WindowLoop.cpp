#include "ui/app/WindowLoop.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <unistd.h>

#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"

namespace ghostlab::ui {

namespace {
// GLFW callbacks are plain functions: they append to the one window's queue.
std::vector<InputEvent>* gQueue = nullptr;

void onCursor(GLFWwindow*, double x, double y) { gQueue->push_back(InputEvent::move(x, y)); }
void onButton(GLFWwindow*, int b, int action, int mods) { gQueue->push_back(InputEvent::button(b, action, mods)); }
void onScroll(GLFWwindow*, double dx, double dy) { gQueue->push_back(InputEvent::scroll(dx, dy)); }
void onKey(GLFWwindow*, int key, int, int action, int mods) {
  if (key >= 0 && key < input::kKeyCount) gQueue->push_back(InputEvent::key(key, action, mods));
}
void onChar(GLFWwindow*, unsigned c) { gQueue->push_back(InputEvent::character(c)); }
void onSize(GLFWwindow*, int w, int h) {
  if (w > 0 && h > 0) gQueue->push_back(InputEvent::resize(w, h));
}
void onDrop(GLFWwindow*, int n, const char** paths) {
  std::vector<std::string> p(paths, paths + n);
  gQueue->push_back(InputEvent::drop(std::move(p)));
}

void printResident(const Viewer& v) {
  const std::size_t rss = residentBytes();
  const std::size_t n = v.session() ? v.session()->pointCount() : 0;
  if (rss && n) std::printf("resident: %.1f MB for %zu points (%.1f bytes per point)\n", double(rss) / 1e6, n, double(rss) / double(n));
}

/// Frames needed one after the other: playing, the LOD subsample after motion, the
/// progressive draw filling in. (A running job is not: the window sleeps, its progress
/// bar redrawn a few times a second, and wakes when the job ends.)
bool animating(Viewer& v) { return v.state().playing || v.coarse() || !v.converged(); }

/// Frames with no input until the progressive draw (if any) has every point in.
void drawUntilConverged(Viewer& v, RenderBackend& backend) {
  for (int i = 0; i < 10000 && !v.converged(); ++i) {
    backend.present();
    v.frame({}, 1.0 / 30.0);
  }
  // The panels are drawn before the scene in a frame and show the frame before's figures:
  // the frame that completed the cloud still read "filling in 2/3". The frames after it
  // (cheap: the complete cloud is kept) bring the status bar up to what the image shows.
  for (int i = 0; i < 4; ++i) {
    const bool shownComplete = v.stats().fillSteps == 0 && !v.stats().coarse;  // what the next frame's panels show
    backend.present();
    v.frame({}, 1.0 / 30.0);
    if (shownComplete) break;
  }
}
}  // namespace

int runWindow(ViewerOptions vo, const WindowRunOptions& run) {
  auto backend = makeBackend("glfw", run.width, run.height);
  vo.wake = [] { glfwPostEmptyEvent(); };  // thread-safe; the viewer (and its threads) go before the window
  GLFWwindow* win = backend->glfwWindow();
  std::vector<InputEvent> queue;
  gQueue = &queue;
  glfwSetCursorPosCallback(win, onCursor);
  glfwSetMouseButtonCallback(win, onButton);
  glfwSetScrollCallback(win, onScroll);
  glfwSetKeyCallback(win, onKey);
  glfwSetCharCallback(win, onChar);
  glfwSetFramebufferSizeCallback(win, onSize);
  glfwSetDropCallback(win, onDrop);
  glfwSetWindowTitle(win, run.source.empty() ? "GhostLab - demo team" : ("GhostLab - " + run.source).c_str());

  std::optional<InputRecorder> recorder;
  int code = 0;
  {
    Viewer viewer(*backend, std::move(vo), run.state);
    // The recording starts from the state the viewer starts from: the one given, or with
    // the panels the saved layout put in its place (a replay has no saved layout).
    if (!run.recordPath.empty())
      recorder.emplace(run.recordPath, backend->width(), backend->height(), run.source,
                       viewer.state().panels == run.state.panels ? run.stateJson : toJson(viewer.state()));
    viewer.open(run.source);
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    int counted = 0;
    std::uint64_t frame = 0;
    while (!viewer.quitRequested()) {
      if (backend->shouldClose()) {  // the close button: the viewer may ask about unsaved labels first
        glfwSetWindowShouldClose(win, GLFW_FALSE);
        viewer.requestQuit();
        if (viewer.quitRequested()) break;
      }
      // At rest the window sleeps until an event (input; glfwPostEmptyEvent from a job that
      // ended or a live message, ViewerOptions::wake) or the viewer's next deadline.
      if (animating(viewer) || !queue.empty() || frame < 3 || run.frames > 0) {
        glfwPollEvents();
      } else if (const double wait = viewer.idleWaitSeconds(); std::isinf(wait)) {
        glfwWaitEvents();
      } else {
        glfwWaitEventsTimeout(wait);
      }
      const auto now = Clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      std::vector<InputEvent> events;
      events.swap(queue);
      if (recorder) {
        recorder->frame(frame, dt);
        for (const auto& e : events) recorder->event(frame, e);
      }
      viewer.frame(events, dt);
      ++frame;
      // Loading is over when a session is shown or the load failed (its error in the Log).
      const bool settled = !viewer.busy() && (viewer.session() || viewer.log().errorCount() > 0);
      if (run.frames > 0 && settled && ++counted >= run.frames && viewer.converged()) {
        if (!run.screenshot.empty()) {
          writePng(run.screenshot, viewer.capture());
          std::printf("screenshot: %s (%dx%d, %llu frames)\n", run.screenshot.c_str(), backend->width(),
                      backend->height(), static_cast<unsigned long long>(frame));
        }
        printResident(viewer);
        backend->present();
        break;
      }
      backend->present();
    }
    if (viewer.log().errorCount() > 0 && run.frames > 0) code = 1;  // (each error went to stderr too)
  }
  if (recorder) {
    recorder->save();
    std::printf("recording: %s\n", recorder->path().c_str());
  }
  glfwSetCursorPosCallback(win, nullptr);
  glfwSetMouseButtonCallback(win, nullptr);
  glfwSetScrollCallback(win, nullptr);
  glfwSetKeyCallback(win, nullptr);
  glfwSetCharCallback(win, nullptr);
  glfwSetFramebufferSizeCallback(win, nullptr);
  glfwSetDropCallback(win, nullptr);
  gQueue = nullptr;
  return code;
}

std::size_t residentBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  return n == 2 ? std::size_t(resident) * std::size_t(sysconf(_SC_PAGESIZE)) : 0;
}

RgbaImage renderWindowOffscreen(ViewerOptions vo, const OffscreenRunOptions& run) {
  auto backend = makeBackend(run.backend, run.width, run.height);
  vo.synchronousJobs = true;
  Viewer viewer(*backend, std::move(vo), run.state);
  if (run.session) viewer.show(run.session, run.source);
  else viewer.open(run.source);
  viewer.waitForJobs();
  for (int i = 0; i < std::max(1, run.frames); ++i) viewer.frame({}, 1.0 / 30.0);
  drawUntilConverged(viewer, *backend);
  RgbaImage img = viewer.capture();
  printResident(viewer);
  backend->present();
  return img;
}

RgbaImage replayOffscreen(ViewerOptions vo, const InputRecording& rec, const std::string& backendName,
                          const std::string& sourceOverride, int extraFrames) {
  auto backend = makeBackend(backendName, rec.width, rec.height);
  vo.synchronousJobs = true;
  AppState state = rec.stateJson.empty() ? AppState{} : appStateFromJson(rec.stateJson, "recording state");
  Viewer viewer(*backend, std::move(vo), state);
  viewer.open(sourceOverride.empty() ? rec.source : sourceOverride);
  viewer.waitForJobs();
  auto ev = rec.events.begin();
  for (std::uint64_t f = 0; f < rec.frames; ++f) {
    std::vector<InputEvent> events;
    for (; ev != rec.events.end() && ev->frame == f; ++ev) events.push_back(*ev);
    viewer.frame(events, rec.stepOf(f));
    backend->present();
  }
  for (int i = 0; i < extraFrames; ++i) {
    viewer.frame({}, 1.0 / 30.0);
    if (i + 1 < extraFrames) backend->present();
  }
  drawUntilConverged(viewer, *backend);
  RgbaImage img = viewer.capture();
  backend->present();
  return img;
}

}  // namespace ghostlab::ui
