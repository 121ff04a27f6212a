#pragma once
// The messages the Log panel shows: what was opened, how long things took, and every error
// with the file and the reason. Errors also raise a message box until acknowledged.
#include <cstddef>
#include <string>
#include <vector>

namespace ghostlab::ui {

enum class LogLevel { Info, Warning, Error };

struct LogEntry {
  LogLevel level = LogLevel::Info;
  std::size_t frame = 0;  // frame number when it was logged
  std::string text;
};

class LogBook {
 public:
  void info(std::string text) { add(LogLevel::Info, std::move(text)); }
  void warning(std::string text) { add(LogLevel::Warning, std::move(text)); }
  /// Logs an error and makes it the pending message box.
  void error(std::string text) {
    pendingError_ = text;
    add(LogLevel::Error, std::move(text));
  }
  void setFrame(std::size_t f) { frame_ = f; }
  const std::vector<LogEntry>& entries() const { return entries_; }
  std::size_t errorCount() const;
  const std::string& pendingError() const { return pendingError_; }
  void acknowledgeError() { pendingError_.clear(); }
  void clear() { entries_.clear(); }

 private:
  void add(LogLevel level, std::string text);
  std::vector<LogEntry> entries_;
  std::string pendingError_;
  std::size_t frame_ = 0;
};

}  // namespace ghostlab::ui
