#pragma once
// Per-point label codes, one byte each, shared by ground truth and hand labels.
//   0 = unknown, 1 = static, 2 + r = ghost showing robot r (r < 240), 242 + i = the i-th
//   further class of the session's class file (core/model/LabelClasses.h: "dynamic, not a
//   robot", "sensor noise", ...). The codes are internal: label files hold each class's id.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab {

using LabelCode = std::uint8_t;

namespace label {
inline constexpr LabelCode kUnknown = 0;
inline constexpr LabelCode kStatic = 1;
inline constexpr LabelCode kGhostBase = 2;
inline constexpr int kMaxRobots = 240;
/// First code of the classes a class file adds beyond unknown, static and ghost.
inline constexpr LabelCode kOtherBase = kGhostBase + kMaxRobots;
inline constexpr int kMaxOtherClasses = 256 - kOtherBase;

constexpr LabelCode ghostOf(int robot) { return static_cast<LabelCode>(kGhostBase + robot); }
constexpr bool isGhost(LabelCode c) { return c >= kGhostBase && c < kOtherBase; }
/// A further class of the class file (neither unknown, static nor ghost).
constexpr bool isOther(LabelCode c) { return c >= kOtherBase; }
constexpr bool isStatic(LabelCode c) { return c == kStatic; }
constexpr bool isKnown(LabelCode c) { return c != kUnknown; }
/// Robot shown by a ghost label, or -1 for a non-ghost code.
constexpr int ghostRobot(LabelCode c) { return isGhost(c) ? int(c) - kGhostBase : -1; }
}  // namespace label

/// A label file's value that names no class of the class file: the point reads as unknown
/// and, while it stays unknown, is written back with this value.
struct ForeignLabel {
  std::uint32_t point = 0;
  std::uint32_t value = 0;  // the whole uint32 (SemanticKITTI's instance bits included)
  bool operator==(const ForeignLabel&) const = default;
};

/// One label per fused point, in fused-cloud order.
struct LabelLayer {
  std::vector<LabelCode> codes;
  std::vector<ForeignLabel> foreign{};  // sorted by point; each such point's code is unknown

  std::size_t size() const { return codes.size(); }
  bool empty() const { return codes.empty(); }
  std::size_t countGhosts() const;
  std::size_t countStatic() const;
  std::size_t countUnknown() const;
};

/// Keep/remove decision per fused point: 1 = keep, 0 = remove.
using Mask = std::vector<std::uint8_t>;

}  // namespace ghostlab
