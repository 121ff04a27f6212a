#include "ui/jobs/JobRunner.h"

#include <chrono>
#include <exception>

namespace ghostlab::ui {

JobRunner::~JobRunner() {
  cancelAll();
  std::lock_guard lock(mutex_);
  for (auto& j : jobs_)
    if (j->thread.joinable()) j->thread.join();
}

std::uint64_t JobRunner::start(std::string title, Work work) {
  auto job = std::make_unique<Job>();
  Job* j = job.get();
  // The thread starts under the lock that puts the job in the list: poll(), cancel() and
  // the destructor, which may run on another thread than this, see the job only with its
  // thread set (they join it).
  std::lock_guard lock(mutex_);
  j->id = nextId_++;
  j->title = std::move(title);
  j->thread = std::thread([j, work = std::move(work), wake = wake_] {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      j->apply = work(j->progress);
      j->status = j->progress.cancelled() ? JobStatus::Cancelled : JobStatus::Done;
    } catch (const Cancelled&) {
      j->status = JobStatus::Cancelled;
    } catch (const std::exception& e) {
      j->status = JobStatus::Failed;
      j->error = e.what();
    } catch (...) {
      j->status = JobStatus::Failed;
      j->error = "unknown error";
    }
    j->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    j->finished.store(true, std::memory_order_release);
    if (wake) wake();
  });
  jobs_.push_back(std::move(job));
  return j->id;
}

void JobRunner::cancel(std::uint64_t id) {
  std::lock_guard lock(mutex_);
  for (auto& j : jobs_)
    if (j->id == id) j->progress.cancel();
}

void JobRunner::cancelAll() {
  std::lock_guard lock(mutex_);
  for (auto& j : jobs_) j->progress.cancel();
}

std::vector<JobView> JobRunner::active() const {
  std::lock_guard lock(mutex_);
  std::vector<JobView> out;
  for (const auto& j : jobs_)
    if (!j->finished.load(std::memory_order_acquire))
      out.push_back({j->id, j->title, j->progress.fraction(), JobStatus::Running});
  return out;
}

bool JobRunner::busy() const {
  std::lock_guard lock(mutex_);
  return !jobs_.empty();
}

std::size_t JobRunner::poll() {
  std::vector<std::unique_ptr<Job>> done;
  {
    std::lock_guard lock(mutex_);
    for (auto it = jobs_.begin(); it != jobs_.end();) {
      if ((*it)->finished.load(std::memory_order_acquire)) {
        done.push_back(std::move(*it));
        it = jobs_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& j : done) {
    j->thread.join();
    JobOutcome outcome{j->id, j->title, j->status, j->error, j->seconds};
    if (j->status == JobStatus::Done && j->apply) {
      try {
        j->apply();
      } catch (const std::exception& e) {
        outcome.status = JobStatus::Failed;
        outcome.error = e.what();
      }
    }
    if (listener_) listener_(outcome);
  }
  return done.size();
}

std::size_t JobRunner::waitAll() {
  std::size_t n = 0;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (jobs_.empty()) break;
    }
    n += poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return n;
}

}  // namespace ghostlab::ui
