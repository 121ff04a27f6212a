#include "core/labels/LabelReview.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostlab::labels {

LabelReview::LabelReview(ReviewState state, const FusedCloud& cloud, float radius) : state_(std::move(state)) {
  if (!state_.consistent()) throw std::invalid_argument("review: the disputed points, labels and settled flags differ in size");
  if (state_.sources.empty()) throw std::invalid_argument("review: no labelers to take labels from");
  if (!(state_.radius > 0)) state_.radius = radius;
  if (!(state_.radius > 0) || !std::isfinite(state_.radius))
    throw std::invalid_argument("review: the cluster radius must be above 0 m (it is " + std::to_string(state_.radius) + ")");
  clusters_ = clusterDisputes(cloud, state_.points, state_.radius);
  settled_ = state_.settledCount();
  go(state_.cluster);
}

void LabelReview::go(std::size_t cluster) { current_ = clusters_.empty() ? 0 : std::min(cluster, clusters_.size() - 1); }

bool LabelReview::step(int delta) {
  if (clusters_.empty()) return false;
  const long n = long(clusters_.size());
  current_ = std::size_t(((long(current_) + delta) % n + n) % n);
  return true;
}

bool LabelReview::nextUnsettled() {
  for (std::size_t d = 1; d <= clusters_.size(); ++d) {
    const std::size_t c = (current_ + d) % clusters_.size();
    if (!clusterSettled(c)) {
      current_ = c;
      return true;
    }
  }
  return false;
}

void LabelReview::follow(const LabelLayer& labels) {
  settled_ = 0;
  for (std::size_t k = 0; k < state_.points.size(); ++k) {
    const std::uint32_t i = state_.points[k];
    const std::uint8_t s = i < labels.size() && label::isKnown(labels.codes[i]) ? 1 : 0;
    state_.settled[k] = s;
    settled_ += s;
  }
}

bool LabelReview::clusterSettled(std::size_t cluster) const {
  for (std::uint32_t k : clusters_.at(cluster).members)
    if (!state_.settled[k]) return false;
  return true;
}

std::vector<std::uint32_t> LabelReview::pointsOf(std::size_t cluster) const {
  std::vector<std::uint32_t> out;
  out.reserve(clusters_.at(cluster).members.size());
  for (std::uint32_t k : clusters_[cluster].members) out.push_back(state_.points[k]);
  return out;
}

LabelChange LabelReview::takeSource(std::size_t s, const LabelLayer& labels) const {
  if (s >= state_.sources.size()) throw std::invalid_argument("review: no labeler " + std::to_string(s));
  LabelChange change("review: cluster " + std::to_string(current_ + 1) + " takes " + state_.sources[s]);
  if (clusters_.empty()) return change;
  for (std::uint32_t k : clusters_[current_].members) {  // ascending, and so are their points
    const std::uint32_t i = state_.points[k];
    const LabelCode to = state_.labels[s][k];
    if (i < labels.size() && label::isKnown(to)) change.record(i, labels.codes[i], to);
  }
  return change;
}

LabelChange LabelReview::takeClass(LabelCode code, const LabelLayer& labels) const {
  LabelChange change("review: cluster " + std::to_string(current_ + 1) + " takes class " + std::to_string(code));
  if (clusters_.empty()) return change;
  for (std::uint32_t k : clusters_[current_].members) {
    const std::uint32_t i = state_.points[k];
    if (i < labels.size()) change.record(i, labels.codes[i], code);
  }
  return change;
}

ReviewState LabelReview::snapshot() const {
  ReviewState s = state_;
  s.cluster = std::uint32_t(current_);
  return s;
}

}  // namespace ghostlab::labels
