#include "ui/render/EglBackend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

#include "ui/render/FramebufferReadback.h"
#include "ui/render/GlProcAddress.h"

namespace ghostlab::ui {
namespace {

std::runtime_error eglError(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
  return std::runtime_error("egl backend: " + what + " (EGL error " + code + ")");
}

/// The surfaceless Mesa display, opened once per process and kept (terminating an EGL
/// display destroys every context on it).
EGLDisplay surfacelessDisplay() {
  static EGLDisplay display = [] {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw eglError("eglGetPlatformDisplayEXT is not available");
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) throw eglError("no surfaceless Mesa display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) throw eglError("eglInitialize failed on the surfaceless display");
    return d;
  }();
  return display;
}

template <class F>
F glProc(const char* name) {
  auto p = reinterpret_cast<F>(eglGetProcAddress(name));
  if (!p) throw std::runtime_error(std::string("egl backend: GL function ") + name + " is missing");
  return p;
}

}  // namespace

struct EglBackend::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext ctx = EGL_NO_CONTEXT;
  int w = 0, h = 0;
  GLuint fbo = 0, colour = 0, depth = 0;

  PFNGLGENFRAMEBUFFERSPROC genFramebuffers = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC genRenderbuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus = nullptr;

  void bind() {
    setGlProcSource(GlProcSource::System);
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) throw eglError("eglMakeCurrent failed");
    if (fbo) bindFramebuffer(GL_FRAMEBUFFER, fbo);
  }

  void allocate() {
    if (fbo) {
      bindFramebuffer(GL_FRAMEBUFFER, 0);
      deleteFramebuffers(1, &fbo);
      deleteRenderbuffers(1, &colour);
      deleteRenderbuffers(1, &depth);
      fbo = colour = depth = 0;
    }
    genRenderbuffers(1, &colour);
    bindRenderbuffer(GL_RENDERBUFFER, colour);
    renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    genRenderbuffers(1, &depth);
    bindRenderbuffer(GL_RENDERBUFFER, depth);
    renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    genFramebuffers(1, &fbo);
    bindFramebuffer(GL_FRAMEBUFFER, fbo);
    framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (checkFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("egl backend: framebuffer object incomplete at " + std::to_string(w) + "x" +
                               std::to_string(h));
    glViewport(0, 0, w, h);
  }
};

EglBackend::EglBackend(int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.display = surfacelessDisplay();
  if (!eglBindAPI(EGL_OPENGL_API)) throw eglError("desktop OpenGL is not available");
  // The surfaceless platform has no window configs (eglChooseConfig's default); frames go
  // to the backend's own framebuffer object, so the config only has to render desktop GL.
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint found = 0;
  if (!eglChooseConfig(m.display, configAttribs, &config, 1, &found) || found == 0)
    throw eglError("no RGB8 desktop-OpenGL config on the surfaceless display");
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
  m.ctx = eglCreateContext(m.display, config, EGL_NO_CONTEXT, contextAttribs);
  if (m.ctx == EGL_NO_CONTEXT) throw eglError("cannot create an OpenGL 3.2 core context");
  m.bind();
  m.genFramebuffers = glProc<PFNGLGENFRAMEBUFFERSPROC>("glGenFramebuffers");
  m.deleteFramebuffers = glProc<PFNGLDELETEFRAMEBUFFERSPROC>("glDeleteFramebuffers");
  m.bindFramebuffer = glProc<PFNGLBINDFRAMEBUFFERPROC>("glBindFramebuffer");
  m.genRenderbuffers = glProc<PFNGLGENRENDERBUFFERSPROC>("glGenRenderbuffers");
  m.deleteRenderbuffers = glProc<PFNGLDELETERENDERBUFFERSPROC>("glDeleteRenderbuffers");
  m.bindRenderbuffer = glProc<PFNGLBINDRENDERBUFFERPROC>("glBindRenderbuffer");
  m.renderbufferStorage = glProc<PFNGLRENDERBUFFERSTORAGEPROC>("glRenderbufferStorage");
  m.framebufferRenderbuffer = glProc<PFNGLFRAMEBUFFERRENDERBUFFERPROC>("glFramebufferRenderbuffer");
  m.checkFramebufferStatus = glProc<PFNGLCHECKFRAMEBUFFERSTATUSPROC>("glCheckFramebufferStatus");
  m.w = width;
  m.h = height;
  m.allocate();
}

EglBackend::~EglBackend() {
  Impl& m = *impl_;
  if (m.ctx != EGL_NO_CONTEXT) {
    if (eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, m.ctx) && m.fbo) {
      m.bindFramebuffer(GL_FRAMEBUFFER, 0);
      m.deleteFramebuffers(1, &m.fbo);
      m.deleteRenderbuffers(1, &m.colour);
      m.deleteRenderbuffers(1, &m.depth);
    }
    eglMakeCurrent(m.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m.display, m.ctx);
  }
}

void EglBackend::makeCurrent() { impl_->bind(); }
int EglBackend::width() const { return impl_->w; }
int EglBackend::height() const { return impl_->h; }

void EglBackend::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("egl backend: size must be positive");
  if (width == impl_->w && height == impl_->h) return;
  impl_->bind();
  impl_->w = width;
  impl_->h = height;
  impl_->allocate();
}

void EglBackend::present() {
  impl_->bind();
  glFinish();
}

unsigned EglBackend::framebuffer() const { return impl_->fbo; }

RgbaImage EglBackend::readPixels() {
  impl_->bind();
  return readBoundFramebuffer(impl_->w, impl_->h, GL_COLOR_ATTACHMENT0);
}

ImGuiRenderer EglBackend::imguiRenderer() const { return ImGuiRenderer::OpenGL3; }

}  // namespace ghostlab::ui
