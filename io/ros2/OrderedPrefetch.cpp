#include "io/ros2/OrderedPrefetch.h"

#include <algorithm>

namespace ghostlab::io::ros2 {

std::shared_ptr<OrderedPrefetch::Buffer> OrderedPrefetch::Pool::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  // A count of one: only the pool holds it. (It can only fall while we look: nobody but the
  // pool, under this lock, hands a kept buffer out.)
  for (const auto& b : buffers_)
    if (b.use_count() == 1) return b;
  auto b = std::make_shared<Buffer>();
  if (buffers_.size() < keep_) buffers_.push_back(b);
  return b;
}

OrderedPrefetch::OrderedPrefetch(std::size_t jobs, Job job, SizeHint sizes, std::size_t workers, std::size_t window,
                                 std::shared_ptr<Pool> pool)
    : jobs_(jobs),
      window_(std::max<std::size_t>(window, 1)),
      job_(std::move(job)),
      sizes_(std::move(sizes)),
      pool_(std::move(pool)),
      slots_(window_) {
  for (std::size_t k = 0; k < std::min(jobs_, window_); ++k) prepare(k);
  const std::size_t n = std::min(std::max<std::size_t>(workers, 1), jobs_);
  threads_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) threads_.emplace_back([this] { work(); });
}

OrderedPrefetch::~OrderedPrefetch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  workReady_.notify_all();
  for (std::thread& t : threads_) t.join();
}

std::size_t OrderedPrefetch::defaultWorkers(std::size_t cap) {
  // One core stays the consumer's: on 2 cores one worker beside it measured faster than two
  // (34 against 31 M points/s importing lap-stereo-large), which would take turns with it.
  const std::size_t cores = std::max<std::size_t>(std::thread::hardware_concurrency(), 2);
  return std::clamp<std::size_t>(cores - 1, 1, std::max<std::size_t>(cap, 1));
}

void OrderedPrefetch::prepare(std::size_t job) {
  const Sizes want = sizes_ ? sizes_(job) : Sizes{};
  auto out = pool_->take();
  auto scratch = pool_->take();
  out->reserve(want.result);
  scratch->reserve(want.scratch);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Slot& s = slots_[job % window_];
    s.out = std::move(out);
    s.scratch = std::move(scratch);
    s.prepared = true;
  }
  workReady_.notify_all();
}

bool OrderedPrefetch::claimable() const {
  return claimed_ < jobs_ && claimed_ < taken_ + window_ && slots_[claimed_ % window_].prepared;
}

void OrderedPrefetch::runClaimed(std::unique_lock<std::mutex>& lock) {
  const std::size_t k = claimed_++;
  Slot& claimedSlot = slots_[k % window_];
  std::shared_ptr<Buffer> out = std::move(claimedSlot.out);
  std::shared_ptr<Buffer> scratch = std::move(claimedSlot.scratch);
  lock.unlock();
  std::shared_ptr<const Buffer> result;
  std::exception_ptr error;
  try {
    result = job_(k, out, *scratch);
  } catch (...) {
    error = std::current_exception();
  }
  out.reset();  // back to the pool unless it is the result
  scratch.reset();
  lock.lock();
  Slot& s = slots_[k % window_];
  s.result = std::move(result);
  s.error = error;
  s.ready = true;
  resultReady_.notify_all();
}

void OrderedPrefetch::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    workReady_.wait(lock, [&] { return stopping_ || claimed_ >= jobs_ || claimable(); });
    if (stopping_ || claimed_ >= jobs_) return;
    runClaimed(lock);
  }
}

std::shared_ptr<const OrderedPrefetch::Buffer> OrderedPrefetch::take() {
  std::shared_ptr<const Buffer> buffer;
  std::exception_ptr error;
  std::size_t next;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (taken_ >= jobs_) return nullptr;
    // Waiting, the caller runs a job that is due too (one beyond those in flight): its core
    // works instead of idling, and no worker thread has to take turns with it.
    while (!slots_[taken_ % window_].ready) {
      if (claimable()) runClaimed(lock);
      else resultReady_.wait(lock);
    }
    Slot& s = slots_[taken_ % window_];
    buffer = std::move(s.result);
    error = s.error;
    s = Slot{};
    next = taken_ + window_;
    ++taken_;
  }
  if (next < jobs_) prepare(next);
  if (error) std::rethrow_exception(error);
  return buffer;
}

}  // namespace ghostlab::io::ros2
