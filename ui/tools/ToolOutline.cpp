#include "ui/tools/ToolOutline.h"

#include <algorithm>
#include <vector>

#include <imgui.h>

#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
constexpr ImU32 kOutline = IM_COL32(255, 230, 60, 255);
constexpr ImU32 kFill = IM_COL32(255, 230, 60, 40);
constexpr ImU32 kBox = IM_COL32(80, 220, 255, 255);

void drawBox(ImDrawList* dl, const select::Camera& camera, const Eigen::AlignedBox3f& box, ImU32 colour) {
  ImVec2 corner[8];
  for (int k = 0; k < 8; ++k) {
    select::ScreenPoint sp;
    const Eigen::Vector3f c = box.corner(Eigen::AlignedBox3f::CornerType(k));
    if (!camera.project(c, sp)) return;  // a corner behind the camera: leave it out
    corner[k] = ImVec2(sp.pixel.x(), sp.pixel.y());
  }
  // Eigen's corner bits: 1 = x, 2 = y, 4 = z; an edge joins corners one bit apart.
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit)) dl->AddLine(corner[a], corner[a | bit], colour, 1.5f);
}
}  // namespace

void drawToolOutline(const LabelingTools& tools, const select::Camera& camera) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const auto& o = tools.outline();
  switch (tools.outlineTool()) {
    case ViewTool::Rectangle:
    case ViewTool::Box:
      if (o.size() == 4) {
        const ImVec2 a(std::min(o[0].x(), o[2].x()), std::min(o[0].y(), o[2].y()));
        const ImVec2 b(std::max(o[0].x(), o[2].x()), std::max(o[0].y(), o[2].y()));
        dl->AddRectFilled(a, b, kFill);
        dl->AddRect(a, b, kOutline, 0, 0, 1.5f);
      }
      break;
    case ViewTool::Lasso:
      if (o.size() >= 2) {
        std::vector<ImVec2> path;
        path.reserve(o.size());
        for (const auto& v : o) path.emplace_back(v.x(), v.y());
        dl->AddPolyline(path.data(), int(path.size()), kOutline, ImDrawFlags_Closed, 1.5f);
      }
      break;
    case ViewTool::Brush:
      if (o.size() == 1) dl->AddCircle(ImVec2(o[0].x(), o[0].y()), tools.brushRadius(), kOutline, 48, 1.5f);
      break;
    case ViewTool::Orbit: break;
  }
  if (tools.boxDraft()) drawBox(dl, camera, *tools.boxDraft(), kBox);
  else if (tools.lastBox()) drawBox(dl, camera, *tools.lastBox(), kBox);
}

}  // namespace ghostlab::ui
