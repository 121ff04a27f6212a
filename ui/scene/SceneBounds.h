#pragma once
// The region a shown session's presets frame (sceneBounds), kept with the shown session so
// that a view change does not scan every point: a session with a room reads the room; else
// the cloud's points are read once, then only the points appended since (a live intake).
// Points that move (a localization applied) make it read them all again (forget()).
#include <Eigen/Geometry>
#include <cstddef>

#include "core/model/Session.h"

namespace ghostlab::ui {

class SceneBounds {
 public:
  /// sceneBounds(s): the same box, bit for bit. A session other than the last one asked
  /// about, or one with fewer points than were read, is read afresh.
  Eigen::AlignedBox3d of(const Session& s);
  /// Takes the bounds of s's first `points` points as found elsewhere (prepareScene, on a
  /// job thread): of(s) then reads only the points after them.
  void seed(const Session& s, const Eigen::AlignedBox3f& cloud, std::size_t points);
  /// The points moved in place: the next of() reads them all.
  void forget();
  /// Points read since construction (what a test counts: none for a repeated view).
  std::size_t pointsRead() const { return pointsRead_; }

 private:
  const Session* session_ = nullptr;
  std::size_t counted_ = 0;    // the cloud's first counted_ points are in cloud_
  Eigen::AlignedBox3f cloud_;  // as FusedCloud::bounds, extended point by point in order
  std::size_t pointsRead_ = 0;
};

}  // namespace ghostlab::ui
