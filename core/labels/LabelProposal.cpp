#include "core/labels/LabelProposal.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace ghostlab::labels {

LabelLayer proposeLabels(const Session& session, const Mask& keep) {
  const std::size_t n = session.pointCount();
  if (keep.size() != n)
    throw std::invalid_argument("filter mask of " + std::to_string(keep.size()) + " points for a session of " +
                                std::to_string(n));
  const auto& frames = session.frames();
  const int robots = int(session.robots.size());
  // Per frame: the other robots' estimated positions at the frame's time.
  struct Seen {
    int robot;
    Eigen::Vector2f xy;
  };
  std::vector<std::vector<Seen>> others(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (int r = 0; r < robots; ++r) {
      if (r == frames[f].meta.robot) continue;
      Pose2 p;
      if (session.estimatedPoseAt(r, frames[f].meta.stamp, p)) others[f].push_back({r, {float(p.x), float(p.y)}});
    }
  }
  LabelLayer out;
  out.codes.resize(n, label::kStatic);
  const auto& cloud = session.cloud();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto& cand = others[f];
    for (std::size_t i = frames[f].offset, e = frames[f].offset + frames[f].count; i < e; ++i) {
      if (keep[i]) continue;
      int best = 0;
      float bestD = std::numeric_limits<float>::infinity();
      const Eigen::Vector2f p(cloud.xyz[3 * i], cloud.xyz[3 * i + 1]);
      for (const Seen& s : cand) {
        const float d = (s.xy - p).squaredNorm();
        if (d < bestD) {
          bestD = d;
          best = s.robot;
        }
      }
      out.codes[i] = label::ghostOf(best);
    }
  }
  return out;
}

LabelChange confirmProposals(const LabelLayer& hand, const LabelLayer& proposed, const select::Selection* only,
                             bool overwriteConfirmed) {
  if (hand.size() != proposed.size())
    throw std::invalid_argument("proposed labels of " + std::to_string(proposed.size()) +
                                " points for hand labels of " + std::to_string(hand.size()));
  if (only && only->size() != hand.size())
    throw std::invalid_argument("selection of " + std::to_string(only->size()) + " points for hand labels of " +
                                std::to_string(hand.size()));
  LabelChange change;
  for (std::size_t i = 0; i < hand.size(); ++i) {
    if (only && !only->contains(i)) continue;
    const LabelCode p = proposed.codes[i];
    if (!label::isKnown(p)) continue;
    if (label::isKnown(hand.codes[i]) && !overwriteConfirmed) continue;
    change.record(std::uint32_t(i), hand.codes[i], p);
  }
  change.setDescription("confirm " + std::to_string(change.pointCount()) + " proposed labels");
  return change;
}

}  // namespace ghostlab::labels
