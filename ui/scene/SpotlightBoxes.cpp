#include "ui/scene/SpotlightBoxes.h"

#include <cmath>

namespace ghostlab::ui {

std::vector<BoxHandle> widgetHandles() {
  std::vector<BoxHandle> out;
  for (int axis = 0; axis < 3; ++axis)
    for (bool maxSide : {false, true}) out.push_back(BoxHandle::face(axis, maxSide));
  out.push_back(BoxHandle::centre());
  for (bool z : {false, true})
    for (bool y : {false, true})
      for (bool x : {false, true}) out.push_back(BoxHandle::corner(x, y, z));
  return out;
}

std::vector<SceneBox> spotlightSceneBoxes(const SpotlightSet& set, int selected, float handleSize) {
  std::vector<SceneBox> out;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const bool sel = int(i) == selected;
    out.push_back({set.box(i), sel ? spotlightColours::kSelected : spotlightColours::kBox, sel ? 0.28f : 0.15f});
  }
  if (selected >= 0 && std::size_t(selected) < set.size()) {
    const Eigen::AlignedBox3f& b = set.box(std::size_t(selected));
    const Eigen::Vector3f half = Eigen::Vector3f::Constant(0.5f * handleSize);
    for (const BoxHandle& h : widgetHandles()) {
      const Eigen::Vector3f p = h.position(b);
      out.push_back({Eigen::AlignedBox3f(p - half, p + half), spotlightColours::kHandle, 0.9f});
    }
  }
  return out;
}

std::vector<SceneBox> stepSceneBoxes(const SpotlightSlice& step) {
  if (!step.hasBox) return {};
  return {SceneBox{step.box, spotlightColours::kStepBox, 0.1f}};  // faint: its points show through
}

Ray pickRay(const Eigen::Matrix4d& worldToClip, int width, int height, double x, double y) {
  const double nx = 2.0 * x / std::max(width, 1) - 1.0;
  const double ny = 1.0 - 2.0 * y / std::max(height, 1);
  const Eigen::Matrix4d inv = worldToClip.inverse();
  Eigen::Vector4d n = inv * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  Eigen::Vector4d f = inv * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const Eigen::Vector3d near = n.head<3>() / n.w(), far = f.head<3>() / f.w();
  Ray r;
  r.origin = near.cast<float>();
  r.direction = (far - near).normalized().cast<float>();
  return r;
}

std::optional<Eigen::Vector2d> toPixel(const Eigen::Matrix4d& worldToClip, int width, int height,
                                       const Eigen::Vector3f& world) {
  const Eigen::Vector4d c = worldToClip * Eigen::Vector4d(world.x(), world.y(), world.z(), 1.0);
  if (c.w() <= 1e-9) return std::nullopt;
  const double nx = c.x() / c.w(), ny = c.y() / c.w();
  return Eigen::Vector2d((nx + 1.0) * 0.5 * width, (1.0 - ny) * 0.5 * height);
}

std::optional<HandlePick> pickHandle(const SpotlightSet& set, int selected, const Eigen::Matrix4d& worldToClip,
                                     int width, int height, double x, double y, double radius) {
  std::optional<HandlePick> best;
  const auto handles = widgetHandles();
  for (std::size_t i = 0; i < set.size(); ++i)
    for (const BoxHandle& h : handles) {
      const auto px = toPixel(worldToClip, width, height, h.position(set.box(i)));
      if (!px) continue;
      const double d = std::hypot(px->x() - x, px->y() - y);
      if (d > radius) continue;
      const bool better = !best || d < best->pixels - 1e-9 ||
                          (std::abs(d - best->pixels) <= 1e-9 && int(i) == selected && int(best->box) != selected);
      if (better) best = HandlePick{i, h, d};
    }
  return best;
}

}  // namespace ghostlab::ui
