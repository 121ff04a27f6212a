#pragma once
// Reads a ROS 1 bag as a FrameSource: each sensor_msgs/PointCloud2 becomes a frame of the
// robot its topic belongs to (RosTopicMap), posed at its header stamp by interpolating the
// robot's pose topics (PoseTrack), with the sensor-to-body mount from tf/tf_static.
//   - a geometry_msgs/PoseWithCovarianceStamped topic (a localization estimate) gives the
//     frame's estimate as is (PoseSource::AsGiven, sensorPose = pose * mount);
//   - otherwise nav_msgs/Odometry feeds the session's Kalman filter (PoseSource::Filter);
//   - an Odometry topic named like "ground_truth" gives the true pose;
//   - with neither, the cloud is taken to be in the world frame.
// A bag written by GhostLab (RosBagWriter) also carries the team description on
// /ghostlab/session, so robots, room and times come back as they were exported.
// Frames are read lazily, one message per next(). Pimpl: no ROS header here.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "io/FrameSource.h"
#include "io/ros/RosTopicMap.h"

namespace ghostlab::io {

struct BagImportStats {
  std::size_t clouds = 0;            // cloud messages read so far
  std::size_t points = 0;            // points yielded
  std::size_t droppedInvalid = 0;    // non-finite points dropped
  std::size_t clampedPoses = 0;      // clouds stamped outside their robot's pose track
  std::size_t missingMounts = 0;     // robots whose cloud frame tf does not link to the body
};

class RosBagSource : public FrameSource {
 public:
  /// Opens the bag and reads its pose, tf and team topics. Throws std::runtime_error naming
  /// the file when it is not a readable bag or has no PointCloud2 topic for any robot.
  explicit RosBagSource(const std::string& path, const RosConfig& config = {});
  ~RosBagSource() override;
  RosBagSource(const RosBagSource&) = delete;
  RosBagSource& operator=(const RosBagSource&) = delete;

  std::string name() const override;
  const std::vector<Robot>& robots() const override;
  std::optional<Room> room() const override;
  /// Throws std::runtime_error naming the bag, topic and message for a malformed cloud
  /// (big-endian data, a missing field, a wrong point_step or data size).
  bool next(FrameData& out, PoseSource& how) override;
  std::size_t frameCountHint() const override;

  const RosTopicMap& topics() const;
  const BagImportStats& stats() const;
  /// ROS time (s) of session time 0.
  double stampOrigin() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::io
