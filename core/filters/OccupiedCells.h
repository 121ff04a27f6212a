#pragma once
// The occupied cells of a dense grid as a bit per cell plus a rank table, so each occupied
// cell also has a compact id (0 .. count()-1, in flat-index order): per-cell state for the
// occupied cells only (a room's surfaces are a few per cent of its cells) and a membership
// test that stays in cache (a 4 x 4 x 3.5 m room at 5 cm is 56 KB of bits).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostlab {

class OccupiedCells {
 public:
  OccupiedCells() = default;
  explicit OccupiedCells(std::size_t cells) : words_((cells + 63) / 64, 0), cells_(cells) {}

  std::size_t cells() const { return cells_; }
  /// Marks a cell; not thread-safe (use markAtomic from several threads).
  void mark(std::size_t c) { words_[c >> 6] |= std::uint64_t(1) << (c & 63); }
  void markAtomic(std::size_t c);
  bool test(std::size_t c) const { return (words_[c >> 6] >> (c & 63)) & 1u; }

  /// Builds the rank table; call once after the last mark and before id()/count()/list().
  void finish();
  /// Occupied cells.
  std::size_t count() const { return count_; }
  /// Compact id of an occupied cell c (test(c) must hold).
  std::uint32_t id(std::size_t c) const {
    const std::uint64_t below = words_[c >> 6] & ((std::uint64_t(1) << (c & 63)) - 1);
    return rank_[c >> 6] + std::uint32_t(std::popcount(below));
  }
  /// Flat indices of the occupied cells, by id.
  std::vector<std::uint32_t> list() const;

 private:
  std::vector<std::uint64_t> words_;
  std::vector<std::uint32_t> rank_;  // occupied cells in the words before
  std::size_t cells_ = 0, count_ = 0;
};

}  // namespace ghostlab
