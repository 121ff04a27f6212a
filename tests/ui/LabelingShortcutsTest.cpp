// The labeling keys: none collides with a viewer shortcut under the viewer's matching (Ctrl
// and Alt compared, so Ctrl+Shift+Z would also fire a Ctrl+Z), each key + modifiers is bound
// once, every robot 0..8 has its Ctrl+digit, and G grows the selection exactly as
// core/select's growSelection does.
#include <gtest/gtest.h>

#include <set>

#include "LabelingTestSupport.h"
#include "core/select/SelectionGrowth.h"
#include "ui/state/Shortcuts.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingShortcuts.h"
#include "ui/tools/LabelingTools.h"

using namespace ghostlab;
using namespace ghostlab::ui;

TEST(LabelingShortcuts, NoKeyCollidesWithTheViewersOrWithItself) {
  std::set<std::pair<int, int>> seen;
  for (const auto& l : labelShortcuts()) {
    EXPECT_TRUE(seen.insert({l.key, l.mods}).second) << l.keys << " bound twice";
    for (const auto& s : shortcuts())
      EXPECT_FALSE(s.key == l.key && (l.mods & (input::kCtrl | input::kAlt)) == s.mods)
          << l.keys << " (" << l.description << ") also fires " << s.keys << " (" << s.description << ")";
  }
  std::set<int> robots;
  for (const auto& l : labelShortcuts())
    if (l.action == LabelAction::AssignGhost) robots.insert(l.robot);
  EXPECT_EQ(robots, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(LabelingShortcuts, GGrowsTheSelectionAsCoreDoes) {
  const auto dir = labeltest::freshDir("grow");
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open("sim:lap-laser:1");
  const Session& s = *v.session();
  const Eigen::AlignedBox3f seed(Eigen::Vector3f(0.0f, 0.0f, -1.0f), Eigen::Vector3f(0.3f, 0.3f, 3.0f));
  v.labeling()->selectInBox(seed, select::SelectMode::Replace, v.state());
  select::Selection expected = v.labeling()->selection();
  ASSERT_GT(expected.count(), 0u);
  v.state().tools.growRadius = 0.04f;
  labeltest::play(v, labeltest::Script().key(0, input::letter('g')).recording());
  const std::size_t added = select::growSelection(select::PointSet::of(s.cloud()), expected, 0.04f);
  EXPECT_GT(added, 0u);
  EXPECT_TRUE(v.labeling()->selection() == expected);
  EXPECT_EQ(v.state().selectedPoints.size(), expected.count());
}
