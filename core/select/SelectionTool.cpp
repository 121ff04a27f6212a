#include "core/select/SelectionTool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostlab::select {

SelectMode SelectionTool::modeFor(const Modifiers& m) const {
  if (m.shift) return SelectMode::Add;
  if (m.ctrl) return SelectMode::Subtract;
  return settings_.mode;
}

std::size_t SelectionTool::brushDab(const Eigen::Vector2f& at, const Camera& camera, Selection& selection) {
  const ScreenMask disc = ScreenMask::disc(at, settings_.brushRadius, camera.viewport());
  // A replacing stroke cleared the selection at its press; its dabs add.
  return strokeIndex_->mark(disc, selection, gestureMode_ != SelectMode::Subtract);
}

bool SelectionTool::handle(const PointerEvent& e, const PointSet& points, const Camera& camera,
                           Selection& selection) {
  if (selection.size() != points.count)
    throw std::invalid_argument("selection tool: selection of " + std::to_string(selection.size()) +
                                " points for " + std::to_string(points.count) + " points");
  using T = PointerEvent::Type;
  switch (e.type) {
    case T::Wheel: {
      if (kind_ != ToolKind::Brush) return false;
      const float r = settings_.brushRadius * std::pow(settings_.wheelFactor, e.wheel);
      settings_.brushRadius = std::clamp(r, settings_.minBrushRadius, settings_.maxBrushRadius);
      return false;
    }
    case T::Cancel:
      active_ = false;
      outline_.clear();
      strokeIndex_.reset();
      return false;
    case T::Press: {
      active_ = true;
      gestureMode_ = modeFor(e.modifiers);
      start_ = last_ = e.pixel;
      outline_.clear();
      if (kind_ == ToolKind::Rectangle) {
        outline_ = {e.pixel, e.pixel, e.pixel, e.pixel};
        return false;
      }
      if (kind_ == ToolKind::Lasso) {
        outline_.push_back(e.pixel);
        return false;
      }
      // Brush: the stroke's points are bucketed on screen once (the camera stays put),
      // visible ones only for a visible-only brush (depth buffer over the whole view).
      outline_ = {e.pixel};
      if (settings_.depth == DepthTest::VisibleOnly) {
        const DepthBuffer depth(points, camera, PixelRegion::whole(camera.viewport()), settings_.visibility);
        strokeIndex_.emplace(points, camera, &depth);
      } else {
        strokeIndex_.emplace(points, camera, nullptr);
      }
      const Selection before = selection;  // once a stroke
      if (gestureMode_ == SelectMode::Replace) selection.clear();
      brushDab(e.pixel, camera, selection);
      return !(selection == before);
    }
    case T::Move: {
      if (kind_ == ToolKind::Brush && !active_) {
        outline_ = {e.pixel};  // hover: where the disc would paint
        return false;
      }
      if (!active_) return false;
      if (kind_ == ToolKind::Rectangle) {
        outline_ = {start_, {e.pixel.x(), start_.y()}, e.pixel, {start_.x(), e.pixel.y()}};
        return false;
      }
      if (kind_ == ToolKind::Lasso) {
        if ((e.pixel - outline_.back()).norm() >= settings_.lassoSpacing) outline_.push_back(e.pixel);
        return false;
      }
      // Brush: dabs along the segment, half a radius apart, so a fast drag leaves no gaps.
      const float step = std::max(1.0f, 0.5f * settings_.brushRadius);
      const float len = (e.pixel - last_).norm();
      const int n = std::max(1, int(std::ceil(len / step)));
      std::size_t changed = 0;
      for (int k = 1; k <= n; ++k) changed += brushDab(last_ + (e.pixel - last_) * (float(k) / float(n)), camera, selection);
      last_ = e.pixel;
      outline_ = {e.pixel};
      return changed > 0;
    }
    case T::Release: {
      if (!active_) return false;
      active_ = false;
      if (kind_ == ToolKind::Brush) {
        outline_ = {e.pixel};
        const bool changed = e.pixel != last_ && brushDab(e.pixel, camera, selection) > 0;
        strokeIndex_.reset();
        return changed;
      }
      ScreenMask shape;
      if (kind_ == ToolKind::Rectangle) {
        shape = ScreenMask::rectangle(start_, e.pixel, camera.viewport());
      } else {
        if ((e.pixel - outline_.back()).norm() > 0) outline_.push_back(e.pixel);
        shape = ScreenMask::polygon(outline_, camera.viewport());
      }
      outline_.clear();
      const Selection hits = selectOnScreen(points, camera, shape, settings_.depth, settings_.visibility);
      const Selection before = selection;
      selection.combine(hits, gestureMode_);
      return !(selection == before);
    }
  }
  return false;
}

}  // namespace ghostlab::select
