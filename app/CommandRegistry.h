#pragma once
// Subcommands register themselves here from their own file (app/cmd_*.cpp), so adding a
// command touches one file. Each registration adds its CLI11 subcommand and the callback
// that runs it; the callback returns the process exit code.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace ghostlab::app {

/// Builds the subcommand on `parent` and returns the function that runs it after parsing.
using CommandSetup = std::function<std::function<int()>(CLI::App& parent)>;

struct CommandEntry {
  std::string name;
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<CommandEntry>& commandRegistry();

struct RegisterCommand {
  RegisterCommand(std::string name, int order, CommandSetup setup) {
    commandRegistry().push_back({std::move(name), order, std::move(setup)});
  }
};

/// Exit codes shared by every subcommand.
enum ExitCode : int { kOk = 0, kFailure = 1, kBadInput = 2 };

}  // namespace ghostlab::app
