// ghostlab: the GUI when run with no subcommand, headless subcommands otherwise.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>

#include "app/CommandHint.h"
#include "app/CommandRegistry.h"
#include "app/HugePages.h"
#include "core/ThreadLimit.h"

namespace ghostlab::app {
std::vector<CommandEntry>& commandRegistry() {
  static std::vector<CommandEntry> entries;
  return entries;
}
/// Adds the GUI's own options (the path to open, --frames, --record, ...) to the top-level
/// command and returns what runs when no subcommand is given (app/gui_main.cpp).
std::function<int()> setupDefault(CLI::App& cli);
}  // namespace ghostlab::app

int main(int argc, char** argv) {
  using namespace ghostlab::app;
  reexecWithHugePages(argv);
  CLI::App cli{"GhostLab: find, label and filter mutual views (ghosts) in point clouds fused from robot teams"};
  cli.set_version_flag("--version", "ghostlab 0.1.0");
  cli.require_subcommand(0, 1);
  auto entries = commandRegistry();
  std::sort(entries.begin(), entries.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runs;
  for (auto& e : entries) {
    auto run = e.setup(cli);
    runs.emplace_back(cli.get_subcommand(e.name), std::move(run));
  }
  auto runDefault = setupDefault(cli);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // `ghostlab evaluate run1`: a mistyped command with its arguments reads as a path the
    // GUI was given too many words for; say what it is, as for the word alone.
    if (argc > 2 && argv[1][0] != '-' && e.get_exit_code() != 0) {
      if (const std::string hint = notACommandHint(argv[1]); !hint.empty()) {
        std::fprintf(stderr, "ghostlab: %s\n", hint.c_str());
        return kBadInput;
      }
    }
    return cli.exit(e);
  }
  try {
    // GHOSTLAB_THREADS=n caps TBB's parallel loops at n threads for the whole run.
    const auto threadLimit = ghostlab::limitThreads(ghostlab::threadLimitFromEnvironment());
    for (auto& [sub, run] : runs)
      if (sub && sub->parsed()) return run();
    return runDefault();
  } catch (const std::invalid_argument& e) {  // an option, a parameter, a name: the user's to fix
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {  // a file that cannot be read or written: the same
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kFailure;
  }
}
