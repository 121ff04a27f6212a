#include "core/select/Selection.h"

#include "core/model/HugePages.h"

#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace ghostlab::select {

namespace {
constexpr std::size_t kGrain = 1 << 16;
}

Selection::Selection(std::size_t points) {
  reserveInHugePages(bits_, points);
  bits_.resize(points, 0);
}

Selection Selection::fromIndices(std::size_t points, const std::vector<std::uint32_t>& indices) {
  Selection s(points);
  if (indices.empty()) return s;  // (no need to count: 36.8 M bytes read for a 0)
  for (std::uint32_t i : indices) {
    if (i >= points)
      throw std::out_of_range("selection index " + std::to_string(i) + " out of range for " +
                              std::to_string(points) + " points");
    s.bits_[i] = 1;
  }
  s.recount();
  return s;
}

Selection Selection::fromBits(std::vector<std::uint8_t> bits) {
  Selection s;
  s.bits_ = std::move(bits);
  for (auto& b : s.bits_) b = b ? 1 : 0;
  s.recount();
  return s;
}

Selection Selection::fromCountedBits(std::vector<std::uint8_t> bits, std::size_t count) {
  Selection s;
  s.bits_ = std::move(bits);
  s.count_ = count;
  return s;
}

void Selection::set(std::size_t i, bool on) {
  const std::uint8_t v = on ? 1 : 0;
  if (bits_.at(i) == v) return;
  bits_[i] = v;
  count_ += on ? 1 : std::size_t(-1);
}

std::vector<std::uint32_t> Selection::indices() const {
  std::vector<std::uint32_t> out;
  out.reserve(count_);
  // (Stops at the last selected point: a session just shown has none, and the scan of its
  // bytes took 10 ms of the show frame at 36.8 M points.)
  for (std::size_t i = 0; i < bits_.size() && out.size() < count_; ++i)
    if (bits_[i]) out.push_back(std::uint32_t(i));
  return out;
}

void Selection::recount() {
  count_ = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, bits_.size(), kGrain), std::size_t(0),
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t acc) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) acc += bits_[i];
        return acc;
      },
      [](std::size_t a, std::size_t b) { return a + b; });
}

void Selection::combine(const Selection& hits, SelectMode mode) {
  if (hits.size() != size())
    throw std::invalid_argument("selection of " + std::to_string(hits.size()) +
                                " points combined into one of " + std::to_string(size()));
  if (mode == SelectMode::Replace) {
    bits_ = hits.bits_;
    count_ = hits.count_;
    return;
  }
  const std::uint8_t* h = hits.bits_.data();
  std::uint8_t* b = bits_.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bits_.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (mode == SelectMode::Add)
                        for (std::size_t i = r.begin(); i < r.end(); ++i) b[i] |= h[i];
                      else
                        for (std::size_t i = r.begin(); i < r.end(); ++i) b[i] &= std::uint8_t(h[i] ^ 1);
                    });
  recount();
}

void Selection::clear() {
  std::fill(bits_.begin(), bits_.end(), std::uint8_t(0));
  count_ = 0;
}

void Selection::invert(const std::uint8_t* shown) {
  std::uint8_t* b = bits_.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, bits_.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i)
                        b[i] = std::uint8_t((b[i] ^ 1) & (shown ? (shown[i] != 0) : 1));
                    });
  recount();
}

void Selection::restrictTo(const std::uint8_t* shown) {
  if (!shown) return;
  for (std::size_t i = 0; i < bits_.size(); ++i)
    if (!shown[i]) bits_[i] = 0;
  recount();
}

void Selection::resize(std::size_t points) {
  bits_.resize(points, 0);
  recount();
}

}  // namespace ghostlab::select
