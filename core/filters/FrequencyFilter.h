#pragma once
// Map-based frequency filter (seed 1, eq. 4): V(b) = points in voxel b; over the occupied
// voxels take the mean mu_f and standard deviation sigma_f of V; remove p when
// V(b(p)) < mu_f - k sigma_f.
#include "core/filters/Filter.h"

namespace ghostlab {

struct FrequencyParams {
  float resolution = 0.1f;  // voxel edge r (m)
  float k = 0.5f;           // standard deviations below the mean
};

class FrequencyFilter : public FilterWith<FrequencyParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "frequency"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<FrequencyFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
