#include "ui/app/MapBinding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/mapping/BeaconDetector.h"
#include "core/mapping/CooperativeLocalizer.h"
#include "core/mapping/TeamPoseGraph.h"
#include "core/mapping/TeamRefinement.h"

namespace ghostlab::ui {

ScoreSurface scoreSurfaceOf(const Session& s, std::size_t frame, const HeightBand& band, double r, double halfMetres,
                            double halfAngle) {
  const Frame& f = s.frames().at(frame);
  std::vector<Eigen::Vector2i> cells;
  {
    // The map: the other frames' fused points in the band.
    std::vector<float> others;
    const auto& xyz = s.cloud().xyz;
    others.reserve(xyz.size());
    others.insert(others.end(), xyz.begin(), xyz.begin() + std::ptrdiff_t(3 * f.offset));
    others.insert(others.end(), xyz.begin() + std::ptrdiff_t(3 * (f.offset + f.count)), xyz.end());
    cells = crossSectionCells(others.data(), others.size() / 3, Eigen::Isometry3d::Identity(), band, r);
  }
  const CrossSectionGrid map = CrossSectionGrid::fromCells(cells, r);
  // The scan: its returns in the body frame (the robot's mount), those in the band.
  const std::vector<Eigen::Vector2d> scan = bodySectionPoints(s, frame, band);
  ScoreSurface out;
  out.frame = frame;
  out.resolution = r;
  out.window = SearchWindow::around(f.meta.estimate, halfMetres, halfAngle, r, M_PI / 180.0);
  out.result = searchDistribution(map, scan, out.window);
  for (int v : out.result.surface) out.maxScore = std::max(out.maxScore, v);
  return out;
}

void MapBinding::sessionChanged() {
  pending_.reset();
  tab.surface.reset();
  tab.sightings.clear();
  tab.sightingObservers.clear();
  tab.report.reset();
  tab.graph.reset();
  tab.solution = {};
  ++tab.graphRevision;
  tab.resolving = tab.resolved = tab.resolveRequested = false;
  tab.graphLines.clear();
  tab.hoveredConstraint = -1;
  tab.layers.reset();
  tab.message.clear();
  ++sessionEpoch_;
}

void MapBinding::applyPending(MapHost& host) {
  if (!pending_ || !host.session || host.jobs.busy()) return;
  LocalizationReport report = std::move(*pending_);
  pending_.reset();
  applyLocalization(*host.session, report);  // on the UI thread, no job reading: the scene shares the xyz
  char b[200];
  if (pendingResolved_) {
    const auto off = tab.graph ? std::count_if(tab.graph->constraints.begin(), tab.graph->constraints.end(),
                                               [](const PoseConstraint& c) { return !c.enabled; })
                               : 0;
    std::snprintf(b, sizeof b, "re-solved poses applied to %zu scans (%td constraints off)", report.scans.size(), off);
  } else {
    std::snprintf(b, sizeof b, "localization applied to %zu scans (%s)%s", report.scans.size(), toString(report.mode),
                  report.hasTruth ? "" : ", no truth to compare");
  }
  tab.message = b;
  host.log.info(tab.message);
  if (pendingResolved_) {
    tab.report = std::move(report);  // the graph and its switches stay
    tab.resolved = false;
  } else {
    tab.setReport(std::move(report));
  }
  pendingResolved_ = false;
  ++tab.epoch;  // the layers follow the moved cloud
  tab.surface.reset();
  if (host.reregistered) host.reregistered();
}

void MapBinding::resolveGraph(MapHost& host) {
  tab.resolveRequested = false;
  if (!tab.graph) return;
  tab.resolving = true;
  const std::uint64_t epoch = sessionEpoch_, revision = tab.graphRevision;
  const GraphSolveOptions options = LocalizationParams{}.refinement.solver;  // what the tab's localization used
  host.jobs.start("re-solve the pose graph",
                  [this, graph = *tab.graph, options, epoch, revision](Progress&) -> JobRunner::Apply {
                    GraphSolveResult solution = solve(graph, options);
                    return [this, solution = std::move(solution), epoch, revision]() mutable {
                      // A switch since (or a new session) has a newer re-solve coming, or none.
                      if (epoch != sessionEpoch_ || revision != tab.graphRevision || !tab.report) return;
                      tab.resolving = false;
                      tab.solution = std::move(solution);
                      if (tab.report->scans.size() == tab.solution.poses.size())
                        for (std::size_t i = 0; i < tab.solution.poses.size(); ++i)
                          tab.report->scans[i].pose = tab.solution.poses[i];
                      scoreLocalization(*tab.report);
                      tab.resolved = true;
                      char b[160];
                      std::snprintf(b, sizeof b, "pose graph re-solved in %.2f s (%d iterations)", tab.solution.seconds,
                                    tab.solution.iterations);
                      tab.message = b;
                    };
                  });
}

void MapBinding::afterPanels(MapHost& host) {
  applyPending(host);
  if (tab.resolveRequested) resolveGraph(host);
  if (tab.localizeRequested && tab.resolving) {
    tab.localizeRequested = false;
    tab.message = "the pose graph is being re-solved: apply when it is done";
  }
  if (tab.localizeRequested && tab.resolved && tab.report) {
    // "Apply localization" after a re-solve applies the re-solved poses (no new localization).
    tab.localizeRequested = false;
    pending_ = *tab.report;
    pendingResolved_ = true;
    tab.message = "applying the re-solved poses when the running jobs end";
    applyPending(host);
  }
  const bool ask = tab.surfaceRequested || tab.sightingsRequested || tab.localizeRequested;
  if (!ask) return;
  auto session = host.session;
  if (!session || session->frames().empty()) {
    host.log.warning("map: open a session first");
    tab.surfaceRequested = tab.sightingsRequested = tab.localizeRequested = false;
    return;
  }
  const std::uint64_t epoch = sessionEpoch_;
  if (tab.surfaceRequested) {
    const std::size_t frame = std::size_t(std::clamp(tab.scanFrame, 0, int(session->frames().size()) - 1));
    const HeightBand band = tab.band();
    const double r = tab.resolution, hm = tab.searchHalfMetres, ha = tab.searchHalfAngleDeg * M_PI / 180.0;
    host.jobs.start("score surface of scan " + std::to_string(frame),
                    [this, session, frame, band, r, hm, ha, epoch](Progress&) -> JobRunner::Apply {
                      auto sf = scoreSurfaceOf(*session, frame, band, r, hm, ha);
                      return [this, sf = std::move(sf), epoch]() mutable {
                        if (epoch == sessionEpoch_) tab.surface = std::move(sf);
                      };
                    });
  }
  if (tab.sightingsRequested) {
    host.jobs.start("beacon sightings", [this, session, epoch](Progress& p) -> JobRunner::Apply {
      std::vector<Sighting> all;
      std::vector<Pose2> observers;
      const std::size_t n = session->frames().size();
      for (std::size_t i = 0; i < n; ++i) {
        // Named after the team-mate believed nearest the beacon (within 1 m), as the localizer does.
        const FrameMeta& meta = session->frames()[i].meta;
        std::vector<Pose2> positions(session->robots.size(), Pose2{1e9, 1e9, 0});
        for (std::size_t r = 0; r < positions.size(); ++r)
          if (int(r) != meta.robot) session->estimatedPoseAt(int(r), meta.stamp, positions[r]);
        std::vector<Sighting> found = detectBeacons(*session, i);
        associateTargets(found, meta.estimate, positions, 1.0);
        for (Sighting& s : found) {
          all.push_back(s);
          observers.push_back(session->frames()[i].meta.estimate);
        }
        p.step(double(i + 1) / double(n));
      }
      return [this, all = std::move(all), observers = std::move(observers), epoch]() mutable {
        if (epoch != sessionEpoch_) return;
        tab.sightings = std::move(all);
        tab.sightingObservers = std::move(observers);
        tab.message = std::to_string(tab.sightings.size()) + " beacon sightings";
      };
    });
  }
  if (tab.localizeRequested) {
    LocalizationParams params;
    params.mode = tab.mode == 0 ? LocalizationMode::Single : LocalizationMode::Cooperative;
    params.band = tab.band();
    params.resolution = tab.resolution;
    params.anchoring = tab.anchoring == 1 ? Anchoring::TruthStarts : Anchoring::Observer;
    host.jobs.start(std::string("localize (") + toString(params.mode) + ")",
                    [this, session, params, epoch](Progress& p) -> JobRunner::Apply {
                      auto report = localize(*session, params, &p);
                      return [this, report = std::move(report), epoch]() mutable {
                        if (epoch != sessionEpoch_) return;
                        pending_ = std::move(report);  // applied once no job reads the session
                        pendingResolved_ = false;
                        tab.message = "localized; applying when the running jobs end";
                      };
                    });
  }
  tab.surfaceRequested = tab.sightingsRequested = tab.localizeRequested = false;
}

}  // namespace ghostlab::ui
