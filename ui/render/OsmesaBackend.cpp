#include "ui/render/OsmesaBackend.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "ui/render/FramebufferReadback.h"
#include "ui/render/GlProcAddress.h"

namespace ghostlab::ui {

struct OsmesaBackend::Impl {
  OSMesaContext ctx = nullptr;
  int w = 0, h = 0;
  std::vector<unsigned char> buffer;  // RGBA, w * h * 4, GL row order (bottom first)

  void bind() {
    setGlProcSource(GlProcSource::Osmesa);
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("osmesa backend: OSMesaMakeCurrent failed for " + std::to_string(w) +
                               "x" + std::to_string(h));
  }
};

OsmesaBackend::OsmesaBackend(int width, int height) : impl_(std::make_unique<Impl>()) {
  // RGBA colour, 24-bit depth, 8-bit stencil, no accumulation; a compatibility profile
  // (VTK's OpenGL2 backend and ImGui's OpenGL2 renderer both run on it).
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("osmesa backend: OSMesaCreateContextExt failed (is libOSMesa installed?)");
  impl_->w = width;
  impl_->h = height;
  impl_->buffer.assign(std::size_t(width) * height * 4, 0);
  impl_->bind();
}

OsmesaBackend::~OsmesaBackend() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OsmesaBackend::makeCurrent() { impl_->bind(); }
int OsmesaBackend::width() const { return impl_->w; }
int OsmesaBackend::height() const { return impl_->h; }

void OsmesaBackend::resize(int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("osmesa backend: size must be positive");
  if (width == impl_->w && height == impl_->h) return;
  impl_->w = width;
  impl_->h = height;
  impl_->buffer.assign(std::size_t(width) * height * 4, 0);
  impl_->bind();
}

void OsmesaBackend::present() {
  impl_->bind();
  glFinish();
}

unsigned OsmesaBackend::framebuffer() const { return 0; }

RgbaImage OsmesaBackend::readPixels() {
  impl_->bind();
  return readBoundFramebuffer(impl_->w, impl_->h, GL_FRONT);
}

ImGuiRenderer OsmesaBackend::imguiRenderer() const { return ImGuiRenderer::OpenGL2; }

}  // namespace ghostlab::ui
