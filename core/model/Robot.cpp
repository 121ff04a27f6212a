#include "core/model/Robot.h"

namespace ghostlab {

namespace {
constexpr const char* kNames[] = {"down-laser", "up-laser", "stereo", "mirror-laser", "unknown"};
}

const char* toString(SensorKind k) { return kNames[static_cast<int>(k)]; }

bool parseSensorKind(const std::string& name, SensorKind& out) {
  for (int i = 0; i < 5; ++i)
    if (name == kNames[i]) {
      out = static_cast<SensorKind>(i);
      return true;
    }
  return false;
}

}  // namespace ghostlab
