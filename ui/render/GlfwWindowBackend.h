#pragma once
// RenderBackend "glfw": a GLFW window (GLX; needs DISPLAY), core 3.2+ context, double-buffered, with events; framebuffer() is 0. ImGui: OpenGL3 renderer with ImGui_ImplGlfw on glfwWindow().
#include <memory>

#include "ui/render/RenderBackend.h"

namespace ghostlab::ui {

class GlfwWindowBackend final : public RenderBackend {
 public:
  /// Throws std::runtime_error naming the backend and the reason when no context can be made.
  GlfwWindowBackend(int width, int height);
  ~GlfwWindowBackend() override;

  const char* name() const override { return "glfw"; }
  void makeCurrent() override;
  int width() const override;
  int height() const override;
  void resize(int width, int height) override;
  void present() override;
  unsigned framebuffer() const override;
  RgbaImage readPixels() override;
  ImGuiRenderer imguiRenderer() const override;
  bool hasWindow() const override { return true; }
  GLFWwindow* glfwWindow() const override;
  void pollEvents() override;
  bool shouldClose() const override;
  void setPointerShape(PointerShape shape) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
