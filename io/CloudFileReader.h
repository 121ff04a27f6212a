#pragma once
// A plain PCD or PLY file as a one-frame session. The points keep the coordinates the file
// gives (the frame's sensor pose is the identity, so world = file coordinates); organized
// depth-camera clouds lose their invalid (NaN) pixels, counted in FrameMeta::droppedInvalid;
// packed rgb/rgba colours are unpacked. A cloud with no valid point at all is an error.
// No robot carries the sensor (Robot::hasBody false); an organized cloud's sensor is a
// depth camera.
#include <filesystem>
#include <memory>

#include "io/FrameSource.h"

namespace ghostlab::io {

class CloudFileReader final : public FrameSource {
 public:
  /// Reads the file (.pcd or .ply by extension). Throws std::runtime_error
  /// "<file>: <problem>" for a missing, truncated or malformed file or one with no valid point.
  explicit CloudFileReader(std::filesystem::path file);
  ~CloudFileReader() override;

  std::string name() const override;
  const std::vector<Robot>& robots() const override;
  bool next(FrameData& out, PoseSource& how) override;
  std::size_t frameCountHint() const override { return 1; }
  std::size_t pointCountHint() const override;
  /// Sets the session's up: the optical frame for an organized cloud with the identity
  /// VIEWPOINT (a depth camera's), what the floor says for other identity-viewpoint clouds
  /// (core/analysis/UpFromFloor), z otherwise.
  void finish(Session& session) override;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ghostlab::io
