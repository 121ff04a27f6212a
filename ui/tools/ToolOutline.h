#pragma once
// Draws the active tool over the 3-D view with ImGui's background draw list (over the
// scene, under the panels): the rectangle, the lasso path, the brush circle, and the 3-D
// box (being dragged, or the last one selected with) as its twelve projected edges.
#include "core/select/Camera.h"

namespace ghostlab::ui {

class LabelingTools;

/// `camera` is the selection camera (view pixels); `origin` is the view's top-left corner
/// in the window (where ImGui draws).
void drawToolOutline(const LabelingTools& tools, const select::Camera& camera, Eigen::Vector2f origin = {0, 0});

}  // namespace ghostlab::ui
