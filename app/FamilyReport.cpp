#include "app/FamilyReport.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/CommandRegistry.h"
#include "app/ProgressBar.h"
#include "core/filters/FilterRegistry.h"
#include "core/metrics/FamilyEvaluation.h"
#include "io/FilterParamsReader.h"

namespace ghostlab::app {

namespace {

bool parseRange(const std::string& s, std::uint64_t& a, std::uint64_t& b) {
  const auto dash = s.find('-');
  const std::string x = s.substr(0, dash), y = dash == std::string::npos ? x : s.substr(dash + 1);
  auto whole = [](const std::string& t, std::uint64_t& out) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoull(t);
    return true;
  };
  return whole(x, a) && whole(y, b) && a <= b;
}

nlohmann::json scoresJson(const FamilySummary::Scores& s) {
  return {{"mean_sa", s.meanSa}, {"mean_da", s.meanDa}, {"mean_aa", s.meanAa}, {"worst_sa", s.worstSa},
          {"worst_da", s.worstDa}, {"worst_aa", s.worstAa}, {"worst_aa_seed", s.worstAaSeed}};
}

}  // namespace

int runFamilyReport(const FamilyReportOptions& o) {
  std::uint64_t first = 0, last = 0;
  if (!parseRange(o.range, first, last)) {
    std::fprintf(stderr, "ghostlab eval: --family '%s': expected A-B (whole numbers, A <= B) or A\n", o.range.c_str());
    return kBadInput;
  }
  std::vector<std::string> names = o.filters;
  if (names.empty()) {
    names = evaluatedFilterNames();
    names.push_back("recommended");
  }
  std::vector<std::unique_ptr<Filter>> filters;
  for (const std::string& n : names) filters.push_back(io::filterFromSpec(n));
  FamilyEvaluationOptions eo;
  eo.named = o.named;
  eo.unnamed = o.unnamed;
  Progress progress;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<FamilySeedResult> all;
  {
    ProgressBar bar(progress, "family " + o.range);
    all = evaluateFamily(first, last, filters, eo, &progress);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json layouts = nlohmann::json::object();
  for (const bool unnamed : {false, true}) {
    if (unnamed ? !o.unnamed : !o.named) continue;
    std::vector<FamilySeedResult> results;
    for (const FamilySeedResult& r : all)
      if (r.unnamed == unnamed) results.push_back(r);
    const FamilyTable table = summarizeFamily(results, filters.size());
    // The calibration per team kind: each seed's first filter that chose something.
    std::map<int, std::vector<std::string>> choices;
    for (const FamilySeedResult& r : results)
      if (!r.notes.empty()) choices[int(r.team)].push_back("seed " + std::to_string(r.seed) + " " + r.notes.front());

    if (o.json) {
      nlohmann::json j;
      j["family"] = o.range;
      j["layout"] = unnamed ? "benchmark (no robot ids, robots inferred)" : "simulated (robot ids)";
      j["filters"] = names;
      j["seconds"] = secs;
      auto summaryJson = [&](const FamilySummary& s) {
        nlohmann::json t;
        t["seeds"] = s.seeds;
        if (unnamed) t["track_agreement"] = {{"mean", s.meanTrackAgreement}, {"worst", s.worstTrackAgreement}};
        for (std::size_t f = 0; f < names.size(); ++f) t["filters"][names[f]] = scoresJson(s.filters[f]);
        return t;
      };
      for (const FamilySummary& s : table.byTeam) j["teams"][sim::toString(s.team)] = summaryJson(s);
      j["all"] = summaryJson(table.all);
      j["seeds"] = nlohmann::json::array();
      for (const FamilySeedResult& r : results) {
        nlohmann::json s;
        s["seed"] = r.seed;
        s["team"] = sim::toString(r.team);
        s["robots"] = r.robots;
        s["inferred_robots"] = r.inferredRobots;
        s["track_agreement"] = r.trackAgreement;
        s["points"] = r.points;
        s["ghosts"] = r.ghosts;
        s["choices"] = r.notes;
        for (std::size_t f = 0; f < names.size(); ++f)
          s["filters"][names[f]] = {{"sa", r.counts[f].sa()}, {"da", r.counts[f].da()}, {"aa", r.counts[f].aa()},
                                    {"seconds", r.seconds[f]}};
        j["seeds"].push_back(std::move(s));
      }
      layouts[unnamed ? "benchmark" : "simulated"] = std::move(j);
      continue;
    }

    std::printf("family %s: %zu seeds in %.1f s, %s\n", o.range.c_str(), results.size(), secs,
                unnamed ? "as benchmark-layout logs (no robot ids; robots inferred from pose continuity)"
                          : "as simulated (robot ids known)");
    if (o.perSeed)
      for (const FamilySeedResult& r : results) {
        std::printf("seed %-5llu %-6s %d robots (%d found, %.1f %%) %8zu points %6zu ghosts |", (unsigned long long)r.seed,
                    sim::toString(r.team), r.robots, r.inferredRobots, 100.0 * r.trackAgreement, r.points, r.ghosts);
        for (std::size_t f = 0; f < names.size(); ++f) std::printf(" %s %.1f", names[f].c_str(), r.counts[f].aa());
        std::printf("\n");
      }
    auto print = [&](const char* title, const FamilySummary& s) {
      std::printf("\n%s: %zu seeds", title, s.seeds);
      if (unnamed)
        std::printf("; robots inferred: %.2f %% of scans right on average, %.2f %% worst", 100.0 * s.meanTrackAgreement,
                    100.0 * s.worstTrackAgreement);
      std::printf("\n  %-14s %7s %7s %7s | %7s %7s %7s %s\n", "filter", "SA", "DA", "AA", "SA min", "DA min", "AA min",
                  "(seed)");
      for (std::size_t f = 0; f < names.size(); ++f) {
        const FamilySummary::Scores& c = s.filters[f];
        std::printf("  %-14s %7.2f %7.2f %7.2f | %7.2f %7.2f %7.2f (%llu)\n", names[f].c_str(), c.meanSa, c.meanDa,
                    c.meanAa, c.worstSa, c.worstDa, c.worstAa, (unsigned long long)c.worstAaSeed);
      }
    };
    for (const FamilySummary& s : table.byTeam) print(sim::toString(s.team), s);
    print("all", table.all);
    if (!choices.empty()) {
      std::printf("\nWhat the self-calibrating filters chose:\n");
      for (const auto& [team, lines] : choices) {
        std::printf("  %s:\n", sim::toString(sim::FamilyTeam(team)));
        for (const std::string& l : lines) std::printf("    %s\n", l.c_str());
      }
    }
    std::printf("\n");
  }
  if (o.json) {
    // One layout: its object; both: {"simulated": ..., "benchmark": ...}.
    if (layouts.size() == 1) std::cout << layouts.begin()->dump(2) << "\n";
    else std::cout << layouts.dump(2) << "\n";
  }
  return kOk;
}

}  // namespace ghostlab::app
