#include "core/select/PointSet.h"

#include <stdexcept>
#include <string>

namespace ghostlab::select {

PointSet PointSet::of(const FusedCloud& cloud, const Mask* shown) {
  if (shown && shown->size() != cloud.size())
    throw std::invalid_argument("visibility mask of " + std::to_string(shown->size()) +
                                " points for a cloud of " + std::to_string(cloud.size()));
  return PointSet{cloud.xyz.data(), cloud.size(), shown ? shown->data() : nullptr};
}

}  // namespace ghostlab::select
