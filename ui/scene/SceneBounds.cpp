#include "ui/scene/SceneBounds.h"

#include "ui/scene/CameraPose.h"

namespace ghostlab::ui {

Eigen::AlignedBox3d SceneBounds::of(const Session& s) {
  if (s.room) return sceneBounds(s);  // no points read
  const FusedCloud& c = s.cloud();
  if (&s != session_ || c.size() < counted_) forget();
  session_ = &s;
  // The same extends in the same order as FusedCloud::bounds: the same box.
  for (std::size_t i = counted_; i < c.size(); ++i) cloud_.extend(c.point(i));
  pointsRead_ += c.size() - counted_;
  counted_ = c.size();
  return sceneBoundsOfCloud(cloud_, counted_);
}

void SceneBounds::seed(const Session& s, const Eigen::AlignedBox3f& cloud, std::size_t points) {
  session_ = &s;
  counted_ = points;
  cloud_ = cloud;
}

void SceneBounds::forget() {
  session_ = nullptr;
  counted_ = 0;
  cloud_.setEmpty();
}

}  // namespace ghostlab::ui
