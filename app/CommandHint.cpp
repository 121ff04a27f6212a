#include "app/CommandHint.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "app/CommandRegistry.h"

namespace ghostlab::app {

std::string notACommandHint(const std::string& word) {
  if (word.empty() || word.rfind("sim:", 0) == 0) return {};
  std::error_code ec;
  if (std::filesystem::exists(word, ec)) return {};
  if (!std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::islower(c) || c == '-'; })) return {};
  std::vector<std::string> names;
  for (const auto& e : commandRegistry()) names.push_back(e.name);
  if (std::find(names.begin(), names.end(), word) != names.end()) return {};  // a command: its own errors
  std::sort(names.begin(), names.end());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "'" + word + "' is neither a file nor a command (the commands: " + list + "; `ghostlab --help` says more)";
}

}  // namespace ghostlab::app
