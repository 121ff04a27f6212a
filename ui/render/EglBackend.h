#pragma once
// RenderBackend "egl": EGL on Mesa's surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA), a core 3.2+ context with no window system, drawing into a framebuffer object (RGBA8 + depth24/stencil8 renderbuffers) the backend owns. ImGui: OpenGL3 renderer.
#include <memory>

#include "ui/render/RenderBackend.h"

namespace ghostlab::ui {

class EglBackend final : public RenderBackend {
 public:
  /// Throws std::runtime_error naming the backend and the reason when no context can be made.
  EglBackend(int width, int height);
  ~EglBackend() override;

  const char* name() const override { return "egl"; }
  void makeCurrent() override;
  int width() const override;
  int height() const override;
  void resize(int width, int height) override;
  void present() override;
  unsigned framebuffer() const override;
  RgbaImage readPixels() override;
  ImGuiRenderer imguiRenderer() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
