#include "ui/panels/WindowLayout.h"

#include <algorithm>

namespace ghostlab::ui {

WindowLayout layoutWindow(const PanelsOpen& p, float width, float height) {
  WindowLayout l;
  l.menu = {0, 0, width, kMenuHeight};
  const float statusH = p.statusBar ? kStatusHeight : 0;
  l.status = {0, height - statusH, width, statusH};
  float bottom = height - statusH;
  const float logH = p.log ? (p.logExpanded ? kLogExpanded : kLogCollapsed) : 0;
  l.log = {0, bottom - logH, width, logH};
  bottom -= logH;
  const float timeH = p.timeline ? kTimelineHeight : 0;
  l.timeline = {0, bottom - timeH, width, timeH};
  bottom -= timeH;
  const float top = kMenuHeight;
  const float middleH = std::max(0.0f, bottom - top);
  auto side = [&](bool open, float asked) {
    return open ? std::min(std::max(asked, kMinSidePanelWidth), kSideShare * width) : 0.0f;
  };
  float leftW = side(p.data, p.dataWidth), rightW = side(p.right, p.rightWidth);
  if (const float room = kSidesShare * width; leftW + rightW > room) {  // both give way alike
    const float scale = room / (leftW + rightW);
    leftW *= scale, rightW *= scale;
  }
  l.left = {0, top, leftW, middleH};
  l.right = {width - rightW, top, rightW, middleH};
  l.centre = {leftW, top, std::max(0.0f, width - leftW - rightW), middleH};
  return l;
}

}  // namespace ghostlab::ui
