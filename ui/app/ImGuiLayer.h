#pragma once
// Dear ImGui in the backend's GL context: the renderer the backend asks for (OpenGL3 on
// GLFW and EGL, OpenGL2 on OSMesa) and our own platform side, fed from InputEvents. The
// window and a headless replay feed the very same events, so a recording replays exactly.
// (ImGui 1.86 has no input queue: a press and release in one frame would be lost, so a
// release is held back to the next frame when its press came in the same frame.)
#include <memory>
#include <vector>

#include "ui/state/InputEvent.h"

namespace ghostlab::ui {

class RenderBackend;

/// The input state after a frame's events, for the parts of the UI that are not ImGui.
struct PointerState {
  double x = -1, y = -1;        // cursor (window pixels), -1 when outside
  double dx = 0, dy = 0;        // motion this frame
  double wheel = 0;             // wheel notches this frame (positive = away from the user)
  bool down[3] = {false, false, false};  // left, right, middle
  int mods = 0;                 // input::kShift | kCtrl | ...
  std::vector<int> keysPressed; // keys pressed (or repeated) this frame
  bool imguiWantsMouse = false, imguiWantsKeyboard = false;
};

class ImGuiLayer {
 public:
  /// Creates the ImGui context and the renderer for `backend` (whose context is made current).
  explicit ImGuiLayer(RenderBackend& backend);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Applies the events, sets the display size and time step, and starts an ImGui frame.
  void beginFrame(const std::vector<InputEvent>& events, int width, int height, double dt);
  /// The state after beginFrame (WantCapture flags are those of this frame).
  const PointerState& pointer() const { return pointer_; }
  /// Ends the ImGui frame and draws it into the bound framebuffer.
  void render();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  PointerState pointer_;
};

}  // namespace ghostlab::ui
