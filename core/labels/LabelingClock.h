#pragma once
// The time a person spent labeling: the window reports each input event's time and the
// clock adds the gaps between them, but only gaps up to kIdleGap (a longer one is someone
// away from the desk, and counts nothing). Times are seconds on any steady clock.
#include <optional>

namespace ghostlab::labels {

class LabelingClock {
 public:
  static constexpr double kIdleGap = 30.0;

  /// Starts from `seconds` already spent (the sidecar of the labels being continued).
  explicit LabelingClock(double seconds = 0) : total_(seconds) {}

  /// An input event at time t. A t before the last one is taken as a new start.
  void input(double t) {
    if (last_ && t >= *last_ && t - *last_ <= kIdleGap) total_ += t - *last_;
    last_ = t;
  }
  /// Seconds of labeling so far.
  double seconds() const { return total_; }

 private:
  double total_ = 0;
  std::optional<double> last_;
};

}  // namespace ghostlab::labels
