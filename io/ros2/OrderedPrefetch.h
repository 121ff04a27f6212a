#pragma once
// Runs jobs 0..n-1 (reading and decompressing a log's chunks) on worker threads, a bounded
// number ahead of the consumer, and hands their results back in job order. A reader that
// decompresses while its caller decodes the previous chunk's messages uses both cores
// without holding more than `window` results in memory.
//
// Buffers are taken from a pool and sized on the consumer's thread, before a job runs: a
// buffer allocated on a worker thread would come from that thread's malloc arena, which
// hands its pages back to the kernel when the buffer is freed, so every chunk would fault
// its memory in anew (measured: 2.4x the page faults of a plain sequential read).
//
// A consumer that waits for a result runs the next due job itself meanwhile, so one worker
// beside it keeps two cores busy without the two taking turns on one.
//
// A job that throws hands its exception to the consumer in its turn: errors surface in the
// order a sequential read would meet them.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace ghostlab::io::ros2 {

class OrderedPrefetch {
 public:
  using Buffer = std::vector<std::uint8_t>;

  /// Buffers kept for reuse across jobs and across the prefetches of one reader: a buffer
  /// that keeps its capacity costs no page faults and no zeroing for the next chunk. At
  /// most `keep` are kept.
  class Pool {
   public:
    explicit Pool(std::size_t keep) : keep_(keep) {}
    /// A buffer nobody else holds (the caller's until it drops the pointer).
    std::shared_ptr<Buffer> take();

   private:
    std::mutex mutex_;
    std::size_t keep_;
    std::vector<std::shared_ptr<Buffer>> buffers_;
  };

  /// Job `job`'s result: `out`, filled, or another buffer it already had (a cached chunk);
  /// `scratch` is the job's to use as it likes.
  using Job = std::function<std::shared_ptr<const Buffer>(std::size_t job, const std::shared_ptr<Buffer>& out,
                                                          Buffer& scratch)>;
  /// The bytes to reserve for job `job`'s result and scratch (a hint: a job may grow them).
  struct Sizes {
    std::size_t result = 0, scratch = 0;
  };
  using SizeHint = std::function<Sizes(std::size_t job)>;

  /// `workers` threads (at least one), at most `window` jobs done or in flight ahead of the
  /// consumer (at least one), buffers from `pool`.
  OrderedPrefetch(std::size_t jobs, Job job, SizeHint sizes, std::size_t workers, std::size_t window,
                  std::shared_ptr<Pool> pool);
  ~OrderedPrefetch();  // stops the workers; results not taken are dropped
  OrderedPrefetch(const OrderedPrefetch&) = delete;
  OrderedPrefetch& operator=(const OrderedPrefetch&) = delete;

  std::size_t jobs() const { return jobs_; }
  /// The result of the next job in order (waits for it), null after the last; rethrows what
  /// the job threw. The buffer goes back to the pool once every copy of the pointer is gone.
  std::shared_ptr<const Buffer> take();

  /// Worker threads for this machine: its cores but one (at least one), at most `cap`.
  static std::size_t defaultWorkers(std::size_t cap = 3);

 private:
  struct Slot {
    bool prepared = false, ready = false;
    std::shared_ptr<Buffer> out, scratch;  // prepared for the job
    std::shared_ptr<const Buffer> result;
    std::exception_ptr error;
  };
  void prepare(std::size_t job);  // on the consumer's thread
  bool claimable() const;         // under the lock: the next job may start
  /// Runs the next job (claimed under `lock`, run without it, its result stored under it).
  void runClaimed(std::unique_lock<std::mutex>& lock);
  void work();

  const std::size_t jobs_, window_;
  Job job_;
  SizeHint sizes_;
  std::shared_ptr<Pool> pool_;
  std::mutex mutex_;
  std::condition_variable workReady_, resultReady_;
  std::vector<Slot> slots_;  // by job index modulo window
  std::size_t claimed_ = 0, taken_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace ghostlab::io::ros2
