#include "core/labels/ViewFilter.h"

#include <stdexcept>
#include <string>

namespace ghostlab::labels {

bool LabelClass::matches(LabelCode c) const {
  switch (kind) {
    case Kind::Any: return true;
    case Kind::Unknown: return c == label::kUnknown;
    case Kind::Static: return c == label::kStatic;
    case Kind::Ghost: return label::isGhost(c);
    case Kind::GhostOfRobot: return label::isGhost(c) && label::ghostRobot(c) == robot;
  }
  return false;
}

Mask shownPoints(const Session& session, const LabelLayer& labels, const ViewFilter& filter) {
  const std::size_t n = session.pointCount();
  if (!labels.empty() && labels.size() != n)
    throw std::invalid_argument("label layer of " + std::to_string(labels.size()) + " points for a session of " +
                                std::to_string(n));
  if (filter.robot && (*filter.robot < 0 || std::size_t(*filter.robot) >= session.robots.size()))
    throw std::invalid_argument("view filter: no robot " + std::to_string(*filter.robot) + " (the session has " +
                                std::to_string(session.robots.size()) + ")");
  if (filter.frame && *filter.frame >= session.frames().size())
    throw std::invalid_argument("view filter: no frame " + std::to_string(*filter.frame) + " (the session has " +
                                std::to_string(session.frames().size()) + ")");
  Mask shown(n, 1);
  if (filter.showsEverything()) return shown;

  // Per frame first: robot and frame isolation decide whole frames.
  const auto& frames = session.frames();
  std::vector<std::uint8_t> frameShown(frames.size(), 1);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (filter.frame && f != *filter.frame) frameShown[f] = 0;
    if (filter.robot && frames[f].meta.robot != *filter.robot) frameShown[f] = 0;
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    for (std::size_t i = frames[f].offset, e = frames[f].offset + frames[f].count; i < e; ++i) {
      const LabelCode c = labels.empty() ? label::kUnknown : labels.codes[i];
      bool on = frameShown[f] != 0;
      if (filter.hideLabeled && label::isKnown(c)) on = false;
      if (!filter.onlyClass.matches(c)) on = false;
      shown[i] = on ? 1 : 0;
    }
  }
  return shown;
}

}  // namespace ghostlab::labels
