#pragma once
// A robot's transport latency when its clock need not be ours: a replayed bag (`rosbag play`
// without --clock) carries the recording's stamps, so arrival - stamp is the recording's
// age, not a delay. The stamps still advance with the publisher's clock, so
//   latency = (arrival - stamp) - offset,  offset = min over this robot's messages so far
// of (arrival - stamp): the delay beyond the fastest message seen (the first one, until a
// faster one comes), which is the transport's (and the reorder window's input) jitter.
// Live robots whose clocks agree with ours show the same figure; their absolute delay is
// age(). A publisher playing at another rate (rosbag play -r) drifts linearly: restart() on
// a reconnect measures the offset again.
#include <cstddef>
#include <optional>

namespace ghostlab::io {

class TransportLatency {
 public:
  /// One message stamped `stamp` (publisher clock) that arrived at `arrival` (ours), both
  /// in seconds; returns its latency.
  double observe(double stamp, double arrival);
  /// Forgets the offset (a restarted robot or replayed log).
  void restart() { offset_.reset(); }

  double last() const { return last_; }
  double mean() const { return count_ ? sum_ / double(count_) : 0.0; }
  /// arrival - stamp of the last message.
  double age() const { return age_; }
  std::size_t count() const { return count_; }

 private:
  std::optional<double> offset_;
  double last_ = 0, age_ = 0, sum_ = 0;
  std::size_t count_ = 0;
};

}  // namespace ghostlab::io
