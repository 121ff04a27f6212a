#include "core/model/Robot.h"

namespace ghostlab {

namespace {
constexpr const char* kNames[kSensorKindCount] = {"down-laser", "up-laser",  "stereo",   "mirror-laser",
                                                  "unknown",    "laser-2d",  "lidar-3d", "depth-camera"};
}

const char* toString(SensorKind k) { return kNames[static_cast<int>(k)]; }

bool parseSensorKind(const std::string& name, SensorKind& out) {
  for (int i = 0; i < kSensorKindCount; ++i)
    if (name == kNames[i]) {
      out = static_cast<SensorKind>(i);
      return true;
    }
  return false;
}

}  // namespace ghostlab
