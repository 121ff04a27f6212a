#pragma once
// A recorded robot log (RecordedLog: a ROS 1 bag, a rosbag2 folder, a lone .mcap or .db3)
// as a FrameSource. One code path for both ROS versions from the decoded message on:
//   - robots by topic namespace or the topic-mapping config (RosTopicMap); each
//     sensor_msgs/PointCloud2 or LaserScan becomes a frame of its robot;
//   - poses: a PoseWithCovarianceStamped or PoseStamped topic (a localization estimate) is
//     taken as given; otherwise nav_msgs/Odometry (its own pose, absolute in its odom
//     frame), or the /tf transform to the robot's body frame, feeds the Kalman filter;
//     an Odometry topic named like "ground_truth" gives the true pose;
//   - the sensor mount from tf_static (or /tf), else from the robot's URDF joints;
//   - the body from the team message (GhostLab's own bags), else the config, else the URDF's
//     collision geometry, else the default (Robot::bodySource says which);
//   - the sensor kind from the message: LaserScan = a 2-D laser (down/up by its mount's
//     pitch), an organized cloud = a depth camera, an unorganized one = a 3-D lidar;
//   - a robot whose first message's header seq is above 0 had frames before the log began:
//     reported in warnings().
// Frames are read lazily, one message per next().
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "io/FrameSource.h"
#include "io/ros/RecordedLog.h"
#include "io/ros/RobotDescription.h"
#include "io/ros/RosTopicMap.h"

namespace ghostlab::io {

struct LogImportStats {
  std::size_t clouds = 0;            // sensor messages read so far (clouds and scans)
  std::size_t scans = 0;             // of which LaserScans
  std::size_t points = 0;            // points yielded
  std::size_t droppedInvalid = 0;    // non-finite cloud points dropped
  std::size_t droppedRanges = 0;     // LaserScan ranges dropped (NaN, inf, out of [min, max])
  std::size_t clampedPoses = 0;      // frames stamped outside their robot's pose track
  std::size_t missingMounts = 0;     // robots whose sensor frame links to neither tf nor URDF
};
using BagImportStats = LogImportStats;

struct RecordedLogOptions {
  RosConfig config;
  /// Seconds after the log's first message: sensor messages logged before are skipped
  /// (poses, tf, URDF and team topics are read whole, as a recorder's latched topics are).
  double startOffset = 0;
};

class RecordedLogSource : public FrameSource {
 public:
  /// Reads the log's pose, tf, URDF and team topics. Throws std::runtime_error naming the
  /// log when it has no sensor topic for any robot or a pose topic of the wrong type.
  explicit RecordedLogSource(std::unique_ptr<RecordedLog> log, RecordedLogOptions options = {});
  ~RecordedLogSource() override;
  RecordedLogSource(const RecordedLogSource&) = delete;
  RecordedLogSource& operator=(const RecordedLogSource&) = delete;

  std::string name() const override;
  const std::vector<Robot>& robots() const override;
  std::optional<Room> room() const override;
  /// Throws std::runtime_error naming the log, topic and message for a malformed cloud
  /// (big-endian data, a missing field, a wrong point_step or data size) or scan.
  bool next(FrameData& out, PoseSource& how) override;
  std::size_t frameCountHint() const override;
  /// Each robot's first scan's points times its scans (at most kMaxPointHint): the session's
  /// arrays are sized once instead of doubling through the import, which on a fresh heap
  /// spent most of a cold MCAP import zeroing new pages for the copies.
  std::size_t pointCountHint() const override;
  static constexpr std::size_t kMaxPointHint = std::size_t(1) << 28;
  /// Hands warnings() to the session (Session::importNotes).
  void finish(Session& session) override;

  const RecordedLog& log() const;
  const RosTopicMap& topics() const;
  const LogImportStats& stats() const;
  const std::vector<RobotLogInfo>& robotInfo() const;
  /// The log's own warnings and what the import noticed (frames missed, mounts unknown).
  std::vector<std::string> warnings() const;
  /// ROS time (s) of session time 0.
  double stampOrigin() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::io
