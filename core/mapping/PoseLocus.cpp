#include "core/mapping/PoseLocus.h"

#include <cmath>

namespace ghostlab {

Pose2 PoseLocus::at(double t) const {
  switch (kind) {
    case Kind::HeadingFree:
      return {x, y, Pose2::wrapAngle(t)};
    case Kind::Circle:
      return {x + radius * std::cos(t), y + radius * std::sin(t), Pose2::wrapAngle(t + M_PI - bearing)};
    case Kind::Fixed:
      break;
  }
  return fixed;
}

std::vector<Pose2> PoseLocus::sample(double step) const {
  std::vector<Pose2> out;
  if (kind == Kind::Fixed || !(step > 0)) {
    out.push_back(at(0));
    return out;
  }
  const int n = int(std::ceil(2 * M_PI / step - 1e-9));
  out.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) out.push_back(at(-M_PI + i * step));
  return out;
}

PoseLocus locusFromSeenBy(const Pose2& s, const Sighting& sSeesR) {
  PoseLocus l;
  l.kind = PoseLocus::Kind::HeadingFree;
  const double a = s.theta + sSeesR.bearing;
  l.x = s.x + sSeesR.range * std::cos(a);
  l.y = s.y + sSeesR.range * std::sin(a);
  return l;
}

PoseLocus locusFromSeeing(const Pose2& s, const Sighting& rSeesS) {
  PoseLocus l;
  l.kind = PoseLocus::Kind::Circle;
  l.x = s.x;
  l.y = s.y;
  l.radius = rSeesS.range;
  l.bearing = rSeesS.bearing;
  return l;
}

PoseLocus locusFromMutual(const Pose2& s, const Sighting& sSeesR, const Sighting& rSeesS) {
  PoseLocus l;
  l.kind = PoseLocus::Kind::Fixed;
  const double range = 0.5 * (sSeesR.range + rSeesS.range);
  const double a = s.theta + sSeesR.bearing;  // direction S -> R in S's frame
  l.fixed.x = s.x + range * std::cos(a);
  l.fixed.y = s.y + range * std::sin(a);
  // R sees S along a + pi, at bearing rSeesS.bearing from its heading.
  l.fixed.theta = Pose2::wrapAngle(a + M_PI - rSeesS.bearing);
  return l;
}

}  // namespace ghostlab
