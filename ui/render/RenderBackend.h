#pragma once
// The owner of one OpenGL context and the framebuffer a frame is drawn into, chosen at run
// time by name (polyscope / Open3D style):
//   "osmesa"  OsmesaBackend      Mesa's off-screen library, compatibility context (default
//                                offscreen backend of the design; Mesa 25.1 dropped it)
//   "egl"     EglBackend         EGL on Mesa's surfaceless platform, core 3.2+ context,
//                                drawing into a framebuffer object the backend owns
//   "glfw"    GlfwWindowBackend  a real window (GLX), core 3.2+ context, with events
// No GL, EGL, OSMesa, GLFW or VTK header is included here (each backend is a pimpl).
//
// One frame, the same on every backend (ui::Scene does steps 1-2 in Scene::render):
//   backend.makeCurrent();                 // binds the context and framebuffer()
//   scene.render(backend);                 // VTK draws the 3-D view
//   // optional ImGui pass (GUI engineer), in the same context, after the scene:
//   //   imguiRenderer() == ImGuiRenderer::OpenGL2 -> ImGui_ImplOpenGL2_Init() /
//   //       ImGui_ImplOpenGL2_NewFrame() / ImGui_ImplOpenGL2_RenderDrawData(...)
//   //       (OSMesa: ImGui's OpenGL3 loader opens libGL itself and misses the OSMesa
//   //       context; the GL2 backend calls GL directly and works)
//   //   imguiRenderer() == ImGuiRenderer::OpenGL3 -> ImGui_ImplOpenGL3_Init(glslVersion())
//   //   Platform side: with hasWindow(), ImGui_ImplGlfw_InitForOpenGL(glfwWindow(), true);
//   //   headless (no window), set ImGuiIO::DisplaySize = {width(), height()} and
//   //   DeltaTime yourself and feed input with io.AddMousePosEvent/AddKeyEvent (1.86) -
//   //   that is also how a recorded event file is replayed.
//   //   Before the next scene.render(), VTK's GL state cache is reset (Scene does it).
//   backend.present();                     // swap (window) or glFinish (offscreen)
//   RgbaImage img = backend.readPixels();  // the composed frame, alpha forced to 255
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ui/render/RgbaImage.h"

struct GLFWwindow;  // GLFW's opaque window handle

namespace ghostlab::ui {

/// Which Dear ImGui OpenGL renderer backend works in this context.
enum class ImGuiRenderer { OpenGL2, OpenGL3 };

/// The mouse pointer's look over the window: what the UI under it does.
enum class PointerShape { Arrow, Text, ResizeHorizontal, ResizeVertical, Hand };

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  RenderBackend(const RenderBackend&) = delete;
  RenderBackend& operator=(const RenderBackend&) = delete;

  /// "osmesa", "egl" or "glfw".
  virtual const char* name() const = 0;
  /// Makes the context current on the calling thread and binds framebuffer() for drawing
  /// and reading.
  virtual void makeCurrent() = 0;
  /// Size of the framebuffer in pixels (for a window: the framebuffer, not screen points).
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Resizes the drawing surface (offscreen: reallocates it; window: resizes the window).
  virtual void resize(int width, int height) = 0;
  /// Ends a frame: swaps buffers (window) or waits for the frame to finish (offscreen).
  virtual void present() = 0;
  /// The GL framebuffer object frames are drawn into (0 = the context's default one).
  virtual unsigned framebuffer() const = 0;
  /// The finished frame in RGBA8, top row first, alpha forced to 255. Makes the context
  /// current. For a window, read before present() (the back buffer).
  virtual RgbaImage readPixels() = 0;

  /// The ImGui OpenGL renderer to use with this context, and the GLSL version string to
  /// pass to ImGui_ImplOpenGL3_Init when it is OpenGL3.
  virtual ImGuiRenderer imguiRenderer() const = 0;
  virtual const char* glslVersion() const { return "#version 150"; }

  /// True for a real window that delivers input events.
  virtual bool hasWindow() const { return false; }
  /// The GLFW window (for ImGui_ImplGlfw and GLFW callbacks); nullptr when offscreen.
  virtual GLFWwindow* glfwWindow() const { return nullptr; }
  /// Window only: processes pending events / asks whether the user closed the window.
  virtual void pollEvents() {}
  virtual bool shouldClose() const { return false; }
  /// Window only: the pointer's shape from now on (offscreen backends have no pointer).
  virtual void setPointerShape(PointerShape) {}

 protected:
  RenderBackend() = default;
};

/// The backend names makeBackend accepts, in order of preference for offscreen use.
const std::vector<std::string>& backendNames();
/// Creates the backend called `name` with a width x height surface. Throws
/// std::invalid_argument for an unknown name or a non-positive size, std::runtime_error
/// when the context cannot be created (the message names the backend and the reason).
std::unique_ptr<RenderBackend> makeBackend(std::string_view name, int width, int height);

}  // namespace ghostlab::ui
