#pragma once
// The one interface through which every source of frames (a session directory, the KTH
// DynamicMap layout, a PCD/PLY file, a ROS bag, live ROS topics, the simulator) feeds a
// Session, frame by frame, so the view, the filters and the metrics never care where the
// frames came from.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/model/Frame.h"
#include "core/model/Robot.h"
#include "core/model/Room.h"
#include "core/model/Session.h"

namespace ghostlab::io {

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// A name for the session the frames make (the folder or file name, the bag, ...).
  virtual std::string name() const = 0;
  /// The robots known so far, robots[i].id == i. A live source may add robots between
  /// next() calls (never remove or reorder them); appendAll picks the new ones up.
  virtual const std::vector<Robot>& robots() const = 0;
  /// The site, when the source knows it (simulated sessions).
  virtual std::optional<Room> room() const { return std::nullopt; }

  /// Fills `out` with the next frame (points in the sensor frame, optional per-point truth)
  /// and says how its pose is to be taken: PoseSource::Filter to run the session's Kalman
  /// filter on odometry (+ measurement), PoseSource::AsGiven when meta.estimate, covariance
  /// and sensorPose are final (a saved session, a 3-D log with sensor poses).
  /// Returns false when there is no further frame (a live source: none *yet*; see done()).
  /// Throws std::runtime_error naming the file and the problem on bad input.
  virtual bool next(FrameData& out, PoseSource& how) = 0;
  /// True once next() will never yield a frame again (always true after next() returned
  /// false for a file source; a live source stays open until it is closed).
  virtual bool done() const { return true; }

  /// Live sources: calls `wake` (from the source's own threads) whenever a message comes
  /// in, so that a window at rest may sleep until then. Returns false when the source
  /// cannot (a window then looks at it every intake interval). Set once, before streaming.
  virtual bool wakeOnArrival(std::function<void()> /*wake*/) { return false; }
  /// Live sources: something received waits inside the source to be released to next()
  /// (a reorder window, a robot not joined yet): the window keeps taking frames until it is out.
  virtual bool holdsFrames() const { return false; }

  /// Frames and points to expect in total (0 = unknown): for reserving and for progress.
  virtual std::size_t frameCountHint() const { return 0; }
  virtual std::size_t pointCountHint() const { return 0; }

  /// Called once after the last frame: session-wide layers that are not per frame
  /// (hand labels of a saved session). Throws like next().
  virtual void finish(Session&) {}
};

/// Copies the source's name, robots and room into `session` (robots only when the
/// session has none yet), then appends every frame next() yields until it returns false,
/// picking up robots the source adds on the way, and calls finish() when the source is
/// done(). Reports progress by frameCountHint() and throws Cancelled when cancelled.
/// Returns the number of frames appended. With `maxPoints` > 0 it stops after the frame
/// that brings the points appended to maxPoints or more (the rest stays in the source for
/// the next call).
std::size_t appendAll(FrameSource& source, Session& session, Progress* progress = nullptr,
                      std::size_t maxPoints = 0);

/// A new session holding everything the source yields.
Session readAll(FrameSource& source, Progress* progress = nullptr);

}  // namespace ghostlab::io
