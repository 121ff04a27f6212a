#include "core/analysis/RerunScheduler.h"

#include <chrono>
#include <stdexcept>

namespace ghostlab {

double SteadyClock::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

RerunScheduler::RerunScheduler(const Clock& clock, double pauseSeconds) : clock_(clock), pause_(pauseSeconds) {
  if (!(pauseSeconds >= 0.0)) throw std::invalid_argument("re-run: pause must be >= 0 s");
}

void RerunScheduler::changed() {
  ++generation_;
  pending_ = true;
  dueAt_ = clock_.now() + pause_;
  if (running_) {
    running_->progress->cancel();
    ++cancelled_;
    running_.reset();
  }
}

std::optional<RerunTicket> RerunScheduler::poll() {
  if (!pending_ || clock_.now() < dueAt_) return std::nullopt;
  pending_ = false;
  RerunTicket t{generation_, std::make_shared<Progress>()};
  running_ = t;
  ++started_;
  return t;
}

bool RerunScheduler::finish(const RerunTicket& ticket) {
  const bool latest = running_ && running_->generation == ticket.generation && ticket.generation == generation_ &&
                      !ticket.progress->cancelled();
  if (running_ && running_->generation == ticket.generation) running_.reset();
  if (latest) ++shown_;
  return latest;
}

}  // namespace ghostlab
