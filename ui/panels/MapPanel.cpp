#include "ui/panels/MapPanel.h"
#include "ui/panels/PanelWindow.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "ui/colour/ColourModes.h"

namespace ghostlab::ui {

MapLayers buildMapLayers(const Session& s, const HeightBand& band, double r) {
  MapLayers out;
  const FusedCloud& c = s.cloud();
  out.section = CrossSectionGrid::fromCells(
      crossSectionCells(c.xyz.data(), c.size(), Eigen::Isometry3d::Identity(), band, r), r);
  out.poses.resize(s.robots.size());
  for (const Frame& f : s.frames())
    if (f.meta.robot >= 0 && std::size_t(f.meta.robot) < out.poses.size())
      out.poses[std::size_t(f.meta.robot)].push_back(f.meta.estimate);
  if (c.size() == 0) return out;
  Eigen::AlignedBox3f b;
  for (std::size_t i = 0; i < c.size(); ++i) b.extend(c.point(i));
  out.depthOriginX = cellIndex(b.min().x(), r);
  out.depthOriginY = cellIndex(b.min().y(), r);
  out.depthWidth = cellIndex(b.max().x(), r) - out.depthOriginX + 1;
  out.depthHeight = cellIndex(b.max().y(), r) - out.depthOriginY + 1;
  out.depthTop.assign(std::size_t(out.depthWidth) * std::size_t(out.depthHeight), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto p = c.point(i);
    if (p.z() >= band.zMin) continue;  // under the band: the clutter, not the ceiling
    const int ix = cellIndex(p.x(), r) - out.depthOriginX, iy = cellIndex(p.y(), r) - out.depthOriginY;
    float& top = out.depthTop[std::size_t(iy) * std::size_t(out.depthWidth) + std::size_t(ix)];
    if (std::isnan(top) || p.z() > top) top = p.z();
  }
  out.zLow = s.room ? 0.0f : b.min().z();
  out.zHigh = std::max(float(band.zMin), out.zLow + 0.01f);
  out.extent.extend(Eigen::Vector2d(out.depthOriginX * r, out.depthOriginY * r));
  out.extent.extend(Eigen::Vector2d((out.depthOriginX + out.depthWidth) * r, (out.depthOriginY + out.depthHeight) * r));
  for (const auto& track : out.poses)
    for (const Pose2& p : track) out.extent.extend(Eigen::Vector2d(p.x, p.y));
  return out;
}

std::vector<std::uint32_t> sectionImage(const CrossSectionGrid& g, std::uint32_t on) {
  std::vector<std::uint32_t> img(std::size_t(g.width()) * std::size_t(g.height()), 0u);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.occupied(x, y)) img[std::size_t(y) * std::size_t(g.width()) + std::size_t(x)] = on;
  return img;
}

const MapLayers& MapTab::layersFor(const Session& s) {
  if (!layers || layersOf != &s || layersPoints != s.pointCount() || layersEpoch != epoch || layersZMin != zMin ||
      layersZMax != zMax || layersResolution != resolution) {
    layers = buildMapLayers(s, band(), resolution);
    layersOf = &s;
    layersPoints = s.pointCount();
    layersEpoch = epoch;
    layersZMin = zMin;
    layersZMax = zMax;
    layersResolution = resolution;
  }
  return *layers;
}

namespace {

ImU32 toImU32(Rgb8 c, int a = 255) { return IM_COL32(c.r, c.g, c.b, a); }

/// World x-y to a canvas: equal scale on both axes, y up, the extent fitted in.
struct Canvas {
  ImVec2 origin, size;
  Eigen::AlignedBox2d world;
  double scale = 1;
  ImVec2 at(double x, double y) const {
    const double ox = origin.x + 0.5 * (size.x - scale * world.sizes().x());
    const double oy = origin.y + 0.5 * (size.y + scale * world.sizes().y());
    return ImVec2(float(ox + (x - world.min().x()) * scale), float(oy - (y - world.min().y()) * scale));
  }
};

void drawCells(ImDrawList* dl, const Canvas& cv, double r, int ox, int oy, int w, int h,
               const std::function<std::optional<ImU32>(int, int)>& colour) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (auto c = colour(x, y)) {
        const ImVec2 a = cv.at((ox + x) * r, (oy + y + 1) * r), b = cv.at((ox + x + 1) * r, (oy + y) * r);
        dl->AddRectFilled(a, ImVec2(std::max(b.x, a.x + 1), std::max(b.y, a.y + 1)), *c);
      }
}

void mapView(PanelContext& ctx, MapTab& tab, const MapLayers& L) {
  const float w = ImGui::GetContentRegionAvail().x;
  const ImVec2 size(w, std::max(160.0f, std::min(w, 360.0f)));
  Canvas cv{ImGui::GetCursorScreenPos(), size, L.extent, 1};
  if (L.extent.isEmpty() || L.extent.sizes().maxCoeff() <= 0) {
    ImGui::TextDisabled("no points");
    return;
  }
  cv.scale = std::min(size.x / L.extent.sizes().x(), size.y / L.extent.sizes().y());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(cv.origin, ImVec2(cv.origin.x + size.x, cv.origin.y + size.y), IM_COL32(20, 20, 24, 255));
  const double r = tab.resolution;
  if (tab.showDepth)
    drawCells(dl, cv, r, L.depthOriginX, L.depthOriginY, L.depthWidth, L.depthHeight, [&](int x, int y) -> std::optional<ImU32> {
      const float z = L.depthTop[std::size_t(y) * std::size_t(L.depthWidth) + std::size_t(x)];
      if (std::isnan(z)) return std::nullopt;
      return toImU32(palette::heightRamp((z - L.zLow) / (L.zHigh - L.zLow)), 150);
    });
  if (tab.showSection)
    drawCells(dl, cv, r, L.section.originX(), L.section.originY(), L.section.width(), L.section.height(),
              [&](int x, int y) -> std::optional<ImU32> {
                if (!L.section.occupied(x, y)) return std::nullopt;
                return IM_COL32(255, 255, 255, 255);
              });
  if (tab.showPoses && ctx.session)
    for (std::size_t rb = 0; rb < L.poses.size(); ++rb) {
      const ImU32 col = toImU32(rb < ctx.session->robots.size() ? ctx.session->robots[rb].displayColour : Rgb8{200, 200, 200});
      const auto& track = L.poses[rb];
      for (std::size_t i = 1; i < track.size(); ++i)
        dl->AddLine(cv.at(track[i - 1].x, track[i - 1].y), cv.at(track[i].x, track[i].y), col, 1.5f);
      if (!track.empty()) {
        const Pose2& p = track.back();
        dl->AddCircleFilled(cv.at(p.x, p.y), 4.0f, col);
        dl->AddLine(cv.at(p.x, p.y), cv.at(p.x + 0.5 * std::cos(p.theta), p.y + 0.5 * std::sin(p.theta)), col, 2.0f);
      }
    }
  if (tab.showSightings)
    for (std::size_t i = 0; i < tab.sightings.size() && i < tab.sightingObservers.size(); ++i) {
      const Sighting& s = tab.sightings[i];
      const Pose2& o = tab.sightingObservers[i];
      const double a = o.theta + s.bearing;
      dl->AddLine(cv.at(o.x, o.y), cv.at(o.x + s.range * std::cos(a), o.y + s.range * std::sin(a)),
                  s.target >= 0 ? IM_COL32(0, 255, 255, 220) : IM_COL32(255, 120, 0, 200), 1.0f);
    }
  if (tab.surface) {  // the scored window of the chosen scan
    const ScoreSurface& sf = *tab.surface;
    const double hx = sf.window.halfCellsX * sf.resolution, hy = sf.window.halfCellsY * sf.resolution;
    dl->AddRect(cv.at(sf.window.centreX - hx, sf.window.centreY + hy), cv.at(sf.window.centreX + hx, sf.window.centreY - hy),
                IM_COL32(255, 60, 60, 255));
  }
  ImGui::Dummy(size);
  const auto named = std::count_if(tab.sightings.begin(), tab.sightings.end(), [](const Sighting& s) { return s.target >= 0; });
  ImGui::TextDisabled("%zu cross-section cells, %dx%d depth cells", L.section.occupiedCount(), L.depthWidth, L.depthHeight);
  if (!tab.sightings.empty())
    ImGui::TextDisabled("%zu sightings: %td of a team-mate (cyan), %td unexplained (orange)", tab.sightings.size(), named,
                        std::ptrdiff_t(tab.sightings.size()) - named);
}

void surfaceView(const ScoreSurface& sf) {
  const SearchResult& res = sf.result;
  if (res.surface.empty()) return;
  ImGui::Text("Scan %zu: best %d coincident cells at (%.2f, %.2f, %.1f deg)", sf.frame, res.best.score, res.best.pose.x,
              res.best.pose.y, res.best.pose.theta * 180.0 / M_PI);
  const float w = ImGui::GetContentRegionAvail().x;
  const float cell = std::max(1.0f, std::min(w / float(res.nx), 220.0f / float(res.ny)));
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (int j = 0; j < res.ny; ++j)
    for (int i = 0; i < res.nx; ++i) {
      const int v = res.surface[std::size_t(j) * std::size_t(res.nx) + std::size_t(i)];
      const Rgb8 c = palette::heightRamp(sf.maxScore > 0 ? float(v) / float(sf.maxScore) : 0.0f);
      const ImVec2 a(o.x + i * cell, o.y + (res.ny - 1 - j) * cell);  // dj up
      dl->AddRectFilled(a, ImVec2(a.x + cell, a.y + cell), toImU32(c));
    }
  const int bi = res.best.di + sf.window.halfCellsX, bj = res.best.dj + sf.window.halfCellsY;
  const ImVec2 a(o.x + bi * cell, o.y + (res.ny - 1 - bj) * cell);
  dl->AddRect(a, ImVec2(a.x + cell, a.y + cell), IM_COL32(255, 255, 255, 255), 0, 0, 2.0f);
  ImGui::Dummy(ImVec2(cell * res.nx, cell * res.ny));
  ImGui::TextDisabled("%d x %d translations x %d headings, best over headings (max %d)", res.nx, res.ny,
                      res.headingCount, sf.maxScore);
}

}  // namespace

void drawMapPanel(PanelContext& ctx, MapTab& tab) {
  tab.surfaceRequested = tab.sightingsRequested = tab.localizeRequested = false;
  if (!ctx.session || ctx.session->pointCount() == 0) {
    ImGui::TextDisabled("Open a session to see its map.");
    return;
  }
  ImGui::SetNextItemWidth(180);
  ImGui::DragFloatRange2("band z (m)", &tab.zMin, &tab.zMax, 0.01f, -1.0f, 10.0f, "%.2f", "%.2f");
  if (tab.zMax <= tab.zMin) tab.zMax = tab.zMin + 0.01f;
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("cell (m)", &tab.resolution, 0.05f, 0.5f, "%.2f");
  ImGui::Checkbox("depth", &tab.showDepth);
  sameLineIfFits(checkboxWidth("cross-section"));
  ImGui::Checkbox("cross-section", &tab.showSection);
  sameLineIfFits(checkboxWidth("poses"));
  ImGui::Checkbox("poses", &tab.showPoses);
  sameLineIfFits(checkboxWidth("sightings"));
  ImGui::Checkbox("sightings", &tab.showSightings);
  mapView(ctx, tab, tab.layersFor(*ctx.session));

  if (ImGui::Button("Detect sightings")) tab.sightingsRequested = true;
  ImGui::Separator();
  const int last = std::max(0, int(ctx.session->frames().size()) - 1);
  tab.scanFrame = std::clamp(tab.scanFrame, 0, last);
  ImGui::SetNextItemWidth(160);
  ImGui::SliderInt("scan", &tab.scanFrame, 0, last);
  ImGui::SameLine();
  if (ImGui::Button("Score surface")) tab.surfaceRequested = true;
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("search +- m", &tab.searchHalfMetres, 0.1f, 3.0f, "%.1f");
  sameLineIfFits(100 + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize("+- deg").x);
  ImGui::SetNextItemWidth(100);
  ImGui::SliderFloat("+- deg", &tab.searchHalfAngleDeg, 0.0f, 180.0f, "%.0f");
  if (tab.surface) surfaceView(*tab.surface);
  ImGui::Separator();
  ImGui::RadioButton("single", &tab.mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("cooperative", &tab.mode, 1);
  if (tab.mode == 1) {
    ImGui::TextDisabled("anchor:");
    ImGui::SameLine();
    ImGui::RadioButton("observer", &tab.anchoring, 0);
    ImGui::SameLine();
    ImGui::RadioButton("true starts", &tab.anchoring, 1);
  }
  if (ImGui::Button("Apply localization")) tab.localizeRequested = true;
  if (tab.report && tab.report->hasTruth) {
    ImGui::Text("%s: mean position error %.3f m (odometry %.3f m), %zu scans", toString(tab.report->mode),
                tab.report->meanPositionError, tab.report->meanOdometryError, tab.report->evaluated);
    if (tab.report->refined)
      ImGui::Text("pose graph: %.3f m before, %.3f m after (%d rounds, %zu constraints, %.2f s)",
                  tab.report->meanSequentialError, tab.report->meanPositionError, tab.report->refinement.rounds,
                  tab.report->refinement.graph.constraints.size(), tab.report->refinement.seconds);
  }
  if (!tab.message.empty()) ImGui::TextWrapped("%s", tab.message.c_str());
}

}  // namespace ghostlab::ui
