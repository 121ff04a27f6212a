#include "core/filters/TeamPoses.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace ghostlab {

std::vector<FrameTeam> teamPosesByFrame(const Session& session) {
  const auto& frames = session.frames();
  const std::size_t nr = session.robots.size();
  // Frames of each robot in time order, for the nearest-frame covariance.
  std::vector<std::vector<std::size_t>> ofRobot(nr);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const int r = frames[f].meta.robot;
    if (r >= 0 && std::size_t(r) < nr) ofRobot[std::size_t(r)].push_back(f);
  }
  for (auto& v : ofRobot)
    std::stable_sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) {
      return frames[a].meta.stamp < frames[b].meta.stamp;
    });

  std::vector<FrameTeam> out(frames.size());
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    const FrameMeta& m = frames[f].meta;
    FrameTeam& team = out[f];
    team.sensorOrigin = m.sensorPose.translation().cast<float>();
    for (std::size_t r = 0; r < nr; ++r) {
      if (int(r) == m.robot || ofRobot[r].empty()) continue;
      TeamMatePose mate;
      mate.robot = int(r);
      if (!session.estimatedPoseAt(int(r), m.stamp, mate.pose)) continue;
      const auto& idx = ofRobot[r];
      auto it = std::lower_bound(idx.begin(), idx.end(), m.stamp, [&](std::size_t fi, double t) {
        return frames[fi].meta.stamp < t;
      });
      std::size_t best = it == idx.end() ? idx.back() : *it;
      if (it != idx.begin() && it != idx.end() &&
          std::abs(frames[*(it - 1)].meta.stamp - m.stamp) < std::abs(frames[*it].meta.stamp - m.stamp))
        best = *(it - 1);
      mate.covariance = frames[best].meta.covariance;
      team.mates.push_back(mate);
    }
  });
  return out;
}

}  // namespace ghostlab
