#include "core/mapping/CooperativeLocalizer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/mapping/FastPoseSearch.h"
#include "core/mapping/PoseLocus.h"
#include "core/mapping/PoseSearch.h"
#include "core/model/Session.h"

namespace ghostlab {

const char* toString(LocalizationMode m) { return m == LocalizationMode::Single ? "single" : "cooperative"; }

bool parseLocalizationMode(const std::string& s, LocalizationMode& out) {
  if (s == "single") out = LocalizationMode::Single;
  else if (s == "cooperative") out = LocalizationMode::Cooperative;
  else return false;
  return true;
}

const char* toString(Anchoring a) { return a == Anchoring::Observer ? "observer" : "truth_starts"; }

bool parseAnchoring(const std::string& s, Anchoring& out) {
  if (s == "observer") out = Anchoring::Observer;
  else if (s == "truth_starts") out = Anchoring::TruthStarts;
  else return false;
  return true;
}

const char* toString(PoseFix f) {
  switch (f) {
    case PoseFix::Anchor: return "anchor";
    case PoseFix::Search: return "search";
    case PoseFix::Odometry: return "odometry";
    case PoseFix::SeenBy: return "seen_by";
    case PoseFix::Seeing: return "seeing";
    case PoseFix::Mutual: return "mutual";
  }
  return "?";
}

namespace {

std::vector<Eigen::Vector2d> sectionPoints(const Session& s, std::size_t frame, const HeightBand& band) {
  return bodySectionPoints(s, frame, band);
}

void insertFrame(OccupancyList& list, const Session& s, std::size_t frame, const Eigen::Isometry3d& sensorPose) {
  const Frame& f = s.frames()[frame];
  const Eigen::Isometry3f sensor = sensorPose.cast<float>();
  std::vector<float> world(f.localXyz.size());
  for (std::size_t i = 0; i < f.count; ++i) {
    const Eigen::Vector3f w = sensor * Eigen::Map<const Eigen::Vector3f>(f.localXyz.data() + 3 * i);
    world[3 * i] = w.x();
    world[3 * i + 1] = w.y();
    world[3 * i + 2] = w.z();
  }
  list.insertScan(sensor.translation(), world.data(), f.count);
}

struct Placement {
  Pose2 pose;
  PoseFix fix;
  int score;
  int partner = -1;
};

class Localizer {
 public:
  explicit Localizer(const LocalizationParams& p) : p_(p) {}

  /// Exhaustive search about the prediction; the prediction when the match is weak.
  Placement search(const CrossSectionGrid& grid, const std::vector<Eigen::Vector2d>& scan, const Pose2& pred) const {
    if (grid.width() == 0 || scan.empty()) return {pred, PoseFix::Odometry, 0};
    const SearchWindow w = SearchWindow::around(pred, p_.searchHalfMetres, p_.searchHalfAngle, p_.resolution, p_.angleStep);
    const SearchResult r = searchFast(grid, scan, w);
    if (r.best.score < p_.minScore) return {pred, PoseFix::Odometry, r.best.score};
    return {p_.subCell ? subCell(grid, scan, r.best.pose) : r.best.pose, PoseFix::Search, r.best.score};
  }

  /// The grid search moves in whole cells; within +-half a cell and +-one heading step of
  /// its best pose, the centre of the poses that keep the best score locates it finer.
  Pose2 subCell(const CrossSectionGrid& grid, const std::vector<Eigen::Vector2d>& scan, const Pose2& at) const {
    const double h = 0.5 * p_.resolution, dx = h / 5, dth = p_.angleStep / 4;
    int best = -1;
    double sx = 0, sy = 0, st = 0;
    int n = 0;
    for (int a = -4; a <= 4; ++a)
      for (int j = -5; j <= 5; ++j)
        for (int i = -5; i <= 5; ++i) {
          const Pose2 q{at.x + i * dx, at.y + j * dx, at.theta + a * dth};
          const int s = scoreAtPose(grid, scan, q);
          if (s < best) continue;
          if (s > best) {
            best = s;
            sx = sy = st = 0;
            n = 0;
          }
          sx += q.x;
          sy += q.y;
          st += a * dth;
          ++n;
        }
    return {sx / n, sy / n, Pose2::wrapAngle(at.theta + st / n)};
  }

  /// A robot's first scan with no anchor and no prediction: a mutual detection with a
  /// placed robot (matched by range) when the map supports it; else the best of the
  /// sighting loci over every heading, or a search over the whole map, when it scores at
  /// least firstScanMinScore; else the best mutual or locus pose found.
  Placement placeFirst(const CrossSectionGrid& grid, const std::vector<Eigen::Vector2d>& scan,
                       const std::vector<std::vector<Sighting>>& raw, const std::vector<std::optional<Pose2>>& placed,
                       const std::vector<std::size_t>& frameOf, std::size_t noFrame, std::size_t r) const {
    std::optional<Placement> mutualBest, sweptBest;
    auto consider = [&](std::optional<Placement>& best, const Pose2& q, PoseFix fix, int partner) {
      const int score = grid.width() ? scoreAtPose(grid, scan, q) : 0;
      if (!best || score > best->score) best = Placement{q, fix, score, partner};
    };
    for (std::size_t sIdx = 0; sIdx < placed.size(); ++sIdx) {
      if (sIdx == r || !placed[sIdx] || frameOf[sIdx] >= noFrame) continue;
      const Pose2& sp = *placed[sIdx];
      for (const Sighting& x : raw[sIdx]) {  // S sees something: is it r?
        for (const Sighting& y : raw[r])
          if (std::abs(x.range - y.range) <= p_.mutual.maxRangeGap)
            consider(mutualBest, locusFromMutual(sp, x, y).fixed, PoseFix::Mutual, int(sIdx));
        for (const Pose2& q : locusFromSeenBy(sp, x).sample(p_.angleStep)) consider(sweptBest, q, PoseFix::SeenBy, int(sIdx));
      }
      for (const Sighting& y : raw[r])  // r sees something: is it S?
        for (const Pose2& q : locusFromSeeing(sp, y).sample(p_.angleStep)) consider(sweptBest, q, PoseFix::Seeing, int(sIdx));
    }
    auto finish = [&](Placement pl) {
      if (grid.width() && p_.subCell && pl.fix != PoseFix::Mutual && pl.score >= p_.minScore)
        pl.pose = subCell(grid, scan, pl.pose);
      return pl;
    };
    if (mutualBest && mutualBest->score >= p_.minScore) return finish(*mutualBest);
    if (sweptBest && sweptBest->score >= p_.firstScanMinScore) return finish(*sweptBest);
    if (grid.width() && !scan.empty()) {
      const double r0 = p_.resolution;
      const Pose2 centre{(grid.originX() + 0.5 * grid.width()) * r0, (grid.originY() + 0.5 * grid.height()) * r0, 0};
      const SearchWindow w =
          SearchWindow::around(centre, 0.5 * std::max(grid.width(), grid.height()) * r0, M_PI, r0, p_.angleStep);
      const SearchResult res = searchFast(grid, scan, w);
      if (res.best.score >= p_.firstScanMinScore) return finish({res.best.pose, PoseFix::Search, res.best.score});
    }
    if (mutualBest) return *mutualBest;
    if (sweptBest) return *sweptBest;
    return {Pose2{}, PoseFix::Odometry, 0};
  }

  /// Best-scoring pose of the locus within the search window about the prediction.
  std::optional<Placement> alongLocus(const CrossSectionGrid& grid, const std::vector<Eigen::Vector2d>& scan,
                                      const Pose2& pred, const PoseLocus& locus, PoseFix fix, int partner) const {
    std::optional<Placement> best;
    double bestDist = 0;
    for (const Pose2& q : locus.sample(p_.angleStep)) {
      if (std::abs(Pose2::wrapAngle(q.theta - pred.theta)) > p_.searchHalfAngle + 1e-9) continue;
      if (q.distanceTo(pred) > 2 * p_.searchHalfMetres) continue;
      const int score = grid.width() ? scoreAtPose(grid, scan, q) : 0;
      const double d = q.distanceTo(pred);
      if (!best || score > best->score || (score == best->score && d < bestDist)) {
        best = Placement{q, fix, score, partner};
        bestDist = d;
      }
    }
    // A fixed relative pose needs no map support; a swept locus does.
    if (best && fix != PoseFix::Mutual && best->score < p_.minScore) return std::nullopt;
    if (best && grid.width() && p_.subCell && best->score >= p_.minScore) best->pose = subCell(grid, scan, best->pose);
    // The sighting carries the placed robot's own error: let the map correct the locus
    // pose within a cell or two. The window's centre is the locus pose itself and wins ties.
    if (best && grid.width() && p_.refineHalfMetres > 0) {
      const SearchWindow w =
          SearchWindow::around(best->pose, p_.refineHalfMetres, p_.refineHalfAngle, p_.resolution, p_.angleStep);
      const SearchResult r = searchFast(grid, scan, w);
      if (r.best.score > best->score) {
        best->pose = r.best.pose;
        best->score = r.best.score;
      }
    }
    return best;
  }

 private:
  const LocalizationParams& p_;
};

}  // namespace

LocalizationReport localize(const Session& s, const LocalizationParams& p, Progress* progress) {
  const std::size_t nRobots = s.robots.size();
  if (p.observer < 0 || std::size_t(p.observer) >= std::max<std::size_t>(nRobots, 1))
    throw std::invalid_argument("observer robot " + std::to_string(p.observer) + " is not in the session (" +
                                std::to_string(nRobots) + " robots)");
  if (!(p.resolution > 0)) throw std::invalid_argument("localization resolution must be > 0");

  LocalizationReport rep;
  rep.mode = p.mode;
  const auto& frames = s.frames();
  rep.scans.resize(frames.size());

  // Frames by time, then robot; instants group the frames taken together.
  std::vector<std::size_t> order(frames.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& ma = frames[a].meta;
    const auto& mb = frames[b].meta;
    return ma.stamp < mb.stamp || (ma.stamp == mb.stamp && ma.robot < mb.robot);
  });
  std::vector<std::vector<std::size_t>> instants;
  for (std::size_t fi : order) {
    if (instants.empty() || frames[fi].meta.stamp - frames[instants.back().front()].meta.stamp > 0.5)
      instants.emplace_back();
    instants.back().push_back(fi);
  }

  const bool coop = p.mode == LocalizationMode::Cooperative;
  std::vector<OccupancyList> maps(coop ? 1 : std::max<std::size_t>(nRobots, 1), OccupancyList(p.resolution, p.occupancy));
  std::vector<std::optional<Pose2>> last(nRobots), lastOdom(nRobots), dead(nRobots);
  Localizer loc(p);

  for (std::size_t ii = 0; ii < instants.size(); ++ii) {
    const auto& group = instants[ii];
    // Predictions (or anchors) of every robot scanning now.
    std::vector<std::optional<Pose2>> pred(nRobots), placedPose(nRobots);
    std::vector<std::size_t> frameOf(nRobots, frames.size());
    std::vector<bool> firstScan(nRobots, false);
    for (std::size_t fi : group) {
      const FrameMeta& m = frames[fi].meta;
      const std::size_t r = std::size_t(m.robot);
      frameOf[r] = fi;
      ScanLocalization& sc = rep.scans[fi];
      sc.frame = fi;
      sc.robot = m.robot;
      sc.stamp = m.stamp;
      sc.truth = m.truth;
      if (!last[r] && coop && p.anchoring == Anchoring::Observer && r != std::size_t(p.observer)) {
        firstScan[r] = true;  // placed from sightings or by search below
        sc.fix = PoseFix::Search;
      } else if (!last[r]) {
        const Pose2 anchor = m.truth ? *m.truth : m.estimate;
        sc.pose = sc.odometry = anchor;
        sc.fix = PoseFix::Anchor;
        placedPose[r] = anchor;
        pred[r] = anchor;
        dead[r] = anchor;
      } else {
        const Pose2 step = lastOdom[r]->between(m.odometry);
        pred[r] = last[r]->compose(step);
        dead[r] = dead[r]->compose(step);
        sc.odometry = *dead[r];
      }
    }
    auto place = [&](std::size_t r, const Placement& pl) {
      ScanLocalization& sc = rep.scans[frameOf[r]];
      sc.pose = pl.pose;
      sc.fix = pl.fix;
      sc.score = pl.score;
      sc.partner = pl.partner;
      placedPose[r] = pl.pose;
      if (!dead[r]) {  // a first scan placed without an anchor: dead reckoning starts here
        dead[r] = pl.pose;
        sc.odometry = pl.pose;
      }
    };

    if (!coop) {
      for (std::size_t fi : group) {
        const std::size_t r = std::size_t(frames[fi].meta.robot);
        if (placedPose[r]) continue;
        const CrossSectionGrid grid = CrossSectionGrid::fromCells(crossSectionCells(maps[r], p.band), p.resolution);
        place(r, loc.search(grid, sectionPoints(s, fi, p.band), *pred[r]));
      }
    } else {
      const CrossSectionGrid grid = CrossSectionGrid::fromCells(crossSectionCells(maps[0], p.band), p.resolution);
      std::vector<std::vector<Eigen::Vector2d>> scan(nRobots);
      for (std::size_t fi : group) scan[std::size_t(frames[fi].meta.robot)] = sectionPoints(s, fi, p.band);
      const std::size_t obs = std::size_t(p.observer);
      if (frameOf[obs] < frames.size() && !placedPose[obs]) place(obs, loc.search(grid, scan[obs], *pred[obs]));

      // First scans with no anchor: placed from the raw sightings of robots placed now, or
      // by a search over the whole map (with this instant's placed scans in it).
      if (std::any_of(firstScan.begin(), firstScan.end(), [](bool b) { return b; })) {
        std::vector<std::vector<Sighting>> raw(nRobots);
        for (std::size_t fi : group) raw[std::size_t(frames[fi].meta.robot)] = detectBeacons(s, fi, p.beacons);
        for (std::size_t r = 0; r < nRobots; ++r) {
          if (!firstScan[r] || placedPose[r]) continue;
          std::vector<Eigen::Vector2i> cells = crossSectionCells(maps[0], p.band);
          for (std::size_t q = 0; q < nRobots; ++q) {
            if (!placedPose[q] || frameOf[q] >= frames.size()) continue;
            const auto qc = cellsAtPose(scan[q], *placedPose[q], p.resolution);
            cells.insert(cells.end(), qc.begin(), qc.end());
          }
          const CrossSectionGrid g0 = CrossSectionGrid::fromCells(cells, p.resolution);
          place(r, loc.placeFirst(g0, scan[r], raw, placedPose, frameOf, frames.size(), r));
        }
      }

      // Sightings of this instant, named by the placed or predicted poses.
      std::vector<Pose2> believed(nRobots);
      for (std::size_t r = 0; r < nRobots; ++r)
        believed[r] = placedPose[r] ? *placedPose[r] : (pred[r] ? *pred[r] : (last[r] ? *last[r] : Pose2{1e6, 1e6, 0}));
      std::vector<Sighting> sightings;
      for (std::size_t fi : group) {
        auto found = detectBeacons(s, fi, p.beacons);
        const int r = frames[fi].meta.robot;
        associateTargets(found, believed[std::size_t(r)], believed, p.associationGate);
        for (const Sighting& x : found) {
          ++rep.sightings;
          if (x.target >= 0 && frameOf[std::size_t(x.target)] < frames.size()) {
            ++rep.associated;
            sightings.push_back(x);
          }
        }
      }
      const auto mutual = findMutualDetections(sightings, p.mutual);
      rep.mutualDetections += mutual.size();
      for (std::size_t k = 0; k < sightings.size(); ++k) {
        TeamSighting ts{sightings[k], frameOf[std::size_t(sightings[k].target)], false};
        for (const auto& m : mutual) ts.mutual = ts.mutual || m.first == k || m.second == k;
        rep.teamSightings.push_back(ts);
      }

      // Place the others by their strongest sighting of a robot already placed.
      for (;;) {
        int bestRobot = -1, bestRank = 0;
        for (std::size_t fi : group) {
          const std::size_t r = std::size_t(frames[fi].meta.robot);
          if (placedPose[r]) continue;
          int rank = 0;
          for (const auto& m : mutual) {
            const Sighting &a = sightings[m.first], &b = sightings[m.second];
            if ((a.target == int(r) && placedPose[std::size_t(a.observer)]) ||
                (b.target == int(r) && placedPose[std::size_t(b.observer)]))
              rank = 3;
          }
          for (const Sighting& x : sightings) {
            if (x.target == int(r) && placedPose[std::size_t(x.observer)]) rank = std::max(rank, 2);
            if (x.observer == int(r) && placedPose[std::size_t(x.target)]) rank = std::max(rank, 1);
          }
          if (rank > bestRank) {
            bestRank = rank;
            bestRobot = int(r);
          }
        }
        if (bestRobot < 0) break;
        const std::size_t r = std::size_t(bestRobot);
        std::optional<Placement> got;
        // Try the constraints strongest first; the first one with support places r.
        for (const auto& m : mutual) {
          if (got) break;
          const Sighting &a = sightings[m.first], &b = sightings[m.second];
          const Sighting* sSeesR = a.target == int(r) ? &a : (b.target == int(r) ? &b : nullptr);
          if (!sSeesR || !placedPose[std::size_t(sSeesR->observer)]) continue;
          const Sighting* rSeesS = sSeesR == &a ? &b : &a;
          got = loc.alongLocus(grid, scan[r], *pred[r],
                               locusFromMutual(*placedPose[std::size_t(sSeesR->observer)], *sSeesR, *rSeesS),
                               PoseFix::Mutual, sSeesR->observer);
        }
        for (const Sighting& x : sightings) {
          if (got) break;
          if (x.target == int(r) && placedPose[std::size_t(x.observer)])
            got = loc.alongLocus(grid, scan[r], *pred[r], locusFromSeenBy(*placedPose[std::size_t(x.observer)], x),
                                 PoseFix::SeenBy, x.observer);
        }
        for (const Sighting& x : sightings) {
          if (got) break;
          if (x.observer == int(r) && placedPose[std::size_t(x.target)])
            got = loc.alongLocus(grid, scan[r], *pred[r], locusFromSeeing(*placedPose[std::size_t(x.target)], x),
                                 PoseFix::Seeing, x.target);
        }
        place(r, got ? *got : loc.search(grid, scan[r], *pred[r]));
      }
      for (std::size_t fi : group) {
        const std::size_t r = std::size_t(frames[fi].meta.robot);
        if (!placedPose[r]) place(r, loc.search(grid, scan[r], *pred[r]));
      }
    }

    // The instant's scans join the map(s) at their new poses.
    for (std::size_t fi : group) {
      const FrameMeta& m = frames[fi].meta;
      const std::size_t r = std::size_t(m.robot);
      insertFrame(maps[coop ? 0 : r], s, fi, placedPose[r]->toIsometry() * s.robots[r].mount);
      last[r] = placedPose[r];
      lastOdom[r] = m.odometry;
    }
    reportProgress(progress, double(ii + 1) / double(instants.size()));
  }

  for (ScanLocalization& sc : rep.scans) sc.sequential = sc.pose;
  rep.anchoring = coop ? p.anchoring : Anchoring::TruthStarts;

  // The team pose graph over every scan, the sequential poses its initial guess.
  if (coop && p.refinement.enabled && !frames.empty()) {
    std::vector<Pose2> initial(frames.size());
    std::vector<bool> fixed(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      initial[i] = rep.scans[i].pose;
      fixed[i] = rep.scans[i].fix == PoseFix::Anchor;
    }
    rep.refinement = refineTeam(s, initial, fixed, rep.teamSightings, p.resolution, p.band, p.angleStep, p.occupancy,
                                p.refinement);
    rep.refined = true;
    for (std::size_t i = 0; i < frames.size(); ++i) rep.scans[i].pose = rep.refinement.poses[i];
  }
  scoreLocalization(rep);
  return rep;
}

void scoreLocalization(LocalizationReport& rep) {
  std::vector<double> errs;
  double headSum = 0, odoSum = 0, seqSum = 0, seqHeadSum = 0;
  rep.hasTruth = false;
  for (ScanLocalization& sc : rep.scans) {
    if (!sc.truth) continue;
    rep.hasTruth = true;
    sc.positionError = sc.pose.distanceTo(*sc.truth);
    sc.headingError = std::abs(Pose2::wrapAngle(sc.pose.theta - sc.truth->theta));
    sc.odometryPositionError = sc.odometry.distanceTo(*sc.truth);
    sc.sequentialPositionError = sc.sequential.distanceTo(*sc.truth);
    sc.sequentialHeadingError = std::abs(Pose2::wrapAngle(sc.sequential.theta - sc.truth->theta));
    if (sc.fix == PoseFix::Anchor) continue;
    errs.push_back(sc.positionError);
    headSum += sc.headingError;
    odoSum += sc.odometryPositionError;
    seqSum += sc.sequentialPositionError;
    seqHeadSum += sc.sequentialHeadingError;
  }
  rep.evaluated = errs.size();
  rep.histogram.assign(21, 0);
  rep.meanPositionError = rep.meanHeadingError = rep.meanOdometryError = rep.maxPositionError = 0;
  rep.medianPositionError = rep.meanSequentialError = rep.meanSequentialHeadingError = 0;
  if (!errs.empty()) {
    const double n = double(errs.size());
    rep.meanPositionError = std::accumulate(errs.begin(), errs.end(), 0.0) / n;
    rep.meanHeadingError = headSum / n;
    rep.meanOdometryError = odoSum / n;
    rep.meanSequentialError = seqSum / n;
    rep.meanSequentialHeadingError = seqHeadSum / n;
    rep.maxPositionError = *std::max_element(errs.begin(), errs.end());
    std::vector<double> sorted = errs;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t m = sorted.size();
    rep.medianPositionError = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
    for (double e : errs)
      ++rep.histogram[std::min(rep.histogram.size() - 1, std::size_t(e / rep.binWidth))];
  }
}

void applyLocalization(Session& s, const LocalizationReport& rep) {
  for (const ScanLocalization& sc : rep.scans) {
    if (sc.frame >= s.frames().size()) continue;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    cov(0, 0) = cov(1, 1) = 0.05 * 0.05;  // one cell's worth
    cov(2, 2) = std::pow(0.5 * M_PI / 180.0, 2);
    s.setFramePose(sc.frame, sc.pose, cov);
  }
}

OccupancyList buildOccupancyList(const Session& s, float resolution, const OccupancyUpdate& update, Progress* progress) {
  OccupancyList list(resolution, update);
  const std::size_t n = s.frames().size();
  for (std::size_t fi = 0; fi < n; ++fi) {
    insertFrame(list, s, fi, s.frames()[fi].meta.sensorPose);
    reportProgress(progress, double(fi + 1) / double(n));
  }
  return list;
}

}  // namespace ghostlab
