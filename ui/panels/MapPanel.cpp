#include "ui/panels/MapPanel.h"
#include "ui/panels/PanelWindow.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <utility>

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

void MapTab::setReport(LocalizationReport r) {
  report = std::move(r);
  graph.reset();
  solution = {};
  if (report->refined) {
    graph = report->refinement.graph;
    solution = report->refinement.solution;
  }
  ++graphRevision;
  resolving = resolved = false;
  graphLines.clear();
  hoveredConstraint = -1;
}

void MapTab::toggleConstraint(std::size_t k) {
  if (!graph || k >= graph->constraints.size()) return;
  graph->constraints[k].enabled = !graph->constraints[k].enabled;
  ++graphRevision;
  resolveRequested = true;
}

std::uint32_t constraintColour(ConstraintKind k) {
  // Apart from each other and from the robots' own red, blue, green and yellow (the nodes).
  switch (k) {
    case ConstraintKind::Odometry: return IM_COL32(190, 190, 190, 255);     // light grey
    case ConstraintKind::Sighting: return IM_COL32(255, 140, 0, 255);       // orange
    case ConstraintKind::Mutual: return IM_COL32(255, 50, 200, 255);        // magenta
    case ConstraintKind::ScanMatch: return IM_COL32(0, 220, 180, 255);      // teal
    case ConstraintKind::LoopClosure: return IM_COL32(170, 140, 255, 255);  // lavender
  }
  return IM_COL32(255, 255, 255, 255);
}

double constraintStrength(const PoseConstraint& c, double weight) {
  const double meanInfo = 0.5 * (c.information(0, 0) + c.information(1, 1));
  return std::max(0.0, weight) * std::sqrt(std::max(0.0, meanInfo));
}

float constraintWidth(double strength) {
  if (!(strength > 10.0)) return 1.0f;
  return std::min(kMaxConstraintWidth, 1.0f + float(std::log2(strength / 10.0)));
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

/// The graph's nodes as drawn: each frame's localized pose (the re-solved one after a
/// re-solve), or the graph's own when the report does not match it.
std::vector<Pose2> graphNodes(const MapTab& tab) {
  const TeamPoseGraph& g = *tab.graph;
  std::vector<Pose2> nodes = g.poses;
  if (tab.report && tab.report->scans.size() == nodes.size())
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i] = tab.report->scans[i].pose;
  return nodes;
}

Eigen::Vector2f toVec(ImVec2 p) { return Eigen::Vector2f(p.x, p.y); }
ImVec2 toIm(const Eigen::Vector2f& p) { return ImVec2(p.x(), p.y()); }

/// Each constraint's line on the canvas, from its node a to its node b (a unary scan match:
/// from the pose the match measured to the node); the lines joining the same two nodes are
/// spread kConstraintSpacing apart across their direction.
std::vector<ScreenSegment> graphLinesOn(const Canvas& cv, const TeamPoseGraph& g, const std::vector<Pose2>& nodes) {
  std::vector<ScreenSegment> lines(g.constraints.size());
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> joining;
  for (std::size_t k = 0; k < g.constraints.size(); ++k) {
    const PoseConstraint& c = g.constraints[k];
    if (c.a < nodes.size() && c.b < nodes.size()) joining[std::minmax(c.a, c.b)].push_back(k);
  }
  for (const auto& group : joining) {
    const std::size_t lo = group.first.first, hi = group.first.second;
    const std::vector<std::size_t>& ks = group.second;
    for (std::size_t j = 0; j < ks.size(); ++j) {
      const PoseConstraint& c = g.constraints[ks[j]];
      Eigen::Vector2f p = toVec(cv.at(nodes[lo].x, nodes[lo].y)), q = toVec(cv.at(nodes[hi].x, nodes[hi].y));
      if (lo == hi) p = toVec(cv.at(c.relative.x, c.relative.y));
      const Eigen::Vector2f d = q - p;
      const Eigen::Vector2f across = d.norm() > 0.5f ? Eigen::Vector2f(-d.y(), d.x()) / d.norm() : Eigen::Vector2f(0, 0);
      const Eigen::Vector2f off = across * (float(j) - 0.5f * float(ks.size() - 1)) * kConstraintSpacing;
      ScreenSegment seg{p + off, q + off};
      if (c.a != lo) std::swap(seg.a, seg.b);  // a -> b as the constraint has it
      lines[ks[j]] = seg;
    }
  }
  return lines;
}

void dashedLine(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float width) {
  const float len = std::hypot(b.x - a.x, b.y - a.y);
  if (len < 1.0f) return;
  const ImVec2 u((b.x - a.x) / len, (b.y - a.y) / len);
  for (float t = 0; t < len; t += 8.0f) {
    const float e = std::min(len, t + 4.0f);
    dl->AddLine(ImVec2(a.x + u.x * t, a.y + u.y * t), ImVec2(a.x + u.x * e, a.y + u.y * e), col, width);
  }
}

/// The graph over the map: constraints, then the nodes on top.
void drawGraph(PanelContext& ctx, const MapTab& tab, const Canvas& cv, const std::vector<Pose2>& nodes) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const TeamPoseGraph& g = *tab.graph;
  for (std::size_t k = 0; k < g.constraints.size() && k < tab.graphLines.size(); ++k) {
    const PoseConstraint& c = g.constraints[k];
    const ScreenSegment& seg = tab.graphLines[k];
    const ImU32 base = constraintColour(c.kind);
    if (int(k) == tab.hoveredConstraint)
      dl->AddLine(toIm(seg.a), toIm(seg.b), IM_COL32(255, 255, 255, 255), kMaxConstraintWidth + 3.0f);
    if (!c.enabled) {
      dashedLine(dl, toIm(seg.a), toIm(seg.b), (base & ~IM_COL32_A_MASK) | IM_COL32(0, 0, 0, 150), 1.5f);
      continue;
    }
    const double weight = k < tab.solution.weight.size() ? tab.solution.weight[k] : 1.0;
    const float width = constraintWidth(constraintStrength(c, weight));
    // Faded as the robust loss turns it down: a rejected sighting is a faint line.
    const auto alpha = ImU32(std::lround(255.0 * (0.3 + 0.7 * std::clamp(weight, 0.0, 1.0))));
    const ImU32 col = (base & ~IM_COL32_A_MASK) | (alpha << IM_COL32_A_SHIFT);
    if (c.a == c.b && (seg.b - seg.a).norm() < 2.0f) {
      dl->AddCircle(toIm(seg.b), 6.0f, col, 12, width);  // a unary match on its own node
      continue;
    }
    dl->AddLine(toIm(seg.a), toIm(seg.b), col, width);
    if (c.kind == ConstraintKind::Sighting) {  // one-way: an arrowhead at the robot seen
      const Eigen::Vector2f d = seg.b - seg.a;
      const float len = d.norm();
      if (len > 14.0f) {
        const Eigen::Vector2f u = d / len, n(-u.y(), u.x());
        const Eigen::Vector2f tip = seg.b - 5.0f * u, base = tip - 7.0f * u;
        dl->AddTriangleFilled(toIm(tip), toIm(base + 4.0f * n), toIm(base - 4.0f * n), col);
      }
    }
  }
  const auto& frames = ctx.session->frames();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int robot = i < frames.size() ? frames[i].meta.robot : -1;
    const Rgb8 rc = robot >= 0 && std::size_t(robot) < ctx.session->robots.size()
                        ? ctx.session->robots[std::size_t(robot)].displayColour
                        : Rgb8{200, 200, 200};
    const ImVec2 p = cv.at(nodes[i].x, nodes[i].y);
    if (i < g.fixed.size() && g.fixed[i]) {  // the anchor: a square
      dl->AddRectFilled(ImVec2(p.x - 4, p.y - 4), ImVec2(p.x + 4, p.y + 4), IM_COL32(0, 0, 0, 255));
      dl->AddRectFilled(ImVec2(p.x - 3, p.y - 3), ImVec2(p.x + 3, p.y + 3), toImU32(rc));
    } else {
      dl->AddCircleFilled(p, 4.0f, IM_COL32(0, 0, 0, 255));
      dl->AddCircleFilled(p, 3.0f, toImU32(rc));
    }
  }
}

void graphTooltip(const MapTab& tab) {
  const std::size_t k = std::size_t(tab.hoveredConstraint);
  const PoseConstraint& c = tab.graph->constraints[k];
  ImGui::BeginTooltip();
  ImGui::Text("%s, scan %zu -> scan %zu", toString(c.kind), c.a, c.b);
  if (c.enabled && k < tab.solution.residual.size())
    ImGui::Text("residual %.2f sigma, weight %.2f", tab.solution.residual[k], tab.solution.weight[k]);
  ImGui::TextDisabled(c.enabled ? "click: switch off and re-solve" : "switched off; click: switch on and re-solve");
  ImGui::EndTooltip();
}

/// One row per kind: a sample of its line, its name and how many of its constraints are on.
void graphLegend(const TeamPoseGraph& g) {
  static constexpr ConstraintKind kinds[] = {ConstraintKind::Odometry, ConstraintKind::Mutual, ConstraintKind::Sighting,
                                             ConstraintKind::ScanMatch, ConstraintKind::LoopClosure};
  static constexpr const char* names[] = {"odometry", "mutual sighting", "sighting (seeing -> seen)", "scan match",
                                          "loop closure"};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float h = ImGui::GetTextLineHeight();
  bool first = true;
  for (int i = 0; i < 5; ++i) {
    std::size_t on = 0, all = 0;
    for (const PoseConstraint& c : g.constraints)
      if (c.kind == kinds[i]) {
        ++all;
        on += c.enabled;
      }
    char label[80];
    if (on == all)
      std::snprintf(label, sizeof label, "%s %zu", names[i], all);
    else
      std::snprintf(label, sizeof label, "%s %zu (%zu off)", names[i], all, all - on);
    const float width = 22.0f + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
    if (!first) sameLineIfFits(width + ImGui::GetStyle().ItemSpacing.x);
    first = false;
    const ImVec2 o = ImGui::GetCursorScreenPos();
    dl->AddLine(ImVec2(o.x + 1, o.y + 0.5f * h), ImVec2(o.x + 21, o.y + 0.5f * h), constraintColour(kinds[i]), 3.0f);
    ImGui::Dummy(ImVec2(22.0f, h));
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("thicker = stronger (information x robust weight), faint = turned down by the robust loss, "
                     "dashed = off; click a line to switch it off or on");
  ImGui::PopStyleColor();
}

void mapView(PanelContext& ctx, MapTab& tab, const MapLayers& L) {
  const float w = ImGui::GetContentRegionAvail().x;
  const bool graph = tab.showGraph && tab.graph;
  const std::vector<Pose2> nodes = graph ? graphNodes(tab) : std::vector<Pose2>{};
  Eigen::AlignedBox2d world = L.extent;
  for (const Pose2& p : nodes) world.extend(Eigen::Vector2d(p.x, p.y));
  // As tall as the world's aspect asks at the panel's width, within 160-480 px.
  const double aspect = world.isEmpty() || world.sizes().x() <= 0 ? 1.0 : world.sizes().y() / world.sizes().x();
  const ImVec2 size(w, std::clamp(float(w * aspect), 160.0f, 480.0f));
  Canvas cv{ImGui::GetCursorScreenPos(), size, world, 1};
  if (world.isEmpty() || world.sizes().maxCoeff() <= 0) {
    ImGui::TextDisabled("no points");
    return;
  }
  cv.scale = std::min(size.x / std::max(1e-9, world.sizes().x()), size.y / std::max(1e-9, world.sizes().y()));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(cv.origin, ImVec2(cv.origin.x + size.x, cv.origin.y + size.y), IM_COL32(20, 20, 24, 255));
  // The canvas takes the clicks (a constraint switched by clicking its line).
  ImGui::InvisibleButton("##map canvas", size);
  const bool clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  const bool hovered = ImGui::IsItemHovered();
  tab.hoveredConstraint = -1;
  if (graph) {
    tab.graphLines = graphLinesOn(cv, *tab.graph, nodes);
    if (hovered)
      if (auto k = nearestSegment(toVec(ImGui::GetIO().MousePos), tab.graphLines, kConstraintPickReach)) {
        tab.hoveredConstraint = int(*k);
        if (clicked) tab.toggleConstraint(*k);
      }
  } else {
    tab.graphLines.clear();
  }
  const double r = tab.resolution;
  const int layerAlpha = graph ? 90 : 150;  // the graph's colours stand out over a dimmed map
  if (tab.showDepth)
    drawCells(dl, cv, r, L.depthOriginX, L.depthOriginY, L.depthWidth, L.depthHeight, [&](int x, int y) -> std::optional<ImU32> {
      const float z = L.depthTop[std::size_t(y) * std::size_t(L.depthWidth) + std::size_t(x)];
      if (std::isnan(z)) return std::nullopt;
      return toImU32(palette::heightRamp((z - L.zLow) / (L.zHigh - L.zLow)), layerAlpha);
    });
  if (tab.showSection)
    drawCells(dl, cv, r, L.section.originX(), L.section.originY(), L.section.width(), L.section.height(),
              [&](int x, int y) -> std::optional<ImU32> {
                if (!L.section.occupied(x, y)) return std::nullopt;
                return graph ? IM_COL32(85, 85, 90, 255) : IM_COL32(255, 255, 255, 255);
              });
  if (tab.showPoses && ctx.session && !graph)  // the graph's nodes are the poses when it is shown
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
  if (graph) {
    drawGraph(ctx, tab, cv, nodes);
    if (tab.hoveredConstraint >= 0) graphTooltip(tab);
    graphLegend(*tab.graph);
  }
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
  if (tab.graph) {
    sameLineIfFits(checkboxWidth("pose graph"));
    ImGui::Checkbox("pose graph", &tab.showGraph);
  }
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
    if (tab.report->refined) {
      ImGui::Text("pose graph: %.3f m before, %.3f m after (%d rounds, %zu constraints, %.2f s)",
                  tab.report->meanSequentialError, tab.report->meanPositionError, tab.report->refinement.rounds,
                  tab.report->refinement.graph.constraints.size(), tab.report->refinement.seconds);
      ImGui::Text("heading: %.2f deg before, %.2f deg after", tab.report->meanSequentialHeadingError * 180.0 / M_PI,
                  tab.report->meanHeadingError * 180.0 / M_PI);
    }
  }
  if (tab.graph) {
    const auto off = std::count_if(tab.graph->constraints.begin(), tab.graph->constraints.end(),
                                   [](const PoseConstraint& c) { return !c.enabled; });
    if (tab.resolving)
      ImGui::TextDisabled("re-solving the pose graph...");
    else if (tab.resolved)
      ImGui::TextDisabled("re-solved with %td constraints off: Apply localization applies these poses", off);
    if (off > 0) {
      if (ImGui::Button("All constraints on")) {
        for (PoseConstraint& c : tab.graph->constraints) c.enabled = true;
        ++tab.graphRevision;
        tab.resolveRequested = true;
      }
    }
  }
  if (!tab.message.empty()) ImGui::TextWrapped("%s", tab.message.c_str());
}

}  // namespace ghostlab::ui
