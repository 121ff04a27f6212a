#pragma once
// The recently opened sources, newest first, kept in $XDG_CONFIG_HOME/ghostlab/recent.json
// (~/.config when unset). A file that cannot be read or written is not an error: the list
// starts empty and the reason goes to the log.
#include <string>
#include <vector>

namespace ghostlab::ui {

class RecentFiles {
 public:
  /// `file` empty = the default location; "-" = kept in memory only.
  explicit RecentFiles(std::string file = {});
  const std::vector<std::string>& items() const { return items_; }
  /// Moves `source` to the front (at most 12 kept) and saves; returns an error message or "".
  std::string add(const std::string& source);
  const std::string& loadError() const { return loadError_; }
  static std::string defaultFile();

 private:
  std::string file_;
  std::vector<std::string> items_;
  std::string loadError_;
};

}  // namespace ghostlab::ui
