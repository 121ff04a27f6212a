#include "core/model/WorldUp.h"

#include <cmath>

namespace ghostlab {

int UpFrame::upAxis() const {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(up[i]) > std::abs(up[k])) k = i;
  return k;
}

float UpFrame::upSign() const { return up[upAxis()] < 0 ? -1.0f : 1.0f; }

UpFrame upFrame(UpConvention c) {
  switch (c) {
    case UpConvention::YUp: return {{0, 1, 0}, {0, 0, -1}, {0, 0, -1}, {0, 1, 0}};
    case UpConvention::Optical: return {{0, -1, 0}, {0, 0, 1}, {0, 0, 1}, {0, -1, 0}};
    case UpConvention::ZUp: break;
  }
  return {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}};
}

const char* toString(UpConvention c) {
  switch (c) {
    case UpConvention::YUp: return "y";
    case UpConvention::Optical: return "optical";
    case UpConvention::ZUp: break;
  }
  return "z";
}

bool parseUpConvention(const std::string& name, UpConvention& out) {
  if (name == "z" || name == "+z") out = UpConvention::ZUp;
  else if (name == "y" || name == "+y") out = UpConvention::YUp;
  else if (name == "optical" || name == "-y") out = UpConvention::Optical;
  else return false;
  return true;
}

const char* upConventionNames() { return "z, y or optical"; }

}  // namespace ghostlab
