#pragma once
// RenderBackend "osmesa": Mesa's off-screen library (OSMesaCreateContextExt, RGBA, 24-bit depth, 8-bit stencil), a compatibility-profile context drawing into a client memory buffer; framebuffer() is 0. ImGui: OpenGL2 renderer.
#include <memory>

#include "ui/render/RenderBackend.h"

namespace ghostlab::ui {

class OsmesaBackend final : public RenderBackend {
 public:
  /// Throws std::runtime_error naming the backend and the reason when no context can be made.
  OsmesaBackend(int width, int height);
  ~OsmesaBackend() override;

  const char* name() const override { return "osmesa"; }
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
