#pragma once
// What to say for a first word that reads like a mistyped command ("simulte", "evaluate")
// rather than a path: the default command (the GUI) would report "no such file", and
// CLI11 "arguments were not expected" when words follow it (`ghostlab evaluate run1`).
#include <string>

namespace ghostlab::app {

/// "'WORD' is neither a file nor a command (the commands: ...)" for a word that is no
/// existing path, no command, no sim: source and all lower-case letters and '-'; ""
/// otherwise.
std::string notACommandHint(const std::string& word);

}  // namespace ghostlab::app
