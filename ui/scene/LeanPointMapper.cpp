#include "ui/scene/LeanPointMapper.h"

#include <vtk_glew.h>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkMath.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>

#include <algorithm>

namespace ghostlab::ui {
namespace {

// VTK's shader cache fills in the version line (//VTK::System::Dec) and the fragment
// output (//VTK::Output::Dec, gl_FragData[0]) for the context, as for its own shaders.
const char* kVertex = R"(//VTK::System::Dec
in vec4 vertexMC;
in vec4 colourMC;
uniform mat4 MCDCMatrix;
out vec4 colourVS;
void main() {
  gl_Position = MCDCMatrix * vertexMC;
  colourVS = colourMC;
}
)";
const char* kFragment = R"(//VTK::System::Dec
//VTK::Output::Dec
in vec4 colourVS;
void main() { gl_FragData[0] = colourVS; }
)";

struct PointsState {
  // The bound memory.
  const float* xyz = nullptr;
  const std::uint8_t* rgba = nullptr;
  std::size_t xyzCount = 0, rgbaCount = 0;
  // What the GL buffers hold: valid points of each, and their capacity in points.
  std::size_t xyzUploaded = 0, rgbaUploaded = 0, capacity = 0;
  bool xyzStale = true, rgbaStale = true;  // in place: upload [0, count) again
  // What to draw.
  bool ranged = true;
  std::size_t first = 0, count = 0;
  const std::int32_t* ids = nullptr;
  const std::int32_t* idsUploaded = nullptr;
  std::size_t idsUploadedCount = 0, idsCapacity = 0;
  bool idsStale = true;
  bool boundsStale = true;  // the xyz bounds (GetBounds) are computed again when asked

  GLuint xyzBuffer = 0, rgbaBuffer = 0, idBuffer = 0, vao = 0;
  int vaoProgram = -1;  // the program handle the VAO's attributes were located in
  vtkOpenGLRenderWindow* window = nullptr;  // whose context holds the objects

  void release() {
    if (vao) glDeleteVertexArrays(1, &vao);
    const GLuint buffers[3] = {xyzBuffer, rgbaBuffer, idBuffer};
    for (GLuint b : buffers)
      if (b) glDeleteBuffers(1, &b);
    vao = xyzBuffer = rgbaBuffer = idBuffer = 0;
    vaoProgram = -1;
    xyzUploaded = rgbaUploaded = capacity = 0;
    idsUploaded = nullptr;
    idsUploadedCount = idsCapacity = 0;
    xyzStale = rgbaStale = idsStale = true;
    window = nullptr;
  }

  /// Makes both point buffers hold `n` points' room (growth by half again, so that a
  /// slice fed by a live stream reallocates rarely). A new allocation loses the contents.
  void reserve(std::size_t n) {
    if (n <= capacity && xyzBuffer) return;
    const std::size_t room = std::max(n, capacity + capacity / 2);
    if (!xyzBuffer) glGenBuffers(1, &xyzBuffer);
    if (!rgbaBuffer) glGenBuffers(1, &rgbaBuffer);
    glBindBuffer(GL_ARRAY_BUFFER, xyzBuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(12 * room), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, rgbaBuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(4 * room), nullptr, GL_DYNAMIC_DRAW);
    capacity = room;
    xyzUploaded = rgbaUploaded = 0;
  }

  /// Uploads what the buffers miss: all again when stale, else the points appended.
  void upload() {
    const std::size_t n = std::min(xyzCount, rgbaCount);
    reserve(n);
    if (xyzStale) xyzUploaded = 0;
    if (rgbaStale) rgbaUploaded = 0;
    if (xyz && xyzUploaded < xyzCount) {
      glBindBuffer(GL_ARRAY_BUFFER, xyzBuffer);
      glBufferSubData(GL_ARRAY_BUFFER, GLintptr(12 * xyzUploaded), GLsizeiptr(12 * (xyzCount - xyzUploaded)),
                      xyz + 3 * xyzUploaded);
      xyzUploaded = xyzCount;
    }
    if (rgba && rgbaUploaded < rgbaCount) {
      glBindBuffer(GL_ARRAY_BUFFER, rgbaBuffer);
      glBufferSubData(GL_ARRAY_BUFFER, GLintptr(4 * rgbaUploaded), GLsizeiptr(4 * (rgbaCount - rgbaUploaded)),
                      rgba + 4 * rgbaUploaded);
      rgbaUploaded = rgbaCount;
    }
    xyzStale = rgbaStale = false;
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }

  void bindAttributes(vtkShaderProgram* program) {
    if (!vao) glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    if (vaoProgram == program->GetHandle()) return;
    const GLint at = glGetAttribLocation(GLuint(program->GetHandle()), "vertexMC");
    const GLint ac = glGetAttribLocation(GLuint(program->GetHandle()), "colourMC");
    glBindBuffer(GL_ARRAY_BUFFER, xyzBuffer);
    glEnableVertexAttribArray(GLuint(at));
    glVertexAttribPointer(GLuint(at), 3, GL_FLOAT, GL_FALSE, 12, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, rgbaBuffer);
    glEnableVertexAttribArray(GLuint(ac));
    glVertexAttribPointer(GLuint(ac), 4, GL_UNSIGNED_BYTE, GL_TRUE, 4, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    vaoProgram = program->GetHandle();
  }

  /// With the VAO bound: the listed ids into the index buffer (only when they changed).
  void uploadIds() {
    if (!idBuffer) glGenBuffers(1, &idBuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, idBuffer);  // (VAO state)
    if (!idsStale && idsUploaded == ids && idsUploadedCount == count) return;
    if (count > idsCapacity) {
      idsCapacity = std::max(count, idsCapacity + idsCapacity / 2);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(4 * idsCapacity), nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, GLsizeiptr(4 * count), ids);
    idsUploaded = ids;
    idsUploadedCount = count;
    idsStale = false;
  }
};

/// The vtkMapper VTK's actor calls in its render pass.
class PointsMapper : public vtkMapper {
 public:
  static PointsMapper* New();
  vtkTypeMacro(PointsMapper, vtkMapper);
  PointsState state;

  void Render(vtkRenderer* renderer, vtkActor* actor) override;
  using vtkMapper::GetBounds;
  double* GetBounds() override;
  void ReleaseGraphicsResources(vtkWindow*) override {
    if (state.window) state.release();
  }

 protected:
  PointsMapper() { ScalarVisibilityOff(); }
  // Like VTK's own buffer objects, the GL objects are deleted on whatever context is
  // current (the scene keeps its backend's current while it changes the cloud).
  ~PointsMapper() override {
    if (state.window) state.release();
  }

 private:
  PointsMapper(const PointsMapper&) = delete;
  void operator=(const PointsMapper&) = delete;
};

vtkStandardNewMacro(PointsMapper);

void PointsMapper::Render(vtkRenderer* renderer, vtkActor* actor) {
  PointsState& m = state;
  const std::size_t n = std::min(m.xyzCount, m.rgbaCount);
  if (m.count == 0 || n == 0 || (m.ranged && m.first >= n)) return;
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  if (m.window && m.window != window) m.release();
  m.window = window;
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(kVertex, kFragment, "");
  if (!program) return;
  m.upload();

  vtkMatrix4x4 *wcvc = nullptr, *vcdc = nullptr, *wcdc = nullptr;
  vtkMatrix3x3* normals = nullptr;
  static_cast<vtkOpenGLCamera*>(renderer->GetActiveCamera())->GetKeyMatrices(renderer, wcvc, normals, vcdc, wcdc);
  program->SetUniformMatrix("MCDCMatrix", wcdc);
  window->GetState()->vtkglPointSize(float(actor->GetProperty()->GetPointSize()));

  m.bindAttributes(program);
  if (m.ranged) {
    const std::size_t count = std::min(m.count, n - m.first);
    glDrawArrays(GL_POINTS, GLint(m.first), GLsizei(count));
  } else {
    m.uploadIds();
    glDrawElements(GL_POINTS, GLsizei(m.count), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

double* PointsMapper::GetBounds() {
  PointsState& m = state;
  if (!m.boundsStale) return Bounds;
  m.boundsStale = false;
  if (!m.xyz || m.xyzCount == 0) {
    vtkMath::UninitializeBounds(Bounds);
    return Bounds;
  }
  float lo[3] = {m.xyz[0], m.xyz[1], m.xyz[2]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (std::size_t k = 1; k < m.xyzCount; ++k)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], m.xyz[3 * k + d]);
      hi[d] = std::max(hi[d], m.xyz[3 * k + d]);
    }
  for (int d = 0; d < 3; ++d) {
    Bounds[2 * d] = lo[d];
    Bounds[2 * d + 1] = hi[d];
  }
  return Bounds;
}

}  // namespace

struct LeanPointMapper::Impl {
  vtkNew<PointsMapper> mapper;
};

LeanPointMapper::LeanPointMapper() : impl_(std::make_unique<Impl>()) {}
LeanPointMapper::~LeanPointMapper() = default;

vtkMapper* LeanPointMapper::vtk() const { return impl_->mapper.Get(); }

void LeanPointMapper::setXyz(const float* xyz, std::size_t n) {
  PointsState& m = impl_->mapper->state;
  if (xyz != m.xyz || n < m.xyzUploaded) m.xyzStale = true;
  m.boundsStale = m.boundsStale || xyz != m.xyz || n != m.xyzCount;
  m.xyz = xyz;
  m.xyzCount = n;
  impl_->mapper->Modified();
}

void LeanPointMapper::setRgba(const std::uint8_t* rgba, std::size_t n) {
  PointsState& m = impl_->mapper->state;
  if (rgba != m.rgba || n < m.rgbaUploaded) m.rgbaStale = true;
  m.rgba = rgba;
  m.rgbaCount = n;
  impl_->mapper->Modified();
}

void LeanPointMapper::xyzChanged() {
  PointsState& m = impl_->mapper->state;
  m.xyzStale = true;
  m.boundsStale = true;
  impl_->mapper->Modified();
}

void LeanPointMapper::rgbaChanged() {
  impl_->mapper->state.rgbaStale = true;
  impl_->mapper->Modified();
}

void LeanPointMapper::drawRange(std::size_t first, std::size_t count) {
  PointsState& m = impl_->mapper->state;
  m.ranged = true;
  m.first = first;
  m.count = count;
  m.ids = nullptr;
}

void LeanPointMapper::drawIds(const std::int32_t* ids, std::size_t count) {
  PointsState& m = impl_->mapper->state;
  m.ranged = false;
  m.first = 0;
  m.count = count;
  m.ids = ids;
}

void LeanPointMapper::forgetIds() { impl_->mapper->state.idsStale = true; }
std::size_t LeanPointMapper::drawCount() const { return impl_->mapper->state.count; }
const double* LeanPointMapper::bounds() const { return impl_->mapper->GetBounds(); }

}  // namespace ghostlab::ui
