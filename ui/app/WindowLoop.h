#pragma once
// Running the Viewer: in a GLFW window (events from GLFW callbacks, optionally recorded),
// or offscreen from a UI state or a recording (`ghostlab render --ui`, `ghostlab --play`).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "ui/state/AppState.h"
#include "ui/app/InputRecording.h"
#include "ui/app/Viewer.h"
#include "ui/render/RgbaImage.h"

namespace ghostlab::ui {

struct WindowRunOptions {
  std::string source;        // "" = the demo team
  int width = 1280, height = 800;
  int frames = 0;            // > 0: draw this many frames once loading is done, then exit
  std::string screenshot;    // written after the last frame when frames > 0
  std::string recordPath;    // write the input events here on exit
  AppState state;
  std::string stateJson;     // the state as given (kept in a recording's header)
};

/// Opens the window (throws std::runtime_error when no window can be made: no DISPLAY, no
/// GLX) and runs until the user quits or `frames` frames are done. Returns the exit code.
int runWindow(ViewerOptions viewer, const WindowRunOptions& run);

struct OffscreenRunOptions {
  std::string backend = "osmesa";  // osmesa | egl
  std::string source;              // "" = the demo team
  std::shared_ptr<Session> session;  // shown as `source` instead of loading it, when set
  int width = 1280, height = 800;
  int frames = 3;                  // frames drawn after loading (ImGui settles in 2)
  AppState state;
};

/// Resident memory of this process (bytes), from /proc/self/statm; 0 when unknown.
std::size_t residentBytes();

/// Renders the whole window (panels included) offscreen from a UI state.
RgbaImage renderWindowOffscreen(ViewerOptions viewer, const OffscreenRunOptions& run);

/// Replays a recording offscreen: the window size, source and state of its header (the
/// source can be overridden), each frame's events and time step; then `extraFrames` more
/// frames with no input. Jobs finish within the frame that starts them, so the replay does
/// not depend on the machine's speed. Returns the last frame.
RgbaImage replayOffscreen(ViewerOptions viewer, const InputRecording& recording, const std::string& backend,
                          const std::string& sourceOverride = {}, int extraFrames = 2);

}  // namespace ghostlab::ui
