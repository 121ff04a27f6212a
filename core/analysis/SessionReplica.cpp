#include "core/analysis/SessionReplica.h"

#include <algorithm>
#include <stdexcept>

namespace ghostlab {

std::size_t catchUpReplica(const Session& from, Session& to, std::size_t upToFrames) {
  const auto& frames = from.frames();
  if (to.frames().size() > frames.size() || to.pointCount() > from.pointCount())
    throw std::invalid_argument("replica: it is ahead of the session it copies");
  to.name = from.name;
  to.robots = from.robots;
  to.room = from.room;
  const FusedCloud& c = from.cloud();
  std::size_t copied = 0;
  for (std::size_t k = to.frames().size(); k < std::min(frames.size(), upToFrames); ++k, ++copied) {
    const Frame& f = frames[k];
    FrameData d;
    d.meta = f.meta;
    d.points.xyz = f.localXyz;
    d.points.rgb.assign(c.rgb.begin() + std::ptrdiff_t(3 * f.offset), c.rgb.begin() + std::ptrdiff_t(3 * (f.offset + f.count)));
    if (!c.intensity.empty())
      d.points.intensity.assign(c.intensity.begin() + std::ptrdiff_t(f.offset),
                                c.intensity.begin() + std::ptrdiff_t(f.offset + f.count));
    if (from.hasTruth())
      d.truth.assign(from.truth().codes.begin() + std::ptrdiff_t(f.offset),
                     from.truth().codes.begin() + std::ptrdiff_t(f.offset + f.count));
    to.append(std::move(d), PoseSource::AsGiven);
  }
  return copied;
}

}  // namespace ghostlab
