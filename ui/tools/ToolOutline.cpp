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

// A box corner on screen, whatever the camera's depth range (the box may reach beyond the
// clipping range fitted to the scene); false behind the eye.
bool onScreen(const select::Camera& camera, const Eigen::Vector3f& p, const ImVec2& origin, ImVec2& out) {
  const Eigen::Vector4f clip = camera.viewProjection() * p.homogeneous();
  if (clip.w() <= 1e-6f) return false;
  const auto vp = camera.viewport();
  out = ImVec2(origin.x + (clip.x() / clip.w() + 1.0f) * 0.5f * float(vp.width),
               origin.y + (1.0f - clip.y() / clip.w()) * 0.5f * float(vp.height));
  return true;
}

void drawBox(ImDrawList* dl, const select::Camera& camera, const ImVec2& origin, const Eigen::AlignedBox3f& box,
             ImU32 colour) {
  ImVec2 corner[8];
  bool seen[8];
  for (int k = 0; k < 8; ++k) seen[k] = onScreen(camera, box.corner(Eigen::AlignedBox3f::CornerType(k)), origin, corner[k]);
  // Eigen's corner bits: 1 = x, 2 = y, 4 = z; an edge joins corners one bit apart.
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4})
      if (!(a & bit) && seen[a] && seen[a | bit]) dl->AddLine(corner[a], corner[a | bit], colour, 1.5f);
}
}  // namespace

void drawToolOutline(const LabelingTools& tools, const select::Camera& camera, Eigen::Vector2f viewOrigin) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImVec2 origin(viewOrigin.x(), viewOrigin.y());
  auto at = [&](const Eigen::Vector2f& v) { return ImVec2(origin.x + v.x(), origin.y + v.y()); };
  const auto& o = tools.outline();
  switch (tools.outlineTool()) {
    case ViewTool::Rectangle:
    case ViewTool::Box:
      if (o.size() == 4) {
        const ImVec2 a = at({std::min(o[0].x(), o[2].x()), std::min(o[0].y(), o[2].y())});
        const ImVec2 b = at({std::max(o[0].x(), o[2].x()), std::max(o[0].y(), o[2].y())});
        dl->AddRectFilled(a, b, kFill);
        dl->AddRect(a, b, kOutline, 0, 0, 1.5f);
      }
      break;
    case ViewTool::Lasso:
      if (o.size() >= 2) {
        std::vector<ImVec2> path;
        path.reserve(o.size());
        for (const auto& v : o) path.push_back(at(v));
        dl->AddPolyline(path.data(), int(path.size()), kOutline, ImDrawFlags_Closed, 1.5f);
      }
      break;
    case ViewTool::Brush:
      if (o.size() == 1) dl->AddCircle(at(o[0]), tools.brushRadius(), kOutline, 48, 1.5f);
      break;
    case ViewTool::Orbit: break;
  }
  if (tools.boxDraft()) drawBox(dl, camera, origin, *tools.boxDraft(), kBox);
  else if (tools.lastBox()) drawBox(dl, camera, origin, *tools.lastBox(), kBox);
}

}  // namespace ghostlab::ui
