// ghostlab simulate: run a named team scenario (or a scenario file) and write the session.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/CommandRegistry.h"
#include "app/ProgressBar.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"
#include "io/KthLayout.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"

namespace ghostlab::app {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::uint64_t seed = 1;
  std::string format = "session";
  std::string out;
  bool list = false;
  bool seedGiven = false;
  bool robotIds = false;
};

int runSimulate(const SimulateOptions& o) {
  if (o.list) {
    for (const auto& n : io::scenarioNames()) std::printf("%s\n", n.c_str());
    std::printf("%s\n", sim::familyDescription().c_str());
    return kOk;
  }
  if (o.scenario.empty() || o.out.empty()) {
    std::fprintf(stderr, "ghostlab simulate: --scenario and -o are required (see --help; --list names the scenarios)\n");
    return kBadInput;
  }
  sim::ScenarioSpec spec;
  try {
    spec = io::loadScenario(o.scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  std::uint64_t seed = o.seed;
  if (std::uint64_t familySeed = 0; !o.seedGiven && io::parseFamilyName(o.scenario, familySeed)) seed = familySeed;
  Progress progress;
  const auto t0 = std::chrono::steady_clock::now();
  Session session;
  {
    ProgressBar bar(progress, "simulating " + spec.name);
    session = sim::simulate(spec, seed, &progress);
  }
  const double simSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    ProgressBar bar(progress, "writing " + o.out);
    if (o.format == "kth") io::writeKth(session, o.out, &progress, o.robotIds);
    else io::writeSession(session, o.out, &progress);
  }
  for (const std::string& n : spec.notes) std::printf("%s\n", n.c_str());
  std::printf("%s: %zu robots, %zu frames, %zu points (%zu ghosts) in %.2f s -> %s\n", spec.name.c_str(),
              session.robots.size(), session.frames().size(), session.pointCount(),
              session.truth().countGhosts(), simSeconds, o.out.c_str());
  return kOk;
}

RegisterCommand reg("simulate", 10, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<SimulateOptions>();
  CLI::App* c = parent.add_subcommand("simulate", "Simulate a robot team in a confined room and write its session log");
  c->add_option("--scenario", opts->scenario, "Scenario name (see --list) or a scenario JSON file");
  c->add_option("--seed", opts->seed, "Random seed; the same seed gives the same session (family:SEED: SEED unless given)")
      ->capture_default_str();
  c->add_option("--format", opts->format, "Output layout: session (GhostLab session log) or kth (KTH DynamicMap benchmark)")
      ->check(CLI::IsMember({"session", "kth"}))
      ->capture_default_str();
  c->add_option("-o,--output", opts->out, "Output directory");
  c->add_flag("--list", opts->list, "List the named scenarios and the scenario family, and exit");
  c->add_flag("--robot-ids", opts->robotIds, "kth: also write robot_ids.txt, each scan's robot (io/FORMATS.md)");
  return [opts, c] {
    opts->seedGiven = c->count("--seed") > 0;
    return runSimulate(*opts);
  };
});

}  // namespace
}  // namespace ghostlab::app
