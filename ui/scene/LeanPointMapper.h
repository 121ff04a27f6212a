#pragma once
// A lean VTK mapper for one slice of the fused cloud (a CloudBlocks block): the points as
// one vertex buffer of xyz floats and one of RGBA bytes, drawn as GL points inside VTK's
// render pass (the actor's point size, the camera's matrices, VTK's shader cache and GL
// state), with none of vtkOpenGLPolyDataMapper's per-draw work: no poly data, no scalar
// mapping, no index buffer for a contiguous run (glDrawArrays over [first, first+count)).
//   - Memory is borrowed (the session's xyz, the scene's RGBA); it is uploaded at the next
//     draw that needs it, so a block that is never drawn is never uploaded.
//   - Points appended in place (the same memory, a larger count: a live intake) upload
//     only the new ones; colours changed in place rewrite the colour buffer in place
//     (glBufferSubData), never reallocate it.
//   - An explicit list of point ids (a drawn subset) goes to an index buffer of its own.
// The actor's matrix is taken to be the identity (the cloud is in world coordinates).
// VTK stays behind the pimpl: vtk() is the vtkMapper to give the actor.
#include <cstddef>
#include <cstdint>
#include <memory>

class vtkMapper;

namespace ghostlab::ui {

class LeanPointMapper {
 public:
  LeanPointMapper();
  ~LeanPointMapper();
  LeanPointMapper(const LeanPointMapper&) = delete;
  LeanPointMapper& operator=(const LeanPointMapper&) = delete;

  /// The VTK mapper (owned here) for vtkActor::SetMapper.
  vtkMapper* vtk() const;

  /// Points [0, n) at xyz (3 floats each) and rgba (4 bytes each), kept by the caller.
  /// Another pointer, or fewer points, uploads again in full at the next draw; the same
  /// pointer with more points uploads the new points only.
  void setXyz(const float* xyz, std::size_t n);
  void setRgba(const std::uint8_t* rgba, std::size_t n);
  /// The bound memory changed in place: uploaded again (in place) at the next draw.
  void xyzChanged();
  void rgbaChanged();

  /// What the next draws draw: points [first, first + count) of the slice, or the listed
  /// ids (each < the point count; kept by the caller until the next call or forgetIds()).
  void drawRange(std::size_t first, std::size_t count);
  void drawIds(const std::int32_t* ids, std::size_t count);
  /// The listed ids' contents changed (same memory): uploaded again at the next draw.
  void forgetIds();
  std::size_t drawCount() const;

  /// The bounds of every bound point (xmin, xmax, ymin, ymax, zmin, zmax; computed when
  /// they changed, uninitialised with no point): VTK's culler reads them too (a prop with
  /// uninitialised bounds is culled).
  const double* bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
