#pragma once
// The Filters tab's own state and requests (drawFiltersTab is declared in Panels.h): the
// parameter form edits the viewer's FilterParamsForm (core/analysis) in place; saving and
// loading a parameter file are left for the viewer (ui/app/EditorBinding), which reports
// the outcome in `message` and the log.
#include <string>

namespace ghostlab::ui {

struct FiltersTabState {
  char paramsPath[256] = "filter-params.json";
  std::string message;  // the last save's or load's outcome
  bool messageIsError = false;
};

struct FiltersTabEvents {
  bool save = false;  // write the picked filter's parameters to paramsPath
  bool load = false;  // read paramsPath into the form
};

}  // namespace ghostlab::ui
