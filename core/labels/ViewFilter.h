#pragma once
// Which points the labeling view shows: hide the already labeled ones, show one class only,
// isolate one robot's or one frame's points (to label frame by frame). The result is the
// `shown` mask the selection tools take, so hidden points can be neither selected nor hide
// others.
#include <cstddef>
#include <optional>

#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab::labels {

/// A label class to show: any, unknown, static, ghost of any robot, ghost of one robot.
struct LabelClass {
  enum class Kind { Any, Unknown, Static, Ghost, GhostOfRobot };
  Kind kind = Kind::Any;
  int robot = -1;  // for GhostOfRobot

  static LabelClass ghostOf(int r) { return {Kind::GhostOfRobot, r}; }
  bool matches(LabelCode c) const;
};

struct ViewFilter {
  bool hideLabeled = false;          // hide points whose label is known
  LabelClass onlyClass;              // show only points of this class
  std::optional<int> robot;          // show only points scanned by this robot
  std::optional<std::size_t> frame;  // show only this frame's points

  bool showsEverything() const {
    return !hideLabeled && onlyClass.kind == LabelClass::Kind::Any && !robot && !frame;
  }
};

/// A byte per fused point, 1 = shown. `labels` is the layer being edited (empty = every
/// point unknown, as before the first edit). Throws std::invalid_argument for a layer of
/// the wrong size or a robot / frame the session does not have.
Mask shownPoints(const Session& session, const LabelLayer& labels, const ViewFilter& filter);

}  // namespace ghostlab::labels
