#pragma once
// The VTK content for one Session, drawn through any RenderBackend: the fused cloud as
// points (the session's xyz memory is shared with VTK, not copied), one RGB per point,
// the set of drawn points as an index list (timeline cut, hidden robots/classes, LOD
// subsample: replace only the index list), robot bodies and sensor frusta at a time,
// trajectories, the floor plane, translucent boxes (spotlights, colour blocks), a legend
// and a camera. The window and the headless renderer share every line of this.
// VTK stays behind the pimpl: no VTK header is included here.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/model/Robot.h"
#include "core/model/Session.h"
#include "ui/colour/ColourModes.h"
#include "ui/scene/CameraPose.h"

namespace ghostlab::ui {

class RenderBackend;

/// A translucent axis-aligned box in the scene (a spotlight, a colour block, a selection).
struct SceneBox {
  Eigen::AlignedBox3f box;
  Rgb8 colour{255, 220, 0};
  float opacity = 0.2f;  // of the faces; edges are drawn opaque
};

class Scene {
 public:
  /// `session` must outlive the Scene. Draws every point, coloured by robot, from the iso
  /// view, robots hidden, legend shown.
  explicit Scene(const Session& session);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const Session& session() const;

  // --- points -------------------------------------------------------------------------
  /// Call after the session gained points (live source, background load): re-binds the
  /// shared xyz memory, grows the colour array (new points grey) and, when all points were
  /// drawn, keeps drawing all.
  void refreshPoints();
  /// One RGB triple per fused point (3 * pointCount bytes); the legend is replaced too.
  /// Throws std::invalid_argument on a wrong length.
  void setColouring(Colouring colouring);
  /// Recolours in place by `mode` (no allocation: the scene's colour buffer is reused and
  /// VTK keeps sharing it). Throws like colourBy.
  void recolour(ColourMode mode, const ColourOptions& options = {});
  /// The legend of the current colours.
  const Legend& legend() const;
  /// Edits the current colours in place (3 bytes a point, fused order), for overlays such
  /// as the selection highlight; the legend is kept. The next recolour undoes the edit.
  void editColours(const std::function<void(std::vector<std::uint8_t>& rgb)>& edit);
  /// Draw only these fused point indices (each < pointCount). Cheap: only the index list
  /// changes. Throws std::invalid_argument on an index out of range.
  void setDrawnPoints(std::vector<std::uint32_t> indices);
  /// Draw every point (the default).
  void drawAllPoints();
  std::size_t drawnPointCount() const;
  void setPointSize(float pixels);

  // --- context ------------------------------------------------------------------------
  /// Shows each robot's body box and sensor frustum at session time t (estimated poses),
  /// or hides them with std::nullopt.
  void showRobotsAt(std::optional<double> time);
  /// Shows each robot's estimated trajectory as a line in its colour.
  void showTrajectories(bool show);
  /// The fitted floor plane a x + b y + c z = d (coefficients (a, b, c, d)), drawn as a
  /// translucent quad over the scene bounds; std::nullopt hides it.
  void setFloorPlane(std::optional<Eigen::Vector4d> plane);
  /// Replaces the translucent boxes.
  void setBoxes(const std::vector<SceneBox>& boxes);
  void showLegend(bool show);
  void setBackground(Rgb8 colour);

  // --- camera -------------------------------------------------------------------------
  /// Applies a preset (top/front/side/iso/robot) for the backend's aspect at next render.
  void setView(const ViewSpec& view);
  void resetCamera();  // the iso preset
  void focusOn(const Eigen::AlignedBox3f& box);
  CameraPose camera() const;
  void setCamera(const CameraPose& pose);
  /// Interaction for the GUI: orbit about the focal point (degrees), pan by a fraction of
  /// the view height, dolly towards the focal point (factor > 1 moves closer).
  void orbit(double azimuthDeg, double elevationDeg);
  void pan(double dxFraction, double dyFraction);
  void dolly(double factor);
  /// World -> clip matrix of the current camera for a width x height view (for selection
  /// geometry in core: project points and test polygons without GL).
  Eigen::Matrix4d worldToClip(int width, int height) const;
  /// The same camera as two matrices (OpenGL conventions), as core/select's Camera takes
  /// them: world -> eye, and eye -> clip for a width x height view.
  Eigen::Matrix4d worldToEye(int width, int height) const;
  Eigen::Matrix4d eyeToClip(int width, int height) const;

  // --- drawing ------------------------------------------------------------------------
  /// Draws the scene into backend.framebuffer() at the backend's size. Makes the
  /// backend's context current and resets VTK's GL state cache first (so an ImGui pass
  /// drawn in between does no harm). Does not present.
  void render(RenderBackend& backend);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
