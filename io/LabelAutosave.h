#pragma once
// Autosave of the hand labels to a recovery file beside the session, and the check at
// start-up for a recovery file newer than the saved labels (the app then offers to recover).
// The recovery file is a SemanticKITTI-style .label file written atomically, so a crash
// during an autosave leaves the previous recovery file whole.
//
// The timer is driven by the caller (tick(now, ...) from the UI loop), so tests need no
// sleeping. The write itself runs on a background thread from a copy of the labels; a tick
// while a write is still running writes nothing.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <future>
#include <optional>
#include <string>

#include "core/model/LabelClasses.h"
#include "core/model/Labels.h"

namespace ghostlab::io {

class LabelAutosave {
 public:
  using Clock = std::chrono::steady_clock;

  /// Recovery file for `session` (a session directory or file): <session>.recovery.label
  /// beside it.
  static std::filesystem::path recoveryPathFor(const std::filesystem::path& session);

  /// Autosaves every `interval` (> 0; std::invalid_argument otherwise), counting from
  /// `start`.
  LabelAutosave(const std::filesystem::path& session, std::chrono::milliseconds interval,
                Clock::time_point start = Clock::now());
  ~LabelAutosave();  // waits for a write in flight
  LabelAutosave(const LabelAutosave&) = delete;
  LabelAutosave& operator=(const LabelAutosave&) = delete;

  const std::filesystem::path& recoveryPath() const { return path_; }

  /// Starts a background write when the interval has passed since the last write (or the
  /// start) and `revision` (EditHistory::revision()) differs from the one last written or
  /// saved. Returns true when it started one. The file holds the ids of `classes`.
  bool tick(Clock::time_point now, std::uint64_t revision, const LabelLayer& labels,
            const LabelClasses& classes = LabelClasses::builtIn());
  /// When the next tick would write labels at `revision`: the interval's end, or none when
  /// that revision is written already (a window at rest sleeps until then).
  std::optional<Clock::time_point> dueFor(std::uint64_t revision) const {
    if (written_ && *written_ == revision) return std::nullopt;
    return last_ + interval_;
  }
  /// Waits for a write in flight. Returns false, with lastError() set, when it failed.
  bool wait();
  /// The message of the last failed write ("" when none).
  const std::string& lastError() const { return error_; }
  std::size_t writes() const { return writes_; }

  /// The labels were saved properly at `revision`: the recovery file is removed and
  /// nothing is autosaved until they change again.
  void savedAt(std::uint64_t revision);

 private:
  std::filesystem::path path_;
  std::chrono::milliseconds interval_;
  Clock::time_point last_;
  std::optional<std::uint64_t> written_;
  std::future<void> pending_;
  std::string error_;
  std::size_t writes_ = 0;
};

/// A recovery file worth offering: it exists and is newer than the saved labels (or there
/// are no saved labels).
struct RecoveryOffer {
  std::filesystem::path file;
  std::filesystem::file_time_type written;
};

/// Looks for the recovery file of `session` against the saved labels file `savedLabels`
/// (the session's labels/hand.label).
std::optional<RecoveryOffer> findRecovery(const std::filesystem::path& session,
                                          const std::filesystem::path& savedLabels);

/// Reads the offered labels; refuses (std::runtime_error naming the file) another point
/// count than the session's.
LabelLayer recoverLabels(const RecoveryOffer& offer, std::size_t expectedPoints,
                         const LabelClasses& classes = LabelClasses::builtIn());

/// Removes the recovery file (declined offer, or after a proper save).
void discardRecovery(const std::filesystem::path& session);

}  // namespace ghostlab::io
