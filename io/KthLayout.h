#pragma once
// The KTH DynamicMap benchmark layout (io/FORMATS.md), both ways:
//   DIR/pcd/NNNNNN.pcd  one scan each: binary, fields x y z intensity, WORLD frame, the
//                       sensor pose in the header's VIEWPOINT tx ty tz qw qx qy qz
//   DIR/gt_cloud.pcd    all scans concatenated, intensity 0 static / 1 dynamic
//   DIR/robot_ids.txt   optional (GhostLab's): each scan's robot, one line per scan
// Reading: each scan becomes a frame, its points moved back to the sensor frame with the
// viewpoint; truth from gt_cloud.pcd when present (dynamic -> ghost of robot 0, static ->
// static). The robot of each scan comes from robot_ids.txt when there is one; otherwise it
// is inferred from pose continuity (core/fusion/ScanTracks.h), and the robots' bodies are
// estimated from their sightings (core/analysis/BodyFromSightings.h). Writing drops what
// the layout cannot hold (odometry, covariance, and robot identity unless asked for):
// see FORMATS.md.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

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
  void finish(Session& session) override;

  /// How the scans' robots were found: "robot_ids.txt" or "inferred from pose continuity".
  const std::string& robotSource() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// Writes the session's fused points in the KTH layout (atomically: the folder is built
/// under a temporary name and swapped in). gt_cloud.pcd is written when the session has
/// truth labels (ghost -> 1, anything else -> 0); robot_ids.txt when `robotIds`.
void writeKth(const Session& session, const std::filesystem::path& dir, Progress* progress = nullptr,
              bool robotIds = false);

/// Writes DIR/robot_ids.txt (atomically) for the scans of DIR/pcd/ in the reader's order:
/// scan i taken by robot robotOfScan[i]. Throws std::runtime_error naming the file when the
/// count is not the scans' or an id is outside 0-255.
void writeKthRobotIds(const std::filesystem::path& dir, const std::vector<int>& robotOfScan);

/// The name of the optional per-scan robot file beside pcd/.
constexpr const char* kKthRobotIdsFile = "robot_ids.txt";

}  // namespace ghostlab::io
