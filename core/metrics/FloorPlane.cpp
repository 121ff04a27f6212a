#include "core/metrics/FloorPlane.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ghostlab {

double improvementPctSmaller(double before, double after) {
  return std::abs(before) > 0 ? 100.0 * (std::abs(before) - std::abs(after)) / std::abs(before) : 0.0;
}
double improvementPctBigger(double before, double after) {
  return before != 0 ? 100.0 * (after - before) / before : 0.0;
}

FloorPlaneStats measureFloorPlane(const FusedCloud& cloud, const Mask* keep, const LabelLayer* truth,
                                  const FloorPlaneParams& params) {
  FloorPlaneStats st;
  const std::size_t n = cloud.size();
  const float* xyz = cloud.xyz.data();
  const UpFrame frame = upFrame(params.up);
  const int axis = frame.upAxis();
  const float sign = frame.upSign();
  auto height = [&](std::size_t i) { return sign * xyz[3 * i + std::size_t(axis)]; };
  auto kept = [&](std::size_t i) { return !keep || (*keep)[i] != 0; };
  // The floor's lowest points: the 0.1 % quantile of kept z (on at most ~100 K samples).
  std::vector<float> zs;
  std::size_t keptCount = 0;
  for (std::size_t i = 0; i < n; ++i) keptCount += kept(i);
  st.kept = keptCount;
  if (keptCount < 3) return st;
  const std::size_t stride = std::max<std::size_t>(1, keptCount / 100000);
  for (std::size_t i = 0, k = 0; i < n; ++i)
    if (kept(i) && k++ % stride == 0) zs.push_back(height(i));
  const std::size_t q = zs.size() / 1000;
  std::nth_element(zs.begin(), zs.begin() + std::ptrdiff_t(q), zs.end());
  const float top = zs[q] + params.band;

  std::vector<std::uint8_t> use(n, 0);
  for (std::size_t i = 0; i < n; ++i) use[i] = kept(i) && height(i) <= top;
  PlaneFitParams fitParams = params.fit;
  fitParams.up = frame.up.cast<float>();
  const PlaneFitResult fit = fitPlane(xyz, n, use.data(), fitParams);
  if (!fit.found) return st;
  st.found = true;
  st.plane = fit.model;
  double sum = 0, sumAbs = 0;
  const bool labels = truth && truth->size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    if (!kept(i)) continue;
    const float e = st.plane.signedDistance(xyz + 3 * i);
    if (std::abs(e) > params.fit.threshold) continue;
    ++st.inliers;
    sum += e;
    sumAbs += std::abs(e);
    if (labels && label::isGhost(truth->codes[i])) ++st.ghostInliers;
  }
  if (st.inliers > 0) {
    st.meanErrorMm = 1000.0 * sum / double(st.inliers);
    st.meanAbsErrorMm = 1000.0 * sumAbs / double(st.inliers);
    st.ghostInlierPct = 100.0 * double(st.ghostInliers) / double(st.inliers);
  }
  st.inlierPct = 100.0 * double(st.inliers) / double(keptCount);
  return st;
}

}  // namespace ghostlab
