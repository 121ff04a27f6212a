#include "core/filters/OccupiedCells.h"

#include <atomic>

namespace ghostlab {

void OccupiedCells::markAtomic(std::size_t c) {
  const std::uint64_t bit = std::uint64_t(1) << (c & 63);
  std::atomic_ref<std::uint64_t> w(words_[c >> 6]);
  if (!(w.load(std::memory_order_relaxed) & bit)) w.fetch_or(bit, std::memory_order_relaxed);
}

void OccupiedCells::finish() {
  rank_.assign(words_.size(), 0);
  std::uint32_t acc = 0;
  for (std::size_t w = 0; w < words_.size(); ++w) {
    rank_[w] = acc;
    acc += std::uint32_t(std::popcount(words_[w]));
  }
  count_ = acc;
}

std::vector<std::uint32_t> OccupiedCells::list() const {
  std::vector<std::uint32_t> out;
  out.reserve(count_);
  for (std::size_t w = 0; w < words_.size(); ++w)
    for (std::uint64_t bits = words_[w]; bits; bits &= bits - 1)
      out.push_back(std::uint32_t(64 * w + std::size_t(std::countr_zero(bits))));
  return out;
}

}  // namespace ghostlab
