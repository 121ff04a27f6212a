#pragma once
// Draws the active tool over the 3-D view with ImGui's background draw list (over the
// scene, under the panels): the rectangle, the lasso path, the brush circle, and the 3-D
// box (being dragged, or the last one selected with) as its twelve projected edges.
#include "core/select/Camera.h"

namespace ghostlab::ui {

class LabelingTools;

void drawToolOutline(const LabelingTools& tools, const select::Camera& camera);

}  // namespace ghostlab::ui
