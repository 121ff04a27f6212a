#include "core/mapping/Sighting.h"

#include <cmath>
#include <limits>

namespace ghostlab {

std::vector<MutualDetection> findMutualDetections(const std::vector<Sighting>& s,
                                                  const MutualDetectionParams& p) {
  std::vector<MutualDetection> out;
  std::vector<bool> used(s.size(), false);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (used[i] || s[i].target < 0) continue;
    std::size_t best = s.size();
    double bestDt = std::numeric_limits<double>::infinity(), bestDr = bestDt;
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (used[j] || s[j].observer != s[i].target || s[j].target != s[i].observer) continue;
      const double dt = std::abs(s[j].stamp - s[i].stamp);
      const double dr = std::abs(s[j].range - s[i].range);
      if (dt > p.maxTimeGap || dr > p.maxRangeGap) continue;
      if (dt < bestDt || (dt == bestDt && dr < bestDr)) {
        best = j;
        bestDt = dt;
        bestDr = dr;
      }
    }
    if (best < s.size()) {
      used[i] = used[best] = true;
      out.push_back({i, best});
    }
  }
  return out;
}

}  // namespace ghostlab
