#pragma once
// The tools of the 3-D view's tool strip: orbit (the camera), and the selection tools
// rectangle, lasso, brush (screen space, core/select) and box (a 3-D box in the world).
#include <string>

#include "core/select/SelectionTool.h"

namespace ghostlab::ui {

enum class ViewTool { Orbit, Rectangle, Lasso, Brush, Box };

/// "orbit", "rectangle", "lasso", "brush", "box" (AppState's ToolState::tool).
const char* toString(ViewTool t);
/// False for any other name.
bool parseViewTool(const std::string& name, ViewTool& out);
/// The screen-space kind of a selection tool; false for orbit and box.
bool screenToolKind(ViewTool t, select::ToolKind& out);

/// "replace", "add", "subtract" (ToolState::mode).
const char* toString(select::SelectMode m);
bool parseSelectMode(const std::string& name, select::SelectMode& out);

}  // namespace ghostlab::ui
