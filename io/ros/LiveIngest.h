#pragma once
// The live ingest logic, free of ROS so it is tested without a master: clouds, poses and
// transforms come in (from any thread) with the wall-clock time they arrived; frames come
// out in stamp order per robot, posed at their stamps, ready for Session::append.
//   - Reorder window: a cloud waits `reorderWindow` seconds (wall clock) for earlier-stamped
//     ones; within that it is re-ordered by stamp ("reordered"). A cloud stamped before one
//     already released is "late" and dropped (the fused map stays in time order).
//   - Validation: a malformed cloud (missing field, wrong point_step, data size mismatch,
//     big-endian, bad field type) is counted by kind and dropped; nothing else is affected.
//   - Staleness: a robot silent for `staleAfter` seconds is marked stale; its next message
//     counts a reconnect and restarts its ordering (a restarted robot or replayed log may
//     begin again at earlier stamps).
//   - Stamp jumps: a cloud or pose stamped more than `maxStampJump` seconds from its stream's
//     last one (hours forward or back) is refused and counted ("stamp jumps"), unless three
//     in a row agree: then that is the stream's new time base ("clock jumps"; the cloud
//     ordering restarts). See io/ros/StampJumpGuard.
//   - Master loss/return are counted here too, for one report.
// A robot joins robots() (and so the session) when its first frame is released, described
// by describeRobot from what has come in (team message, config, URDF, tf, its first
// message): the same robot a recorded log of the same messages gives. LaserScans are turned
// into points when released, de-skewed with the poses that came in by then.
//   - Latched topics: a transport that knows a robot's URDF or /tf_static is subscribed
//     (awaitLatched) holds the frames of robots not yet joined until it has come, at most
//     `latchedGrace` seconds after the frame arrived: a late subscriber may get a
//     transient-local topic's message after the first clouds (foxglove_bridge does), and a
//     robot described without its mount would stay so.
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Frame.h"
#include "core/model/Robot.h"
#include "core/model/Session.h"
#include "io/ros/PointCloudDecoder.h"
#include "io/ros/RecordedLog.h"
#include "io/ros/RobotDescription.h"
#include "io/ros/PoseTrack.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros/StampJumpGuard.h"
#include "io/ros/TransportLatency.h"
#include "io/ros/TransformTree.h"

namespace ghostlab::io {

struct LiveIngestOptions {
  double reorderWindow = 0.25;  // s
  double staleAfter = 2.0;      // s
  double rateWindow = 2.0;      // s over which the message rate is measured
  double latchedGrace = 2.0;    // s a joining robot waits for an awaited latched topic
  double maxStampJump = 600.0;  // s between a stream's consecutive stamps before one is refused
};

struct RobotLiveStatus {
  std::string name;
  bool joined = false;             // has a frame in the session
  bool stale = false;
  std::size_t frames = 0;          // released into the session
  std::size_t points = 0;
  double rateHz = 0;               // cloud messages per second, recent
  double latency = 0;              // s, transport latency of the last cloud (io/ros/TransportLatency)
  double meanLatency = 0;
  double age = 0;                  // s, arrival - header stamp of the last cloud (clocks agreeing)
  double lastSeenAgo = -1;         // s since the last message (-1: never)
  std::size_t pending = 0;         // waiting in the reorder window
  std::size_t reordered = 0, late = 0, malformed = 0, staleEvents = 0, reconnects = 0;
  std::size_t stampJumps = 0, clockJumps = 0;  // refused stamps; new time bases accepted
  std::size_t droppedInvalid = 0;  // NaN points dropped
  std::size_t clampedPoses = 0;    // clouds stamped outside the robot's pose track
};

struct LiveFaults {
  std::map<CloudFault, std::size_t> malformed;  // by kind
  std::size_t reordered = 0, late = 0, staleEvents = 0, reconnects = 0;
  std::size_t stampJumps = 0, clockJumps = 0;
  std::size_t masterLost = 0, masterReconnects = 0;
  std::size_t totalMalformed() const;
};

class LiveIngest {
 public:
  explicit LiveIngest(LiveIngestOptions options = {});

  /// A robot slot (topic-map index order); returns its index. `bodyFrame` names the frame
  /// the mount is looked up from ("" = NAME/base_link).
  int addRobot(const std::string& name, SensorKind sensor = SensorKind::Unknown, const std::string& bodyFrame = "",
               std::optional<RobotBody> body = {}, const std::string& sensorTopic = "");
  std::size_t slotCount() const;

  enum class PoseKind { Odometry, Estimate, Truth };
  void onPose(int slot, PoseKind kind, const StampedPose& pose, double now);
  /// A transform; `moving` for /tf (not /tf_static): a transform to a robot's body frame is then
  /// that robot's dead reckoning at `stamp` when it has no odometry topic.
  void onTransform(const std::string& parent, const std::string& child, const Eigen::Isometry3d& parentFromChild,
                   bool moving = false, double stamp = 0);
  void onTeam(const TeamInfo& team);
  /// Validates and decodes now (the bytes need not outlive the call). `seq` is the header's
  /// sequence number where the transport has one (ROS 1).
  void onCloud(int slot, double stamp, const std::string& frameId, const CloudView& cloud, double now,
               std::optional<std::uint32_t> seq = {});
  /// A sensor_msgs/LaserScan, turned into points when it is released.
  void onScan(int slot, double stamp, const std::string& frameId, LaserScanData scan, double now,
              std::optional<std::uint32_t> seq = {});
  /// A URDF: the robot's own (`slot` >= 0) or the team's (`slot` < 0, every robot without its own).
  void onDescription(int slot, const std::string& urdf, const std::string& source);
  /// A latched topic is subscribed and its message not yet in: a robot's URDF (`slot` >= 0),
  /// the team's URDF (`slot` < 0), or /tf_static (`tfStatic`). Robots not yet joined wait for
  /// it (LiveIngestOptions::latchedGrace); onDescription / onTfStatic end the wait.
  void awaitLatched(int slot, bool tfStatic = false);
  /// A /tf_static message came (its transforms go to onTransform).
  void onTfStatic();
  void noteMasterLost();
  void noteMasterBack();

  /// Releases clouds whose window has passed and updates staleness.
  void tick(double now);
  /// Releases everything pending (closing).
  void flush();
  /// The next released frame, if any.
  bool pop(FrameData& out, PoseSource& how);
  /// Called (on the caller's thread, outside the lock) after every cloud or scan that
  /// comes in: a window at rest wakes to take it. Set before messages flow.
  void setArrivalHook(std::function<void()> hook);
  /// A cloud or scan waits to be released or popped.
  bool holdsFrames() const;

  /// Robots that have joined, in joining order (robots()[i].id == i): what a FrameSource
  /// hands the session.
  std::vector<Robot> robots() const;
  std::vector<RobotLiveStatus> status(double now) const;
  /// What the joining robots' descriptions noticed (frames missed before the subscription, a
  /// sensor mount nobody published), one line each.
  std::vector<std::string> notes() const;
  /// Per joined robot (robots() order): where its mount came from, frames missed.
  std::vector<RobotLogInfo> robotInfo() const;
  LiveFaults faults() const;
  std::size_t releasedFrames() const;
  /// Frames released and not yet popped.
  std::size_t readyCount() const;
  std::size_t releasedPoints() const;
  /// ROS time (s) of session time 0: the first released cloud's stamp, or the team's origin.
  std::optional<double> stampOrigin() const;

 private:
  struct Pending {
    double stamp, arrival;
    std::string frameId;
    DecodedCloud cloud;
    std::optional<LaserScanData> scan;  // a LaserScan, not yet points
    bool organized = false;
  };
  struct Slot {
    std::string name, bodyFrame;
    SensorKind sensor = SensorKind::Unknown;
    std::optional<RobotBody> body;
    std::optional<std::string> urdf, urdfSource;
    std::optional<std::uint32_t> firstSeq;  // of the first sensor message that arrived
    bool awaitingUrdf = false;              // its URDF topic is subscribed, nothing came yet
    std::string sensorTopicHint;
    int robot = -1;  // index in robots_ once joined
    PoseTrack odom, estimate, truth;
    PoseTrack tfBody;  // /tf transforms to the body frame (dead reckoning without an odometry topic)
    StampJumpGuard cloudStamps, odomStamps, estimateStamps, truthStamps;
    std::vector<Pending> pending;  // unsorted; small
    std::optional<double> lastReleased, maxArrived;
    double lastSeen = -1;
    bool stale = false;
    std::deque<double> arrivals;
    TransportLatency latency;
    RobotLiveStatus counts;
  };
  void seen(Slot& s, double now);
  /// The guard's verdict on a stamp of the robot's, counted (under the lock).
  StampJumpGuard::Verdict checkStamp(Slot& s, StampJumpGuard& guard, double stamp);
  /// Queues a decoded cloud or a scan (under the lock).
  void enqueue(Slot& s, Pending p, double now, std::optional<std::uint32_t> seq);
  void release(Slot& s, std::size_t index);
  void releaseDue(double now, bool all);
  /// A robot not yet joined whose awaited latched topics have not all come (under the lock).
  bool awaitingLatched(const Slot& s) const;

  LiveIngestOptions opt_;
  mutable std::mutex mutex_;
  std::vector<Slot> slots_;
  std::vector<Robot> robots_;
  TransformTree tf_;
  std::optional<TeamInfo> team_;
  std::optional<std::string> teamUrdf_, teamUrdfSource_;
  bool awaitingTeamUrdf_ = false, awaitingTfStatic_ = false;
  std::vector<std::string> notes_;
  std::vector<RobotLogInfo> robotInfo_;
  std::optional<double> origin_;
  std::deque<std::pair<FrameData, PoseSource>> ready_;
  std::function<void()> arrivalHook_;
  LiveFaults faults_;
  std::size_t releasedFrames_ = 0, releasedPoints_ = 0;
};

}  // namespace ghostlab::io
