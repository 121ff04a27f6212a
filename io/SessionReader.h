#pragma once
// Reads a session directory (io/FORMATS.md) frame by frame. The manifest and the truth
// labels are read and checked when the reader is made; each next() reads one frame's PCD.
// Frames come PoseSource::AsGiven, so the session read is the session written, bit for bit.
#include <cstddef>
#include <filesystem>
#include <memory>

#include "io/FrameSource.h"

namespace ghostlab::io {

class SessionReader final : public FrameSource {
 public:
  /// Throws std::runtime_error "<file>: <problem>" for a missing or bad manifest or labels.
  explicit SessionReader(std::filesystem::path dir);
  ~SessionReader() override;

  /// True when `dir` is a directory holding a manifest.json.
  static bool isSessionDir(const std::filesystem::path& dir);

  std::string name() const override;
  const std::vector<Robot>& robots() const override;
  std::optional<Room> room() const override;
  bool next(FrameData& out, PoseSource& how) override;
  std::size_t frameCountHint() const override;
  std::size_t pointCountHint() const override;
  /// Loads the hand labels (labels/hand.label) when the session has them.
  void finish(Session& session) override;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// The whole session at `dir` (SessionReader + readAll).
Session readSession(const std::filesystem::path& dir, Progress* progress = nullptr);

}  // namespace ghostlab::io
