#include "ui/timeline/TimelineCut.h"

#include <algorithm>
#include <cmath>

namespace ghostlab::ui {

TimelineCut::TimelineCut(const std::vector<Frame>& frames) {
  order_.reserve(frames.size());
  stampOf_.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    order_.push_back({frames[i].meta.stamp, i, frames[i].offset, frames[i].count});
    stampOf_[i] = frames[i].meta.stamp;
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [](const Entry& a, const Entry& b) { return a.stamp < b.stamp; });
  pointsBefore_.resize(order_.size() + 1, 0);
  for (std::size_t i = 0; i < order_.size(); ++i) pointsBefore_[i + 1] = pointsBefore_[i] + order_[i].count;
  if (!order_.empty()) {
    start_ = order_.front().stamp;
    end_ = order_.back().stamp;
  }
}

std::size_t TimelineCut::framesUpTo(double t) const {
  return std::size_t(std::upper_bound(order_.begin(), order_.end(), t,
                                      [](double v, const Entry& e) { return v < e.stamp; }) -
                     order_.begin());
}

std::size_t TimelineCut::pointsUpTo(double t) const { return pointsBefore_[framesUpTo(t)]; }

std::vector<PointRange> TimelineCut::rangesUpTo(double t) const {
  const std::size_t n = framesUpTo(t);
  std::vector<PointRange> r;
  r.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (order_[i].count) r.push_back({order_[i].offset, order_[i].offset + order_[i].count});
  std::sort(r.begin(), r.end(), [](const PointRange& a, const PointRange& b) { return a.begin < b.begin; });
  std::vector<PointRange> merged;
  for (const auto& x : r) {
    if (!merged.empty() && merged.back().end == x.begin) merged.back().end = x.end;
    else merged.push_back(x);
  }
  return merged;
}

bool TimelineCut::includes(std::size_t frame, double t) const {
  return frame < stampOf_.size() && stampOf_[frame] <= t;
}

void TimelinePlayer::setRange(double start, double end) {
  start_ = start;
  end_ = std::max(start, end);
  t_ = std::clamp(t_, start_, end_);
}

void TimelinePlayer::seek(double t) { t_ = std::clamp(t, start_, end_); }

void TimelinePlayer::play() {
  if (t_ >= end_) t_ = start_;  // play from the start again after the end
  playing_ = true;
}

bool TimelinePlayer::advance(double wallSeconds) {
  if (!playing_ || wallSeconds <= 0) return false;
  const double before = t_;
  t_ += wallSeconds * speed_;
  if (t_ >= end_) {
    if (loop_ && end_ > start_) {
      t_ = start_ + std::fmod(t_ - start_, end_ - start_);
    } else {
      t_ = end_;
      playing_ = false;
    }
  }
  return t_ != before;
}

}  // namespace ghostlab::ui
