#include "core/fusion/ScanTracks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace ghostlab {

namespace {

constexpr double kDeg = M_PI / 180.0;

struct ScanFeature {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double z = 0;
  Eigen::Vector3d down = Eigen::Vector3d::Zero();  // gravity in the sensor frame
  double heading = 0;
};

ScanFeature featureOf(const Eigen::Isometry3d& p) {
  ScanFeature f;
  f.xy = p.translation().head<2>();
  f.z = p.translation().z();
  f.down = p.linear().transpose() * Eigen::Vector3d(0, 0, -1);
  // Heading of the sensor's x axis, or of its z axis for a camera looking along z.
  const Eigen::Vector3d ax = p.linear().col(0);
  const Eigen::Vector3d az = p.linear().col(2);
  const Eigen::Vector3d fwd = std::hypot(ax.x(), ax.y()) > 0.3 ? ax : az;
  f.heading = std::atan2(fwd.y(), fwd.x());
  return f;
}

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

struct Track {
  ScanFeature last;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // per scan index
  double headingRate = 0;
  std::size_t lastIndex = 0;
  double z = 0;                 // running mean of the height
  Eigen::Vector3d down = Eigen::Vector3d::Zero();  // running mean of the tilt
  std::size_t scans = 0;
};

double cost(const Track& t, const ScanFeature& f, std::size_t index, const ScanTrackParams& p) {
  const double gap = double(index - t.lastIndex);
  const Eigen::Vector2d pred = t.last.xy + t.velocity * gap;
  // A robot's scans one or two places apart in the log are a fraction of its step apart.
  const double scale = std::min(p.posScale, p.posFloor + p.posPerIndex * gap);
  // Where the robot goes on at its velocity, or anywhere within a step of its speed from
  // where it was (it turned back, stopped or started): whichever fits the scan better, so a
  // U-turn at a long step between scans does not start a new track.
  const double onward = (f.xy - pred).norm() / scale;
  const double anyway = (f.xy - t.last.xy).norm() / (scale + t.velocity.norm() * gap);
  const double a = std::min(onward, anyway);
  const double dz = f.z - t.z;
  const double tilt = std::acos(std::clamp(f.down.dot(t.down.normalized()), -1.0, 1.0));
  const double dh = wrap(f.heading - (t.last.heading + t.headingRate * gap));
  const double b = dz / p.heightScale, c = tilt / (p.tiltScaleDeg * kDeg), d = dh / (p.headingScaleDeg * kDeg);
  return a * a + b * b + c * c + d * d;
}

void extend(Track& t, const ScanFeature& f, std::size_t index) {
  const double gap = double(index - t.lastIndex);
  if (t.scans > 0 && gap > 0) {
    const Eigen::Vector2d v = (f.xy - t.last.xy) / gap;
    const double w = wrap(f.heading - t.last.heading) / gap;
    // Smoothed, so one noisy pose does not throw the prediction.
    t.velocity = t.scans == 1 ? v : 0.5 * (t.velocity + v);
    t.headingRate = t.scans == 1 ? w : 0.5 * (t.headingRate + w);
  }
  t.z = (t.z * double(t.scans) + f.z) / double(t.scans + 1);
  t.down = (t.down * double(t.scans) + f.down) / double(t.scans + 1);
  t.last = f;
  t.lastIndex = index;
  ++t.scans;
}

}  // namespace

ScanTracks inferScanTracks(const std::vector<Eigen::Isometry3d>& poses, const ScanTrackParams& p) {
  ScanTracks out;
  const std::size_t n = poses.size();
  out.robotOfScan.assign(n, 0);
  if (n == 0) return out;
  std::vector<ScanFeature> feat(n);
  for (std::size_t i = 0; i < n; ++i) feat[i] = featureOf(poses[i]);
  std::vector<Track> tracks;
  std::vector<int> trackOf(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    int best = -1;
    double bestCost = p.gate;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      const double c = cost(tracks[t], feat[i], i, p);
      if (c < bestCost) {
        bestCost = c;
        best = int(t);
      }
    }
    if (best < 0) {
      best = int(tracks.size());
      Track t;
      t.down = feat[i].down;
      tracks.push_back(t);
    }
    extend(tracks[std::size_t(best)], feat[i], i);
    trackOf[i] = best;
  }
  // Short tracks (a pose glitch): into the track that fits their first scan best.
  std::vector<int> target(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) target[t] = int(t);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    if (tracks[t].scans >= std::size_t(p.minScans)) continue;
    const std::size_t first = std::size_t(std::find(trackOf.begin(), trackOf.end(), int(t)) - trackOf.begin());
    int best = -1;
    double bestCost = std::numeric_limits<double>::infinity();
    for (std::size_t u = 0; u < tracks.size(); ++u) {
      if (u == t || tracks[u].scans < std::size_t(p.minScans)) continue;
      // Compare with the long track's state: its mount and where it last was.
      Track probe = tracks[u];
      probe.velocity.setZero();
      probe.headingRate = 0;
      probe.lastIndex = std::min(probe.lastIndex, first);
      const double c = cost(probe, feat[first], first, p);
      if (c < bestCost) {
        bestCost = c;
        best = int(u);
      }
    }
    if (best >= 0) target[t] = best;
  }
  // Robots of one mount driving abreast, their scans interleaved, can be read as one track
  // that steps sideways between them: its scans are then far apart at lag 1 and close at lag
  // P (every P-th scan is one robot's). Such a track is split by its scans' position mod P.
  std::vector<int> finalOf(n);
  for (std::size_t i = 0; i < n; ++i) finalOf[i] = target[std::size_t(trackOf[i])];
  {
    std::map<int, std::vector<std::size_t>> scansOf;
    for (std::size_t i = 0; i < n; ++i) scansOf[finalOf[i]].push_back(i);
    int next = int(tracks.size());
    for (auto& tracked : scansOf) {
      const std::vector<std::size_t>& idx = tracked.second;  // (clang 14 lets no lambda capture a structured binding)
      // The q-quantile of the steps between scans `lag` apart in the track.
      auto stepQuantile = [&](std::size_t lag, double q) {
        std::vector<double> d;
        for (std::size_t k = 0; k + lag < idx.size(); ++k) d.push_back((feat[idx[k + lag]].xy - feat[idx[k]].xy).norm());
        if (d.empty()) return std::numeric_limits<double>::infinity();
        const std::size_t at = std::min(d.size() - 1, std::size_t(q * double(d.size())));
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(at), d.end());
        return d[at];
      };
      // Robots abreast are apart at every step, so even the short steps (the 10th percentile)
      // are long; one robot that stops and goes has many steps near zero, and its steps at
      // some lag can be as short as its stops are long: it must not be split.
      const double m1 = stepQuantile(1, 0.1);
      if (!(m1 > p.splitMinStep)) continue;
      std::size_t bestLag = 0;
      double best = m1;
      for (std::size_t lag = 2; lag <= std::size_t(p.splitMaxLag); ++lag) {
        if (idx.size() < 4 * lag) break;
        const double m = stepQuantile(lag, 0.5);
        if (m < best) {
          best = m;
          bestLag = lag;
        }
      }
      if (bestLag == 0 || !(best < p.splitRatio * m1)) continue;
      for (std::size_t k = 0; k < idx.size(); ++k)
        if (k % bestLag) finalOf[idx[k]] = next + int(k % bestLag) - 1;
      next += int(bestLag) - 1;
    }
  }
  // Number the robots in order of their first scan.
  std::map<int, int> number;
  for (std::size_t i = 0; i < n; ++i) {
    const int t = finalOf[i];
    auto it = number.find(t);
    if (it == number.end()) it = number.emplace(t, int(number.size())).first;
    out.robotOfScan[i] = it->second;
  }
  out.robots = int(number.size());
  return out;
}

std::vector<int> reassignScans(std::vector<int> robots, int from, std::size_t first, std::size_t last, int to) {
  for (std::size_t i = first; i <= last && i < robots.size(); ++i)
    if (robots[i] == from) robots[i] = to;
  std::map<int, int> number;
  for (int& r : robots) {
    auto it = number.find(r);
    if (it == number.end()) it = number.emplace(r, int(number.size())).first;
    r = it->second;
  }
  return robots;
}

double trackAgreement(const std::vector<int>& inferred, const std::vector<int>& truth) {
  if (inferred.empty()) return 1.0;
  // One to one: the largest overlaps first, each inferred and each true robot used once
  // (a robot split in two counts its smaller half as wrong).
  std::map<std::pair<int, int>, std::size_t> votes;
  for (std::size_t i = 0; i < inferred.size() && i < truth.size(); ++i) ++votes[{inferred[i], truth[i]}];
  std::vector<std::pair<std::size_t, std::pair<int, int>>> order;
  for (const auto& [k, c] : votes) order.push_back({c, k});
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::map<int, bool> usedInferred, usedTrue;
  std::size_t agree = 0;
  for (const auto& [c, k] : order) {
    if (usedInferred[k.first] || usedTrue[k.second]) continue;
    usedInferred[k.first] = usedTrue[k.second] = true;
    agree += c;
  }
  return double(agree) / double(inferred.size());
}

}  // namespace ghostlab
