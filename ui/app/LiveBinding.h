#pragma once
// The viewer's side of the Connect tab: the live ROS source (io/ros/RosLiveSource) opened
// and closed on the tab's request, its frames appended to the session the viewer shows as
// they arrive (each frame of the window: what is ready, never waiting), and the per-robot
// status table filled from the source. Without ROS (GHOSTLAB_WITH_ROS unset) the tab is
// not offered and nothing here connects.
#include <functional>
#include <memory>
#include <string>

#include "core/model/Session.h"
#include "io/FrameSource.h"
#include "ui/app/LogBook.h"
#include "ui/panels/ConnectPanel.h"

namespace ghostlab::ui {

struct LiveHost {
  LogBook& log;
  std::shared_ptr<Session> session;  // what the viewer shows
  std::string source;                // its name ("live:URI" while connected)
  /// A job reads the session: frames wait in the source (nothing is lost) until it ends.
  bool sessionInUse = false;
  /// Shows a new, empty session named `source` for the frames to stream into.
  std::function<void(std::shared_ptr<Session>, std::string source)> show;
  /// Frames were appended to the shown session (refresh the scene incrementally).
  std::function<void(std::size_t frames)> grew;
};

class LiveBinding {
 public:
  LiveBinding();
  ~LiveBinding();
  LiveBinding(const LiveBinding&) = delete;
  LiveBinding& operator=(const LiveBinding&) = delete;

  /// Built with ROS: the Connect tab is offered.
  static bool available();
  ConnectTab tab;
  /// The tab for PanelContext (null without ROS).
  ConnectTab* tabForPanel() { return available() ? &tab : nullptr; }

  /// After the panels: connect / disconnect as asked, then stream what is ready.
  void afterPanels(LiveHost& host);
  void disconnect();

  /// Appends every frame `source` has ready to `session` (robots the source added join
  /// the session first); returns the frames appended. What afterPanels streams with.
  static std::size_t pump(io::FrameSource& source, Session& session);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
