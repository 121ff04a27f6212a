#pragma once
// Progress and cancellation shared between a worker and whoever watches it (a CLI bar, a
// UI thread). Workers call step(); a cancelled job throws Cancelled from step().
#include <atomic>
#include <stdexcept>

namespace ghostlab {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

class Progress {
 public:
  void set(double fraction) { fraction_.store(fraction, std::memory_order_relaxed); }
  double fraction() const { return fraction_.load(std::memory_order_relaxed); }
  void cancel() { cancelled_.store(true); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  /// Reports progress and throws Cancelled when a cancel was asked for.
  void step(double fraction) {
    set(fraction);
    if (cancelled()) throw Cancelled();
  }

 private:
  std::atomic<double> fraction_{0.0};
  std::atomic<bool> cancelled_{false};
};

/// Calls step() only when a Progress is given.
inline void reportProgress(Progress* p, double fraction) {
  if (p) p->step(fraction);
}

}  // namespace ghostlab
