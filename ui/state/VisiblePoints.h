#pragma once
// Which fused points the view draws: those of shown robots and sensors, fused up to the
// timeline's time, in a shown label class. Whole frames are taken or left at once; labels
// are only looked at when a class is hidden.
#include <array>
#include <cstdint>
#include <vector>

#include "core/model/Session.h"
#include "ui/state/AppState.h"
#include "ui/timeline/TimelineCut.h"

namespace ghostlab::ui {

/// Point indices in fused order.
std::vector<std::uint32_t> visiblePoints(const Session& session, const AppState& state, const TimelineCut& cut);
/// True when visiblePoints would list every point (each frame shown and fused by the
/// timeline's time, no label class hidden), found from the frames alone. False may still
/// mean every point (a hidden class with no points in it).
bool everyPointVisible(const Session& session, const AppState& state, const TimelineCut& cut);

/// Per label class counts of a layer: unknown, static, ghosts, and ghosts per robot.
struct LabelCounts {
  std::size_t unknown = 0, staticPts = 0, ghosts = 0;
  std::vector<std::size_t> ghostsOfRobot;
  std::vector<std::size_t> ofOther;  // the class file's further classes, by code - kOtherBase
  std::size_t counted = 0;                 // the layer's first `counted` codes are in these counts
  std::array<std::size_t, 256> codeCounts{};  // of each code, what the classes are summed from
};
LabelCounts countLabels(const std::vector<LabelCode>& codes, std::size_t robots);
/// Counts a layer's codes past c.counted into c (a live intake's new points: the codes
/// already counted are not read again), for `robots` robots (there may be more than
/// when c was counted). The same counts as countLabels(codes, robots) of a layer that only
/// grew since; a layer shorter than c.counted (another layer) is counted afresh.
void countNewLabels(LabelCounts& c, const std::vector<LabelCode>& codes, std::size_t robots);

}  // namespace ghostlab::ui
