#pragma once
// The floor of drawing a cloud on a context: N points from one vertex buffer of xyz floats
// (and, for the coloured variant, a second buffer of RGBA bytes), 1-pixel points, the
// simplest shader (position times one matrix; one colour, or the point's), depth-tested,
// one glDrawArrays. No VTK in the draw: it is what `ghostlab bench --ui` holds VTK's mapper
// against (the ui/draw/floor-vs-vtk rows), on the same context.
// GL is reached through VTK's loader (its GLEW), so make it on a context a Scene has
// rendered in, and keep that context current for every call and the destructor.
// No GL header is included here (pimpl).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace ghostlab::ui {

class BarePointDraw {
 public:
  /// Uploads points [0, n) of xyz (3 floats a point) and, when rgba is not null, their
  /// colours (4 bytes a point) into buffers of their own on the current context.
  BarePointDraw(const float* xyz, const std::uint8_t* rgba, std::size_t n);
  ~BarePointDraw();
  BarePointDraw(const BarePointDraw&) = delete;
  BarePointDraw& operator=(const BarePointDraw&) = delete;

  /// Clears colour and depth of `framebuffer` (0: the context's default) over width x
  /// height and draws every point through `worldToClip` (column vectors, OpenGL clip
  /// space): in the uploaded colours when `coloured` (and colours were given), else in one
  /// grey. Does not wait for the GPU (glFinish is the caller's).
  void draw(const Eigen::Matrix4f& worldToClip, unsigned framebuffer, int width, int height, bool coloured);

  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
