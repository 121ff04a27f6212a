#include "ui/scene/Scene.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLegendBoxActor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "ui/render/RenderBackend.h"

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
  if (kind == SensorKind::Stereo) {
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
  const Session& session;
  RenderBackend* backend = nullptr;  // the one this scene draws through
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> panelLayer;  // layer 1: the legend's dark panel, over the points
  vtkNew<vtkRenderer> overlay;     // layer 2: the legend, over its panel
  bool initialised = false;

  // The cloud: xyz shared with the session, colours and the drawn index list owned here.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> xyz;
  vtkNew<vtkUnsignedCharArray> colours;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkTypeInt32Array> vertOffsets, vertIds;
  vtkNew<vtkPolyDataMapper> cloudMapper;
  vtkNew<vtkActor> cloudActor;
  std::vector<std::uint8_t> rgb;      // 3 per point
  std::vector<std::int32_t> drawn;    // point ids drawn
  std::int32_t offsets[2] = {0, 0};   // one poly-vertex cell over `drawn`
  bool drawingAll = true;
  std::size_t boundPoints = 0;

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

  std::optional<ViewSpec> pendingView;  // resolved at render time, for the backend's aspect
  double lastAspect = 4.0 / 3.0;

  vtkNew<vtkCallbackCommand> errorObserver;

  explicit Impl(const Session& s) : session(s) {
    errorObserver->SetCallback(reportVtkError);
    window->AddObserver(vtkCommand::ErrorEvent, errorObserver);
    window->SetMultiSamples(0);
    window->SetFrameBlitModeToBlitToCurrent();
    window->SetIsCurrent(true);
    window->SetReadyForRendering(true);
    window->SetMapped(1);
    window->SetNumberOfLayers(3);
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

    xyz->SetNumberOfComponents(3);
    points->SetData(xyz);
    colours->SetNumberOfComponents(3);
    colours->SetName("colours");
    cloud->SetPoints(points);
    cloud->GetPointData()->SetScalars(colours);
    cloud->SetVerts(verts);
    cloudMapper->SetInputData(cloud);
    cloudMapper->SetScalarModeToUsePointData();
    cloudMapper->SetColorModeToDirectScalars();
    cloudMapper->ScalarVisibilityOn();
    cloudActor->SetMapper(cloudMapper);
    cloudActor->GetProperty()->LightingOff();  // the colour modes' colours, exactly
    cloudActor->GetProperty()->SetPointSize(2);
    renderer->AddActor(cloudActor);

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

  void bindPoints() {
    const std::size_t n = session.pointCount();
    float* data = const_cast<float*>(session.cloud().xyz.data());  // VTK reads it only
    xyz->SetArray(data, vtkIdType(3 * n), 1 /* VTK does not own it */);
    xyz->Modified();
    points->Modified();
    if (rgb.size() != 3 * n) rgb.resize(3 * n, 128);
    colours->SetArray(rgb.data(), vtkIdType(3 * n), 1);
    colours->Modified();
    boundPoints = n;
    if (drawingAll) {
      drawn.resize(n);
      std::iota(drawn.begin(), drawn.end(), 0);
    }
    bindVerts();
  }

  void bindVerts() {
    offsets[0] = 0;
    offsets[1] = std::int32_t(drawn.size());
    vertOffsets->SetArray(offsets, drawn.empty() ? 1 : 2, 1);
    vertIds->SetArray(drawn.data(), vtkIdType(drawn.size()), 1);
    verts->SetData(vertOffsets, vertIds);
    verts->Modified();
    cloud->Modified();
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
    renderer->ResetCameraClippingRange();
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

  void clearActors(std::vector<vtkSmartPointer<vtkActor>>& actors) {
    for (auto& a : actors) renderer->RemoveActor(a);
    actors.clear();
  }
};

Scene::Scene(const Session& session) : impl_(std::make_unique<Impl>(session)) {
  impl_->bindPoints();
  setColouring(colourByRobot(session));
}

Scene::~Scene() = default;

const Session& Scene::session() const { return impl_->session; }

void Scene::refreshPoints() { impl_->bindPoints(); }

void Scene::setColouring(Colouring colouring) {
  Impl& m = *impl_;
  if (colouring.rgb.size() != 3 * m.session.pointCount())
    throw std::invalid_argument("scene colours: " + std::to_string(colouring.rgb.size()) + " bytes for " +
                                std::to_string(m.session.pointCount()) + " points (3 a point expected)");
  if (m.boundPoints != m.session.pointCount()) m.bindPoints();
  m.rgb = std::move(colouring.rgb);
  m.colours->SetArray(m.rgb.data(), vtkIdType(m.rgb.size()), 1);
  m.colours->Modified();
  m.cloud->Modified();
  m.legendData = std::move(colouring.legend);
  m.applyLegend();
}

void Scene::recolour(ColourMode mode, const ColourOptions& options) {
  Impl& m = *impl_;
  Colouring c;
  c.rgb.swap(m.rgb);  // keep the buffer: colourInto writes over it
  try {
    colourInto(m.session, mode, options, c);
  } catch (...) {
    m.rgb.swap(c.rgb);
    throw;
  }
  setColouring(std::move(c));
}

const Legend& Scene::legend() const { return impl_->legendData; }

void Scene::editColours(const std::function<void(std::vector<std::uint8_t>& rgb)>& edit) {
  Impl& m = *impl_;
  if (m.boundPoints != m.session.pointCount()) m.bindPoints();
  const std::uint8_t* before = m.rgb.data();
  const std::size_t size = m.rgb.size();
  edit(m.rgb);
  if (m.rgb.data() != before || m.rgb.size() != size) throw std::logic_error("scene colours: an edit may not resize the buffer");
  m.colours->Modified();
  m.cloud->Modified();
}

void Scene::setDrawnPoints(std::vector<std::uint32_t> indices) {
  Impl& m = *impl_;
  const std::size_t n = m.session.pointCount();
  m.drawn.resize(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= n)
      throw std::invalid_argument("scene: drawn point " + std::to_string(indices[i]) + " is out of range (" +
                                  std::to_string(n) + " points)");
    m.drawn[i] = std::int32_t(indices[i]);
  }
  m.drawingAll = false;
  m.bindVerts();
}

void Scene::drawAllPoints() {
  impl_->drawingAll = true;
  impl_->bindPoints();
}

std::size_t Scene::drawnPointCount() const { return impl_->drawn.size(); }

void Scene::setPointSize(float pixels) { impl_->cloudActor->GetProperty()->SetPointSize(std::max(1.0f, pixels)); }

void Scene::showRobotsAt(std::optional<double> time) {
  Impl& m = *impl_;
  m.clearActors(m.robotActors);
  if (!time) return;
  for (const Robot& r : m.session.robots) {
    Pose2 pose;
    if (!m.session.estimatedPoseAt(r.id, *time, pose) && !m.session.truePoseAt(r.id, *time, pose)) continue;
    const Eigen::Isometry3d body = pose.toIsometry();
    const RobotBody& b = r.body;
    auto hull = boxActor(b.size.cast<double>(), {0, 0, b.wheelClearance + 0.5 * b.size.z()});
    auto mast = boxActor(b.mastSize.cast<double>(), {0, 0, b.topOfBody() + 0.5 * b.mastSize.z()});
    for (auto& a : {hull, mast}) {
      a->SetUserMatrix(toVtk(body));
      setColour(a->GetProperty(), r.displayColour);
      m.robotActors.push_back(a);
    }
    vtkNew<vtkPolyDataMapper> fm;
    fm->SetInputData(frustumLines(r.sensor));
    auto frustum = vtkSmartPointer<vtkActor>::New();
    frustum->SetMapper(fm);
    frustum->SetUserMatrix(toVtk(body * r.mount));
    setColour(frustum->GetProperty(), r.displayColour);
    frustum->GetProperty()->LightingOff();
    frustum->GetProperty()->SetLineWidth(2);
    m.robotActors.push_back(frustum);
  }
  for (auto& a : m.robotActors) m.renderer->AddActor(a);
}

void Scene::showTrajectories(bool show) {
  Impl& m = *impl_;
  m.clearActors(m.trajectoryActors);
  if (!show) return;
  for (const Robot& r : m.session.robots) {
    vtkNew<vtkPoints> pts;
    for (const Frame& f : m.session.frames())
      if (f.meta.robot == r.id) pts->InsertNextPoint(f.meta.estimate.x, f.meta.estimate.y, 0.01);
    if (pts->GetNumberOfPoints() < 2) continue;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(pts->GetNumberOfPoints());
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i) line->InsertCellPoint(i);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetLines(line);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    setColour(actor->GetProperty(), r.displayColour);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetLineWidth(2);
    m.trajectoryActors.push_back(actor);
    m.renderer->AddActor(actor);
  }
}

void Scene::setFloorPlane(std::optional<Eigen::Vector4d> plane) {
  Impl& m = *impl_;
  if (m.floorActor) m.renderer->RemoveActor(m.floorActor);
  m.floorActor = nullptr;
  if (!plane) return;
  const double a = (*plane)[0], b = (*plane)[1], c = (*plane)[2], d = (*plane)[3];
  if (std::abs(c) < 1e-6) throw std::invalid_argument("scene: the floor plane is vertical (c = 0)");
  const Eigen::AlignedBox3d box = sceneBounds(m.session);
  auto at = [&](double x, double y) { return Eigen::Vector3d(x, y, (d - a * x - b * y) / c); };
  const Eigen::Vector3d o = at(box.min().x(), box.min().y()), p1 = at(box.max().x(), box.min().y()),
                        p2 = at(box.min().x(), box.max().y());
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

void Scene::setBackground(Rgb8 c) { impl_->renderer->SetBackground(c.r / 255.0, c.g / 255.0, c.b / 255.0); }

void Scene::setView(const ViewSpec& view) {
  // Validate now (a bad robot id is the caller's error), apply at render for the aspect.
  cameraFor(impl_->session, view, impl_->lastAspect);
  impl_->pendingView = view;
}

void Scene::resetCamera() { impl_->pendingView = ViewSpec{ViewPreset::Iso}; }

void Scene::focusOn(const Eigen::AlignedBox3f& box) {
  impl_->pendingView.reset();
  impl_->setCamera(ui::focusOn(impl_->camera(), box.cast<double>(), impl_->lastAspect));
}

CameraPose Scene::camera() const {
  if (impl_->pendingView) return cameraFor(impl_->session, *impl_->pendingView, impl_->lastAspect);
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
  vtkMatrix4x4* vm =
      impl_->renderer->GetActiveCamera()->GetProjectionTransformMatrix(double(width) / std::max(height, 1), -1, 1);
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = vm->GetElement(r, c);
  return out;
}

Eigen::Matrix4d Scene::worldToClip(int width, int height) const {
  Impl& m = *impl_;
  if (m.pendingView) {
    m.lastAspect = double(width) / std::max(height, 1);
    m.setCamera(cameraFor(m.session, *m.pendingView, m.lastAspect));
    m.pendingView.reset();
  }
  m.renderer->ResetCameraClippingRange();
  vtkMatrix4x4* vm =
      m.renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(double(width) / std::max(height, 1), -1, 1);
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = vm->GetElement(r, c);
  return out;
}

void Scene::render(RenderBackend& backend) {
  Impl& m = *impl_;
  if (m.backend && m.backend != &backend)
    throw std::invalid_argument("scene: a Scene draws through the one backend it first rendered with");
  m.backend = &backend;
  backend.makeCurrent();
  const int w = backend.width(), h = backend.height();
  if (m.boundPoints != m.session.pointCount()) m.bindPoints();
  m.window->SetSize(w, h);
  if (!m.initialised) {
    m.window->InitializeFromCurrentContext();
    m.initialised = true;
  }
  m.lastAspect = double(w) / std::max(h, 1);
  if (m.pendingView) {
    m.setCamera(cameraFor(m.session, *m.pendingView, m.lastAspect));
    m.pendingView.reset();
  }
  m.renderer->ResetCameraClippingRange();
  // ImGui (or anything else) may have changed GL state behind VTK's cache.
  m.window->GetState()->Reset();
  m.window->Render();
  backend.makeCurrent();  // rebind the backend's framebuffer for whoever draws next
}

}  // namespace ghostlab::ui
