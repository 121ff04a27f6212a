#pragma once
// One stream of stamped messages (a robot's clouds, its odometry): refuses a stamp that
// jumps by more than `limit` seconds from the stream's last accepted one (a robot clock
// reset, a corrupted header, a driver bug: hours forward or back), so one bad stamp cannot
// stretch the session's time line, hold a frame back until the end, or make every later
// cloud "late". A real change of time base (a clock set by NTP at boot, a replayed log)
// shows as `confirm` consecutive refused stamps that agree with each other: the last of
// them is then accepted as the stream's new time base (the ones before it are lost).
#include <cmath>
#include <cstddef>
#include <optional>

namespace ghostlab::io {

class StampJumpGuard {
 public:
  enum class Verdict { Accept, Refuse, NewBase };
  explicit StampJumpGuard(double limit = 600.0, std::size_t confirm = 3) : limit_(limit), confirm_(confirm) {}

  Verdict check(double stamp) {
    if (!last_ || std::abs(stamp - *last_) <= limit_) {
      last_ = stamp;
      agreeing_ = 0;
      return Verdict::Accept;
    }
    // A refused stamp: does it agree with the refused one before it?
    agreeing_ = (agreeing_ > 0 && std::abs(stamp - candidate_) <= limit_) ? agreeing_ + 1 : 1;
    candidate_ = stamp;
    if (agreeing_ >= confirm_) {
      last_ = stamp;
      agreeing_ = 0;
      return Verdict::NewBase;
    }
    return Verdict::Refuse;
  }
  /// Forgets the time base (a robot back after going stale may start anywhere).
  void reset() {
    last_.reset();
    agreeing_ = 0;
  }

 private:
  double limit_;
  std::size_t confirm_;
  std::optional<double> last_;
  double candidate_ = 0;
  std::size_t agreeing_ = 0;
};

}  // namespace ghostlab::io
