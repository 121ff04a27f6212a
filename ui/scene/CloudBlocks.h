#pragma once
// The fused cloud as VTK draws it: one actor per block of kBlockPoints consecutive fused
// points, so that what is uploaded at a time is bounded by a block, plus one small actor
// that holds its own copy of a scattered subset (the LOD subsample, the progressive
// preview).
//
// Why blocks: a 2.3 M-point cloud's 37 MB uploaded in one frame took 230-380 ms (the first
// frame of a newly shown session, and every live intake, which grows the arrays). With
// blocks a block is uploaded when it is next drawn and only if its memory, its count or
// its colours changed: a live intake touches the last block or two (and uploads only its
// new points); a newly shown session is uploaded block by block as the progressive draw
// reaches it. The copy actor draws the subsample without any block being uploaded
// (motion, the preview).
//
// The blocks draw through LeanPointMapper (an xyz and an RGBA vertex buffer, drawn inside
// VTK's render pass; a contiguous run is one glDrawArrays, a recolour rewrites the colour
// buffer in place): no poly data, no scalar mapping, no index buffer per step; about 7 B a
// point less resident than vtkOpenGLPolyDataMapper's blocks (ui/memory per-point row,
// 54.4 -> 47.1 B measured on lap-stereo vs lap-stereo-large). The copy actor is a vtkOpenGLPolyDataMapper; both
// compute a point's clip position the same way (the camera's world-to-clip matrix times
// the point), so a point has the same depth whichever actor draws it.
//
// Memory is borrowed: xyz (3 floats a point, the session's) and rgba (4 bytes a point, the
// scene's) are shared, not copied; only the subset actor copies its points.
// Coordinates are uploaded as they are (VTK's shift-and-scale is off: room-sized clouds
// need none).
// VTK stays behind the pimpl: only ui/scene/Scene.cpp includes this.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

class vtkProp;
class vtkRenderer;

namespace ghostlab::ui {

class CloudBlocks {
 public:
  static constexpr std::size_t kBlockPoints = std::size_t(1) << 17;

  /// Adds its actors to `renderer` (which must outlive it).
  explicit CloudBlocks(vtkRenderer* renderer);
  ~CloudBlocks();
  CloudBlocks(const CloudBlocks&) = delete;
  CloudBlocks& operator=(const CloudBlocks&) = delete;

  /// Points [0, n) at xyz and rgba. A block whose memory or count changed uploads again
  /// when it is next drawn; the others keep what VTK uploaded. The drawn set is kept when
  /// it is "every point" (it grows with n); an explicit drawn set must still be valid.
  void bind(const float* xyz, const std::uint8_t* rgba, std::size_t n);
  /// The colours changed (same memory): every block's, or only those of points
  /// [first, last). The subset copy takes them at its next draw.
  void coloursChanged();
  void coloursChanged(std::size_t first, std::size_t last);
  /// The xyz of every point changed (same memory: frames re-registered).
  void pointsChanged();

  /// Draw every point (the default), or only these fused ids (each < n; not checked
  /// here). They are kept grouped by block, each block's in the given order, so an
  /// ascending list keeps its order: the "drawn order" below.
  void drawAll();
  void setDrawn(const std::vector<std::uint32_t>& ids);
  bool drawingAll() const;
  std::size_t drawnCount() const;
  /// Bounds of the drawn points (empty box when none).
  Eigen::AlignedBox3d drawnBounds() const;

  /// Shows drawn points [begin, end) of the drawn order through the blocks (a block is
  /// drawn only if the range meets it) and hides the subset copy.
  void showDrawn(std::size_t begin, std::size_t end);
  /// Shows the drawn set through the subset copy (for a small scattered set; no block is
  /// drawn, so none uploads) and hides the blocks.
  void showDrawnCopy();
  /// Shows these fused ids (each < n) through the subset copy and hides the blocks.
  void showCopy(const std::vector<std::int32_t>& ids);
  /// Shows one point of its own, at `xyz` in `rgba`, through the subset copy (the
  /// blocks hidden): drawing it compiles the cloud's shader program while there is no
  /// cloud yet (llvmpipe: about 20 ms, else paid by the frame that shows a session).
  void showPoint(const float xyz[3], const std::uint8_t rgba[4]);
  /// Points the actors shown would draw.
  std::size_t shownCount() const;
  /// How often the subset copy has been written from the bound points (VTK uploads it
  /// again at its next draw: on llvmpipe about as dear a point as drawing it).
  std::uint64_t copyFills() const;

  /// Hides every cloud actor until resume() puts back what was shown.
  void suspend();
  void resume();
  bool owns(vtkProp* prop) const;
  void setPointSize(float pixels);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
