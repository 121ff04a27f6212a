#include "core/analysis/SpotlightSteps.h"

#include <cstdio>

namespace ghostlab {

const char* toString(SpotlightSlice::Kind k) {
  switch (k) {
    case SpotlightSlice::Kind::Horizontal: return "horizontal";
    case SpotlightSlice::Kind::Down: return "vertical (down)";
    case SpotlightSlice::Kind::Up: return "vertical (up)";
  }
  return "?";
}

SpotlightSteps SpotlightSteps::build(const Session& session, const SpotlightParams& params, const Mask* active) {
  SpotlightSteps s;
  s.params_ = params;
  buildSpotlights(session, params, active, &s.trace_);
  return s;
}

std::vector<Eigen::AlignedBox3f> SpotlightSteps::boxesThrough(std::size_t i) const {
  std::vector<Eigen::AlignedBox3f> out;
  for (std::size_t k = 0; k <= i && k < trace_.slices.size(); ++k)
    if (trace_.slices[k].hasBox) out.push_back(trace_.slices[k].box);
  return out;
}

std::string SpotlightSteps::describe(std::size_t i) const {
  const SpotlightSlice& s = step(i);
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "robot %d frame %zu: %s slice %d of %d, %zu points, ", s.robot, s.frame,
                        toString(s.kind), s.index + 1, params_.slices, s.points.size());
  std::string out(buf, std::size_t(n));
  if (!s.hasBox) return out + "no box (too few points)";
  // The thin axis: the one whose extent is smallest.
  int axis = 0;
  const Eigen::Vector3f size = s.box.sizes();
  for (int a = 1; a < 3; ++a)
    if (size[a] < size[axis]) axis = a;
  n = std::snprintf(buf, sizeof buf, "%zu most distant, box %c [%.2f, %.2f]", s.distant.size(), "xyz"[axis],
                    double(s.box.min()[axis]), double(s.box.max()[axis]));
  return out + std::string(buf, std::size_t(n));
}

}  // namespace ghostlab
