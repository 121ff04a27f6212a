#include "core/analysis/UpFromFloor.h"

#include "core/metrics/FloorPlane.h"

namespace ghostlab {

UpConvention upFromFloor(const FusedCloud& cloud) {
  auto floorInliers = [&](UpConvention up) {
    FloorPlaneParams p;
    p.up = up;
    p.fit.iterations = 200;  // a guess at load time: the metrics' 1000 are not needed to tell
    p.fit.threshold = 0.02f;
    const FloorPlaneStats st = measureFloorPlane(cloud, nullptr, nullptr, p);
    return st.found ? double(st.inliers) : 0.0;
  };
  const double z = floorInliers(UpConvention::ZUp), optical = floorInliers(UpConvention::Optical);
  const double n = double(cloud.size());
  return n > 0 && optical >= kFloorShare * n && optical >= 3 * z ? UpConvention::Optical : UpConvention::ZUp;
}

}  // namespace ghostlab
