#pragma once
// The screen-space selection tools as the view drives them: rectangle, lasso and brush,
// fed pointer events in pixels (press, move, release, wheel, cancel) and turning them into
// a Selection, with no OpenGL. The UI forwards its mouse events and draws outline(); tests
// script the same events. Modifiers pick the mode for one gesture: Shift adds, Ctrl
// subtracts (otherwise the tool's mode applies).
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "core/select/Camera.h"
#include "core/select/DepthBuffer.h"
#include "core/select/PointSet.h"
#include "core/select/ScreenIndex.h"
#include "core/select/ScreenMask.h"
#include "core/select/ScreenSelection.h"
#include "core/select/Selection.h"

namespace ghostlab::select {

enum class ToolKind : std::uint8_t { Rectangle, Lasso, Brush };

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
};

struct PointerEvent {
  enum class Type : std::uint8_t { Press, Move, Release, Wheel, Cancel };
  Type type = Type::Move;
  Eigen::Vector2f pixel = Eigen::Vector2f::Zero();
  float wheel = 0;  // notches, positive = away from the user (grows the brush)
  Modifiers modifiers;

  static PointerEvent press(float x, float y, Modifiers m = {}) { return {Type::Press, {x, y}, 0, m}; }
  static PointerEvent move(float x, float y, Modifiers m = {}) { return {Type::Move, {x, y}, 0, m}; }
  static PointerEvent release(float x, float y, Modifiers m = {}) { return {Type::Release, {x, y}, 0, m}; }
  static PointerEvent scroll(float notches) { return {Type::Wheel, Eigen::Vector2f::Zero(), notches, {}}; }
  static PointerEvent cancel() { return {Type::Cancel, Eigen::Vector2f::Zero(), 0, {}}; }
};

struct ToolSettings {
  SelectMode mode = SelectMode::Replace;
  DepthTest depth = DepthTest::Through;
  VisibilityOptions visibility;
  float brushRadius = 20.0f;        // pixels
  float minBrushRadius = 1.0f, maxBrushRadius = 400.0f;
  float wheelFactor = 1.15f;        // radius scale per wheel notch
  float lassoSpacing = 2.0f;        // pixels between recorded lasso vertices
};

class SelectionTool {
 public:
  explicit SelectionTool(ToolKind kind) : kind_(kind) {}

  ToolKind kind() const { return kind_; }
  ToolSettings& settings() { return settings_; }
  const ToolSettings& settings() const { return settings_; }

  /// Feeds one event. `points` and `camera` are the view's at that moment (the camera
  /// does not move during a gesture). Returns true when `selection` changed. Throws
  /// std::invalid_argument when the selection's size differs from the point count.
  bool handle(const PointerEvent& event, const PointSet& points, const Camera& camera, Selection& selection);

  /// A gesture is in progress (between press and release).
  bool active() const { return active_; }
  /// What to draw: the rectangle's four corners, the lasso's vertices so far, or the
  /// brush disc's centre (a single vertex; radius in settings().brushRadius).
  const ScreenPolygon& outline() const { return outline_; }

 private:
  SelectMode modeFor(const Modifiers& m) const;
  /// One brush disc through the stroke's index; returns the points that changed.
  std::size_t brushDab(const Eigen::Vector2f& at, const Camera& camera, Selection& selection);

  ToolKind kind_;
  ToolSettings settings_;
  bool active_ = false;
  SelectMode gestureMode_ = SelectMode::Replace;
  Eigen::Vector2f start_ = Eigen::Vector2f::Zero(), last_ = Eigen::Vector2f::Zero();
  ScreenPolygon outline_;
  std::optional<ScreenIndex> strokeIndex_;  // the brush's, built once per stroke
};

}  // namespace ghostlab::select
