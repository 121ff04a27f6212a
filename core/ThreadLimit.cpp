#include "core/ThreadLimit.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ghostlab {

int threadLimitFromEnvironment() {
  const char* value = std::getenv("GHOSTLAB_THREADS");
  if (!value || !*value) return 0;
  const std::string text(value);
  bool digits = text.size() <= 4;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  const int n = digits ? std::atoi(value) : 0;
  if (n < 1 || n > 4096)
    throw std::invalid_argument("GHOSTLAB_THREADS is '" + text +
                                "': give a whole number of threads from 1 to 4096, or unset it for all cores");
  return n;
}

std::unique_ptr<tbb::global_control> limitThreads(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(threads));
}

}  // namespace ghostlab
