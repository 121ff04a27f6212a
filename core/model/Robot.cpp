#include "core/model/Robot.h"

namespace ghostlab {

namespace {
constexpr const char* kNames[kSensorKindCount] = {"down-laser", "up-laser",  "stereo",   "mirror-laser",
                                                  "unknown",    "laser-2d",  "lidar-3d", "depth-camera"};
}

Rgb8 teamColour(int index) {
  static const Rgb8 palette[8] = {{200, 40, 40},  {40, 80, 200},  {40, 160, 60},  {220, 190, 40},
                                  {160, 60, 180}, {230, 120, 30}, {40, 170, 170}, {120, 120, 120}};
  return palette[(index % 8 + 8) % 8];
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
