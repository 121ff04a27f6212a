#pragma once
// A sparse map from integer voxel to a float: the occupancy list's store. Voxels are kept
// in bricks of 8 x 8 x 8 (a dense block of values plus a bit per voxel saying it is in the
// map), the bricks found through a small open-addressing hash table, and the last brick
// looked up remembered, so the cells a ray crosses one after another mostly land in the same
// brick without hashing at all.
// Hand-written rather than a library's because core links Eigen and TBB only (Debian's flat
// maps come with Abseil), and std::unordered_map, one node per voxel, spent more than half
// of `ghostlab localize` on a 20 x 12 m hall in its lookups, one per voxel a ray crosses.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/mapping/VoxelRay.h"

namespace ghostlab {

class VoxelMap {
 public:
  struct Entry {
    VoxelKey key;
    float value;
  };

  /// The value of `k`, inserted as 0 when absent. Unlike std::unordered_map's, the reference
  /// is valid only until the next insertion.
  float& operator[](const VoxelKey& k) {
    Brick& b = brickFor(k);
    const unsigned i = local(k);
    std::uint64_t& word = b.in[i >> 6];
    const std::uint64_t bit = std::uint64_t(1) << (i & 63);
    if (!(word & bit)) {
      word |= bit;
      b.values[i] = 0.0f;
      ++size_;
    }
    return b.values[i];
  }
  /// The value of `k`, or null when absent.
  const float* find(const VoxelKey& k) const {
    const std::uint32_t at = lookup(brickOf(k));
    if (at == kNone) return nullptr;
    const Brick& b = bricks_[at];
    const unsigned i = local(k);
    return (b.in[i >> 6] >> (i & 63)) & 1u ? &b.values[i] : nullptr;
  }
  std::size_t count(const VoxelKey& k) const { return find(k) ? 1 : 0; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() {
    bricks_.clear();
    table_.clear();
    mask_ = 0;
    size_ = 0;
    last_ = kNone;
  }

  /// Iteration over the entries, brick by brick (an unspecified order, as for
  /// std::unordered_map).
  class const_iterator {
   public:
    const_iterator(const VoxelMap* m, std::size_t brick) : m_(m), brick_(brick) { settle(); }
    Entry operator*() const {
      const Brick& b = m_->bricks_[brick_];
      return {VoxelKey{b.origin.x + int(cell_ & 7), b.origin.y + int((cell_ >> 3) & 7), b.origin.z + int(cell_ >> 6)},
              b.values[cell_]};
    }
    const_iterator& operator++() {
      ++cell_;
      settle();
      return *this;
    }
    bool operator==(const const_iterator& o) const { return brick_ == o.brick_ && cell_ == o.cell_; }

   private:
    // Moves to the first voxel in the map at or after (brick_, cell_).
    void settle() {
      for (; brick_ < m_->bricks_.size(); ++brick_, cell_ = 0) {
        const Brick& b = m_->bricks_[brick_];
        for (; cell_ < kCells; cell_ = (cell_ | 63) + 1) {
          const std::uint64_t rest = b.in[cell_ >> 6] >> (cell_ & 63);
          if (rest) {
            cell_ += unsigned(std::countr_zero(rest));
            return;
          }
        }
      }
      cell_ = 0;
    }
    const VoxelMap* m_;
    std::size_t brick_;
    unsigned cell_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, bricks_.size()}; }

 private:
  static constexpr int kShift = 3;                         // bricks of 8 voxels a side
  static constexpr unsigned kCells = 1u << (3 * kShift);  // 512
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  struct Brick {
    VoxelKey origin;  // the brick's first voxel
    std::uint64_t in[kCells / 64] = {};
    float values[kCells];
  };

  static VoxelKey brickOf(const VoxelKey& k) {  // arithmetic shifts: floor division
    return {k.x >> kShift, k.y >> kShift, k.z >> kShift};
  }
  static unsigned local(const VoxelKey& k) {
    constexpr int m = (1 << kShift) - 1;
    return unsigned(k.x & m) | unsigned(k.y & m) << kShift | unsigned(k.z & m) << (2 * kShift);
  }
  std::size_t slot(const VoxelKey& b) const {
    std::uint64_t h = std::uint64_t(std::uint32_t(b.x)) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(std::uint32_t(b.y)) * 0xC2B2AE3D27D4EB4Full;
    h ^= std::uint64_t(std::uint32_t(b.z)) * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    return std::size_t(h) & mask_;
  }
  std::uint32_t lookup(const VoxelKey& b) const {
    if (table_.empty()) return kNone;
    for (std::size_t i = slot(b);; i = (i + 1) & mask_) {
      const std::uint32_t at = table_[i];
      if (at == kNone || brickOf(bricks_[at].origin) == b) return at;
    }
  }
  Brick& brickFor(const VoxelKey& k) {
    const VoxelKey b = brickOf(k);
    if (last_ != kNone && brickOf(bricks_[last_].origin) == b) return bricks_[last_];
    std::uint32_t at = lookup(b);
    if (at == kNone) {
      if (2 * (bricks_.size() + 1) > table_.size()) grow();
      at = std::uint32_t(bricks_.size());
      bricks_.emplace_back().origin = VoxelKey{b.x << kShift, b.y << kShift, b.z << kShift};
      std::size_t i = slot(b);
      while (table_[i] != kNone) i = (i + 1) & mask_;
      table_[i] = at;
    }
    last_ = at;
    return bricks_[at];
  }
  void grow() {
    const std::size_t capacity = table_.empty() ? 256 : 2 * table_.size();
    table_.assign(capacity, kNone);
    mask_ = capacity - 1;
    for (std::uint32_t at = 0; at < bricks_.size(); ++at) {
      std::size_t i = slot(brickOf(bricks_[at].origin));
      while (table_[i] != kNone) i = (i + 1) & mask_;
      table_[i] = at;
    }
  }

  std::vector<Brick> bricks_;
  std::vector<std::uint32_t> table_;  // brick index per slot, kNone when free
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
  std::uint32_t last_ = kNone;
};

}  // namespace ghostlab
