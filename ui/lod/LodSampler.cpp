#include "ui/lod/LodSampler.h"

#include <algorithm>
#include <bitset>
#include <functional>
#include <numeric>

namespace ghostlab::ui {

std::size_t FrameCostModel::budget(double targetMs, std::size_t minPoints) const {
  const double spare = targetMs - baseMs_;
  if (spare <= 0 || usPerPoint_ <= 0) return minPoints;
  return std::max(minPoints, std::size_t(spare * 1000.0 / usPerPoint_));
}

double FrameCostModel::perPointOf(double frameMs, std::size_t points) const {
  if (points < 20000 || frameMs <= baseMs_) return -1;
  return (frameMs - baseMs_) * 1000.0 / double(points);
}

void FrameCostModel::observe(double frameMs, std::size_t points) {
  const double measured = perPointOf(frameMs, points);
  if (measured < 0) return;
  const double ratio = measured / usPerPoint_;
  // A frame far slower than the model is most often the machine busy with something else
  // (a shared machine's builds): it nudges the model, it does not swing it.
  if (ratio > 2.0) usPerPoint_ *= 1.1;
  else usPerPoint_ = 0.7 * usPerPoint_ + 0.3 * measured;
}

void MotionCostModel::observe(double frameMs, std::size_t points, bool refilled) {
  history_ = std::uint8_t((history_ << 1) | (refilled ? 1 : 0));
  if (!refilled) {
    kept_.observe(frameMs, points);
    return;
  }
  const double measured = kept_.perPointOf(frameMs, points);
  if (measured < 0) return;
  refilledUs_[nextRefilled_] = measured;
  nextRefilled_ = (nextRefilled_ + 1) % kWindow;
}

double MotionCostModel::refilledUsPerPoint() const {
  std::array<double, kWindow> seen = refilledUs_;
  std::sort(seen.begin(), seen.end(), std::greater<>());
  return seen[1] > 0 ? seen[1] : FrameCostModel().usPerPoint();  // (seen[1] == 0: fewer than two)
}

bool MotionCostModel::refillsOften() const { return std::bitset<8>(history_).count() >= 2; }

std::size_t MotionCostModel::refilledBudget(double targetMs, std::size_t minPoints) const {
  return FrameCostModel(kept_.baseMs(), refilledUsPerPoint()).budget(targetMs, minPoints);
}

std::size_t MotionCostModel::budget(double targetMs, double refilledTargetMs, std::size_t minPoints) const {
  const std::size_t kept = kept_.budget(targetMs, minPoints);
  return refillsOften() ? std::min(kept, refilledBudget(refilledTargetMs, minPoints)) : kept;
}

std::size_t nextStepPoints(std::size_t points, double frameMs, double baseMs, double targetMs, std::size_t minPoints) {
  const double n = double(std::max<std::size_t>(points, 1));
  const double spare = targetMs - baseMs, spent = frameMs - baseMs;
  // A base as dear as the target (the model's fixed cost, learnt from other frames, can
  // exceed it) leaves no spare time to share: the step is sized by the whole frame's
  // points per ms instead of growing.
  const double wanted = spare <= 0 ? n * targetMs / std::max(frameMs, 1e-3) : spent > 0 ? n * spare / spent : 1.2 * n;
  return std::max(minPoints, std::size_t(std::clamp(wanted, 0.25 * n, 1.2 * n)));
}

namespace {
// splitmix64 finaliser: a well-mixed hash of the stratum index.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The stratified pick of `budget` of n elements, element(i) giving the i-th.
template <class Element>
std::vector<std::uint32_t> stratified(std::size_t n, std::size_t budget, Element element) {
  std::vector<std::uint32_t> out;
  if (budget == 0) return out;
  out.resize(budget);
  // Stratum k covers [k*n/budget, (k+1)*n/budget): sizes differ by at most one.
  for (std::size_t k = 0; k < budget; ++k) {
    const std::size_t lo = k * n / budget;
    const std::size_t hi = (k + 1) * n / budget;
    out[k] = element(lo + std::size_t(mix(k) % (hi - lo)));
  }
  return out;
}
}  // namespace

std::vector<std::uint32_t> stratifiedSample(const std::vector<std::uint32_t>& drawn, std::size_t budget) {
  if (budget >= drawn.size()) return drawn;
  return stratified(drawn.size(), budget, [&](std::size_t i) { return drawn[i]; });
}

std::vector<std::uint32_t> stratifiedSampleOfAll(std::size_t n, std::size_t budget) {
  if (budget >= n) {
    std::vector<std::uint32_t> all(n);
    std::iota(all.begin(), all.end(), std::uint32_t(0));
    return all;
  }
  return stratified(n, budget, [](std::size_t i) { return std::uint32_t(i); });
}

}  // namespace ghostlab::ui
