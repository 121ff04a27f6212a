#pragma once
// Background work for the UI: each job runs on its own thread with a Progress the UI reads
// and can cancel. A job's work returns a closure that applies its result; poll() runs those
// closures on the UI thread, so the session and the scene are only touched from there.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/Progress.h"

namespace ghostlab::ui {

enum class JobStatus { Running, Done, Cancelled, Failed };

/// What the UI shows of a job.
struct JobView {
  std::uint64_t id = 0;
  std::string title;
  double fraction = 0;
  JobStatus status = JobStatus::Running;
};

/// How a finished job ended, handed to the runner's listener on the UI thread.
struct JobOutcome {
  std::uint64_t id = 0;
  std::string title;
  JobStatus status = JobStatus::Done;
  std::string error;  // the exception's message when Failed
  double seconds = 0;  // wall time of the work
};

class JobRunner {
 public:
  /// The work runs on a worker thread; the closure it returns runs on the UI thread in poll().
  using Apply = std::function<void()>;
  using Work = std::function<Apply(Progress&)>;
  using Listener = std::function<void(const JobOutcome&)>;

  JobRunner() = default;
  ~JobRunner();  // cancels and joins every job
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  void setListener(Listener l) { listener_ = std::move(l); }
  /// Called on the worker thread as each job finishes (the window's glfwPostEmptyEvent, so
  /// a window asleep at rest wakes to apply the result). Set it before starting jobs.
  void setWake(std::function<void()> wake) { wake_ = std::move(wake); }
  std::uint64_t start(std::string title, Work work);
  void cancel(std::uint64_t id);
  void cancelAll();
  /// Jobs still running.
  std::vector<JobView> active() const;
  bool busy() const;
  /// Applies the results of finished jobs and reports their outcome; returns how many ended.
  std::size_t poll();
  /// Blocks until every job has ended, then polls (headless runs and tests).
  std::size_t waitAll();

 private:
  struct Job {
    std::uint64_t id = 0;
    std::string title;
    Progress progress;
    std::atomic<bool> finished{false};
    JobStatus status = JobStatus::Running;
    std::string error;
    Apply apply;
    double seconds = 0;
    std::thread thread;
  };
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Job>> jobs_;
  std::uint64_t nextId_ = 1;
  Listener listener_;
  std::function<void()> wake_;
};

}  // namespace ghostlab::ui
