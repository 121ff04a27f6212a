#pragma once
// The loop the robot-based filters share: for every frame (in parallel), a per-frame setup
// from the frame's team (its shapes: spheres, cones, boxes), then a block test over the
// frame's points that vectorises.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/filters/TeamPoses.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

/// Points per call of a block test.
inline constexpr std::size_t kFrameBlock = 256;

/// The start of every block test: a block's interleaved xyz split into px, py, pz (so the
/// per-shape loops vectorise) and out[] set to keep. Always inlined, so it is compiled for
/// each target_clones variant of the block test that calls it.
[[gnu::always_inline]] inline void splitBlock(const float* xyz, std::size_t n, float* px, float* py, float* pz,
                                              std::uint8_t* out) {
  for (std::size_t j = 0; j < n; ++j) {
    px[j] = xyz[3 * j];
    py[j] = xyz[3 * j + 1];
    pz[j] = xyz[3 * j + 2];
    out[j] = 1;
  }
}

/// makeShapes(frameIndex, const FrameTeam&)
/// returns a std::vector of the frame's shapes, and testBlock(xyz, n, shapes, count, keep)
/// writes keep[0, n) for n <= kFrameBlock points (xyz interleaved).
template <class MakeShapes, class TestBlock>
Mask runPerFrameBlocks(const Session& session, const Mask* active, MakeShapes&& makeShapes, TestBlock&& testBlock) {
  const std::vector<FrameTeam> team = teamPosesByFrame(session);
  const auto& frames = session.frames();
  const float* xyz = session.cloud().xyz.data();
  Mask keep(session.pointCount(), 0);
  const std::uint8_t* act = active ? active->data() : nullptr;
  tbb::parallel_for(std::size_t(0), frames.size(), [&](std::size_t f) {
    const Frame& fr = frames[f];
    const std::size_t end = fr.offset + fr.count;
    // A frame with no active point stays all-removed (incremental runs: core/analysis/LiveFilter).
    if (act && std::none_of(act + fr.offset, act + end, [](std::uint8_t v) { return v != 0; })) return;
    const auto shapes = makeShapes(f, team[f]);
    for (std::size_t i = fr.offset; i < end; i += kFrameBlock) {
      const std::size_t m = std::min(kFrameBlock, end - i);
      testBlock(xyz + 3 * i, m, shapes.data(), shapes.size(), keep.data() + i);
      if (act)
        for (std::size_t j = i; j < i + m; ++j) keep[j] &= act[j];
    }
  });
  return keep;
}

}  // namespace ghostlab
