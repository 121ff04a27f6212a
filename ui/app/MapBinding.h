#pragma once
// The viewer's side of the Map tab: the tab's state, and the background jobs it asks for -
// the match-score surface of a scan (searchDistribution of the scan's cross-section against
// the other scans' map), the beacon sightings of every frame, and localization (localize in
// a job; applyLocalization on the UI thread once no other job reads the session, then the
// viewer re-registers the scene and the view follows), and the re-solve of the pose graph
// after a constraint was switched in the tab (solve() in a job; the report's poses and
// errors follow; "Apply localization" then applies those poses).
#include <functional>
#include <memory>
#include <optional>

#include "core/model/Session.h"
#include "ui/state/LogBook.h"
#include "ui/jobs/JobRunner.h"
#include "ui/panels/MapPanel.h"

namespace ghostlab::ui {

struct MapHost {
  JobRunner& jobs;
  std::shared_ptr<Session> session;  // null: nothing open
  LogBook& log;
  /// The session's frames were moved (applyLocalization): refresh the scene's points and
  /// follow with the view. UI thread.
  std::function<void()> reregistered;
};

/// The score surface of frame `frame`: its returns in the band (body frame) matched
/// against the cross-section of every other frame's fused points, over a window about the
/// frame's estimated pose (one-degree headings).
ScoreSurface scoreSurfaceOf(const Session& session, std::size_t frame, const HeightBand& band, double resolution,
                            double halfMetres, double halfAngle);

class MapBinding {
 public:
  MapTab tab;
  MapTab* tabForPanel() { return &tab; }
  void sessionChanged();
  /// After the panels were drawn: starts the jobs the tab asked for.
  void afterPanels(MapHost& host);

 private:
  /// Moves the frames to a finished localization once no job reads the session.
  void applyPending(MapHost& host);
  /// Re-solves the tab's graph in a job.
  void resolveGraph(MapHost& host);
  std::optional<LocalizationReport> pending_;
  bool pendingResolved_ = false;  // pending_ is the tab's re-solved report, not a fresh localization
  std::uint64_t sessionEpoch_ = 0;
};

}  // namespace ghostlab::ui
