#pragma once
// The VTK content for one Session, drawn through any RenderBackend: the fused cloud as
// points in blocks (CloudBlocks: the session's xyz memory is shared with VTK, not copied,
// and VTK uploads a block at a time), one RGB per point, the set of drawn points as an
// index list (timeline cut, hidden robots/classes, LOD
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

/// A rectangle of the drawing surface in pixels, origin at the surface's top-left corner,
/// y down (the mouse's convention): the region of the window the 3-D view occupies.
struct ViewRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

/// A translucent axis-aligned box in the scene (a spotlight, a colour block, a selection).
struct SceneBox {
  Eigen::AlignedBox3f box;
  Rgb8 colour{255, 220, 0};
  float opacity = 0.2f;  // of the faces; edges are drawn opaque
};

/// The parts of a newly shown session's scene that cost a point, made on a job thread
/// before the UI thread shows it (prepareScene): on this VM a first touch of fresh memory
/// costs about 4.5 ms a MB, and 36.8 M points' colours are 147 MB. No VTK in it.
struct PreparedScene {
  ColourMode mode = ColourMode::Robot;
  Colouring colouring;  // every point in `mode`
  std::size_t points = 0;  // the session's point count when it was made
  Eigen::AlignedBox3f bounds;  // of every point (as the scene's blocks compute theirs)
};
/// Colours `session` by `mode` (throws like Scene::recolour) and bounds its points. Safe
/// on any thread while nothing changes the session.
PreparedScene prepareScene(const Session& session, ColourMode mode, const ColourOptions& options = {});

class Scene {
 public:
  /// `session` must outlive the Scene. Draws every point, coloured by robot, from the iso
  /// view, robots hidden, legend shown.
  explicit Scene(const Session& session);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const Session& session() const;
  /// Shows another session (which must outlive the Scene or the next setSession): its
  /// points, all drawn and coloured by robot, from the iso view; robots, trajectories,
  /// floor and boxes cleared; the viewport, point size, legend and background kept. The
  /// VTK window stays, and with it the shaders it compiled: a new Scene compiles them
  /// again on its first render (about 100 ms on llvmpipe).
  /// The points are coloured by `firstMode` at once (so that a window showing a session
  /// in another mode than Robot colours it once, not twice: 36.8 M points cost 50-80 ms a
  /// pass); throws like recolour, the scene then coloured by robot.
  void setSession(const Session& session, ColourMode firstMode = ColourMode::Robot, const ColourOptions& options = {});
  /// The same with what prepareScene made for it: its colours are taken as they are (no
  /// pass over the points) and its bounds stand for every point's until the points change.
  /// Made for another point count, it is ignored (coloured by robot).
  void setSession(const Session& session, PreparedScene prepared);

  // --- points -------------------------------------------------------------------------
  /// Call after the session gained points (live source, background load): re-binds the
  /// shared xyz memory, grows the colour array (new points grey) and, when all points were
  /// drawn, keeps drawing all.
  void refreshPoints();
  /// Call after the session's points moved in place (frames re-registered by a new
  /// localization): every block uploads its xyz again when next drawn.
  void pointsMoved();
  /// Four bytes per fused point, RGBA (4 * pointCount bytes); the legend is replaced too.
  /// Throws std::invalid_argument on a wrong length.
  void setColouring(Colouring colouring);
  /// Recolours in place by `mode` (no allocation: the scene's colour buffer is reused and
  /// VTK keeps sharing it). Throws like colourBy.
  void recolour(ColourMode mode, const ColourOptions& options = {});
  /// The legend of the current colours.
  const Legend& legend() const;
  /// Edits the current colours in place (RGBA, 4 bytes a point, fused order), for overlays
  /// such as the selection highlight; the legend is kept. The next recolour undoes the edit.
  void editColours(const std::function<void(std::vector<std::uint8_t>& rgba)>& edit);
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
  /// Draws the 3-D view into `rect` of the backend's surface (the window's centre, left
  /// free by the panels); the rest of the surface is cleared to the background. An empty
  /// rect (the default) is the whole surface. The camera's aspect is the rect's.
  void setViewport(ViewRect rect);
  ViewRect viewport() const;
  /// The rect as drawn on a width x height surface: clipped to it, the whole surface when
  /// empty.
  ViewRect viewportIn(int width, int height) const;
  /// Applies a preset (top/front/side/iso/robot) for the backend's aspect at next render.
  void setView(const ViewSpec& view);
  void resetCamera();  // the session's first look (firstLookView: iso, or front for a lone camera's cloud)
  void focusOn(const Eigen::AlignedBox3f& box);
  CameraPose camera() const;
  /// The shown session's sceneBounds, kept with it (ui/scene/SceneBounds): its points are
  /// read once, then only those a live intake adds (pointsMoved reads them all again).
  Eigen::AlignedBox3d sceneBounds() const;
  /// The points read for sceneBounds so far (a test's count).
  std::size_t boundsPointsRead() const;
  void setCamera(const CameraPose& pose);
  /// Interaction for the GUI: orbit about the focal point (degrees), pan by a fraction of
  /// the view height, dolly towards the focal point (factor > 1 moves closer).
  void orbit(double azimuthDeg, double elevationDeg);
  void pan(double dxFraction, double dyFraction);
  void dolly(double factor);
  /// World -> clip matrix of the current camera for a width x height surface, in the
  /// surface's clip space: the viewport rect is folded in, so NDC (-1, 1) is the surface's
  /// top-left corner whatever the rect (window pixels, as the box handles are picked).
  Eigen::Matrix4d worldToClip(int width, int height) const;
  /// The camera as two matrices (OpenGL conventions), as core/select's Camera takes them,
  /// for the view rect's own pixels (origin at its top-left corner, viewportIn's size):
  /// world -> eye, and eye -> clip of the rect on a width x height surface.
  Eigen::Matrix4d worldToEye(int width, int height) const;
  Eigen::Matrix4d eyeToClip(int width, int height) const;

  // --- progressive drawing (the window at rest on a large cloud) -----------------------
  /// Draws the cloud over several render() calls, so that no frame blocks for long. The
  /// first render after any change (camera, viewport, surface size, drawn points, colours,
  /// point size, context, boxes) draws `preview` (fused indices, e.g. the LOD subsample)
  /// on a cleared view; each further render draws the next `pointsPerStep` drawn points,
  /// in their order, depth-tested over the image so far, which is kept in an offscreen
  /// colour + depth buffer; the context (robots, trajectories, floor, boxes, legend) is
  /// drawn over a copy of it every frame. Once every drawn point is in, the image is the
  /// one-pass render's (same points, same order, same clipping range) and further renders
  /// only composite it. pointsPerStep 0 (the default) draws everything in one pass.
  /// Called again with the same preview and only another (non-zero) pointsPerStep, the
  /// progression under way goes on with steps of the new size (the image is the same).
  /// Throws std::invalid_argument on a preview index out of range.
  void setProgressive(std::size_t pointsPerStep, std::vector<std::uint32_t> preview);
  bool progressive() const;
  /// A session is on its way (loading): the next render that draws no cloud makes the
  /// progressive draw's accumulation buffer at the surface's size and touches it, so the
  /// first progressive frame need not (8 MB at 1280x800, kept from then on).
  void prepareProgressive();
  /// True when the last render() finished the cloud (always true in one-pass mode).
  bool converged() const;
  /// Renders of the current progression (the preview included) and how many are done.
  std::size_t progressSteps() const;
  std::size_t progressDone() const;
  /// Points the last render() sent to GL (the preview or a step; 0 for a composite).
  std::size_t pointsDrawnLastRender() const;
  /// The last render() drew the preview.
  bool lastRenderWasPreview() const;
  /// The last render() drew a scattered subset (the LOD subsample, the preview, a small
  /// drawn set) from a copy it had to write again first: a new subset, new colours, new
  /// points. Such a frame also uploads the copy, and costs about twice as much a point.
  bool lastRenderRefilled() const;

  // --- drawing ------------------------------------------------------------------------
  /// Draws the scene into backend.framebuffer() at the backend's size. Makes the
  /// backend's context current and resets VTK's GL state cache first (so an ImGui pass
  /// drawn in between does no harm). Does not present.
  void render(RenderBackend& backend);
  /// Sets VTK up in the backend's context without drawing the scene: its framebuffers
  /// (two, of colour and depth, at the backend's size: page faults on fresh memory, up to
  /// 60 ms measured at 1280x800 on this VM) are made now, and the backend's framebuffer
  /// is cleared to the colour beside the view. An interactive viewer's first frame does
  /// this alone, so that first frame and the first render() are each cheaper than the two
  /// in one. The same backend rules as render().
  void prepare(RenderBackend& backend);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
