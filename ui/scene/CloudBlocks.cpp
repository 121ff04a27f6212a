#include "ui/scene/CloudBlocks.h"

#include "ui/scene/LeanPointMapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <optional>

namespace ghostlab::ui {
namespace {

/// One poly-vertex cloud actor: points, RGBA colours and one vertex cell over an id list,
/// all three borrowed or owned by the caller, handed to VTK without copies.
struct CloudActor {
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> xyz;
  vtkNew<vtkUnsignedCharArray> colours;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkTypeInt32Array> offsets, ids;
  vtkNew<vtkOpenGLPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  std::int32_t offsetValues[2] = {0, 0};
  const std::int32_t* cellIds = nullptr;  // what the cell holds (nullptr: not set yet)
  std::size_t cellSize = 0;

  CloudActor(vtkRenderer* renderer, float pointSize) {
    xyz->SetNumberOfComponents(3);
    points->SetData(xyz);
    colours->SetNumberOfComponents(4);
    colours->SetName("colours");
    data->SetPoints(points);
    data->GetPointData()->SetScalars(colours);
    data->SetVerts(verts);
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();  // RGBA as it is: no per-draw conversion
    mapper->ScalarVisibilityOn();
    mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    actor->SetMapper(mapper);
    actor->UseBoundsOff();  // the scene sets the clipping range from the drawn points
    actor->GetProperty()->LightingOff();  // the colour modes' colours, exactly
    actor->GetProperty()->SetPointSize(pointSize);
    actor->VisibilityOff();
    renderer->AddActor(actor);
  }

  /// Points the cell at ids[0, n) (no copy); nothing changes if it holds them already.
  void setCell(const std::int32_t* idList, std::size_t n) {
    if (cellIds == idList && cellSize == n) return;
    cellIds = idList;
    cellSize = n;
    offsetValues[1] = std::int32_t(n);
    offsets->SetArray(offsetValues, n == 0 ? 1 : 2, 1);
    ids->SetArray(const_cast<std::int32_t*>(idList), vtkIdType(n), 1);  // VTK reads it only
    verts->SetData(offsets, ids);
    verts->Modified();
    data->Modified();
  }
  void forgetCell() { cellIds = nullptr; }
};

/// A slice of the fused cloud drawn through the lean mapper: no poly data, no copies; a
/// contiguous run is one glDrawArrays.
struct Block {
  LeanPointMapper mapper;
  vtkNew<vtkActor> actor;
  const float* boundXyz = nullptr;
  const std::uint8_t* boundRgba = nullptr;
  std::size_t count = 0;
  std::optional<Eigen::AlignedBox3f> bounds;  // of all its points, kept until they change

  Block(vtkRenderer* renderer, float pointSize) {
    actor->SetMapper(mapper.vtk());
    actor->UseBoundsOff();  // the scene sets the clipping range from the drawn points
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetPointSize(pointSize);
    actor->VisibilityOff();
    renderer->AddActor(actor);
  }

  const Eigen::AlignedBox3f& allBounds() {
    if (!bounds) {  // the mapper's (VTK's culler asks it for them too)
      Eigen::AlignedBox3f box;
      if (count) {
        const double* b = mapper.bounds();
        box.extend(Eigen::Vector3f(float(b[0]), float(b[2]), float(b[4])));
        box.extend(Eigen::Vector3f(float(b[1]), float(b[3]), float(b[5])));
      }
      bounds = box;
    }
    return *bounds;
  }
};

}  // namespace

struct CloudBlocks::Impl {
  vtkRenderer* renderer;
  float pointSize = 2;
  std::vector<std::unique_ptr<Block>> blocks;
  std::size_t n = 0;
  std::vector<std::int32_t> iota;  // 0 .. kBlockPoints-1: every block's "all points" cell

  // The drawn set: every point, or `local` (block-local ids grouped by block) with block
  // b's run at [start[b], start[b + 1]).
  bool all = true;
  std::vector<std::int32_t> local;
  std::vector<std::size_t> start;
  std::uint64_t drawnVersion = 0;  // bumped when the drawn set or the bound points change

  // The subset copy.
  std::unique_ptr<CloudActor> copy;
  std::vector<std::int32_t> copyIds, copyCell;
  bool copyStale = true;
  std::uint64_t fills = 0;
  bool copyFromDrawn = false;
  std::uint64_t copyDrawnVersion = ~std::uint64_t(0);

  std::size_t shown = 0;
  std::vector<char> suspended;  // visibilities saved by suspend()

  explicit Impl(vtkRenderer* r) : renderer(r), iota(kBlockPoints) {
    std::iota(iota.begin(), iota.end(), 0);
    copy = std::make_unique<CloudActor>(renderer, pointSize);
  }
  ~Impl() {
    for (auto& b : blocks) renderer->RemoveActor(b->actor);
    renderer->RemoveActor(copy->actor);
  }

  std::size_t base(std::size_t b) const { return b * kBlockPoints; }
  /// Block b's run in the drawn order.
  std::size_t runBegin(std::size_t b) const { return all ? base(b) : start[b]; }
  std::size_t runEnd(std::size_t b) const { return all ? base(b) + blocks[b]->count : start[b + 1]; }
  const std::int32_t* runIds(std::size_t b) const { return all ? iota.data() : local.data() + start[b]; }
  std::size_t drawnCount() const { return all ? n : local.size(); }

  template <class F>
  void forEachDrawn(F&& f) const {  // f(global id)
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::int32_t* ids = runIds(b);
      const std::size_t count = runEnd(b) - runBegin(b), offset = base(b);
      for (std::size_t k = 0; k < count; ++k) f(offset + std::size_t(ids[k]));
    }
  }

  void hideAll() {
    for (auto& b : blocks) b->actor->VisibilityOff();
    copy->actor->VisibilityOff();
    shown = 0;
  }

  /// Gives the copy `m` points, point k's xyz and RGBA written by write(k, xyz, rgba),
  /// and a cell over all of them.
  template <class Write>
  void writeCopy(std::size_t m, Write write) {
    CloudActor& c = *copy;
    c.xyz->SetNumberOfTuples(vtkIdType(m));
    c.colours->SetNumberOfTuples(vtkIdType(m));
    float* to = c.xyz->GetPointer(0);
    std::uint8_t* rgba = c.colours->GetPointer(0);
    for (std::size_t k = 0; k < m; ++k) write(k, to + 3 * k, rgba + 4 * k);
    c.xyz->Modified();
    c.points->Modified();
    c.colours->Modified();
    copyCell.resize(m);
    std::iota(copyCell.begin(), copyCell.end(), 0);
    c.forgetCell();
    c.setCell(copyCell.data(), m);
  }

  /// Rebuilds the copy from copyIds and the bound memory.
  void fillCopy() {
    writeCopy(copyIds.size(), [&](std::size_t k, float* xyz, std::uint8_t* rgba) {
      const std::size_t id = std::size_t(copyIds[k]);
      const Block& b = *blocks[id / kBlockPoints];
      const std::size_t j = id % kBlockPoints;
      std::memcpy(xyz, b.boundXyz + 3 * j, 12);
      std::memcpy(rgba, b.boundRgba + 4 * j, 4);
    });
    copyStale = false;
    ++fills;
  }

  /// Shows the copy (filled from copyIds if stale) alone.
  void showCopyActor() {
    if (copyStale) fillCopy();
    hideAll();
    copy->actor->VisibilityOn();
    shown = copy->cellSize;
  }
};

CloudBlocks::CloudBlocks(vtkRenderer* renderer) : impl_(std::make_unique<Impl>(renderer)) {}
CloudBlocks::~CloudBlocks() = default;

void CloudBlocks::bind(const float* xyz, const std::uint8_t* rgba, std::size_t n) {
  Impl& m = *impl_;
  const std::size_t nb = (n + kBlockPoints - 1) / kBlockPoints;
  while (m.blocks.size() > nb) {
    m.renderer->RemoveActor(m.blocks.back()->actor);
    m.blocks.pop_back();
  }
  while (m.blocks.size() < nb) m.blocks.push_back(std::make_unique<Block>(m.renderer, m.pointSize));
  for (std::size_t b = 0; b < nb; ++b) {
    Block& k = *m.blocks[b];
    const std::size_t first = m.base(b), count = std::min(kBlockPoints, n - first);
    const float* px = xyz + 3 * first;
    const std::uint8_t* pc = rgba + 4 * first;
    const bool grew = count != k.count;
    if (px != k.boundXyz || grew) {
      k.mapper.setXyz(px, count);  // (the same memory, more points: only those upload)
      k.bounds.reset();
    }
    if (pc != k.boundRgba || grew) k.mapper.setRgba(pc, count);
    k.boundXyz = px;
    k.boundRgba = pc;
    k.count = count;
  }
  if (m.all) {
    m.n = n;
  } else {  // an explicit set stays; new blocks join it empty
    m.n = n;
    m.start.resize(nb + 1, m.start.empty() ? 0 : m.start.back());
  }
  m.copyStale = true;
  ++m.drawnVersion;
}

void CloudBlocks::coloursChanged() {
  Impl& m = *impl_;
  for (auto& b : m.blocks) b->mapper.rgbaChanged();
  m.copyStale = true;
}

void CloudBlocks::coloursChanged(std::size_t first, std::size_t last) {
  Impl& m = *impl_;
  if (first >= last) return;
  const std::size_t b0 = first / kBlockPoints, b1 = std::min(m.blocks.size(), (last - 1) / kBlockPoints + 1);
  for (std::size_t b = b0; b < b1; ++b) m.blocks[b]->mapper.rgbaChanged();
  m.copyStale = true;
}

void CloudBlocks::pointsChanged() {
  Impl& m = *impl_;
  for (auto& b : m.blocks) {
    b->mapper.xyzChanged();
    b->bounds.reset();
  }
  m.copyStale = true;
}

void CloudBlocks::drawAll() {
  Impl& m = *impl_;
  m.all = true;
  std::vector<std::int32_t>().swap(m.local);  // (9 MB on a 2.3 M-point cloud)
  m.start.clear();
  for (auto& b : m.blocks) b->mapper.forgetIds();
  ++m.drawnVersion;
}

void CloudBlocks::setDrawn(const std::vector<std::uint32_t>& ids) {
  Impl& m = *impl_;
  const std::size_t nb = m.blocks.size();
  m.start.assign(nb + 1, 0);
  for (std::uint32_t id : ids) ++m.start[id / kBlockPoints + 1];
  for (std::size_t b = 0; b < nb; ++b) m.start[b + 1] += m.start[b];
  std::vector<std::size_t> fill(m.start.begin(), m.start.end() - 1);
  m.local.resize(ids.size());
  for (std::uint32_t id : ids) m.local[fill[id / kBlockPoints]++] = std::int32_t(id % kBlockPoints);
  m.all = false;
  for (auto& b : m.blocks) b->mapper.forgetIds();  // same memory, new contents
  ++m.drawnVersion;
}

bool CloudBlocks::drawingAll() const { return impl_->all; }
std::size_t CloudBlocks::drawnCount() const { return impl_->drawnCount(); }

Eigen::AlignedBox3d CloudBlocks::drawnBounds() const {
  const Impl& m = *impl_;
  Eigen::AlignedBox3f box;
  if (m.all) {  // every point: the blocks' own bounds (only a changed block is scanned again)
    // Those to scan again, on every core (a newly shown 36.8 M-point session: 68 ms on one).
    std::vector<Block*> stale;
    for (const auto& b : m.blocks)
      if (b->count && !b->bounds) stale.push_back(b.get());
    tbb::parallel_for(std::size_t(0), stale.size(), [&](std::size_t k) { stale[k]->allBounds(); });
    for (const auto& b : m.blocks)
      if (b->count) box.extend(b->allBounds());
  } else {
    m.forEachDrawn([&](std::size_t id) {
      const Block& b = *m.blocks[id / kBlockPoints];
      box.extend(Eigen::Vector3f(b.boundXyz + 3 * (id % kBlockPoints)));
    });
  }
  return box.isEmpty() ? Eigen::AlignedBox3d() : box.cast<double>();
}

void CloudBlocks::showDrawn(std::size_t begin, std::size_t end) {
  Impl& m = *impl_;
  m.copy->actor->VisibilityOff();
  m.shown = 0;
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    Block& k = *m.blocks[b];
    const std::size_t s = m.runBegin(b), e = m.runEnd(b);
    const std::size_t p = std::max(s, begin), q = std::min(e, end);
    if (p >= q) {
      k.actor->VisibilityOff();
      continue;
    }
    if (m.all) k.mapper.drawRange(p - s, q - p);
    else k.mapper.drawIds(m.runIds(b) + (p - s), q - p);
    k.actor->VisibilityOn();
    m.shown += q - p;
  }
}

void CloudBlocks::showDrawnCopy() {
  Impl& m = *impl_;
  if (!m.copyFromDrawn || m.copyDrawnVersion != m.drawnVersion) {
    m.copyIds.clear();
    m.copyIds.reserve(m.drawnCount());
    m.forEachDrawn([&](std::size_t id) { m.copyIds.push_back(std::int32_t(id)); });
    m.copyFromDrawn = true;
    m.copyDrawnVersion = m.drawnVersion;
    m.copyStale = true;
  }
  m.showCopyActor();
}

void CloudBlocks::showCopy(const std::vector<std::int32_t>& ids) {
  Impl& m = *impl_;
  if (m.copyFromDrawn || ids != m.copyIds) {
    m.copyIds = ids;
    m.copyFromDrawn = false;
    m.copyStale = true;
  }
  m.showCopyActor();
}

void CloudBlocks::showPoint(const float xyz[3], const std::uint8_t rgba[4]) {
  Impl& m = *impl_;
  m.writeCopy(1, [&](std::size_t, float* to, std::uint8_t* colour) {
    std::memcpy(to, xyz, 12);
    std::memcpy(colour, rgba, 4);
  });
  m.copyIds.clear();
  m.copyFromDrawn = false;
  m.copyStale = true;  // the next showCopy / showDrawnCopy fills it again
  m.hideAll();
  m.copy->actor->VisibilityOn();
  m.shown = 1;
}

std::size_t CloudBlocks::shownCount() const { return impl_->shown; }
std::uint64_t CloudBlocks::copyFills() const { return impl_->fills; }

void CloudBlocks::suspend() {
  Impl& m = *impl_;
  m.suspended.clear();
  for (auto& b : m.blocks) {
    m.suspended.push_back(char(b->actor->GetVisibility()));
    b->actor->VisibilityOff();
  }
  m.suspended.push_back(char(m.copy->actor->GetVisibility()));
  m.copy->actor->VisibilityOff();
}

void CloudBlocks::resume() {
  Impl& m = *impl_;
  if (m.suspended.size() != m.blocks.size() + 1) return;
  for (std::size_t b = 0; b < m.blocks.size(); ++b) m.blocks[b]->actor->SetVisibility(m.suspended[b]);
  m.copy->actor->SetVisibility(m.suspended.back());
  m.suspended.clear();
}

bool CloudBlocks::owns(vtkProp* prop) const {
  const Impl& m = *impl_;
  if (prop == m.copy->actor.Get()) return true;
  for (const auto& b : m.blocks)
    if (prop == b->actor.Get()) return true;
  return false;
}

void CloudBlocks::setPointSize(float pixels) {
  Impl& m = *impl_;
  m.pointSize = pixels;
  for (auto& b : m.blocks) b->actor->GetProperty()->SetPointSize(pixels);
  m.copy->actor->GetProperty()->SetPointSize(pixels);
}

}  // namespace ghostlab::ui
