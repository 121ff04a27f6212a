#pragma once
// The loop the robot-based filters share: for every frame (in parallel), a per-frame setup
// from the frame's team, then a per-point keep test over the frame's points.
#include <tbb/parallel_for.h>

#include "core/filters/TeamPoses.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

/// makeTest(frameIndex, const FrameTeam&) returns a callable keep(const float* p) -> bool.
template <class MakeTest>
Mask runPerFrame(const Session& session, const Mask* active, MakeTest&& makeTest) {
  const std::vector<FrameTeam> team = teamPosesByFrame(session);
  const auto& frames = session.frames();
  const float* xyz = session.cloud().xyz.data();
  Mask keep(session.pointCount(), 0);
  const std::uint8_t* act = active ? active->data() : nullptr;
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    const Frame& fr = frames[f];
    const auto test = makeTest(f, team[f]);
    const std::size_t end = fr.offset + fr.count;
    for (std::size_t i = fr.offset; i < end; ++i) {
      const std::uint8_t k = test(xyz + 3 * i);
      keep[i] = act ? std::uint8_t(k & act[i]) : k;
    }
  });
  return keep;
}

}  // namespace ghostlab
