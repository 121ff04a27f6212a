#include "core/metrics/FamilyEvaluation.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "core/analysis/UnnamedLog.h"
#include "core/sim/TeamSimulator.h"

namespace ghostlab {

std::vector<FamilySeedResult> evaluateFamily(std::uint64_t first, std::uint64_t last,
                                             const std::vector<std::unique_ptr<Filter>>& filters,
                                             const FamilyEvaluationOptions& options, Progress* progress) {
  if (last < first) return {};
  const std::size_t n = std::size_t(last - first + 1);
  const bool both = options.named && options.unnamed;
  std::vector<FamilySeedResult> out(both ? 2 * n : n);
  std::atomic<std::size_t> done{0};
  auto score = [&](FamilySeedResult& r, const Session& session) {
    r.points = session.pointCount();
    r.ghosts = session.truth().countGhosts();
    for (const auto& f : filters) {
      const auto t0 = std::chrono::steady_clock::now();
      const Mask keep = f->run(session);
      r.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      r.counts.push_back(countGhosts(session.truth(), keep));
      const std::string c = f->choices(session);
      if (!c.empty()) r.notes.push_back(f->name() + ": " + c);
    }
  };
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    // Isolated: a thread waiting inside this seed's parallel loops must not pick up another
    // seed (that would hold two more sessions in memory).
    tbb::this_task_arena::isolate([&] {
      const std::uint64_t seed = first + i;
      const sim::FamilyDraw draw = sim::drawFamily(seed);
      Session session = sim::simulate(draw.spec, seed);
      auto start = [&](FamilySeedResult& r, bool unnamed) {
        r.seed = seed;
        r.unnamed = unnamed;
        r.team = draw.team;
        r.robots = int(draw.spec.robots.size());
        r.inferredRobots = r.robots;
      };
      if (options.named) {
        FamilySeedResult& r = out[i];
        start(r, false);
        score(r, session);
      }
      if (options.unnamed) {
        FamilySeedResult& r = out[both ? n + i : i];
        start(r, true);
        const std::vector<int> truth = robotOfFrames(session);
        ScanTracks tracks;
        session = asUnnamedLog(session, &tracks);
        r.inferredRobots = tracks.robots;
        r.trackAgreement = trackAgreement(tracks.robotOfScan, truth);
        score(r, session);
      }
    });
    const std::size_t d = done.fetch_add(1) + 1;
    if (progress) progress->step(double(d) / double(n));
  }, tbb::simple_partitioner());
  return out;
}

namespace {

FamilySummary summarize(const std::vector<const FamilySeedResult*>& rs, std::size_t filterCount, sim::FamilyTeam team) {
  FamilySummary s;
  s.team = team;
  s.seeds = rs.size();
  s.filters.resize(filterCount);
  if (rs.empty()) return s;
  s.worstTrackAgreement = 1.0;
  double agree = 0;
  for (const FamilySeedResult* r : rs) {
    agree += r->trackAgreement;
    s.worstTrackAgreement = std::min(s.worstTrackAgreement, r->trackAgreement);
    for (std::size_t f = 0; f < filterCount && f < r->counts.size(); ++f) {
      FamilySummary::Scores& sc = s.filters[f];
      const GhostCounts& c = r->counts[f];
      sc.meanSa += c.sa();
      sc.meanDa += c.da();
      sc.meanAa += c.aa();
      sc.worstSa = std::min(sc.worstSa, c.sa());
      sc.worstDa = std::min(sc.worstDa, c.da());
      if (c.aa() < sc.worstAa) {
        sc.worstAa = c.aa();
        sc.worstAaSeed = r->seed;
      }
    }
  }
  s.meanTrackAgreement = agree / double(rs.size());
  for (FamilySummary::Scores& sc : s.filters) {
    sc.meanSa /= double(rs.size());
    sc.meanDa /= double(rs.size());
    sc.meanAa /= double(rs.size());
  }
  return s;
}

}  // namespace

FamilyTable summarizeFamily(const std::vector<FamilySeedResult>& results, std::size_t filterCount) {
  FamilyTable t;
  std::vector<const FamilySeedResult*> all;
  for (const FamilySeedResult& r : results) all.push_back(&r);
  for (int k = 0; k < sim::kFamilyTeamCount; ++k) {
    std::vector<const FamilySeedResult*> rs;
    for (const FamilySeedResult& r : results)
      if (int(r.team) == k) rs.push_back(&r);
    if (!rs.empty()) t.byTeam.push_back(summarize(rs, filterCount, sim::FamilyTeam(k)));
  }
  t.all = summarize(all, filterCount, sim::FamilyTeam::Mixed);
  return t;
}

}  // namespace ghostlab
