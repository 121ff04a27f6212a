#include "io/LabelAutosave.h"

#include <stdexcept>
#include <system_error>

#include "io/AtomicFile.h"
#include "io/LabelFile.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

fs::path LabelAutosave::recoveryPathFor(const fs::path& session) {
  fs::path s = session;
  if (s.filename().empty()) s = s.parent_path();  // "dir/"
  return s.parent_path() / (s.filename().string() + ".recovery.label");
}

LabelAutosave::LabelAutosave(const fs::path& session, std::chrono::milliseconds interval, Clock::time_point start)
    : path_(recoveryPathFor(session)), interval_(interval), last_(start) {
  if (interval.count() <= 0)
    throw std::invalid_argument("autosave interval must be positive (got " + std::to_string(interval.count()) + " ms)");
  // An autosave killed before its rename (a crash, a SIGKILL) leaves its temporary beside
  // the recovery file, and the recovery file before it whole: the temporary is never read,
  // and goes when the session is opened again.
  removeStrayTemporaries(path_);
}

LabelAutosave::~LabelAutosave() {
  if (pending_.valid()) pending_.wait();
}

bool LabelAutosave::tick(Clock::time_point now, std::uint64_t revision, const LabelLayer& labels,
                         const LabelClasses& classes) {
  if (now - last_ < interval_) return false;
  if (written_ && *written_ == revision) return false;
  if (pending_.valid()) {
    if (pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
    wait();
  }
  last_ = now;
  written_ = revision;
  ++writes_;
  // The copy is the only work on the caller's thread (a byte a point).
  pending_ = std::async(std::launch::async, [path = path_, copy = labels, ids = classes]() { writeLabelFile(path, copy, ids); });
  return true;
}

bool LabelAutosave::wait() {
  if (!pending_.valid()) return error_.empty();
  try {
    pending_.get();
    error_.clear();
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    written_.reset();  // try again at the next tick
    return false;
  }
}

void LabelAutosave::savedAt(std::uint64_t revision) {
  wait();  // a write in flight must not land after the removal
  written_ = revision;
  std::error_code ec;
  fs::remove(path_, ec);
}

std::optional<RecoveryOffer> findRecovery(const fs::path& session, const fs::path& savedLabels) {
  const fs::path rec = LabelAutosave::recoveryPathFor(session);
  std::error_code ec;
  if (!fs::is_regular_file(rec, ec)) return std::nullopt;
  const auto written = fs::last_write_time(rec, ec);
  if (ec) return std::nullopt;
  std::error_code sec;
  if (fs::is_regular_file(savedLabels, sec)) {
    const auto saved = fs::last_write_time(savedLabels, sec);
    if (!sec && saved >= written) return std::nullopt;  // the saved labels are as new or newer
  }
  return RecoveryOffer{rec, written};
}

LabelLayer recoverLabels(const RecoveryOffer& offer, std::size_t expectedPoints, const LabelClasses& classes) {
  return readLabelFile(offer.file, expectedPoints, classes);
}

void discardRecovery(const fs::path& session) {
  std::error_code ec;
  fs::remove(LabelAutosave::recoveryPathFor(session), ec);
}

}  // namespace ghostlab::io
