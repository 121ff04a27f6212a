#include "ui/panels/ConnectPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace ghostlab::ui {

std::string lastSeenText(double ago) {
  if (ago < 0) return "never";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f s ago", ago);
  return b;
}

namespace {
void drawContinuousFilter(ConnectTab& tab) {
  ImGui::Separator();
  ImGui::Checkbox("filter continuously", &tab.filterContinuously);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(130);
  if (ImGui::BeginCombo("##live-filter", tab.filterName.c_str())) {
    for (const std::string& n : tab.filterChoices)
      if (ImGui::Selectable(n.c_str(), n == tab.filterName)) tab.filterName = n;
    ImGui::EndCombo();
  }
  if (!tab.filterState.empty()) ImGui::TextWrapped("%s", tab.filterState.c_str());
  if (tab.filterRows.empty()) return;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("live-filter-robots", tab.filterHasTruth ? 4 : 3, flags)) return;
  ImGui::TableSetupColumn("robot");
  ImGui::TableSetupColumn("kept");
  ImGui::TableSetupColumn("removed");
  if (tab.filterHasTruth) ImGui::TableSetupColumn("ghosts removed");
  ImGui::TableHeadersRow();
  for (const ConnectFilterRow& r : tab.filterRows) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%zu", r.kept);
    ImGui::TableNextColumn();
    ImGui::Text("%zu", r.removed);
    if (tab.filterHasTruth) {
      ImGui::TableNextColumn();
      ImGui::Text("%zu of %zu", r.ghostsRemoved, r.ghosts);
    }
  }
  ImGui::EndTable();
}
}  // namespace

void drawConnectPanel(PanelContext&, ConnectTab& tab) {
  tab.connectRequested = tab.disconnectRequested = false;
  ImGui::BeginDisabled(tab.connected);
  if (tab.ros1Available) {
    if (ImGui::RadioButton("ROS 1 (master)", tab.transport == LiveTransport::Ros1Master))
      tab.transport = LiveTransport::Ros1Master;
    ImGui::SameLine();
  }
  if (ImGui::RadioButton("ROS 2 (Foxglove bridge)", tab.transport == LiveTransport::FoxgloveBridge))
    tab.transport = LiveTransport::FoxgloveBridge;
  ImGui::SetNextItemWidth(-90);
  if (tab.transport == LiveTransport::Ros1Master) ImGui::InputText("master", tab.masterUri, sizeof tab.masterUri);
  else ImGui::InputText("bridge", tab.bridgeUrl, sizeof tab.bridgeUrl);
  ImGui::EndDisabled();
  const char* what = tab.transport == LiveTransport::Ros1Master ? "master" : "bridge";
  if (!tab.connected) {
    if (ImGui::Button("Connect")) tab.connectRequested = true;
  } else if (ImGui::Button("Disconnect")) {
    tab.disconnectRequested = true;
  }
  if (tab.connected) {
    ImGui::SameLine();
    if (tab.masterUp) ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "%s %s up", what, tab.masterShown.c_str());
    else ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "%s %s DOWN (waiting)", what, tab.masterShown.c_str());
  }
  if (!tab.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", tab.error.c_str());
  ImGui::TextWrapped("%zu frames, %zu points streamed; %s lost %zu, back %zu", tab.frames, tab.points, what, tab.masterLost,
                     tab.masterReconnects);
  if (tab.connected && tab.transport == LiveTransport::FoxgloveBridge) {
    if (tab.dropped > 0) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.5f, 0.3f, 1));
      ImGui::TextWrapped("%zu of %zu messages dropped (%zu clouds): the ingest falls behind the bridge", tab.dropped,
                         tab.received, tab.droppedClouds);
      ImGui::PopStyleColor();
    } else {
      ImGui::Text("%zu messages, none dropped", tab.received);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("At most %zu messages wait for the ingest (the most so far: %zu); past that the newest clouds\n"
                        "are dropped and counted, while poses and tf are kept.",
                        tab.queueLimit, tab.queuePeak);
  }
  // Columns at their own widths, scrolled sideways in a narrow panel (squeezed, the
  // headers read "last... s f"); as tall as its rows.
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit |
                                ImGuiTableFlags_ScrollX;
  const float rowH = ImGui::GetTextLineHeightWithSpacing() + 2 * ImGui::GetStyle().CellPadding.y;
  const float tableH = rowH * float(std::min<std::size_t>(tab.robots.size(), 12) + 1) + ImGui::GetStyle().ScrollbarSize + 4;
  if (ImGui::BeginTable("robots", 8, flags, ImVec2(0, tableH))) {
    for (const char* h : {"robot", "frames", "points", "msg/s", "latency", "last seen", "state", "faults"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const ConnectRow& r : tab.robots) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%zu", r.frames);
      ImGui::TableNextColumn();
      ImGui::Text("%zu", r.points);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", r.rateHz);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f ms", r.latency * 1000.0);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(lastSeenText(r.lastSeenAgo).c_str());
      ImGui::TableNextColumn();
      if (r.stale) ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "stale");
      else ImGui::TextUnformatted(r.joined ? "live" : "waiting");
      ImGui::TableNextColumn();
      if (r.stampJumps > 0)
        ImGui::Text("%zu bad, %zu late, %zu reord, %zu reconn, %zu jumps", r.malformed, r.late, r.reordered, r.reconnects,
                    r.stampJumps);
      else
        ImGui::Text("%zu bad, %zu late, %zu reord, %zu reconn", r.malformed, r.late, r.reordered, r.reconnects);
    }
    ImGui::EndTable();
  }
  drawContinuousFilter(tab);
}

}  // namespace ghostlab::ui
