#pragma once
// Who answers glXGetProcAddress / glXGetProcAddressARB in this process.
// Debian's VTK loads OpenGL through a GLX-only GLEW, which asks glXGetProcAddressARB for
// every entry point. Under OSMesa those must come from OSMesaGetProcAddress (libGL's
// pointers dispatch to a GLX context that does not exist), so GhostLab defines both
// functions itself (GlProcAddress.cpp, exported from the executable) and routes them to
// the loader of the backend that made its context current last.
namespace ghostlab::ui {

enum class GlProcSource {
  System,  // libGL's glXGetProcAddressARB (GLX and EGL contexts through libglvnd)
  Osmesa,  // OSMesaGetProcAddress
};

void setGlProcSource(GlProcSource source);
GlProcSource glProcSource();

}  // namespace ghostlab::ui
