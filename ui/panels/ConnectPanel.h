#pragma once
// Connect tab (issue 9, live robots): the ROS master URI, connect / disconnect, the master's
// state and a per-robot status table (frames, points, message rate, latency, last seen,
// stale, faults). The viewer's live binding (ui/app/LiveBinding) owns the connection and
// fills the table; the tab asks for connect / disconnect through its events. Offered only
// in builds with ROS (GHOSTLAB_WITH_ROS).
#include <cstddef>
#include <string>
#include <vector>

#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

/// One robot's line of the status table.
struct ConnectRow {
  std::string name;
  bool joined = false, stale = false;
  std::size_t frames = 0, points = 0;
  double rateHz = 0, latency = 0, lastSeenAgo = -1;
  std::size_t malformed = 0, late = 0, reordered = 0, reconnects = 0;
};

struct ConnectTab {
  char masterUri[256] = "http://127.0.0.1:11311";  // $ROS_MASTER_URI when set
  bool connected = false;   // a live source is open
  bool masterUp = false;
  std::string masterShown;  // the URI the source talks to
  std::vector<ConnectRow> robots;
  std::size_t frames = 0, points = 0;  // appended to the viewer's session
  std::size_t masterLost = 0, masterReconnects = 0;
  std::string error;
  // Events for the viewer, set by the tab this frame.
  bool connectRequested = false, disconnectRequested = false;
};

/// "12.3 s ago", "never" for the table's last-seen column.
std::string lastSeenText(double secondsAgo);

void drawConnectPanel(PanelContext& ctx, ConnectTab& tab);

}  // namespace ghostlab::ui
