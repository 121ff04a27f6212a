#pragma once
// Where the window keeps what it remembers between runs (recent files, panel layout):
// $XDG_CONFIG_HOME/ghostlab/NAME, or ~/.config/ghostlab/NAME when XDG_CONFIG_HOME is unset.
#include <string>

namespace ghostlab::ui {

/// The path of the config file `name`; "" when neither XDG_CONFIG_HOME nor HOME is set.
std::string userConfigFile(const char* name);

}  // namespace ghostlab::ui
