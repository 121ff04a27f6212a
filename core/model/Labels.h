#pragma once
// Per-point label codes, one byte each, shared by ground truth and hand labels.
//   0 = unknown, 1 = static, 2 + r = ghost showing robot r (r < 254).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab {

using LabelCode = std::uint8_t;

namespace label {
inline constexpr LabelCode kUnknown = 0;
inline constexpr LabelCode kStatic = 1;
inline constexpr LabelCode kGhostBase = 2;
inline constexpr int kMaxRobots = 254;

constexpr LabelCode ghostOf(int robot) { return static_cast<LabelCode>(kGhostBase + robot); }
constexpr bool isGhost(LabelCode c) { return c >= kGhostBase; }
constexpr bool isStatic(LabelCode c) { return c == kStatic; }
constexpr bool isKnown(LabelCode c) { return c != kUnknown; }
/// Robot shown by a ghost label, or -1 for a non-ghost code.
constexpr int ghostRobot(LabelCode c) { return isGhost(c) ? int(c) - kGhostBase : -1; }
}  // namespace label

/// One label per fused point, in fused-cloud order.
struct LabelLayer {
  std::vector<LabelCode> codes;

  std::size_t size() const { return codes.size(); }
  bool empty() const { return codes.empty(); }
  std::size_t countGhosts() const;
  std::size_t countStatic() const;
  std::size_t countUnknown() const;
};

/// Keep/remove decision per fused point: 1 = keep, 0 = remove.
using Mask = std::vector<std::uint8_t>;

}  // namespace ghostlab
