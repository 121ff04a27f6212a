#pragma once
// manifest.json of a session directory (io/FORMATS.md): what the session holds apart
// from the point data. Parsing checks every key and names the first bad one.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Frame.h"
#include "core/model/Robot.h"
#include "core/model/Room.h"
#include "core/model/WorldUp.h"

namespace ghostlab::io {

inline constexpr const char* kSessionFormat = "ghostlab-session";
inline constexpr int kSessionVersion = 1;

struct ManifestFrame {
  FrameMeta meta;
  std::string file;        // relative to the session directory, e.g. frames/000000.pcd
  std::size_t points = 0;  // points stored in the file
};

struct SessionManifest {
  std::string name;
  std::vector<Robot> robots;
  std::optional<Room> room;
  UpConvention up = UpConvention::ZUp;  // "up": written when not z
  std::vector<ManifestFrame> frames;
  std::size_t points = 0;     // sum of the frames' points
  std::string truthLabels;    // relative path of the truth .label file, empty if none
  std::string handLabels;     // same for hand labels
};

/// Pretty-printed JSON text. Throws std::invalid_argument for a non-finite number (JSON
/// has none) naming the frame or robot.
std::string formatManifest(const SessionManifest& m);
/// Reads and checks `file`; throws std::runtime_error "<file>: key '...' <problem>".
SessionManifest readManifest(const std::filesystem::path& file);

}  // namespace ghostlab::io
