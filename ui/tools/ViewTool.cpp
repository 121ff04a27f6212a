#include "ui/tools/ViewTool.h"

namespace ghostlab::ui {

const char* toString(ViewTool t) {
  switch (t) {
    case ViewTool::Orbit: return "orbit";
    case ViewTool::Rectangle: return "rectangle";
    case ViewTool::Lasso: return "lasso";
    case ViewTool::Brush: return "brush";
    case ViewTool::Box: return "box";
  }
  return "orbit";
}

bool parseViewTool(const std::string& name, ViewTool& out) {
  for (ViewTool t : {ViewTool::Orbit, ViewTool::Rectangle, ViewTool::Lasso, ViewTool::Brush, ViewTool::Box})
    if (name == toString(t)) {
      out = t;
      return true;
    }
  return false;
}

bool screenToolKind(ViewTool t, select::ToolKind& out) {
  switch (t) {
    case ViewTool::Rectangle: out = select::ToolKind::Rectangle; return true;
    case ViewTool::Lasso: out = select::ToolKind::Lasso; return true;
    case ViewTool::Brush: out = select::ToolKind::Brush; return true;
    default: return false;
  }
}

const char* toString(select::SelectMode m) {
  switch (m) {
    case select::SelectMode::Replace: return "replace";
    case select::SelectMode::Add: return "add";
    case select::SelectMode::Subtract: return "subtract";
  }
  return "replace";
}

bool parseSelectMode(const std::string& name, select::SelectMode& out) {
  for (auto m : {select::SelectMode::Replace, select::SelectMode::Add, select::SelectMode::Subtract})
    if (name == toString(m)) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace ghostlab::ui
