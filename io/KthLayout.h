#pragma once
// The KTH DynamicMap benchmark layout (io/FORMATS.md), both ways:
//   DIR/pcd/NNNNNN.pcd  one scan each: binary, fields x y z intensity, WORLD frame, the
//                       sensor pose in the header's VIEWPOINT tx ty tz qw qx qy qz
//   DIR/gt_cloud.pcd    all scans concatenated, intensity 0 static / 1 dynamic
// Reading: each scan becomes a frame of robot 0 (the layout names no robots), its points
// moved back to the sensor frame with the viewpoint; truth from gt_cloud.pcd when present
// (dynamic -> ghost of robot 0, static -> static). Writing drops what the layout cannot
// hold (robot identity, odometry, covariance): see FORMATS.md.
#include <cstddef>
#include <filesystem>
#include <memory>

#include "io/FrameSource.h"

namespace ghostlab::io {

class KthReader final : public FrameSource {
 public:
  /// Lists the scans and reads gt_cloud.pcd when present. Throws std::runtime_error
  /// "<file>: <problem>" for a folder with no scans or a bad gt_cloud.pcd.
  explicit KthReader(std::filesystem::path dir);
  ~KthReader() override;

  /// True when `dir` holds a pcd/ folder.
  static bool isKthDir(const std::filesystem::path& dir);

  std::string name() const override;
  const std::vector<Robot>& robots() const override;
  bool next(FrameData& out, PoseSource& how) override;
  std::size_t frameCountHint() const override;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// Writes the session's fused points in the KTH layout (atomically: the folder is built
/// under a temporary name and swapped in). gt_cloud.pcd is written when the session has
/// truth labels (ghost -> 1, anything else -> 0).
void writeKth(const Session& session, const std::filesystem::path& dir, Progress* progress = nullptr);

}  // namespace ghostlab::io
