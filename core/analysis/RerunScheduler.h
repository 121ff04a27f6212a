#pragma once
// The debounced re-run: a parameter change schedules a background re-run after a short
// pause; a newer change pushes the deadline back and cancels a run already started (its
// result would be stale), so only the run of the latest parameters is ever shown.
//   changed()  - on every edit;
//   poll()     - every UI frame: once the pause has passed with no newer change, gives the
//                ticket of the run to start now (once); the job runs with ticket.progress,
//                whose cancel() a newer change calls;
//   finish(t)  - when the job ends: true when its result is the latest and should be shown.
// The clock is injected, so the debounce is tested without waiting. All calls come from one
// thread (the UI's); the worker only sees its ticket's Progress.
#include <cstdint>
#include <memory>
#include <optional>

#include "core/Progress.h"

namespace ghostlab {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now() const = 0;  // seconds, monotonic
};

/// std::chrono::steady_clock.
class SteadyClock : public Clock {
 public:
  double now() const override;
};

struct RerunTicket {
  std::uint64_t generation = 0;        // the change it runs for
  std::shared_ptr<Progress> progress;  // cancelled when a newer change comes
};

class RerunScheduler {
 public:
  explicit RerunScheduler(const Clock& clock, double pauseSeconds = 0.4);

  void changed();
  std::optional<RerunTicket> poll();
  bool finish(const RerunTicket& ticket);

  bool pending() const { return pending_; }
  /// When the pending run starts (meaningful while pending()).
  double dueAt() const { return dueAt_; }
  /// A run was started and has not finished (or been superseded).
  bool running() const { return running_.has_value(); }
  double pause() const { return pause_; }
  std::uint64_t started() const { return started_; }
  std::uint64_t cancelled() const { return cancelled_; }
  std::uint64_t shown() const { return shown_; }

 private:
  const Clock& clock_;
  double pause_;
  std::uint64_t generation_ = 0;
  bool pending_ = false;
  double dueAt_ = 0;
  std::optional<RerunTicket> running_;
  std::uint64_t started_ = 0, cancelled_ = 0, shown_ = 0;
};

}  // namespace ghostlab
