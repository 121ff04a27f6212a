#pragma once
// Live robots over ROS 1: a FrameSource fed by topics through a real master. Robots are
// found by topic namespace as the master lists them (or taken from a RosConfig); clouds,
// odometry/pose, tf/tf_static and GhostLab's team topic are subscribed, and everything goes
// through LiveIngest (reorder window, validation, staleness). A watcher thread checks the
// master: when it goes away that is counted, and when it comes back every subscription is
// registered again (a restarted master knows nothing of us) and counted as a reconnect.
// One per process (roscpp's node is process-wide). Pimpl: no ROS header here.
#include <memory>
#include <string>
#include <vector>

#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"
#include "io/ros/RosTopicMap.h"

namespace ghostlab::io {

struct RosLiveOptions {
  std::string masterUri;      // "" = $ROS_MASTER_URI, else http://127.0.0.1:11311
  RosConfig config;
  std::string nodeName = "ghostlab_live";
  double pollInterval = 0.25;  // s between master checks / topic discovery
};

struct MasterStatus {
  bool up = false;
  std::string uri;
};

class RosLiveSource : public FrameSource {
 public:
  /// Starts the node and its threads. Does not wait for the master (it may come later).
  /// Throws std::runtime_error when roscpp cannot start (a bad master URI).
  explicit RosLiveSource(RosLiveOptions options);
  ~RosLiveSource() override;
  RosLiveSource(const RosLiveSource&) = delete;
  RosLiveSource& operator=(const RosLiveSource&) = delete;

  std::string name() const override { return "live"; }
  const std::vector<Robot>& robots() const override;
  /// Releases what the reorder window lets go and yields it; false when nothing is ready yet.
  bool next(FrameData& out, PoseSource& how) override;
  bool wakeOnArrival(std::function<void()> wake) override;
  bool holdsFrames() const override;
  /// True once close() was called and every frame was yielded.
  bool done() const override;

  /// Stops listening; the frames still in the reorder window are released to next().
  void close();

  std::vector<RobotLiveStatus> status() const;
  /// What the joining robots' descriptions noticed (LiveIngest::notes).
  std::vector<std::string> notes() const;
  /// Hands notes() to the session (Session::importNotes).
  void finish(Session& session) override;
  LiveFaults faults() const;
  MasterStatus master() const;
  /// Wall-clock seconds (ROS wall time).
  static double now();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable std::vector<Robot> robots_;
};

}  // namespace ghostlab::io
