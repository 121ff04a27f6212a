#pragma once
// The points a tool has selected: one byte per cloud point (1 = selected) and their count.
// Tools produce a Selection of hits and combine it into the current one by a mode.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab::select {

enum class SelectMode : std::uint8_t {
  Replace,   // the hits become the selection
  Add,       // hits join the selection
  Subtract,  // hits leave the selection
};

class Selection {
 public:
  Selection() = default;
  /// An empty selection over a cloud of `points` points (its bytes in huge pages where the
  /// kernel has them: a window makes one for each session it shows).
  explicit Selection(std::size_t points);
  /// Throws std::out_of_range for an index >= points.
  static Selection fromIndices(std::size_t points, const std::vector<std::uint32_t>& indices);
  /// Takes a byte per point (non-zero = selected).
  static Selection fromBits(std::vector<std::uint8_t> bits);
  /// Takes bytes that are already 0 or 1 with their count known (the selectors' output:
  /// they count while they test). Neither is checked.
  static Selection fromCountedBits(std::vector<std::uint8_t> bits, std::size_t count);

  std::size_t size() const { return bits_.size(); }  // points in the cloud
  std::size_t count() const { return count_; }       // points selected
  bool empty() const { return count_ == 0; }
  bool contains(std::size_t i) const { return bits_[i] != 0; }
  void set(std::size_t i, bool on);
  const std::vector<std::uint8_t>& bits() const { return bits_; }
  /// Selected indices, ascending.
  std::vector<std::uint32_t> indices() const;

  /// Combines `hits` (same size) into this selection. Throws std::invalid_argument when the
  /// sizes differ.
  void combine(const Selection& hits, SelectMode mode);
  void clear();
  /// Selects exactly the shown points that were not selected (shown: a byte per point,
  /// non-zero = shown; null = every point shown).
  void invert(const std::uint8_t* shown = nullptr);
  /// Deselects points that are not shown (after a view change hid them).
  void restrictTo(const std::uint8_t* shown);
  /// Resizes to a grown cloud (new points unselected) or a shrunk one.
  void resize(std::size_t points);

  bool operator==(const Selection& o) const { return bits_ == o.bits_; }

 private:
  void recount();
  std::vector<std::uint8_t> bits_;
  std::size_t count_ = 0;
};

}  // namespace ghostlab::select
