#include "ui/state/VisiblePoints.h"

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
  const bool allClasses = ls.unknown && ls.staticPts && ls.ghosts;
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
      const bool keep = label::isGhost(l) ? ls.ghosts : (label::isStatic(l) ? ls.staticPts : ls.unknown);
      if (keep) out.push_back(std::uint32_t(i));
    }
  }
  return out;
}

bool everyPointVisible(const Session& session, const AppState& state, const TimelineCut& cut) {
  const auto& ls = state.labelsShown;
  if (!(shownLayer(session, state) ? ls.unknown && ls.staticPts && ls.ghosts : ls.unknown)) return false;
  for (std::size_t f = 0; f < session.frames().size(); ++f)
    if (!frameShownAt(session, state, cut, f)) return false;
  return true;
}

LabelCounts countLabels(const std::vector<LabelCode>& codes, std::size_t robots) {
  LabelCounts c;
  c.ghostsOfRobot.assign(robots, 0);
  c.ofOther.assign(std::size_t(label::kMaxOtherClasses), 0);
  for (LabelCode l : codes) {
    if (label::isGhost(l)) {
      ++c.ghosts;
      const int r = label::ghostRobot(l);
      if (std::size_t(r) < robots) ++c.ghostsOfRobot[std::size_t(r)];
    } else if (label::isStatic(l)) {
      ++c.staticPts;
    } else if (label::isOther(l)) {
      ++c.ofOther[std::size_t(l - label::kOtherBase)];
    } else {
      ++c.unknown;
    }
  }
  return c;
}

}  // namespace ghostlab::ui
