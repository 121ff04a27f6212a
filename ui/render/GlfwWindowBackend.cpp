#include "ui/render/GlfwWindowBackend.h"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include <array>
#include <stdexcept>
#include <string>

#include "ui/render/FramebufferReadback.h"
#include "ui/render/GlProcAddress.h"

namespace ghostlab::ui {

struct GlfwWindowBackend::Impl {
  GLFWwindow* window = nullptr;
  // GLFW's standard cursors, made the first time each is asked for (nullptr = the arrow).
  std::array<GLFWcursor*, 5> cursors{};
  PointerShape shape = PointerShape::Arrow;
};

GlfwWindowBackend::GlfwWindowBackend(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (!glfwInit()) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw std::runtime_error(std::string("glfw backend: cannot initialise GLFW (") + (why ? why : "no display?") + ")");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  impl_->window = glfwCreateWindow(width, height, "GhostLab", nullptr, nullptr);
  if (!impl_->window) {
    const char* why = nullptr;
    glfwGetError(&why);
    throw std::runtime_error(std::string("glfw backend: cannot create a 3.2 core window (") + (why ? why : "?") + ")");
  }
  makeCurrent();
  glfwSwapInterval(0);
}

GlfwWindowBackend::~GlfwWindowBackend() {
  if (impl_->window) glfwDestroyWindow(impl_->window);
  for (GLFWcursor* c : impl_->cursors)
    if (c) glfwDestroyCursor(c);
  // glfwTerminate is left to process exit: another window may still be open.
}

void GlfwWindowBackend::makeCurrent() {
  setGlProcSource(GlProcSource::System);
  glfwMakeContextCurrent(impl_->window);
}

int GlfwWindowBackend::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return w;
}

int GlfwWindowBackend::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  return h;
}

void GlfwWindowBackend::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("glfw backend: size must be positive");
  glfwSetWindowSize(impl_->window, width, height);
}

void GlfwWindowBackend::present() { glfwSwapBuffers(impl_->window); }
unsigned GlfwWindowBackend::framebuffer() const { return 0; }

RgbaImage GlfwWindowBackend::readPixels() {
  makeCurrent();
  return readBoundFramebuffer(width(), height(), GL_BACK);
}

ImGuiRenderer GlfwWindowBackend::imguiRenderer() const { return ImGuiRenderer::OpenGL3; }
GLFWwindow* GlfwWindowBackend::glfwWindow() const { return impl_->window; }
void GlfwWindowBackend::pollEvents() { glfwPollEvents(); }
bool GlfwWindowBackend::shouldClose() const { return glfwWindowShouldClose(impl_->window); }

void GlfwWindowBackend::setPointerShape(PointerShape shape) {
  if (shape == impl_->shape) return;
  impl_->shape = shape;
  const auto i = std::size_t(shape);
  static constexpr int kGlfwShape[] = {GLFW_ARROW_CURSOR, GLFW_IBEAM_CURSOR, GLFW_HRESIZE_CURSOR, GLFW_VRESIZE_CURSOR,
                                       GLFW_HAND_CURSOR};
  if (shape != PointerShape::Arrow && !impl_->cursors[i]) impl_->cursors[i] = glfwCreateStandardCursor(kGlfwShape[i]);
  glfwSetCursor(impl_->window, impl_->cursors[i]);  // nullptr: the window's default arrow
}

}  // namespace ghostlab::ui
