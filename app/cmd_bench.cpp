// ghostlab bench ARGS: runs ghostlab-bench ARGS, the benchmark program built beside this
// one (app/bench/; kept out of this program for the libraries of its peers: see
// app/CMakeLists.txt). Every argument goes through as it is, --help included.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/CommandRegistry.h"
#include "io/AssetPaths.h"

namespace ghostlab::app {
namespace {

int run(const std::vector<std::string>& args) {
#if GHOSTLAB_BUILD_BENCH
  const std::string bench = (io::programFolder() / "ghostlab-bench").string();
  std::vector<std::string> argvStrings = {bench};
  argvStrings.insert(argvStrings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argvStrings) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(bench.c_str(), argv.data());
  throw std::runtime_error("bench: cannot run " + bench + ": " + std::strerror(errno) +
                           (errno == ENOENT ? " (build it: cmake --build BUILD --target ghostlab_bench)" : ""));
#else
  (void)args;
  throw std::invalid_argument("bench: this build has no benchmarks (configured with -DGHOSTLAB_BUILD_BENCH=OFF)");
#endif
}

const RegisterCommand reg("bench", 90, [](CLI::App& parent) -> std::function<int()> {
  CLI::App* sub = parent.add_subcommand(
      "bench", "Benchmarks, each beside its peer (PCL, OctoMap, plain loops), 1 and 2 threads (`ghostlab bench --help`)");
  sub->set_help_flag();   // --help is the benchmark program's
  sub->prefix_command();  // everything after `bench` goes to it unparsed
  return [sub] { return run(sub->remaining()); };
});

}  // namespace
}  // namespace ghostlab::app
