#include "ui/state/VisiblePoints.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <array>
#include <numeric>

namespace ghostlab::ui {
namespace {
/// The label layer the class filter reads (truth or hand labels), or nullptr without one.
const LabelLayer* shownLayer(const Session& session, const AppState& state) {
  if (!(state.labelsFromHand ? session.hasHandLabels() : session.hasTruth())) return nullptr;
  return state.labelsFromHand ? &session.handLabels() : &session.truth();
}
/// Frame f's robot and sensor are shown and it is fused by the timeline's time.
bool frameShownAt(const Session& session, const AppState& state, const TimelineCut& cut, std::size_t f) {
  const int r = session.frames()[f].meta.robot;
  return state.robotVisible(r) && state.sensorVisible(session.robots[std::size_t(r)].sensor) &&
         cut.includes(f, state.time);
}
}  // namespace

std::vector<std::uint32_t> visiblePoints(const Session& session, const AppState& state, const TimelineCut& cut) {
  const auto& frames = session.frames();
  const LabelLayer* labels = shownLayer(session, state);
  const auto& ls = state.labelsShown;
  const bool allClasses = ls.unknown && ls.staticPts && ls.ghosts && ls.allOthersShown();
  // Without a label layer every point is "unknown".
  if (!labels && !ls.unknown) return {};

  std::size_t total = 0;
  std::vector<std::uint8_t> frameShown(frames.size(), 0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    frameShown[f] = frameShownAt(session, state, cut, f);
    if (frameShown[f]) total += frames[f].count;
  }
  std::vector<std::uint32_t> out;
  if (allClasses || !labels) {  // whole frames: sized once, filled run by run
    out.resize(total);
    std::uint32_t* to = out.data();
    for (std::size_t f = 0; f < frames.size(); ++f) {
      if (!frameShown[f]) continue;
      std::iota(to, to + frames[f].count, std::uint32_t(frames[f].offset));
      to += frames[f].count;
    }
    return out;
  }
  out.reserve(total / 2);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (!frameShown[f]) continue;
    const std::size_t b = frames[f].offset, e = b + frames[f].count;
    const LabelCode* c = labels->codes.data();
    for (std::size_t i = b; i < e; ++i) {
      const LabelCode l = c[i];
      const bool keep = label::isGhost(l)    ? ls.ghosts
                        : label::isStatic(l) ? ls.staticPts
                        : label::isOther(l)  ? ls.otherShown(std::size_t(l - label::kOtherBase))
                                             : ls.unknown;
      if (keep) out.push_back(std::uint32_t(i));
    }
  }
  return out;
}

bool everyPointVisible(const Session& session, const AppState& state, const TimelineCut& cut) {
  const auto& ls = state.labelsShown;
  if (!(shownLayer(session, state) ? ls.unknown && ls.staticPts && ls.ghosts && ls.allOthersShown() : ls.unknown))
    return false;
  for (std::size_t f = 0; f < session.frames().size(); ++f)
    if (!frameShownAt(session, state, cut, f)) return false;
  return true;
}

namespace {
using Histogram = std::array<std::size_t, 256>;

/// A histogram of codes [from, codes.size()) (on every core: a newly shown 36.8 M-point
/// session's truth took 37 ms counted class by class on one).
Histogram histogramOf(const std::vector<LabelCode>& codes, std::size_t from) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(from, codes.size(), std::size_t(1) << 16), Histogram{},
      [&](const tbb::blocked_range<std::size_t>& r, Histogram acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) ++acc[codes[i]];
        return acc;
      },
      [](Histogram a, const Histogram& b) {
        for (std::size_t k = 0; k < a.size(); ++k) a[k] += b[k];
        return a;
      });
}

/// The classes from the 256 bins of c.codeCounts.
void sumClasses(LabelCounts& c, std::size_t robots) {
  const Histogram& h = c.codeCounts;
  c.unknown = c.staticPts = c.ghosts = 0;
  c.ghostsOfRobot.assign(robots, 0);
  c.ofOther.assign(std::size_t(label::kMaxOtherClasses), 0);
  for (std::size_t k = 0; k < h.size(); ++k) {
    const LabelCode l = LabelCode(k);
    if (label::isGhost(l)) {
      c.ghosts += h[k];
      const int r = label::ghostRobot(l);
      if (std::size_t(r) < robots) c.ghostsOfRobot[std::size_t(r)] += h[k];
    } else if (label::isStatic(l)) {
      c.staticPts += h[k];
    } else if (label::isOther(l)) {
      c.ofOther[std::size_t(l - label::kOtherBase)] += h[k];
    } else {
      c.unknown += h[k];
    }
  }
}
}  // namespace

LabelCounts countLabels(const std::vector<LabelCode>& codes, std::size_t robots) {
  LabelCounts c;
  c.codeCounts = histogramOf(codes, 0);
  c.counted = codes.size();
  sumClasses(c, robots);
  return c;
}

void countNewLabels(LabelCounts& c, const std::vector<LabelCode>& codes, std::size_t robots) {
  if (codes.size() < c.counted) {
    c = countLabels(codes, robots);
    return;
  }
  const Histogram more = histogramOf(codes, c.counted);
  for (std::size_t k = 0; k < more.size(); ++k) c.codeCounts[k] += more[k];
  c.counted = codes.size();
  sumClasses(c, robots);
}

}  // namespace ghostlab::ui
