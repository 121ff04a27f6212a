// ghostlab eval SESSION [--filters LIST|all] [--labels truth|hand] [--json]: the paper-style
// table (rows = metrics, columns = filters, as in seed 1's Tables 2 and 4).
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/CommandRegistry.h"
#include "app/FamilyReport.h"
#include "core/filters/FilterRegistry.h"
#include "core/metrics/FilterEvaluation.h"
#include "io/EvaluationJson.h"
#include "io/FilterParamsReader.h"
#include "io/SessionSource.h"

namespace ghostlab::app {
namespace {

struct EvalOptions {
  std::string session;
  std::string filters = "all";
  std::string labels = "truth";
  bool json = false;
  int iterations = 1000;
  double threshold = 0.01;
  std::uint64_t seed = 1;
  std::string family;
  bool noIds = false;
  bool bothLayouts = false;
  bool perSeed = false;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int run(const EvalOptions& o) {
  if (!o.family.empty()) {
    FamilyReportOptions f;
    f.range = o.family;
    if (o.filters != "all") f.filters = splitList(o.filters);
    f.unnamed = o.noIds || o.bothLayouts;
    f.named = !o.noIds;
    f.json = o.json;
    f.perSeed = o.perSeed;
    return runFamilyReport(f);
  }
  if (o.session.empty()) {
    std::fprintf(stderr, "ghostlab eval: give a session or --family A-B\n");
    return kBadInput;
  }
  const Session session = io::loadSession(o.session);
  const LabelLayer* truth = nullptr;
  if (o.labels == "truth") {
    if (!session.hasTruth()) {
      std::fprintf(stderr, "ghostlab eval: %s has no ground-truth labels (try --labels hand)\n", o.session.c_str());
      return kBadInput;
    }
    truth = &session.truth();
  } else {
    if (!session.hasHandLabels()) {
      std::fprintf(stderr, "ghostlab eval: %s has no hand labels (try --labels truth)\n", o.session.c_str());
      return kBadInput;
    }
    truth = &session.handLabels();
  }
  std::vector<std::unique_ptr<Filter>> filters;
  for (const auto& spec : (o.filters == "all" ? evaluatedFilterNames() : splitList(o.filters)))
    filters.push_back(io::filterFromSpec(spec));
  if (filters.empty()) {
    std::fprintf(stderr, "ghostlab eval: --filters names no filter\n");
    return kBadInput;
  }
  FloorPlaneParams plane;
  plane.fit.iterations = o.iterations;
  plane.fit.threshold = float(o.threshold);
  plane.fit.seed = o.seed;
  plane.up = session.up;
  const FloorPlaneStats before = measureFloorPlane(session.cloud(), nullptr, truth, plane);
  std::vector<FilterEvaluation> evs;
  for (const auto& f : filters) evs.push_back(evaluateFilter(session, *f, *truth, before, plane));

  const GhostCounts all = countGhosts(*truth, Mask(session.pointCount(), 1));
  if (o.json) {
    nlohmann::json j;
    j["session"] = o.session;
    j["labels"] = o.labels;
    j["points"] = session.pointCount();
    j["ghost_points"] = all.ghosts;
    j["static_points"] = all.others;
    j["unknown_points"] = all.unknown;
    j["plane_fit"] = {{"iterations", o.iterations}, {"threshold_m", o.threshold}, {"seed", o.seed},
                      {"sign", "error = a x + b y + c z - d with (a, b, c) pointing up: positive above the plane"}};
    j["filters"] = nlohmann::json::array();
    for (const auto& e : evs) {
      nlohmann::json f = io::evaluationJson(e);
      f["name"] = e.name;
      for (const auto& fl : filters)
        if (fl->name() == e.name && !fl->choices(session).empty()) f["choices"] = fl->choices(session);
      j["filters"].push_back(std::move(f));
    }
    std::cout << j.dump(2) << "\n";
    return kOk;
  }

  std::printf("%s: %zu points, %zu ghosts (%.2f %%), %zu static, %zu unknown (left out of the counts); labels: %s\n",
              o.session.c_str(), session.pointCount(), all.ghosts,
              session.pointCount() ? 100.0 * double(all.ghosts) / double(session.pointCount()) : 0.0, all.others,
              all.unknown, o.labels.c_str());
  std::printf("Floor plane before: mean error %+.2f mm (|e| %.2f mm), %.1f %% inliers, %.2f %% of them ghosts\n",
              before.meanErrorMm, before.meanAbsErrorMm, before.inlierPct, before.ghostInlierPct);
  std::printf("%-22s", "Metric");
  for (const auto& e : evs) std::printf(" %11s", e.name.c_str());
  std::printf("\n");
  auto row = [&](const char* name, auto get, const char* fmt = " %11.2f") {
    std::printf("%-22s", name);
    for (const auto& e : evs) std::printf(fmt, double(get(e)));
    std::printf("\n");
  };
  row("% Ghosts removed", [](const FilterEvaluation& e) { return e.counts.ghostsRemovedPct(); });
  row("% Other removed", [](const FilterEvaluation& e) { return e.counts.otherRemovedPct(); });
  row("% Imp. plane error", [](const FilterEvaluation& e) { return e.planeErrorImprovementPct; });
  row("% Imp. plane |error|", [](const FilterEvaluation& e) { return e.planeAbsErrorImprovementPct; });
  row("% Imp. plane inliers", [](const FilterEvaluation& e) { return e.planeInlierImprovementPct; });
  row("% Filtered", [](const FilterEvaluation& e) { return e.counts.filteredPct(); });
  row("Plane error after mm", [](const FilterEvaluation& e) { return e.after.meanErrorMm; }, " %+11.3f");
  row("Plane inliers after %", [](const FilterEvaluation& e) { return e.after.inlierPct; });
  row("Ghost inliers after %", [](const FilterEvaluation& e) { return e.after.ghostInlierPct; }, " %11.3f");
  row("SA", [](const FilterEvaluation& e) { return e.counts.sa(); });
  row("DA", [](const FilterEvaluation& e) { return e.counts.da(); });
  row("AA", [](const FilterEvaluation& e) { return e.counts.aa(); });
  row("HA", [](const FilterEvaluation& e) { return e.counts.ha(); });
  row("Seconds", [](const FilterEvaluation& e) { return e.seconds; }, " %11.4f");
  row("M points/s", [](const FilterEvaluation& e) { return e.pointsPerSecond / 1e6; }, " %11.1f");
  for (const auto& f : filters)
    if (const std::string c = f->choices(session); !c.empty()) std::printf("%s chose: %s\n", f->name().c_str(), c.c_str());
  return kOk;
}

const RegisterCommand reg("eval", 40, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<EvalOptions>();
  CLI::App* sub = parent.add_subcommand("eval", "Run ghost filters and measure them against the labels (paper Tables 2 and 4)");
  sub->add_option("session", opts->session, "Session path (dir, KTH folder, PCD, PLY) or sim:NAME[:SEED]");
  sub->add_option("--family", opts->family,
                  "Score the scenario family's seeds A-B instead of one session: a table per team kind (mean and "
                  "worst SA/DA/AA of each filter; default filters: all and 'recommended'). Tune on 1-99; "
                  "1000-1099 are held out");
  sub->add_flag("--no-ids", opts->noIds, "--family: score the logs as the benchmark layout gives them (no robot ids; robots inferred)");
  sub->add_flag("--both-layouts", opts->bothLayouts, "--family: score each seed as simulated and as the benchmark layout, in one run");
  sub->add_flag("--per-seed", opts->perSeed, "--family: one line per seed as well");
  sub->add_option("--filters", opts->filters, "Comma-separated filter names, presets or parameter files, or 'all'");
  sub->add_option("--labels", opts->labels, "Ground truth to score against")->check(CLI::IsMember({"truth", "hand"}));
  sub->add_flag("--json", opts->json, "Machine-readable output");
  sub->add_option("--ransac-iterations", opts->iterations, "Floor-plane RANSAC iterations")->check(CLI::PositiveNumber);
  sub->add_option("--ransac-threshold", opts->threshold, "Floor-plane inlier distance (m)")->check(CLI::PositiveNumber);
  sub->add_option("--seed", opts->seed, "Floor-plane RANSAC seed");
  return [opts] { return run(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
