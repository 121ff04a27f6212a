#include "ui/render/GlProcAddress.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <atomic>

namespace ghostlab::ui {
namespace {
std::atomic<GlProcSource> gSource{GlProcSource::System};

using GlProc = void (*)();
using GetProc = GlProc (*)(const unsigned char*);

GlProc systemProc(const unsigned char* name) {
  // The next definition after ours in symbol lookup order: libGL's.
  static const GetProc real = reinterpret_cast<GetProc>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  return real ? real(name) : nullptr;
}

GlProc resolve(const unsigned char* name) {
  if (gSource.load(std::memory_order_relaxed) == GlProcSource::Osmesa)
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
  return systemProc(name);
}
}  // namespace

void setGlProcSource(GlProcSource source) { gSource.store(source); }
GlProcSource glProcSource() { return gSource.load(); }

}  // namespace ghostlab::ui

// Interposes libGL's definitions (the executable exports these; see ui/CMakeLists.txt).
extern "C" __attribute__((visibility("default"))) void (*glXGetProcAddressARB(const unsigned char* name))() {
  return ghostlab::ui::resolve(name);
}
extern "C" __attribute__((visibility("default"))) void (*glXGetProcAddress(const unsigned char* name))() {
  return ghostlab::ui::resolve(name);
}
