#pragma once
// The window's panel layout between runs: which panels are open and how wide the side
// panels are, kept as the UI state's "panels" object in userConfigFile("layout.json").
// Like the recent files, a file that cannot be read or written is no error: the window
// starts from the default layout and the reason goes to the Log.
#include <optional>
#include <string>

#include "ui/state/AppState.h"

namespace ghostlab::ui {

std::string defaultPanelLayoutFile();
/// The layout saved in `file`; nullopt when there is none or it is bad (then `error` says
/// why, naming the file).
std::optional<PanelsOpen> readPanelLayout(const std::string& file, std::string& error);
/// Writes `panels` to `file` atomically (its folder made when missing); "" or the reason.
std::string writePanelLayout(const std::string& file, const PanelsOpen& panels);

}  // namespace ghostlab::ui
