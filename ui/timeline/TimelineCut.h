#pragma once
// The cloud as it was fused up to time t: the points of every frame stamped at or before t.
// Frames usually arrive in time order (then the cut is a prefix of the fused cloud), but a
// session merged from several logs need not be, so the cut is a list of point ranges.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/Frame.h"

namespace ghostlab::ui {

struct PointRange {
  std::size_t begin = 0, end = 0;  // [begin, end) in fused-cloud order
  std::size_t size() const { return end - begin; }
  bool operator==(const PointRange&) const = default;
};

class TimelineCut {
 public:
  TimelineCut() = default;
  explicit TimelineCut(const std::vector<Frame>& frames);

  double start() const { return start_; }
  double end() const { return end_; }
  std::size_t frameCount() const { return order_.size(); }
  /// Number of frames stamped at or before t.
  std::size_t framesUpTo(double t) const;
  /// Number of points of those frames.
  std::size_t pointsUpTo(double t) const;
  /// Their point ranges in fused order, adjacent ranges merged.
  std::vector<PointRange> rangesUpTo(double t) const;
  /// Whether frame f (session index) is stamped at or before t.
  bool includes(std::size_t frame, double t) const;

 private:
  struct Entry {
    double stamp;
    std::size_t frame, offset, count;
  };
  std::vector<Entry> order_;               // frames sorted by (stamp, index)
  std::vector<std::size_t> pointsBefore_;  // prefix sums of counts over order_
  std::vector<double> stampOf_;            // by session frame index
  double start_ = 0, end_ = 0;
};

/// Playback of the log: play/pause, speed, looping. advance() moves the time by the wall
/// time elapsed times the speed; reaching the end stops (or wraps when looping).
class TimelinePlayer {
 public:
  void setRange(double start, double end);
  double start() const { return start_; }
  double end() const { return end_; }
  double time() const { return t_; }
  void seek(double t);
  bool playing() const { return playing_; }
  void play();
  void pause() { playing_ = false; }
  void toggle() { playing_ ? pause() : play(); }
  double speed() const { return speed_; }
  void setSpeed(double s) { speed_ = s > 0 ? s : speed_; }
  bool looping() const { return loop_; }
  void setLooping(bool l) { loop_ = l; }
  /// Returns true when the time changed.
  bool advance(double wallSeconds);

 private:
  double start_ = 0, end_ = 0, t_ = 0, speed_ = 1.0;
  bool playing_ = false, loop_ = false;
};

}  // namespace ghostlab::ui
