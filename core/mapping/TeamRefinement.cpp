#include "core/mapping/TeamRefinement.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/mapping/FastPoseSearch.h"
#include "core/mapping/PoseSearch.h"
#include "core/model/Session.h"

namespace ghostlab {

std::vector<Eigen::Vector2d> bodySectionPoints(const Session& s, std::size_t frame, const HeightBand& band) {
  const Frame& f = s.frames()[frame];
  const Eigen::Isometry3d& mount = s.robotOfFrame(frame).mount;
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < f.count; ++i) {
    const Eigen::Vector3d q = mount * Eigen::Vector3d(f.localXyz[3 * i], f.localXyz[3 * i + 1], f.localXyz[3 * i + 2]);
    if (band.contains(q.z())) out.emplace_back(q.x(), q.y());
  }
  return out;
}

namespace {

using Cells = std::vector<Eigen::Vector2i>;

bool cellLess(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
}

/// What each frame contributes, computed once: its band points (body x-y) and the
/// sensor-frame returns whose rays can reach the band.
struct FrameRays {
  std::vector<Eigen::Vector2d> section;
  std::vector<float> upper;  // sensor frame, 3 a point
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
};

std::vector<FrameRays> frameRays(const Session& s, const HeightBand& band, float resolution, double thinning) {
  const std::size_t n = s.frames().size();
  std::vector<FrameRays> out(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t fi) {
    const Frame& f = s.frames()[fi];
    FrameRays& fr = out[fi];
    fr.mount = s.robotOfFrame(fi).mount;
    // One point per `thinning` of a cell: the match scores distinct cells, so points that
    // close add little but time.
    {
      std::vector<Eigen::Vector2d> all = bodySectionPoints(s, fi, band);
      std::vector<std::pair<std::int64_t, std::size_t>> key(all.size());
      const double q = std::max(thinning, 1e-6) * resolution;
      for (std::size_t i = 0; i < all.size(); ++i)
        key[i] = {(std::int64_t(std::floor(all[i].x() / q)) << 32) ^ (std::int64_t(std::floor(all[i].y() / q)) & 0xffffffff), i};
      std::sort(key.begin(), key.end());
      for (std::size_t i = 0; i < key.size(); ++i)
        if (i == 0 || key[i].first != key[i - 1].first) fr.section.push_back(all[key[i].second]);
    }
    // A ray rises monotonically from a sensor below the band, so one ending below the
    // lowest band voxel's floor never touches a band voxel (centre in the band).
    const double zLow = band.zMin - resolution;
    for (std::size_t i = 0; i < f.count; ++i) {
      const Eigen::Vector3d p(f.localXyz[3 * i], f.localXyz[3 * i + 1], f.localXyz[3 * i + 2]);
      if ((fr.mount * p).z() < zLow) continue;
      fr.upper.insert(fr.upper.end(), {float(p.x()), float(p.y()), float(p.z())});
    }
  });
  return out;
}

/// The distinct cells (sorted) of a section at a pose.
Cells scanCells(const std::vector<Eigen::Vector2d>& section, const Pose2& pose, double r) {
  Cells out = cellsAtPose(section, pose, r);
  std::sort(out.begin(), out.end(), cellLess);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::size_t commonCells(const Cells& a, const Cells& b) {
  std::size_t n = 0;
  auto i = a.begin(), j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (cellLess(*i, *j)) ++i;
    else if (cellLess(*j, *i)) ++j;
    else {
      ++n;
      ++i;
      ++j;
    }
  }
  return n;
}

/// The map at one set of poses: the occupancy list's band cells with, per cell, how many
/// scans put a return there.
struct TeamMap {
  double r = 0.1;
  std::vector<Cells> cells;  // per frame at its pose
  CrossSectionGrid occupied;  // band cells of the occupancy list
  std::vector<int> support;   // per grid cell of `occupied`: scans with a return there

  int supportAt(const Eigen::Vector2i& g) const {
    const int ix = g.x() - occupied.originX(), iy = g.y() - occupied.originY();
    if (ix < 0 || iy < 0 || ix >= occupied.width() || iy >= occupied.height()) return 0;
    return support[std::size_t(iy) * std::size_t(occupied.width()) + std::size_t(ix)];
  }
  /// The map of every scan but `frame`: occupied cells some other scan supports.
  CrossSectionGrid without(std::size_t frame) const {
    CrossSectionGrid g(occupied.originX(), occupied.originY(), occupied.width(), occupied.height(), r);
    const Cells& own = cells[frame];
    for (int iy = 0; iy < occupied.height(); ++iy)
      for (int ix = 0; ix < occupied.width(); ++ix) {
        if (!occupied.occupied(ix, iy)) continue;
        const int sup = support[std::size_t(iy) * std::size_t(occupied.width()) + std::size_t(ix)];
        if (sup == 0) continue;
        if (sup == 1) {
          const Eigen::Vector2i c(ix + occupied.originX(), iy + occupied.originY());
          if (std::binary_search(own.begin(), own.end(), c, cellLess)) continue;
        }
        g.set(ix, iy);
      }
    return g;
  }
  /// Fraction of the frame's cells the other scans' map does not hold.
  double disagreement(std::size_t frame) const {
    const Cells& own = cells[frame];
    if (own.empty()) return 0;
    std::size_t miss = 0;
    for (const Eigen::Vector2i& c : own) {
      const int ix = c.x() - occupied.originX(), iy = c.y() - occupied.originY();
      if (!occupied.occupied(ix, iy) || supportAt(c) < 2) ++miss;
    }
    return double(miss) / double(own.size());
  }
};

TeamMap buildMap(const Session& s, const std::vector<FrameRays>& rays, const std::vector<Pose2>& poses,
                 float resolution, const HeightBand& band, const OccupancyUpdate& occupancy) {
  TeamMap m;
  m.r = resolution;
  const std::size_t n = rays.size();
  OccupancyList list(resolution, occupancy);
  std::vector<float> world;
  for (std::size_t fi = 0; fi < n; ++fi) {
    const Eigen::Isometry3f sensor = (poses[fi].toIsometry() * rays[fi].mount).cast<float>();
    const std::vector<float>& up = rays[fi].upper;
    world.resize(up.size());
    for (std::size_t i = 0; i + 2 < up.size(); i += 3) {
      const Eigen::Vector3f w = sensor * Eigen::Vector3f(up[i], up[i + 1], up[i + 2]);
      world[i] = w.x();
      world[i + 1] = w.y();
      world[i + 2] = w.z();
    }
    list.insertScan(sensor.translation(), world.data(), up.size() / 3);
  }
  (void)s;
  m.occupied = CrossSectionGrid::fromCells(crossSectionCells(list, band), resolution);
  m.cells.resize(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t fi) { m.cells[fi] = scanCells(rays[fi].section, poses[fi], resolution); });
  m.support.assign(std::size_t(m.occupied.width()) * std::size_t(m.occupied.height()), 0);
  for (const Cells& cs : m.cells)
    for (const Eigen::Vector2i& c : cs) {
      const int ix = c.x() - m.occupied.originX(), iy = c.y() - m.occupied.originY();
      if (ix < 0 || iy < 0 || ix >= m.occupied.width() || iy >= m.occupied.height()) continue;
      ++m.support[std::size_t(iy) * std::size_t(m.occupied.width()) + std::size_t(ix)];
    }
  return m;
}

struct Match {
  Pose2 pose;
  Eigen::Matrix3d covariance;
  int score = 0;
};

/// Best pose about `at`, then the score distribution over a lattice about it (half cells,
/// whole heading steps): its weighted mean and covariance.
std::optional<Match> matchScan(const CrossSectionGrid& grid, const std::vector<Eigen::Vector2d>& scan, const Pose2& at,
                               double angleStep, const RefinementParams& p) {
  if (grid.width() == 0 || scan.empty()) return std::nullopt;
  const double r = grid.resolution();
  const SearchWindow w = SearchWindow::around(at, p.matchHalfMetres, p.matchHalfAngle, r, angleStep);
  const SearchResult best = searchFast(grid, scan, w);
  if (best.best.score < p.minMatchScore) return std::nullopt;
  const Pose2 c = best.best.pose;
  constexpr int H = 3;
  struct Sample {
    double dx, dy, dt;
    int s;
  };
  std::vector<Sample> samples;
  samples.reserve((2 * H + 1) * (2 * H + 1) * (2 * H + 1));
  int smax = 0;
  for (int a = -H; a <= H; ++a)
    for (int j = -H; j <= H; ++j)
      for (int i = -H; i <= H; ++i) {
        const Sample q{i * 0.5 * r, j * 0.5 * r, a * angleStep, 0};
        const int s = scoreAtPose(grid, scan, {c.x + q.dx, c.y + q.dy, c.theta + q.dt});
        samples.push_back({q.dx, q.dy, q.dt, s});
        smax = std::max(smax, s);
      }
  double wsum = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Sample& q : samples) {
    const double wt = std::exp((q.s - smax) / p.temperature);
    wsum += wt;
    mean += wt * Eigen::Vector3d(q.dx, q.dy, q.dt);
  }
  mean /= wsum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Sample& q : samples) {
    const double wt = std::exp((q.s - smax) / p.temperature);
    const Eigen::Vector3d d = Eigen::Vector3d(q.dx, q.dy, q.dt) - mean;
    cov += wt * d * d.transpose();
  }
  cov /= wsum;
  cov(0, 0) += p.floorSigmaXY * p.floorSigmaXY;
  cov(1, 1) += p.floorSigmaXY * p.floorSigmaXY;
  cov(2, 2) += p.floorSigmaTheta * p.floorSigmaTheta;
  return Match{{c.x + mean.x(), c.y + mean.y(), Pose2::wrapAngle(c.theta + mean.z())}, cov, smax};
}

Eigen::Matrix3d odometryInformation(const Pose2& step, const RefinementParams& p) {
  const double d = std::hypot(step.x, step.y);
  const double sxy = p.odoSigmaXY + p.odoSigmaXYPerMetre * d;
  const double sth = p.odoSigmaTheta + p.odoSigmaThetaPerMetre * d;
  return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (sth * sth)).asDiagonal();
}

/// The graph at `poses` and the map disagreement there.
TeamPoseGraph buildGraph(const Session& s, const std::vector<FrameRays>& rays, const TeamMap& map,
                         const std::vector<Pose2>& poses, const std::vector<bool>& fixed,
                         const std::vector<TeamSighting>& sightings, double angleStep, const RefinementParams& p) {
  const auto& frames = s.frames();
  const std::size_t n = frames.size();
  TeamPoseGraph g;
  for (std::size_t i = 0; i < n; ++i) g.add(poses[i], fixed[i]);

  // Odometry between a robot's consecutive stops (frames of one robot in time order).
  std::vector<std::size_t> lastOf(s.robots.size(), n);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frames[a].meta.stamp < frames[b].meta.stamp; });
  for (std::size_t fi : order) {
    const std::size_t r = std::size_t(frames[fi].meta.robot);
    if (lastOf[r] < n) {
      PoseConstraint c;
      c.kind = ConstraintKind::Odometry;
      c.a = lastOf[r];
      c.b = fi;
      c.relative = frames[c.a].meta.odometry.between(frames[fi].meta.odometry);
      c.information = odometryInformation(c.relative, p);
      g.constraints.push_back(c);
    }
    lastOf[r] = fi;
  }
  for (const TeamSighting& ts : sightings) {
    PoseConstraint c;
    c.kind = ts.mutual ? ConstraintKind::Mutual : ConstraintKind::Sighting;
    c.a = ts.sighting.frame;
    c.b = ts.targetFrame;
    c.seen = Eigen::Vector2d(ts.sighting.range * std::cos(ts.sighting.bearing), ts.sighting.range * std::sin(ts.sighting.bearing));
    c.information.setIdentity();
    c.information.topLeftCorner<2, 2>() = sightingInformation(ts.sighting.range, ts.sighting.bearing, p.rangeSigma, p.bearingSigma);
    g.constraints.push_back(c);
  }

  // Scan matches and loop closures, one scan at a time in parallel.
  std::vector<std::optional<PoseConstraint>> matchOf(n);
  std::vector<std::vector<PoseConstraint>> pairsOf(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    if (fixed[i]) return;
    if (p.mapPriors)
    if (auto m = matchScan(map.without(i), rays[i].section, poses[i], angleStep, p)) {
      PoseConstraint c;
      c.kind = ConstraintKind::ScanMatch;
      c.a = c.b = i;
      c.relative = m->pose;
      c.information = p.mapPriorWeight * m->covariance.inverse();
      matchOf[i] = c;
    }
    if (p.pairMatchesPerScan <= 0) return;
    // The scans this one overlaps most among those taken earlier (or at the same instant by
    // a robot listed before it): each a relative constraint, a loop closure when it is
    // another robot's scan from another time.
    std::vector<std::pair<std::size_t, std::size_t>> cand;  // (overlap, j)
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dt = frames[i].meta.stamp - frames[j].meta.stamp;
      const bool sameInstant = std::abs(dt) <= 1.0;
      if (sameInstant ? (frames[j].meta.robot == frames[i].meta.robot || j > i) : dt < 0) continue;
      if (poses[j].distanceTo(poses[i]) > p.loopMaxDistance) continue;
      const std::size_t ov = commonCells(map.cells[i], map.cells[j]);
      if (int(ov) >= p.minLoopScore) cand.emplace_back(ov, j);
    }
    std::sort(cand.begin(), cand.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
    if (cand.size() > std::size_t(p.pairMatchesPerScan)) cand.resize(std::size_t(p.pairMatchesPerScan));
    RefinementParams lp = p;
    lp.minMatchScore = p.minLoopScore;
    for (const auto& [overlap, jj] : cand) {
      const std::size_t j = jj;
      const CrossSectionGrid other = CrossSectionGrid::fromCells(map.cells[j], map.r);
      const auto m = matchScan(other, rays[i].section, poses[i], angleStep, lp);
      if (!m) continue;
      PoseConstraint c;
      const bool loop = frames[j].meta.robot != frames[i].meta.robot && std::abs(frames[i].meta.stamp - frames[j].meta.stamp) > 1.0;
      c.kind = loop ? ConstraintKind::LoopClosure : ConstraintKind::ScanMatch;
      c.a = j;
      c.b = i;
      c.relative = poses[j].between(m->pose);
      // The spread is in the map frame; the residual is in scan a's frame.
      Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
      const double ca = std::cos(poses[j].theta), sa = std::sin(poses[j].theta);
      J.topLeftCorner<2, 2>() << ca, sa, -sa, ca;
      c.information = (J * m->covariance * J.transpose()).inverse();
      pairsOf[i].push_back(c);
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (matchOf[i]) g.constraints.push_back(*matchOf[i]);
    for (const PoseConstraint& c : pairsOf[i]) g.constraints.push_back(c);
  }
  return g;
}

double meanDisagreement(const TeamMap& m) {
  if (m.cells.empty()) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < m.cells.size(); ++i) sum += m.disagreement(i);
  return sum / double(m.cells.size());
}

}  // namespace

double mapDisagreement(const Session& s, const std::vector<Pose2>& poses, float resolution, const HeightBand& band,
                       const OccupancyUpdate& occupancy) {
  const std::vector<FrameRays> rays = frameRays(s, band, resolution, RefinementParams{}.scanThinning);
  return meanDisagreement(buildMap(s, rays, poses, resolution, band, occupancy));
}

RefinementResult refineTeam(const Session& s, const std::vector<Pose2>& initial, const std::vector<bool>& fixed,
                            const std::vector<TeamSighting>& sightings, float resolution, const HeightBand& band,
                            double angleStep, const OccupancyUpdate& occupancy, const RefinementParams& p) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = s.frames().size();
  if (initial.size() != n || fixed.size() != n)
    throw std::invalid_argument("team refinement: one initial pose and one anchor flag per frame");
  for (const TeamSighting& ts : sightings)
    if (ts.sighting.frame >= n || ts.targetFrame >= n)
      throw std::invalid_argument("team refinement: a sighting names a frame out of range");
  RefinementResult out;
  const std::vector<FrameRays> rays = frameRays(s, band, resolution, p.scanThinning);
  std::vector<Pose2> poses = initial;
  out.poses = initial;
  double best = 0;
  TeamPoseGraph lastGraph;
  GraphSolveResult lastSolution;
  for (int round = 0;; ++round) {
    const TeamMap map = buildMap(s, rays, poses, resolution, band, occupancy);
    out.disagreement.push_back(meanDisagreement(map));
    TeamPoseGraph g = buildGraph(s, rays, map, poses, fixed, sightings, angleStep, p);
    GraphSolveOptions so = p.solver;
    if (round == p.maxRounds) so.maxIterations = 0;  // the last round only scores its poses
    GraphSolveResult sol = solve(g, so);
    // The graph's error at the poses it was measured from: how far they are from agreeing
    // with the odometry, the sightings and the fresh matches.
    const double err = sol.initialCost / double(std::max<std::size_t>(1, g.constraints.size()));
    out.graphError.push_back(err);
    if (round > p.minRounds && !(err < best * (1 - 1e-3))) break;  // no better: keep the poses before
    best = err;
    out.poses = poses;
    out.rounds = round;
    if (round == 0) {  // the graph at the initial poses (for the view when no round improves)
      out.graph = g;
      out.solution = sol;
    } else {  // the graph whose solution these poses are
      out.graph = std::move(lastGraph);
      out.solution = std::move(lastSolution);
    }
    if (round == p.maxRounds) break;
    poses = sol.poses;
    lastGraph = std::move(g);
    lastSolution = std::move(sol);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ghostlab
