#pragma once
// Shared by the labeling tests: a viewer on the offscreen backend that loads real sources
// (simulated teams, session folders) synchronously, its labels kept in a fresh directory,
// and a recording builder for scripted input.
#include <filesystem>
#include <string>
#include <vector>

#include "io/SessionSource.h"
#include "ui/state/InputEvent.h"
#include "ui/app/InputRecording.h"
#include "ui/app/Viewer.h"
#include "ui/panels/WindowLayout.h"

namespace ghostlab::ui::labeltest {

inline std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ghostlab-labeling-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Straight down on the 4 m x 4 m room from 9 m: the whole room in view.
inline AppState topDown() {
  AppState s;
  CameraPose c;
  c.position = {2.0, 2.0, 9.0};
  c.focalPoint = {2.0, 2.0, 0.0};
  c.viewUp = {0.0, 1.0, 0.0};
  c.viewAngleDeg = 30;
  s.camera = c;
  return s;
}

inline ViewerOptions options(const std::filesystem::path& labelsDir) {
  ViewerOptions o;
  o.loader = [](const std::string& source, Progress& p) { return io::loadSession(source, &p); };
  o.recentFile = "-";
  o.synchronousJobs = true;
  o.labelsDir = labelsDir.string();
  return o;
}

/// Where the 3-D view sits in a width x height window with the default panels (the
/// selection camera's viewport, its pixels offset by the rect's corner).
struct ViewRegion {
  float x, y;     // top-left corner in the window
  int w, h;       // size in pixels
  Eigen::Vector2f local(Eigen::Vector2f windowPixel) const { return windowPixel - Eigen::Vector2f(x, y); }
  Eigen::Vector2f centre() const { return {x + 0.5f * float(w), y + 0.5f * float(h)}; }
};
inline ViewRegion viewRegion(int width, int height, const PanelsOpen& panels = {}) {
  const PanelRect c = layoutWindow(panels, float(width), float(height)).centre;
  return {c.x, c.y, int(c.w), int(c.h)};
}

/// Events at frames, one gesture step a frame (ImGui sees one mouse state a frame).
class Script {
 public:
  Script& at(std::uint64_t frame, InputEvent e) {
    e.frame = frame;
    rec_.events.push_back(e);
    rec_.frames = std::max(rec_.frames, frame + 2);
    return *this;
  }
  /// A key pressed at `frame` and released at the next.
  Script& key(std::uint64_t frame, int k, int mods = 0) {
    at(frame, InputEvent::key(k, input::kPress, mods));
    return at(frame + 1, InputEvent::key(k, input::kRelease, 0));
  }
  const InputRecording& recording() const { return rec_; }

 private:
  InputRecording rec_;
};

/// Plays frames [from, rec.frames) of a script into the viewer.
inline void play(Viewer& v, const InputRecording& rec, std::uint64_t from = 0) {
  for (std::uint64_t f = from; f < rec.frames; ++f) v.frame(rec.eventsOf(f), rec.stepOf(f));
}

}  // namespace ghostlab::ui::labeltest
