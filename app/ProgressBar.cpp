#include "app/ProgressBar.h"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace ghostlab::app {

ProgressBar::ProgressBar(const Progress& progress, std::string label)
    : progress_(progress), label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {
  if (enabled_) thread_ = std::thread([this] { run(); });
}

ProgressBar::~ProgressBar() {
  done_ = true;
  if (thread_.joinable()) thread_.join();
  if (enabled_) std::fprintf(stderr, "\r\033[K");
}

void ProgressBar::run() {
  constexpr int kWidth = 30;
  while (!done_) {
    const double f = progress_.fraction();
    const int filled = int(f * kWidth + 0.5);
    std::string bar(std::size_t(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%", label_.c_str(), bar.c_str(), int(f * 100 + 0.5));
    std::fflush(stderr);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace ghostlab::app
