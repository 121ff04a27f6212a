// ghostlab localize: cooperative mutual localization (seed 2) on a session, robots alone or
// cooperating; per-scan position and heading error against the truth.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "app/CommandRegistry.h"
#include "app/ProgressBar.h"
#include "core/mapping/CooperativeLocalizer.h"
#include "core/model/Session.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "io/SessionReader.h"

namespace ghostlab::app {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct LocalizeOptions {
  std::string session;
  std::string mode = "cooperative";
  int observer = 0;
  std::string anchoring = "observer";
  bool noRefine = false;
  bool json = false;
};

/// A session directory, or `sim:NAME[:SEED]` for a simulated team.
Session loadInput(const std::string& what, Progress* progress) {
  if (what.rfind("sim:", 0) == 0) {
    const io::SimulationRequest req = io::parseSimPath(what);
    return sim::simulate(req.spec, req.seed, progress);
  }
  if (!std::filesystem::is_directory(what))
    throw std::runtime_error(what + ": no such session directory (give a session folder or sim:NAME[:SEED])");
  return io::readSession(what, progress);
}

/// Cells of a dense grid over the room (or the cloud's bounds) at resolution r.
std::size_t denseCells(const Session& s, double r) {
  Eigen::Vector3d lo, hi;
  if (s.room) {
    lo.setZero();
    hi = s.room->size.cast<double>();
  } else {
    const Eigen::AlignedBox3f b = s.cloud().bounds();
    if (b.isEmpty()) return 0;
    lo = b.min().cast<double>();
    hi = b.max().cast<double>();
  }
  std::size_t n = 1;
  for (int a = 0; a < 3; ++a) n *= std::size_t(std::max(1.0, std::ceil((hi[a] - lo[a]) / r - 1e-9)));
  return n;
}

int runLocalize(const LocalizeOptions& o) {
  LocalizationParams params;
  if (!parseLocalizationMode(o.mode, params.mode)) {
    std::fprintf(stderr, "ghostlab localize: --mode must be single or cooperative, not '%s'\n", o.mode.c_str());
    return kBadInput;
  }
  params.observer = o.observer;
  if (!parseAnchoring(o.anchoring, params.anchoring)) {
    std::fprintf(stderr, "ghostlab localize: --anchoring must be observer or truth_starts, not '%s'\n",
                 o.anchoring.c_str());
    return kBadInput;
  }
  params.refinement.enabled = !o.noRefine;
  Progress progress;
  Session session;
  try {
    ProgressBar bar(progress, "loading " + o.session);
    session = loadInput(o.session, &progress);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostlab: %s\n", e.what());
    return kBadInput;
  }
  LocalizationReport rep;
  try {
    ProgressBar bar(progress, std::string("localizing (") + toString(params.mode) + ")");
    rep = localize(session, params, &progress);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ghostlab: %s: %s\n", o.session.c_str(), e.what());
    return kBadInput;
  }
  applyLocalization(session, rep);
  const OccupancyList list = buildOccupancyList(session, params.resolution, params.occupancy);
  const std::size_t dense = denseCells(session, params.resolution);

  if (o.json) {
    nlohmann::json j;
    j["session"] = session.name;
    j["mode"] = toString(rep.mode);
    j["observer"] = params.observer;
    j["anchoring"] = toString(rep.anchoring);
    j["has_truth"] = rep.hasTruth;
    j["evaluated_scans"] = rep.evaluated;
    j["mean_position_error_m"] = rep.meanPositionError;
    j["median_position_error_m"] = rep.medianPositionError;
    j["max_position_error_m"] = rep.maxPositionError;
    j["mean_heading_error_deg"] = rep.meanHeadingError * kDeg;
    j["mean_odometry_error_m"] = rep.meanOdometryError;
    j["sequential"] = {{"mean_position_error_m", rep.meanSequentialError},
                       {"mean_heading_error_deg", rep.meanSequentialHeadingError * kDeg}};
    if (rep.refined) {
      std::map<std::string, int> kinds;
      for (const PoseConstraint& c : rep.refinement.graph.constraints) ++kinds[toString(c.kind)];
      j["refinement"] = {{"rounds", rep.refinement.rounds},
                         {"seconds", rep.refinement.seconds},
                         {"solve_seconds", rep.refinement.solution.seconds},
                         {"map_disagreement", rep.refinement.disagreement},
                         {"graph_error", rep.refinement.graphError},
                         {"constraints", kinds}};
    }
    j["histogram"] = {{"bin_width_m", rep.binWidth}, {"counts", rep.histogram}};
    j["sightings"] = rep.sightings;
    j["associated_sightings"] = rep.associated;
    j["mutual_detections"] = rep.mutualDetections;
    j["occupancy_list"] = {{"resolution_m", params.resolution},
                           {"cells", list.size()},
                           {"occupied_cells", list.occupiedCount()},
                           {"dense_grid_cells", dense}};
    nlohmann::json scans = nlohmann::json::array();
    for (const ScanLocalization& sc : rep.scans) {
      nlohmann::json e = {{"frame", sc.frame},         {"robot", sc.robot},
                          {"stamp", sc.stamp},         {"fix", toString(sc.fix)},
                          {"score", sc.score},         {"x", sc.pose.x},
                          {"y", sc.pose.y},            {"theta_deg", sc.pose.theta * kDeg}};
      if (sc.partner >= 0) e["partner"] = sc.partner;
      if (rep.refined) e["sequential"] = {{"x", sc.sequential.x}, {"y", sc.sequential.y}, {"theta_deg", sc.sequential.theta * kDeg}};
      if (sc.truth) {
        e["position_error_m"] = sc.positionError;
        if (rep.refined) e["sequential_position_error_m"] = sc.sequentialPositionError;
        e["heading_error_deg"] = sc.headingError * kDeg;
        e["odometry_error_m"] = sc.odometryPositionError;
      }
      scans.push_back(e);
    }
    j["scans"] = scans;
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }

  std::printf("%s: %s localization, %zu scans of %zu robots (observer %d, anchoring %s)\n", session.name.c_str(),
              toString(rep.mode), rep.scans.size(), session.robots.size(), params.observer, toString(rep.anchoring));
  std::printf("%6s %5s %8s %-9s %5s %8s %8s %8s %9s %9s\n", "frame", "robot", "stamp", "fix", "score", "x", "y",
              "theta", "err_m", "err_deg");
  for (const ScanLocalization& sc : rep.scans) {
    std::printf("%6zu %5d %8.1f %-9s %5d %8.3f %8.3f %8.2f", sc.frame, sc.robot, sc.stamp, toString(sc.fix),
                sc.score, sc.pose.x, sc.pose.y, sc.pose.theta * kDeg);
    if (sc.truth) std::printf(" %9.3f %9.2f", sc.positionError, sc.headingError * kDeg);
    std::printf("\n");
  }
  std::printf("sightings %zu (%zu of team-mates), mutual detections %zu\n", rep.sightings, rep.associated,
              rep.mutualDetections);
  if (rep.hasTruth) {
    std::printf("position error over %zu scans: mean %.3f m, median %.3f m, max %.3f m; heading mean %.2f deg\n",
                rep.evaluated, rep.meanPositionError, rep.medianPositionError, rep.maxPositionError,
                rep.meanHeadingError * kDeg);
    std::printf("odometry alone: mean %.3f m\n", rep.meanOdometryError);
    if (rep.refined)
      std::printf("sequential placement (before the pose graph): mean %.3f m, heading %.2f deg; refined in %d rounds, %.2f s\n",
                  rep.meanSequentialError, rep.meanSequentialHeadingError * kDeg, rep.refinement.rounds,
                  rep.refinement.seconds);
    std::printf("error distribution (%.2f m bins):", rep.binWidth);
    for (std::size_t b = 0; b < rep.histogram.size(); ++b)
      if (rep.histogram[b]) std::printf(" %s%.2f:%zu", b + 1 == rep.histogram.size() ? ">=" : "<",
                                        b + 1 == rep.histogram.size() ? b * rep.binWidth : (b + 1) * rep.binWidth,
                                        rep.histogram[b]);
    std::printf("\n");
  } else {
    std::printf("no true poses in this session: errors not computed\n");
  }
  std::printf("occupancy list at %.2f m: %zu cells occupied (%zu touched) vs %zu in a dense grid\n",
              double(params.resolution), list.occupiedCount(), list.size(), dense);
  return kOk;
}

RegisterCommand reg("localize", 60, [](CLI::App& parent) -> std::function<int()> {
  auto opts = std::make_shared<LocalizeOptions>();
  CLI::App* c = parent.add_subcommand(
      "localize", "Mutual localization on the sub-ceiling cross-section: per-scan pose error, alone or cooperating");
  c->add_option("session", opts->session, "Session directory, or sim:NAME[:SEED] for a simulated team")->required();
  c->add_option("--mode", opts->mode, "single (each robot on its own map) or cooperative (shared map, sightings)")
      ->capture_default_str();
  c->add_option("--observer", opts->observer, "Robot whose frame the cooperative map is kept in")->capture_default_str();
  c->add_option("--anchoring", opts->anchoring,
                 "observer (only the observer's first pose is known; the default) or truth_starts (every robot's "
                 "first scan at its true start pose, borrowing the simulator's truth)")
      ->capture_default_str();
  c->add_flag("--no-refine", opts->noRefine, "Cooperative mode: keep the sequential placement (no team pose graph)");
  c->add_flag("--json", opts->json, "Print the report as JSON");
  return [opts] { return runLocalize(*opts); };
});

}  // namespace
}  // namespace ghostlab::app
