#include "core/analysis/LiveFilter.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "core/filters/FilterPipeline.h"

namespace ghostlab {

namespace {
/// Stamp of each robot's last frame (robots without frames: none).
std::vector<std::optional<double>> lastStamps(const Session& s) {
  std::vector<std::optional<double>> last(s.robots.size());
  for (const Frame& f : s.frames()) {
    auto& l = last.at(std::size_t(f.meta.robot));
    l = std::max(f.meta.stamp, l.value_or(f.meta.stamp));
  }
  return last;
}
std::size_t robotsWithFrames(const std::vector<std::optional<double>>& last) {
  return std::size_t(std::count_if(last.begin(), last.end(), [](const auto& l) { return l.has_value(); }));
}
}  // namespace

LiveFilter::LiveFilter(std::unique_ptr<Filter> filter, LiveFilterOptions options)
    : filter_(std::move(filter)), opt_(options) {
  if (!filter_) throw std::invalid_argument("live filter: no filter");
  incremental_ = perFrame(*filter_);
}

bool LiveFilter::perFrame(const Filter& f) {
  if (const auto* p = dynamic_cast<const FilterPipeline*>(&f)) {
    if (p->stages.empty()) return false;
    for (const auto& s : p->stages)
      if (!perFrame(*s)) return false;
    return true;
  }
  const std::string n = f.name();
  return n == "position" || n == "direction" || n == "body";
}

bool LiveFilter::upToDate(const Session& s) const {
  // The session only grows, so the same frame count is the same session: the last run read
  // it as it is (an incremental run computed every frame not proven final on it).
  return !running_ && runs_ > 0 && coveredFrames_ == s.frames().size() && mask_.size() == s.pointCount();
}

bool LiveFilter::due(const Session& s, double now) const {
  if (running_ || now < nextAllowed_ || s.frames().empty()) return false;
  return s.frames().size() > coveredFrames_ || runs_ == 0;  // new frames (a settling mate comes with one)
}

LiveFilterRun LiveFilter::plan(const Session& s, double now) {
  if (running_) throw std::logic_error("live filter: a run is already planned");
  LiveFilterRun run;
  run.frames = s.frames().size();
  run.points = s.pointCount();
  run.robots = s.robots.size();
  run.whole = !incremental_;
  if (incremental_) {
    const auto last = lastStamps(s);
    const std::size_t withFrames = robotsWithFrames(last);
    if (withFrames != settledRobots_) std::fill(settled_.begin(), settled_.end(), std::uint8_t(0));  // new team-mates
    settled_.resize(run.frames, 0);
    run.active.assign(run.points, 0);
    for (std::size_t f = 0; f < run.frames; ++f) {
      if (settled_[f]) continue;
      const Frame& fr = s.frames()[f];
      std::fill(run.active.begin() + std::ptrdiff_t(fr.offset), run.active.begin() + std::ptrdiff_t(fr.offset + fr.count),
                std::uint8_t(1));
      run.computedPoints += fr.count;
      bool bracketed = true;
      for (std::size_t r = 0; r < last.size(); ++r)
        if (int(r) != fr.meta.robot && last[r] && *last[r] < fr.meta.stamp) bracketed = false;
      if (bracketed) run.settles.push_back(f);
    }
    settledRobots_ = withFrames;
  } else {
    run.computedPoints = run.points;
  }
  running_ = true;
  runStarted_ = now;
  return run;
}

Mask LiveFilter::compute(const Filter& filter, const Session& s, const LiveFilterRun& run, Progress* progress) {
  if (s.pointCount() != run.points || s.frames().size() != run.frames)
    throw std::logic_error("live filter: the session changed between planning and computing a run");
  if (run.whole) return filter.run(s, progress);
  if (run.computedPoints == 0) return Mask(run.points, 0);
  return filter.runOn(s, &run.active, progress);
}

void LiveFilter::merge(const LiveFilterRun& run, const Mask& result, double now) {
  if (result.size() != run.points) throw std::invalid_argument("live filter: a run's mask has the wrong size");
  if (run.whole) {
    mask_ = result;
  } else {
    mask_.resize(run.points, 1);
    for (std::size_t i = 0; i < run.points; ++i)
      if (run.active[i]) mask_[i] = result[i];
    for (std::size_t f : run.settles) settled_[f] = 1;
  }
  coveredFrames_ = run.frames;
  running_ = false;
  lastRunSeconds_ = std::max(0.0, now - runStarted_);
  totalRunSeconds_ += lastRunSeconds_;
  computedPoints_ += run.computedPoints;
  ++runs_;
  nextAllowed_ = std::max(runStarted_ + opt_.minInterval, now + (run.whole ? opt_.idleFactor * lastRunSeconds_ : 0.0));
}

void LiveFilter::abandon(double now) {
  if (!running_) return;
  running_ = false;
  if (incremental_) std::fill(settled_.begin(), settled_.end(), std::uint8_t(0));  // plan() may have moved on
  settledRobots_ = 0;
  nextAllowed_ = now + opt_.minInterval;
}

void LiveFilter::runNow(const Session& s, double now, Progress* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const LiveFilterRun run = plan(s, now);
  Mask m;
  try {
    m = compute(*filter_, s, run, progress);
  } catch (...) {
    abandon(now);
    throw;
  }
  merge(run, m, now + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

Mask LiveFilter::maskFor(std::size_t points) const {
  Mask m = mask_;
  m.resize(points, 1);
  return m;
}

std::size_t LiveFilter::settledFrames() const {
  return std::size_t(std::count(settled_.begin(), settled_.end(), std::uint8_t(1)));
}

std::vector<RobotFilterCounts> countByRobot(const Session& s, const Mask& keep) {
  std::vector<RobotFilterCounts> out(s.robots.size());
  const bool truth = s.hasTruth();
  const std::size_t n = std::min(keep.size(), s.pointCount());
  for (const Frame& f : s.frames()) {  // a frame's points are one run of one robot's
    RobotFilterCounts& c = out.at(std::size_t(f.meta.robot));
    for (std::size_t i = f.offset; i < std::min(f.offset + f.count, n); ++i) {
      const bool kept = keep[i] != 0;
      (kept ? c.kept : c.removed)++;
      if (truth && label::isGhost(s.truth().codes[i])) {
        ++c.ghosts;
        if (!kept) ++c.ghostsRemoved;
      }
    }
  }
  return out;
}

}  // namespace ghostlab
