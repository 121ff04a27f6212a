#include "ui/scene/Scene.h"

#include "core/model/HugePages.h"

#include <vtk_glew.h>  // GL enums for the framebuffer copies (VTK's own GL loader)

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLegendBoxActor.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include <algorithm>
#include <exception>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <stdexcept>

#include "ui/render/RenderBackend.h"
#include "ui/scene/CloudBlocks.h"
#include "ui/scene/SceneBounds.h"

namespace ghostlab::ui {
namespace {

void setColour(vtkProperty* p, Rgb8 c) { p->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0); }

vtkSmartPointer<vtkMatrix4x4> toVtk(const Eigen::Isometry3d& t) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, t.matrix()(r, c));
  return m;
}

/// An actor drawing a box of the given size, centred at `centre` in its own frame.
vtkSmartPointer<vtkActor> boxActor(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(size.x());
  cube->SetYLength(size.y());
  cube->SetZLength(size.z());
  cube->SetCenter(centre.x(), centre.y(), centre.z());
  cube->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cube->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

/// A robot's body part: a lit box in the robot's colour.
vtkSmartPointer<vtkActor> bodyActor(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, Rgb8 colour) {
  auto a = boxActor(size, centre);
  setColour(a->GetProperty(), colour);
  return a;
}

/// Context lines (a sensor's frustum, a trajectory): unlit, 2 pixels wide.
vtkSmartPointer<vtkActor> linesActor(vtkPolyData* lines, Rgb8 colour) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  setColour(a->GetProperty(), colour);
  a->GetProperty()->LightingOff();
  a->GetProperty()->SetLineWidth(2);
  return a;
}

/// Lines in the sensor frame sketching what the sensor sees: a fan for the planar lasers,
/// a pyramid for the stereo camera, a half-dome outline for the rotating-mirror scanner.
vtkSmartPointer<vtkPolyData> frustumLines(SensorKind kind) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const vtkIdType ia = pts->InsertNextPoint(a.data()), ib = pts->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {ia, ib};
    lines->InsertNextCell(2, ids);
  };
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if (kind == SensorKind::Stereo || kind == SensorKind::DepthCamera) {
    const double depth = 0.6, hx = std::tan(33.0 * M_PI / 180), hz = std::tan(25.0 * M_PI / 180);
    const Eigen::Vector3d c[4] = {{depth, depth * hx, depth * hz},
                                  {depth, -depth * hx, depth * hz},
                                  {depth, -depth * hx, -depth * hz},
                                  {depth, depth * hx, -depth * hz}};
    for (int i = 0; i < 4; ++i) {
      line(o, c[i]);
      line(c[i], c[(i + 1) % 4]);
    }
  } else {
    const double radius = 0.5;
    const int steps = 12;
    Eigen::Vector3d prev;
    for (int i = 0; i <= steps; ++i) {
      const double a = -M_PI / 2 + M_PI * i / steps;
      const Eigen::Vector3d p(radius * std::cos(a), radius * std::sin(a), 0);
      if (i == 0 || i == steps) line(o, p);
      if (i > 0) line(prev, p);
      prev = p;
    }
    if (kind == SensorKind::MirrorLaser) line(o, {0, 0, radius});
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

/// A small camera sketch in the sensor frame for a sensor no robot carries: a pyramid of
/// `size` along the convention's viewing axis, a tick on its image's up side.
vtkSmartPointer<vtkPolyData> sensorMarkerLines(const UpFrame& frame, double size) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  auto line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
  };
  const Eigen::Vector3d look = frame.sensorLook, up = frame.sensorUp, right = look.cross(up);
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), c = size * look;
  const Eigen::Vector3d corner[4] = {c + 0.6 * size * (right + 0.75 * up), c + 0.6 * size * (-right + 0.75 * up),
                                     c + 0.6 * size * (-right - 0.75 * up), c + 0.6 * size * (right - 0.75 * up)};
  for (int i = 0; i < 4; ++i) {
    line(o, corner[i]);
    line(corner[i], corner[(i + 1) % 4]);
  }
  line(c + 0.6 * size * 0.75 * up, c + 0.6 * size * 1.3 * up);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

/// The marker's size: a few percent of the scene, so it is seen and hides nothing.
double sensorMarkerSize(const Eigen::AlignedBox3d& sceneBox) {
  return std::clamp(0.03 * sceneBox.sizes().norm(), 0.05, 0.3);
}

/// The sensor pose of robot r's frame at time t: the last frame at or before t (the first
/// frame before the session starts). False when r has no frame.
bool sensorPoseAt(const Session& s, int r, double t, Eigen::Isometry3d& out) {
  const Frame *before = nullptr, *first = nullptr;
  for (const Frame& f : s.frames()) {
    if (f.meta.robot != r) continue;
    if (f.meta.stamp <= t && (!before || f.meta.stamp >= before->meta.stamp)) before = &f;
    if (!first || f.meta.stamp < first->meta.stamp) first = &f;
  }
  const Frame* best = before ? before : first;
  if (!best) return false;
  out = best->meta.sensorPose;
  return true;
}

/// The render window's errors, minus the one that is harmless on GhostLab's contexts:
/// "GLEW could not be initialized" (VTK's GLX-only GLEW finds no GLX display under
/// OSMesa/EGL, yet every GL entry point loads; DESIGN.md "Facts measured").
void reportVtkError(vtkObject*, unsigned long, void*, void* callData) {
  const char* text = static_cast<const char*>(callData);
  if (!text || std::strstr(text, "GLEW could not be initialized")) return;
  std::fprintf(stderr, "VTK: %s\n", text);
}

}  // namespace

struct Scene::Impl {
  const Session* session;  // never null
  RenderBackend* backend = nullptr;  // the one this scene draws through
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> backdrop;   // layer 0, whole surface: the background beside the view
  vtkNew<vtkRenderer> renderer;   // layer 0, the view rect: the 3-D scene
  vtkNew<vtkRenderer> panelLayer;  // layer 1: the legend's dark panel, over the points
  vtkNew<vtkRenderer> overlay;     // layer 2: the legend, over its panel
  bool initialised = false;

  // The cloud: xyz shared with the session, colours owned here, both drawn through the
  // blocks' actors without copies (the drawn set is theirs too).
  std::unique_ptr<CloudBlocks> blocks;
  // What VTK draws: RGBA, 4 per point, the colour modes' own layout (Colouring::rgba).
  // VTK's mapper re-maps its scalars whenever the poly data changes (each progressive step
  // changes the cell): 3-component colours are then converted and re-uploaded, RGBA ones
  // are used as they are.
  std::vector<std::uint8_t> rgba;
  std::size_t boundPoints = 0;
  const std::uint8_t* boundRgba = nullptr;
  float pointSize = 2;
  bool pointShaderReady = false;  // a cloud point was drawn in this window
  std::size_t renders = 0;        // one-pass renders so far (the first sets the window up)
  int warmedStages = 0;           // of warmUp()'s, done
  bool accumWanted = false;       // prepareProgressive(): size the accumulation buffer at the next idle render
  // A drawn set this small (not every point) is drawn from the blocks' subset copy: the
  // LOD subsample in motion, without keeping every block uploaded.
  static constexpr std::size_t kCopyLimit = std::size_t(1) << 19;
  std::optional<Eigen::AlignedBox3d> drawnBox;  // bounds of the drawn set (the clipping range's), cached
  // The bounds of every point as prepareScene found them, for that many points (until
  // the points move or grow): the drawn set's when it is every point.
  std::optional<std::pair<Eigen::AlignedBox3f, std::size_t>> knownBounds;
  // The region the presets frame (sceneBounds), kept: a view change reads no point.
  SceneBounds sceneBox;

  // Progressive drawing (setProgressive): `accum` keeps the cloud drawn so far (colour and
  // depth of VTK's render framebuffer, whole surface).
  struct ViewKey {
    CameraPose pose;
    int w = 0, h = 0;
    ViewRect rect;
    bool operator==(const ViewKey& o) const {
      return pose.position == o.pose.position && pose.focalPoint == o.pose.focalPoint && pose.viewUp == o.pose.viewUp &&
             pose.viewAngleDeg == o.pose.viewAngleDeg && w == o.w && h == o.h && rect.x == o.rect.x &&
             rect.y == o.rect.y && rect.width == o.rect.width && rect.height == o.rect.height;
    }
  };
  std::size_t stepPoints = 0;  // 0 = one pass
  std::vector<std::int32_t> preview;
  std::size_t stepsDone = 0;
  std::size_t pointsDone = 0;  // of the drawn order, in the accumulated image (the preview not counted)
  bool restart = true;  // something changed: the next render starts over
  std::optional<ViewKey> stepKey;
  vtkNew<vtkOpenGLFramebufferObject> accum;
  int accumW = 0, accumH = 0;
  std::size_t lastDrawn = 0;
  bool lastWasPreview = false;
  bool lastRefilled = false;

  std::vector<vtkSmartPointer<vtkActor>> robotActors, trajectoryActors, boxActors;
  vtkSmartPointer<vtkActor> floorActor;
  vtkNew<vtkLegendBoxActor> legend;
  // A dark panel under the legend, one layer below it (vtkLegendBoxActor's own background,
  // and any 2-D actor in its layer, is drawn over its text): a quad in normalised viewport
  // coordinates.
  vtkNew<vtkPolyData> legendPanel;
  vtkNew<vtkActor2D> legendPanelActor;
  Legend legendData;
  bool legendShown = true;

  std::optional<ViewSpec> pendingView;  // resolved at render time, for the view's aspect
  double lastAspect = 4.0 / 3.0;
  ViewRect viewRect;  // empty = the whole surface

  vtkNew<vtkCallbackCommand> errorObserver;

  explicit Impl(const Session& s) : session(&s) {
    errorObserver->SetCallback(reportVtkError);
    window->AddObserver(vtkCommand::ErrorEvent, errorObserver);
    window->SetMultiSamples(0);
    window->SetFrameBlitModeToBlitToCurrent();
    window->SetIsCurrent(true);
    window->SetReadyForRendering(true);
    window->SetMapped(1);
    window->SetNumberOfLayers(3);
    backdrop->InteractiveOff();
    backdrop->SetBackground(0.08, 0.08, 0.10);
    backdrop->SetBackgroundAlpha(1.0);
    window->AddRenderer(backdrop);  // before the scene's renderer: it clears, the scene draws over
    window->AddRenderer(renderer);
    panelLayer->SetLayer(1);
    panelLayer->InteractiveOff();
    window->AddRenderer(panelLayer);
    overlay->SetLayer(2);
    overlay->InteractiveOff();
    overlay->SetActiveCamera(renderer->GetActiveCamera());
    window->AddRenderer(overlay);
    renderer->SetBackground(0.08, 0.08, 0.10);
    renderer->SetBackgroundAlpha(1.0);

    blocks = std::make_unique<CloudBlocks>(renderer);

    legend->SetPosition(0.01, 0.70);
    legend->SetPosition2(0.30, 0.29);
    legend->BorderOff();
    legend->SetPadding(2);
    legend->GetEntryTextProperty()->SetFontSize(12);
    legend->GetEntryTextProperty()->SetColor(0.9, 0.9, 0.9);
    legend->GetEntryTextProperty()->SetFontFamilyToArial();
    {
      vtkNew<vtkPoints> corners;
      corners->SetNumberOfPoints(4);
      vtkNew<vtkCellArray> quad;
      const vtkIdType ids[4] = {0, 1, 2, 3};
      quad->InsertNextCell(4, ids);
      legendPanel->SetPoints(corners);
      legendPanel->SetPolys(quad);
      vtkNew<vtkCoordinate> normalised;
      normalised->SetCoordinateSystemToNormalizedViewport();
      vtkNew<vtkPolyDataMapper2D> panelMapper;
      panelMapper->SetInputData(legendPanel);
      panelMapper->SetTransformCoordinate(normalised);
      legendPanelActor->SetMapper(panelMapper);
      legendPanelActor->GetProperty()->SetColor(0.03, 0.03, 0.04);
      legendPanelActor->GetProperty()->SetOpacity(0.8);
    }
    panelLayer->AddViewProp(legendPanelActor);
    overlay->AddViewProp(legend);
    pendingView = ViewSpec{ViewPreset::Iso};
  }

  /// The session's points as they are now (it grew, or it is new): blocks whose memory
  /// or size changed upload again when next drawn.
  void bindPoints() {
    const std::size_t n = session->pointCount();
    // The colours grow as the session's arrays do: a session reserved ahead (a live one)
    // makes them reserve ahead too, so that growing never copies them.
    const std::size_t capacity = session->cloud().xyz.capacity() / 3;
    reserveInHugePages(rgba, 4 * capacity);
    const std::size_t coloured = std::min(n, rgba.size() / 4);
    rgba.resize(4 * n);
    for (std::uint8_t* p = rgba.data() + 4 * coloured; p != rgba.data() + 4 * n; p += 4)
      putColour(p, Rgb8{128, 128, 128});  // grey until the next recolour
    if (knownBounds && knownBounds->second != n) knownBounds.reset();
    blocks->bind(session->cloud().xyz.data(), rgba.data(), n);
    boundPoints = n;
    boundRgba = rgba.data();
    drawnChanged();
  }

  /// The colours changed: the blocks take them at their next draw (bound again if the
  /// buffer moved or the point count changed).
  void coloursChanged() {
    if (rgba.data() != boundRgba || rgba.size() / 4 != boundPoints) bindPoints();
    else blocks->coloursChanged();
  }

  /// New colours (coloursChanged) and their legend.
  void coloursReplaced(Legend legend) {
    coloursChanged();
    legendData = std::move(legend);
    applyLegend();
    restart = true;
  }

  /// The drawn set (or the points under it) changed.
  void drawnChanged() {
    drawnBox.reset();
    restart = true;
  }

  /// The camera's clipping range from the bounds of every drawn point (not of the cell's:
  /// a progressive step holds a part) and of the other visible props, so that the depth
  /// mapping stays the same through a progression and equals the one-pass render's.
  void resetClipping() {
    if (!drawnBox && knownBounds && knownBounds->second == boundPoints && blocks->drawingAll())
      drawnBox = knownBounds->first.isEmpty() ? Eigen::AlignedBox3d() : knownBounds->first.cast<double>();
    if (!drawnBox) drawnBox = blocks->drawnBounds();
    double b[6];
    renderer->ComputeVisiblePropBounds(b);  // the cloud's UseBounds is off: the context's only
    if (!drawnBox->isEmpty()) {
      const bool others = vtkMath::AreBoundsInitialized(b);
      for (int k = 0; k < 3; ++k) {
        b[2 * k] = others ? std::min(b[2 * k], drawnBox->min()[k]) : drawnBox->min()[k];
        b[2 * k + 1] = others ? std::max(b[2 * k + 1], drawnBox->max()[k]) : drawnBox->max()[k];
      }
    }
    if (vtkMath::AreBoundsInitialized(b)) renderer->ResetCameraClippingRange(b);
  }

  ViewKey viewKey(int w, int h) const { return ViewKey{camera(), w, h, rectIn(w, h)}; }

  /// Renders done plus those still to come at the current step size.
  std::size_t progressSteps() const {
    const bool previewDue = !preview.empty() && stepsDone == 0;
    const std::size_t count = blocks->drawnCount();
    const std::size_t left = count - std::min(pointsDone, count);
    const std::size_t chunks = stepPoints ? (left + stepPoints - 1) / stepPoints : 0;
    return std::max<std::size_t>(1, stepsDone + (previewDue ? 1 : 0) + chunks);
  }

  /// Copies colour and depth of the whole surface between two framebuffers.
  void copyFramebuffer(vtkOpenGLFramebufferObject* from, vtkOpenGLFramebufferObject* to, int w, int h) {
    vtkOpenGLState* st = window->GetState();
    st->PushFramebufferBindings();
    from->Bind(GL_READ_FRAMEBUFFER);
    from->ActivateReadBuffer(0);
    to->Bind(GL_DRAW_FRAMEBUFFER);
    to->ActivateDrawBuffer(0);
    vtkOpenGLState::ScopedglEnableDisable scissor(st, GL_SCISSOR_TEST);
    st->vtkglDisable(GL_SCISSOR_TEST);
    st->vtkglBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    st->PopFramebufferBindings();
  }

  /// The accumulation buffer in the render framebuffer's formats (one RGBA8 colour
  /// attachment, 32-bit depth, no multisampling: the blits need equal formats).
  void ensureAccum(int w, int h) {
    if (accumW == w && accumH == h) return;
    vtkOpenGLState* st = window->GetState();
    st->PushFramebufferBindings();
    if (accumW == 0) {
      accum->SetContext(window);
      accum->PopulateFramebuffer(w, h, true, 1, VTK_UNSIGNED_CHAR, true, 32, 0, false);
    } else {
      accum->Resize(w, h);
    }
    st->PopFramebufferBindings();
    accumW = w;
    accumH = h;
  }

  /// Renders with only the cloud (the context hidden, the legend layers off), into VTK's
  /// render framebuffer, without presenting it; `clear` starts a new image.
  void cloudPass(bool clear) {
    std::vector<std::pair<vtkProp*, int>> shown;
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    for (vtkProp* p = props->GetNextProp(); p; p = props->GetNextProp())
      if (!blocks->owns(p) && p->GetVisibility()) {
        shown.emplace_back(p, 1);
        p->VisibilityOff();
      }
    backdrop->SetDraw(clear);
    panelLayer->DrawOff();
    overlay->DrawOff();
    renderer->SetPreserveColorBuffer(!clear);
    renderer->SetPreserveDepthBuffer(!clear);
    window->SwapBuffersOff();
    window->Render();
    window->SwapBuffersOn();
    for (auto& [p, v] : shown) p->SetVisibility(v);
    backdrop->DrawOn();
    panelLayer->DrawOn();
    overlay->DrawOn();
    renderer->SetPreserveColorBuffer(0);
    renderer->SetPreserveDepthBuffer(0);
  }

  /// Binds the scene to `to` (the first backend it is given; throws for another), makes
  /// its context current, binds new points and sizes (and first sets up) VTK's window.
  void attach(RenderBackend& to);

  /// setSession's start: the old session's blocks, context and progression gone.
  void clearSession(const Session& session);

  /// Renders the context over the cloud already in the render framebuffer (its depth
  /// tested against the cloud's) and presents the result to the current framebuffer.
  void contextPass() {
    blocks->suspend();
    backdrop->DrawOff();
    renderer->SetPreserveColorBuffer(1);
    renderer->SetPreserveDepthBuffer(1);
    window->Render();
    blocks->resume();
    backdrop->DrawOn();
    renderer->SetPreserveColorBuffer(0);
    renderer->SetPreserveDepthBuffer(0);
  }

  void renderProgressive(int w, int h) {
    const ViewKey key = viewKey(w, h);
    if (restart || !stepKey || !(key == *stepKey)) {
      stepsDone = 0;
      pointsDone = 0;
      restart = false;
      stepKey = key;
    }
    if (stepsDone > 0) ensureAccum(w, h);  // (on a first render, after VTK set the context up)
    vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
    const std::size_t steps = progressSteps();
    if (stepsDone < steps) {
      const bool hasPreview = !preview.empty();
      lastWasPreview = hasPreview && stepsDone == 0;
      if (lastWasPreview) {
        blocks->showCopy(preview);
      } else {
        const std::size_t count = blocks->drawnCount(), first = std::min(count, pointsDone);
        pointsDone = first + std::min(stepPoints, count - first);
        blocks->showDrawn(first, pointsDone);
      }
      if (stepsDone > 0) copyFramebuffer(accum, target, w, h);
      cloudPass(stepsDone == 0);
      target = window->GetRenderFramebuffer();  // created by the first render
      ensureAccum(w, h);
      copyFramebuffer(target, accum, w, h);
      lastDrawn = blocks->shownCount();
      ++stepsDone;
    } else {
      copyFramebuffer(accum, target, w, h);
      lastDrawn = 0;
      lastWasPreview = false;
    }
    contextPass();
  }

  void renderOnePass() {
    const std::size_t count = blocks->drawnCount();
    // No cloud yet (a session still loading) and the window set up by a first render:
    // what the first frames with a session would otherwise do for the first time is done
    // now, unseen, a stage a render (see warmUp).
    const bool idle = count == 0 && renders > 0;
    std::vector<vtkSmartPointer<vtkActor>> warming;
    const bool sizingAccum = idle && pointShaderReady && accumWanted && window->GetRenderFramebuffer();
    if (sizingAccum) {
      // A session on its way (prepareProgressive): its first progressive frame would
      // otherwise make the whole-surface accumulation buffer, on fresh memory (measured
      // at 1280x800 under load: 40-60 ms of that frame's copy into it). Made and touched
      // now, in a frame that draws nothing.
      int size[2] = {0, 0};
      window->GetRenderFramebuffer()->GetLastSize(size);
      if (size[0] > 0 && size[1] > 0 && (accumW != size[0] || accumH != size[1])) {
        ensureAccum(size[0], size[1]);
        copyFramebuffer(window->GetRenderFramebuffer(), accum, size[0], size[1]);
        copyFramebuffer(accum, window->GetRenderFramebuffer(), size[0], size[1]);
      }
      accumWanted = false;
    }
    if (idle && !pointShaderReady) {
      double bg[3], focal[3];
      renderer->GetBackground(bg);
      renderer->GetActiveCamera()->GetFocalPoint(focal);
      const float at[3] = {float(focal[0]), float(focal[1]), float(focal[2])};
      const std::uint8_t colour[4] = {std::uint8_t(std::lround(bg[0] * 255)), std::uint8_t(std::lround(bg[1] * 255)),
                                      std::uint8_t(std::lround(bg[2] * 255)), 255};
      blocks->showPoint(at, colour);
    } else {
      if (idle && !sizingAccum) warming = warmUp();
      if (!blocks->drawingAll() && count <= kCopyLimit) blocks->showDrawnCopy();
      else blocks->showDrawn(0, count);
    }
    pointShaderReady = pointShaderReady || blocks->shownCount() > 0;
    for (auto& a : warming) renderer->AddActor(a);
    window->Render();
    for (auto& a : warming) renderer->RemoveActor(a);
    ++renders;
    lastDrawn = count;
    lastWasPreview = false;
  }

  /// The next warm-up stage after the cloud's point shader (renderOnePass), for a render
  /// that draws nothing else; returns actors to draw with it, unseen. Measured on
  /// llvmpipe, the first progressive frame of a session paid 20-25 ms for its buffers and
  /// copies, and the first frame with robots 15-20 ms for their shaders.
  ///   1. The progressive draw's accumulation buffer, and its copies both ways (a
  ///      framebuffer blit of colour and depth compiles a shader in Mesa).
  ///   2. The context's shader programs that a session shows at once: a robot's lit
  ///      body, unlit wide lines (frusta, trajectories). Each is built as the real ones
  ///      are (the same builders), with no extent: no fragment. Not the translucent ones
  ///      (an editor box, the floor plane): VTK's first translucent prop sets up its
  ///      order-independent translucency buffers, 18 MB resident measured at 1280x800,
  ///      which a session without boxes would keep for nothing.
  std::vector<vtkSmartPointer<vtkActor>> warmUp() {
    std::vector<vtkSmartPointer<vtkActor>> out;
    if (warmedStages == 0) {
      // A small accumulation buffer: the copies' shaders do not depend on the size, and a
      // scene that never draws progressively (a small cloud) keeps 8 MB less.
      vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
      if (target) {
        ensureAccum(16, 16);
        copyFramebuffer(target, accum, 16, 16);
        copyFramebuffer(accum, target, 16, 16);
      }
    } else if (warmedStages == 1) {
      double focal[3];
      renderer->GetActiveCamera()->GetFocalPoint(focal);
      const Eigen::Vector3d at(focal[0], focal[1], focal[2]), none = Eigen::Vector3d::Zero();
      out.push_back(bodyActor(none, at, Rgb8{128, 128, 128}));
      vtkNew<vtkPoints> pts;
      pts->InsertNextPoint(at.data());
      pts->InsertNextPoint(at.data());
      vtkNew<vtkCellArray> line;
      const vtkIdType ids[2] = {0, 1};
      line->InsertNextCell(2, ids);
      vtkNew<vtkPolyData> pd;
      pd->SetPoints(pts);
      pd->SetLines(line);
      out.push_back(linesActor(pd, Rgb8{128, 128, 128}));
    }
    if (warmedStages < 2) ++warmedStages;
    return out;
  }

  void applyLegend() {
    legend->SetNumberOfEntries(int(legendData.entries.size()));
    vtkNew<vtkCubeSource> square;  // legend symbol
    square->SetZLength(0);
    square->Update();
    for (std::size_t i = 0; i < legendData.entries.size(); ++i) {
      const auto& e = legendData.entries[i];
      double c[3] = {e.colour.r / 255.0, e.colour.g / 255.0, e.colour.b / 255.0};
      const std::string text = e.label + " (" + std::to_string(e.count) + ")";
      legend->SetEntry(int(i), square->GetOutput(), text.c_str(), c);
    }
    const bool visible = legendShown && !legendData.entries.empty();
    const double h = std::min(0.06 * double(legendData.entries.size()), 0.5), x0 = 0.01, y0 = 0.99 - h;
    legend->SetVisibility(visible);
    legend->SetPosition(x0, y0);
    legend->SetPosition2(0.30, h);
    vtkPoints* c = legendPanel->GetPoints();
    c->SetPoint(0, x0 - 0.005, y0 - 0.005, 0);
    c->SetPoint(1, x0 + 0.305, y0 - 0.005, 0);
    c->SetPoint(2, x0 + 0.305, y0 + h + 0.005, 0);
    c->SetPoint(3, x0 - 0.005, y0 + h + 0.005, 0);
    c->Modified();
    legendPanel->Modified();
    legendPanelActor->SetVisibility(visible);
  }

  void setCamera(const CameraPose& p) {
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(p.position.data());
    cam->SetFocalPoint(p.focalPoint.data());
    cam->SetViewUp(p.viewUp.data());
    cam->SetViewAngle(p.viewAngleDeg);
    cam->OrthogonalizeViewUp();
    resetClipping();
  }

  CameraPose camera() const {
    vtkCamera* cam = renderer->GetActiveCamera();
    CameraPose p;
    cam->GetPosition(p.position.data());
    cam->GetFocalPoint(p.focalPoint.data());
    cam->GetViewUp(p.viewUp.data());
    p.viewAngleDeg = cam->GetViewAngle();
    return p;
  }

  /// The view rect clipped to a width x height surface (the whole surface when empty).
  ViewRect rectIn(int w, int h) const {
    if (viewRect.empty()) return {0, 0, w, h};
    ViewRect r;
    r.x = std::clamp(viewRect.x, 0, w);
    r.y = std::clamp(viewRect.y, 0, h);
    r.width = std::clamp(viewRect.x + viewRect.width, 0, w) - r.x;
    r.height = std::clamp(viewRect.y + viewRect.height, 0, h) - r.y;
    if (r.empty()) return {0, 0, w, h};
    return r;
  }
  double aspectIn(int w, int h) const {
    const ViewRect r = rectIn(w, h);
    return double(r.width) / std::max(r.height, 1);
  }
  /// The renderers' viewports (VTK's: normalised, origin bottom-left) for a w x h surface.
  void applyViewport(int w, int h) {
    const ViewRect r = rectIn(w, h);
    const double x0 = double(r.x) / w, x1 = double(r.x + r.width) / w;
    const double y0 = 1.0 - double(r.y + r.height) / h, y1 = 1.0 - double(r.y) / h;
    for (vtkRenderer* ren : {renderer.Get(), panelLayer.Get(), overlay.Get()}) ren->SetViewport(x0, y0, x1, y1);
    backdrop->SetViewport(0, 0, 1, 1);
  }
  /// Clip space of the view rect -> clip space of the whole w x h surface.
  Eigen::Matrix4d surfaceFromView(int w, int h) const {
    const ViewRect r = rectIn(w, h);
    Eigen::Matrix4d s = Eigen::Matrix4d::Identity();
    s(0, 0) = double(r.width) / w;
    s(1, 1) = double(r.height) / h;
    s(0, 3) = (2.0 * r.x + r.width) / w - 1.0;
    s(1, 3) = 1.0 - (2.0 * r.y + r.height) / h;
    return s;
  }

  void clearActors(std::vector<vtkSmartPointer<vtkActor>>& actors) {
    for (auto& a : actors) renderer->RemoveActor(a);
    actors.clear();
  }
};

Scene::Scene(const Session& session) : impl_(std::make_unique<Impl>(session)) { setSession(session); }

Scene::~Scene() = default;

const Session& Scene::session() const { return *impl_->session; }

void Scene::setSession(const Session& session, ColourMode firstMode, const ColourOptions& options) {
  Impl& m = *impl_;
  m.clearSession(session);
  // Coloured first, straight into the buffer VTK will share (fresh memory is dear: its
  // room is advised for huge pages before the colours touch it).
  Colouring c;
  c.rgba.swap(m.rgba);
  reserveInHugePages(c.rgba, 4 * session.pointCount());
  std::exception_ptr failed;
  try {
    colourInto(session, firstMode, options, c);
  } catch (...) {
    failed = std::current_exception();
    colourInto(session, ColourMode::Robot, {}, c);
  }
  m.rgba.swap(c.rgba);
  m.bindPoints();
  m.legendData = std::move(c.legend);
  m.applyLegend();
  if (failed) std::rethrow_exception(failed);
}

void Scene::setSession(const Session& session, PreparedScene prepared) {
  Impl& m = *impl_;
  if (prepared.points != session.pointCount() || prepared.colouring.rgba.size() != 4 * session.pointCount())
    return setSession(session);
  m.clearSession(session);
  m.rgba.swap(prepared.colouring.rgba);  // (the old colours go with `prepared`)
  m.bindPoints();
  m.knownBounds.emplace(prepared.bounds, prepared.points);
  m.sceneBox.seed(session, prepared.bounds, prepared.points);  // (no point read on the UI thread)
  m.legendData = std::move(prepared.colouring.legend);
  m.applyLegend();
}

PreparedScene prepareScene(const Session& session, ColourMode mode, const ColourOptions& options) {
  PreparedScene p;
  p.mode = mode;
  p.points = session.pointCount();
  reserveInHugePages(p.colouring.rgba, 4 * p.points);
  colourInto(session, mode, options, p.colouring);
  // Float minima and maxima, as the blocks' own bounds (LeanPointMapper): the same box.
  const float* xyz = session.cloud().xyz.data();
  if (p.points) {
    float lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {lo[0], lo[1], lo[2]};
    for (std::size_t k = 1; k < p.points; ++k)
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], xyz[3 * k + d]);
        hi[d] = std::max(hi[d], xyz[3 * k + d]);
      }
    p.bounds = Eigen::AlignedBox3f(Eigen::Vector3f(lo[0], lo[1], lo[2]), Eigen::Vector3f(hi[0], hi[1], hi[2]));
  }
  return p;
}

void Scene::Impl::clearSession(const Session& session) {
  Impl& m = *this;
  m.session = &session;
  m.knownBounds.reset();
  m.sceneBox.forget();
  m.blocks = std::make_unique<CloudBlocks>(m.renderer);  // the old blocks' GL buffers go with theirs
  m.blocks->setPointSize(m.pointSize);
  m.boundPoints = 0;
  m.boundRgba = nullptr;
  m.rgba.clear();  // (the buffers are reused: fresh memory is dear to touch)
  m.preview.clear();
  m.stepPoints = 0;
  m.stepKey.reset();
  m.clearActors(m.robotActors);
  m.clearActors(m.trajectoryActors);
  m.clearActors(m.boxActors);
  if (m.floorActor) m.renderer->RemoveActor(m.floorActor);
  m.floorActor = nullptr;
  m.pendingView = ViewSpec{ViewPreset::Iso};
}

void Scene::refreshPoints() { impl_->bindPoints(); }

void Scene::pointsMoved() {
  Impl& m = *impl_;
  m.knownBounds.reset();
  m.sceneBox.forget();
  if (m.boundPoints != m.session->pointCount()) m.bindPoints();
  m.blocks->pointsChanged();
  m.drawnChanged();
}

void Scene::setColouring(Colouring colouring) {
  Impl& m = *impl_;
  const std::size_t n = m.session->pointCount();
  if (colouring.rgba.size() != 4 * n)
    throw std::invalid_argument("scene colours: " + std::to_string(colouring.rgba.size()) + " bytes for " +
                                std::to_string(n) + " points (4 a point expected)");
  if (m.boundPoints != n || m.rgba.size() != 4 * n) m.bindPoints();
  // Into the buffer VTK shares: a new one would make every block bind again.
  std::copy(colouring.rgba.begin(), colouring.rgba.end(), m.rgba.begin());
  m.coloursReplaced(std::move(colouring.legend));
}

void Scene::recolour(ColourMode mode, const ColourOptions& options) {
  Impl& m = *impl_;
  Colouring c;
  c.rgba.swap(m.rgba);  // the buffer VTK shares: colourInto writes over it
  try {
    colourInto(*m.session, mode, options, c);
  } catch (...) {
    m.rgba.swap(c.rgba);
    throw;
  }
  m.rgba.swap(c.rgba);
  m.coloursReplaced(std::move(c.legend));
}

const Legend& Scene::legend() const { return impl_->legendData; }

void Scene::editColours(const std::function<void(std::vector<std::uint8_t>& rgba)>& edit) {
  Impl& m = *impl_;
  if (m.boundPoints != m.session->pointCount()) m.bindPoints();
  const std::uint8_t* before = m.rgba.data();
  const std::size_t size = m.rgba.size();
  edit(m.rgba);
  if (m.rgba.data() != before || m.rgba.size() != size) throw std::logic_error("scene colours: an edit may not resize the buffer");
  m.coloursChanged();
  m.restart = true;
}

void Scene::setDrawnPoints(std::vector<std::uint32_t> indices) {
  Impl& m = *impl_;
  const std::size_t n = m.session->pointCount();
  for (std::uint32_t id : indices)
    if (id >= n)
      throw std::invalid_argument("scene: drawn point " + std::to_string(id) + " is out of range (" +
                                  std::to_string(n) + " points)");
  if (m.boundPoints != n) m.bindPoints();
  m.blocks->setDrawn(indices);
  m.drawnChanged();
}

void Scene::drawAllPoints() {
  Impl& m = *impl_;
  // Only the drawn set changes: the xyz and colour arrays stay as VTK uploaded them.
  m.blocks->drawAll();
  if (m.boundPoints != m.session->pointCount()) m.bindPoints();
  m.drawnChanged();
}

std::size_t Scene::drawnPointCount() const { return impl_->blocks->drawnCount(); }

void Scene::setPointSize(float pixels) {
  impl_->pointSize = std::max(1.0f, pixels);
  impl_->blocks->setPointSize(impl_->pointSize);
  impl_->restart = true;
}

void Scene::showRobotsAt(std::optional<double> time) {
  Impl& m = *impl_;
  m.restart = true;
  m.clearActors(m.robotActors);
  if (!time) return;
  for (const Robot& r : m.session->robots) {
    if (!r.hasBody) {  // a lone sensor: its marker where its frame was taken, no body
      Eigen::Isometry3d at;
      if (!sensorPoseAt(*m.session, r.id, *time, at)) continue;
      auto marker = linesActor(sensorMarkerLines(upFrame(m.session->up), sensorMarkerSize(m.sceneBox.of(*m.session))),
                               palette::vividRobotColour(*m.session, r.id));
      marker->SetUserMatrix(toVtk(at));
      m.robotActors.push_back(marker);
      continue;
    }
    Pose2 pose;
    if (!m.session->estimatedPoseAt(r.id, *time, pose) && !m.session->truePoseAt(r.id, *time, pose)) continue;
    const Eigen::Isometry3d body = pose.toIsometry();
    const RobotBody& b = r.body;
    const double cx = b.centre.x(), cy = b.centre.y();
    auto hull = bodyActor(b.size.cast<double>(), {cx, cy, b.wheelClearance + 0.5 * b.size.z()}, r.displayColour);
    auto mast = bodyActor(b.mastSize.cast<double>(), {cx, cy, b.topOfBody() + 0.5 * b.mastSize.z()}, r.displayColour);
    for (auto& a : {hull, mast}) {
      a->SetUserMatrix(toVtk(body));
      m.robotActors.push_back(a);
    }
    auto frustum = linesActor(frustumLines(r.sensor), r.displayColour);
    frustum->SetUserMatrix(toVtk(body * r.mount));
    m.robotActors.push_back(frustum);
  }
  for (auto& a : m.robotActors) m.renderer->AddActor(a);
}

void Scene::showTrajectories(bool show) {
  Impl& m = *impl_;
  m.restart = true;
  m.clearActors(m.trajectoryActors);
  if (!show) return;
  for (const Robot& r : m.session->robots) {
    vtkNew<vtkPoints> pts;
    for (const Frame& f : m.session->frames()) {
      if (f.meta.robot != r.id) continue;
      if (r.hasBody) pts->InsertNextPoint(f.meta.estimate.x, f.meta.estimate.y, 0.01);
      else pts->InsertNextPoint(f.meta.sensorPose.translation().data());  // the sensor's own path
    }
    if (pts->GetNumberOfPoints() < 2) continue;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(pts->GetNumberOfPoints());
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) line->InsertCellPoint(i);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetLines(line);
    auto actor = linesActor(pd, r.hasBody ? r.displayColour : palette::vividRobotColour(*m.session, r.id));
    m.trajectoryActors.push_back(actor);
    m.renderer->AddActor(actor);
  }
}

void Scene::setFloorPlane(std::optional<Eigen::Vector4d> plane) {
  Impl& m = *impl_;
  m.restart = true;
  if (m.floorActor) m.renderer->RemoveActor(m.floorActor);
  m.floorActor = nullptr;
  if (!plane) return;
  // The quad spans the scene's bounds across the session's up (right, forward) and sits on
  // the plane along up: n . (t right + s forward + h up) = d.
  const Eigen::Vector3d n = plane->head<3>();
  const double d = (*plane)[3];
  const UpFrame frame = upFrame(m.session->up);
  const Eigen::Vector3d e1 = frame.right(), e2 = frame.forward, u = frame.up;
  if (std::abs(n.dot(u)) < 1e-6) throw std::invalid_argument("scene: the floor plane is vertical (normal . up = 0)");
  const Eigen::AlignedBox3d box = m.sceneBox.of(*m.session);
  auto span = [&](const Eigen::Vector3d& e) {
    const double x = box.min().dot(e), y = box.max().dot(e);
    return std::pair(std::min(x, y), std::max(x, y));
  };
  const auto [t0, t1] = span(e1);
  const auto [s0, s1] = span(e2);
  auto at = [&](double t, double s) {
    const Eigen::Vector3d q = t * e1 + s * e2;
    return Eigen::Vector3d(q + (d - n.dot(q)) / n.dot(u) * u);
  };
  const Eigen::Vector3d o = at(t0, s0), p1 = at(t1, s0), p2 = at(t0, s1);
  vtkNew<vtkPlaneSource> src;
  src->SetOrigin(o.x(), o.y(), o.z());
  src->SetPoint1(p1.x(), p1.y(), p1.z());
  src->SetPoint2(p2.x(), p2.y(), p2.z());
  src->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(src->GetOutput());
  m.floorActor = vtkSmartPointer<vtkActor>::New();
  m.floorActor->SetMapper(mapper);
  m.floorActor->GetProperty()->SetColor(0.2, 0.7, 0.9);
  m.floorActor->GetProperty()->SetOpacity(0.3);
  m.floorActor->GetProperty()->LightingOff();
  m.renderer->AddActor(m.floorActor);
}

void Scene::setBoxes(const std::vector<SceneBox>& boxes) {
  Impl& m = *impl_;
  m.restart = true;
  m.clearActors(m.boxActors);
  for (const SceneBox& sb : boxes) {
    if (sb.box.isEmpty()) continue;
    const Eigen::Vector3d size = sb.box.sizes().cast<double>(), centre = sb.box.center().cast<double>();
    auto faces = boxActor(size, centre);
    setColour(faces->GetProperty(), sb.colour);
    faces->GetProperty()->SetOpacity(sb.opacity);
    faces->GetProperty()->LightingOff();
    auto edges = boxActor(size, centre);
    setColour(edges->GetProperty(), sb.colour);
    edges->GetProperty()->SetRepresentationToWireframe();
    edges->GetProperty()->LightingOff();
    m.boxActors.push_back(faces);
    m.boxActors.push_back(edges);
  }
  for (auto& a : m.boxActors) m.renderer->AddActor(a);
}

void Scene::showLegend(bool show) {
  impl_->legendShown = show;
  impl_->applyLegend();
}

void Scene::setProgressive(std::size_t pointsPerStep, std::vector<std::uint32_t> preview) {
  Impl& m = *impl_;
  const std::size_t n = m.session->pointCount();
  std::vector<std::int32_t> ids(preview.size());
  for (std::size_t i = 0; i < preview.size(); ++i) {
    if (preview[i] >= n)
      throw std::invalid_argument("scene: preview point " + std::to_string(preview[i]) + " is out of range (" +
                                  std::to_string(n) + " points)");
    ids[i] = std::int32_t(preview[i]);
  }
  if (pointsPerStep == m.stepPoints && ids == m.preview) return;
  // A new step size alone goes on with the progression under way (the image does not
  // depend on how the points are cut into steps).
  const bool sameRun = ids == m.preview && pointsPerStep > 0 && m.stepPoints > 0;
  m.stepPoints = pointsPerStep;
  if (sameRun) return;
  m.preview = std::move(ids);
  m.restart = true;
}

void Scene::prepareProgressive() { impl_->accumWanted = true; }

bool Scene::progressive() const { return impl_->stepPoints > 0; }

bool Scene::converged() const {
  return impl_->stepPoints == 0 || (!impl_->restart && impl_->stepsDone >= impl_->progressSteps());
}

std::size_t Scene::progressSteps() const { return impl_->stepPoints ? impl_->progressSteps() : 1; }

std::size_t Scene::progressDone() const { return impl_->stepPoints ? impl_->stepsDone : 1; }

std::size_t Scene::pointsDrawnLastRender() const { return impl_->lastDrawn; }

bool Scene::lastRenderWasPreview() const { return impl_->lastWasPreview; }
bool Scene::lastRenderRefilled() const { return impl_->lastRefilled; }

void Scene::setBackground(Rgb8 c) {
  impl_->restart = true;
  for (vtkRenderer* ren : {impl_->renderer.Get(), impl_->backdrop.Get()}) ren->SetBackground(c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void Scene::setViewport(ViewRect rect) { impl_->viewRect = rect; }

ViewRect Scene::viewport() const { return impl_->viewRect; }

ViewRect Scene::viewportIn(int width, int height) const { return impl_->rectIn(width, height); }

void Scene::setView(const ViewSpec& view) {
  // Validate now (a bad robot id is the caller's error), apply at render for the aspect.
  cameraFor(*impl_->session, view, impl_->lastAspect, impl_->sceneBox.of(*impl_->session));
  impl_->pendingView = view;
}

void Scene::resetCamera() { impl_->pendingView = firstLookView(*impl_->session); }

void Scene::focusOn(const Eigen::AlignedBox3f& box) {
  impl_->pendingView.reset();
  impl_->setCamera(ui::focusOn(impl_->camera(), box.cast<double>(), impl_->lastAspect));
}

Eigen::AlignedBox3d Scene::sceneBounds() const { return impl_->sceneBox.of(*impl_->session); }
std::size_t Scene::boundsPointsRead() const { return impl_->sceneBox.pointsRead(); }

CameraPose Scene::camera() const {
  if (impl_->pendingView) return cameraFor(*impl_->session, *impl_->pendingView, impl_->lastAspect, impl_->sceneBox.of(*impl_->session));
  return impl_->camera();
}

void Scene::setCamera(const CameraPose& pose) {
  impl_->pendingView.reset();
  impl_->setCamera(pose);
}

void Scene::orbit(double azimuthDeg, double elevationDeg) {
  if (impl_->pendingView) setCamera(camera());
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  cam->Azimuth(azimuthDeg);
  cam->Elevation(elevationDeg);
  cam->OrthogonalizeViewUp();
}

void Scene::pan(double dxFraction, double dyFraction) {
  if (impl_->pendingView) setCamera(camera());
  CameraPose p = impl_->camera();
  const Eigen::Vector3d back = p.position - p.focalPoint;
  const double viewHeight = 2 * back.norm() * std::tan(0.5 * p.viewAngleDeg * M_PI / 180);
  const Eigen::Vector3d up = p.viewUp.normalized(), right = up.cross(back.normalized());
  const Eigen::Vector3d shift = (-dxFraction * right - dyFraction * up) * viewHeight;
  p.position += shift;
  p.focalPoint += shift;
  impl_->setCamera(p);
}

void Scene::dolly(double factor) {
  if (!(factor > 0)) return;
  if (impl_->pendingView) setCamera(camera());
  impl_->renderer->GetActiveCamera()->Dolly(factor);
}

Eigen::Matrix4d Scene::worldToEye(int width, int height) const {
  worldToClip(width, height);  // resolves a pending view and the clipping range
  vtkMatrix4x4* vm = impl_->renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = vm->GetElement(r, c);
  return out;
}

Eigen::Matrix4d Scene::eyeToClip(int width, int height) const {
  worldToClip(width, height);
  vtkMatrix4x4* vm = impl_->renderer->GetActiveCamera()->GetProjectionTransformMatrix(impl_->aspectIn(width, height), -1, 1);
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = vm->GetElement(r, c);
  return out;
}

Eigen::Matrix4d Scene::worldToClip(int width, int height) const {
  Impl& m = *impl_;
  if (m.pendingView) {
    m.lastAspect = m.aspectIn(width, height);
    m.setCamera(cameraFor(*m.session, *m.pendingView, m.lastAspect, m.sceneBox.of(*m.session)));
    m.pendingView.reset();
  }
  m.resetClipping();
  vtkMatrix4x4* vm = m.renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(m.aspectIn(width, height), -1, 1);
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = vm->GetElement(r, c);
  return m.surfaceFromView(width, height) * out;
}

void Scene::Impl::attach(RenderBackend& to) {
  if (backend && backend != &to)
    throw std::invalid_argument("scene: a Scene draws through the one backend it first rendered with");
  backend = &to;
  to.makeCurrent();
  if (boundPoints != session->pointCount()) bindPoints();
  window->SetSize(to.width(), to.height());
  if (!initialised) {
    window->InitializeFromCurrentContext();
    initialised = true;
  }
}

void Scene::prepare(RenderBackend& backend) {
  Impl& m = *impl_;
  m.attach(backend);
  m.window->Start();  // creates VTK's framebuffers (or resizes them) and binds them
  m.window->End();
  backend.makeCurrent();
  vtkOpenGLState* st = m.window->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissor(st, GL_SCISSOR_TEST);
  st->vtkglDisable(GL_SCISSOR_TEST);
  double bg[3];
  m.backdrop->GetBackground(bg);
  st->vtkglClearColor(bg[0], bg[1], bg[2], 1.0);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
}

void Scene::render(RenderBackend& backend) {
  Impl& m = *impl_;
  m.attach(backend);
  const int w = backend.width(), h = backend.height();
  m.applyViewport(w, h);
  m.lastAspect = m.aspectIn(w, h);
  if (m.pendingView) {
    m.setCamera(cameraFor(*m.session, *m.pendingView, m.lastAspect, m.sceneBox.of(*m.session)));
    m.pendingView.reset();
  }
  m.resetClipping();
  // ImGui (or anything else) may have changed GL state behind VTK's cache.
  m.window->GetState()->Reset();
  const std::uint64_t fills = m.blocks->copyFills();
  if (m.stepPoints) m.renderProgressive(w, h);
  else m.renderOnePass();
  m.lastRefilled = m.blocks->copyFills() != fills;
  backend.makeCurrent();  // rebind the backend's framebuffer for whoever draws next
}

}  // namespace ghostlab::ui
