#pragma once
// A terminal progress bar for long headless work: a thread watches a Progress and redraws
// one line on stderr (only when stderr is a terminal; otherwise it stays silent so logs and
// JSON output stay clean).
#include <atomic>
#include <string>
#include <thread>

#include "core/Progress.h"

namespace ghostlab::app {

class ProgressBar {
 public:
  ProgressBar(const Progress& progress, std::string label);
  ~ProgressBar();  // stops the thread and clears the line
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void run();
  const Progress& progress_;
  std::string label_;
  std::atomic<bool> done_{false};
  bool enabled_;
  std::thread thread_;
};

}  // namespace ghostlab::app
