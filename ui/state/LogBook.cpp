#include "ui/state/LogBook.h"

#include <algorithm>
#include <cstdio>

namespace ghostlab::ui {

void LogBook::add(LogLevel level, std::string text) {
  if (level == LogLevel::Error) std::fprintf(stderr, "ghostlab: %s\n", text.c_str());
  entries_.push_back({level, frame_, std::move(text)});
  if (entries_.size() > 5000) entries_.erase(entries_.begin(), entries_.begin() + 1000);
}

std::size_t LogBook::errorCount() const {
  return std::size_t(std::count_if(entries_.begin(), entries_.end(),
                                   [](const LogEntry& e) { return e.level == LogLevel::Error; }));
}

}  // namespace ghostlab::ui
