#pragma once
// Connect tab (issue 9, live robots; issue 17: ROS 2): the source (a ROS 1 master URI, or a
// ROS 2 Foxglove bridge's ws:// URL), connect / disconnect, the master's or bridge's
// state and a per-robot status table (frames, points, message rate, latency, last seen,
// stale, faults), and continuous filtering: a filter kept running on the frames as they
// arrive, the view's outcome colours following (ui/app/LiveBinding, core/analysis/LiveFilter).
// The viewer's live binding owns the connection and the filter and fills the tables; the tab
// asks for connect / disconnect through its events. The Foxglove bridge is offered in every
// build; the ROS 1 master only in builds with ROS (GHOSTLAB_WITH_ROS).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

/// One robot's line of the continuous filter's table (session robots, joining order).
struct ConnectFilterRow {
  std::string name;
  std::size_t kept = 0, removed = 0, ghosts = 0, ghostsRemoved = 0;
};

/// One robot's line of the status table.
struct ConnectRow {
  std::string name;
  bool joined = false, stale = false;
  std::size_t frames = 0, points = 0;
  double rateHz = 0, latency = 0, lastSeenAgo = -1;
  std::size_t malformed = 0, late = 0, reordered = 0, reconnects = 0;
  std::size_t stampJumps = 0;  // stamps refused for jumping (hours forward or back)
};

/// Where the live team comes from.
enum class LiveTransport : std::uint8_t { Ros1Master, FoxgloveBridge };

struct ConnectTab {
  LiveTransport transport = LiveTransport::Ros1Master;  // ROS 2 (Foxglove bridge) in builds without ROS 1
  char masterUri[256] = "http://127.0.0.1:11311";  // $ROS_MASTER_URI when set
  char bridgeUrl[256] = "ws://127.0.0.1:8765";     // a foxglove_bridge (ROS 2)
  std::size_t bridgeQueue = 1024;  // messages waiting for the ingest before clouds are dropped (`live --queue`)
  bool ros1Available = true;                      // the build has ROS 1 (set by the binding)
  bool connected = false;   // a live source is open
  bool masterUp = false;
  std::string masterShown;  // the URI the source talks to
  std::vector<ConnectRow> robots;
  std::size_t frames = 0, points = 0;  // appended to the viewer's session
  std::size_t masterLost = 0, masterReconnects = 0;
  // A Foxglove bridge's transport: messages received, dropped because the ingest fell behind
  // (clouds first), the most that waited at once, and the queue's bound.
  std::size_t received = 0, dropped = 0, droppedClouds = 0, queuePeak = 0, queueLimit = 0;
  std::string error;
  // Continuous filtering: asked for with the checkbox, the filter by name.
  bool filterContinuously = false;
  std::string filterName = "position";
  std::vector<std::string> filterChoices;  // filled by the binding (the registry's names)
  std::string filterState;                 // "position, incremental: 12 runs, last 8 ms, ..."
  bool filterHasTruth = false;             // the ghost column means something
  std::vector<ConnectFilterRow> filterRows;
  // Events for the viewer, set by the tab this frame.
  bool connectRequested = false, disconnectRequested = false;
};

/// "12.3 s ago", "never" for the table's last-seen column.
std::string lastSeenText(double secondsAgo);

void drawConnectPanel(PanelContext& ctx, ConnectTab& tab);

}  // namespace ghostlab::ui
