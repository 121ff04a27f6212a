// ghostlab-bench [--json] [--filter REGEX] [--ui], run as `ghostlab bench ...`
// (app/cmd_bench.cpp): every benchmark of app/bench/*.cpp, each beside its named peer in
// the same run. Benchmarks named "<group>/<case>/ghostlab/..." and
// "<group>/<case>/peer:<what>/..." with the same trailing arguments are paired and their
// ratio printed. Names starting with "ui/" (the GUI's benchmarks, which need a render
// backend) run only with --ui, unless a --filter names them: a filter chooses among every
// row.
#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/HugePages.h"

namespace ghostlab::app {
namespace {

struct BenchOptions {
  bool json = false;
  bool ui = false;
  std::string filter;
  double minTime = 0;
};

struct Row {
  std::string name;
  double seconds = 0;         // real time per iteration
  double itemsPerSecond = 0;  // points/s when the benchmark counts items
  std::map<std::string, double> counters;  // every user counter, as printed
};

class Collector : public benchmark::ConsoleReporter {
 public:
  explicit Collector(bool quiet) : quiet_(quiet) {}
  bool ReportContext(const Context& c) override { return quiet_ ? true : ConsoleReporter::ReportContext(c); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      Row row;
      row.name = r.benchmark_name();
      row.seconds = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);  // (in the row's unit)
      if (auto it = r.counters.find("items_per_second"); it != r.counters.end()) row.itemsPerSecond = it->second;
      for (const auto& [name, counter] : r.counters) row.counters[name] = counter.value;
      rows.push_back(row);
    }
    if (!quiet_) ConsoleReporter::ReportRuns(runs);
  }
  std::vector<Row> rows;

 private:
  bool quiet_;
};

// "group/case/ghostlab/threads:2" -> key "group/case", role "ghostlab". Every peer row is
// paired with every ghostlab row of its key (each thread count of ours against the peer).
bool split(const std::string& name, std::string& key, std::string& role) {
  const auto a = name.find('/');
  if (a == std::string::npos) return false;
  const auto b = name.find('/', a + 1);
  if (b == std::string::npos) return false;
  const auto c = name.find('/', b + 1);
  role = name.substr(b + 1, c == std::string::npos ? std::string::npos : c - b - 1);
  key = name.substr(0, b);
  return true;
}

int run(const BenchOptions& o) {
  std::vector<std::string> args = {"ghostlab-bench"};
  std::string filter = o.filter;
  if (filter.empty()) filter = o.ui ? "." : "-^ui/";
  args.push_back("--benchmark_filter=" + filter);
  if (o.minTime > 0) args.push_back("--benchmark_min_time=" + std::to_string(o.minTime));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int argc = int(argv.size());
  benchmark::Initialize(&argc, argv.data());
  Collector rep(o.json);
  benchmark::RunSpecifiedBenchmarks(&rep);

  // Pair each ghostlab row with its peers.
  std::multimap<std::string, const Row*> ours;
  for (const Row& r : rep.rows) {
    std::string key, role;
    if (split(r.name, key, role) && role == "ghostlab") ours.emplace(key, &r);
  }
  nlohmann::json ratios = nlohmann::json::array();
  if (!o.json) std::printf("\n%-58s %14s %14s %10s\n", "GhostLab vs peer", "ours Mpts/s", "peer Mpts/s", "speed-up");
  for (const Row& r : rep.rows) {
    std::string key, role;
    if (!split(r.name, key, role) || role.rfind("peer", 0) != 0) continue;
    const auto [from, to] = ours.equal_range(key);
    for (auto it = from; it != to; ++it) {
    // Points per second when both count points (a peer may run on a subset), else time.
    const double ratio = it->second->itemsPerSecond > 0 && r.itemsPerSecond > 0
                             ? it->second->itemsPerSecond / r.itemsPerSecond
                             : (it->second->seconds > 0 ? r.seconds / it->second->seconds : 0.0);
    if (!o.json)
      std::printf("%-58s %14.1f %14.1f %9.1fx\n", (it->second->name + " vs " + role).c_str(),
                  it->second->itemsPerSecond / 1e6, r.itemsPerSecond / 1e6, ratio);
    ratios.push_back({{"benchmark", it->second->name}, {"peer", r.name}, {"ours_seconds", it->second->seconds},
                      {"peer_seconds", r.seconds}, {"ours_points_per_second", it->second->itemsPerSecond},
                      {"peer_points_per_second", r.itemsPerSecond}, {"speedup", ratio}});
    }
  }
  if (o.json) {
    nlohmann::json j;
    j["benchmarks"] = nlohmann::json::array();
    for (const Row& r : rep.rows)
      j["benchmarks"].push_back(
          {{"name", r.name}, {"seconds", r.seconds}, {"points_per_second", r.itemsPerSecond}, {"counters", r.counters}});
    j["ratios"] = ratios;
    std::cout << j.dump(2) << "\n";
  }
  benchmark::Shutdown();
  return 0;
}

}  // namespace
}  // namespace ghostlab::app

int main(int argc, char** argv) {
  using namespace ghostlab::app;
  reexecWithHugePages(argv);  // as `ghostlab` runs: what is measured is the tool's own behaviour
  BenchOptions o;
  CLI::App cli{"Benchmarks, each beside its peer (PCL, OctoMap, plain loops), 1 and 2 threads", "ghostlab bench"};
  cli.add_flag("--json", o.json, "Machine-readable output");
  cli.add_option("--filter", o.filter, "Regular expression selecting benchmarks (Google Benchmark syntax; '-RE' excludes)");
  cli.add_flag("--ui", o.ui, "Also run the GUI's benchmarks (names starting with ui/; a --filter chooses among every row)");
  cli.add_option("--min-time", o.minTime, "Minimum seconds per benchmark");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab bench: %s\n", e.what());
    return 1;
  }
}
