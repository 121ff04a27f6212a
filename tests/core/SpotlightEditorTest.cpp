// The spotlight (SPF) editor's model: list edits, numeric bounds, handle moves and drags,
// and what an edited box does to the VFA result on a hand-built cloud.
#include <gtest/gtest.h>

#include "core/analysis/SpotlightSet.h"
#include "core/filters/VfaFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::AlignedBox3f;
using Eigen::Vector3f;

namespace {
void expectBox(const AlignedBox3f& b, const Vector3f& lo, const Vector3f& hi) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_FLOAT_EQ(b.min()[a], lo[a]) << "min axis " << a;
    EXPECT_FLOAT_EQ(b.max()[a], hi[a]) << "max axis " << a;
  }
}
}  // namespace

TEST(SpotlightEditor, EditedBoxChangesTheVfaResultAsComputedByHand) {
  // Points along x at 0.5, 1.5, 2.5, 3.5 (y = z = 0.5), and one above at z = 1.5.
  const std::vector<Vector3f> pts = {{0.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}, {2.5f, 0.5f, 0.5f},
                                     {3.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 1.5f}};
  const Session s = test::cloudOf(pts);
  SpotlightSet set;
  set.add(AlignedBox3f(Vector3f(0, 0, 0), Vector3f(1, 1, 1)));
  VfaFilter f;
  f.params.autoSpotlights = false;
  f.params.autoColourBlocks = false;
  f.params.spotlights = set.boxes();
  EXPECT_EQ(f.run(s), (Mask{1, 0, 0, 0, 0}));
  // Drag the max-x face out by 1.2: x in [0, 2.2] holds points 0 and 1.
  set.moveHandle(0, BoxHandle::face(0, true), Vector3f(1.2f, 0.7f, -3.0f));  // only x counts
  expectBox(set.box(0), {0, 0, 0}, {2.2f, 1, 1});
  f.params.spotlights = set.boxes();
  EXPECT_EQ(f.run(s), (Mask{1, 1, 0, 0, 0}));
  // Duplicate it and move the copy by +2 in x: [2, 4.2] adds points 2 and 3.
  const std::size_t copy = set.duplicate(0);
  EXPECT_EQ(copy, 1u);
  set.moveHandle(copy, BoxHandle::centre(), Vector3f(2, 0, 0));
  expectBox(set.box(1), {2, 0, 0}, {4.2f, 1, 1});
  f.params.spotlights = set.boxes();
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 1, 0}));
  // Type a new max z of 2 into the first box: the point above (z = 1.5) is lit too.
  set.setBound(0, 2, true, 2.0f);
  f.params.spotlights = set.boxes();
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 1, 1}));
  // Delete the first box: only the copy's points 2 and 3 remain.
  set.remove(0);
  f.params.spotlights = set.boxes();
  EXPECT_EQ(f.run(s), (Mask{0, 0, 1, 1, 0}));
}

TEST(SpotlightEditor, ListEditsKeepBoxesOrderedAndNonEmpty) {
  SpotlightSet set({}, 0.1f);
  EXPECT_EQ(set.add(AlignedBox3f(Vector3f(1, 1, 1), Vector3f(2, 2, 2))), 0u);
  EXPECT_EQ(set.addAt(Vector3f(5, 5, 5), Vector3f(2, -4, 6)), 1u);  // size taken by magnitude
  expectBox(set.box(1), {4, 3, 2}, {6, 7, 8});
  // Bounds typed the wrong way round are put in order; a flat axis grows to min size.
  set.setBounds(0, Vector3f(3, 0, 1), Vector3f(1, 2, 1));
  expectBox(set.box(0), {1, 0, 0.95f}, {3, 2, 1.05f});
  // A bound typed past the opposite one stops min size short of it.
  set.setBound(0, 0, false, 10.0f);
  EXPECT_FLOAT_EQ(set.box(0).min().x(), 2.9f);
  set.setBound(0, 1, true, -5.0f);
  EXPECT_FLOAT_EQ(set.box(0).max().y(), 0.1f);
  EXPECT_EQ(set.duplicate(0), 1u);
  EXPECT_EQ(set.size(), 3u);
  expectBox(set.box(2), {4, 3, 2}, {6, 7, 8});  // the old box 1 moved down
  set.remove(1);
  EXPECT_EQ(set.size(), 2u);
  EXPECT_THROW(set.remove(2), std::out_of_range);
  EXPECT_THROW(set.duplicate(7), std::out_of_range);
  EXPECT_THROW(SpotlightSet({}, 0.0f), std::invalid_argument);
}

TEST(SpotlightEditor, HandleMovesFacesCornersAndCentre) {
  SpotlightSet set({AlignedBox3f(Vector3f(0, 0, 0), Vector3f(1, 1, 1))}, 0.1f);
  set.moveHandle(0, BoxHandle::face(1, false), Vector3f(0, -0.5f, 0));
  expectBox(set.box(0), {0, -0.5f, 0}, {1, 1, 1});
  set.moveHandle(0, BoxHandle::corner(true, false, true), Vector3f(0.5f, 0.25f, -0.5f));
  expectBox(set.box(0), {0, -0.25f, 0}, {1.5f, 1, 0.5f});
  set.moveHandle(0, BoxHandle::centre(), Vector3f(1, 1, 1));
  expectBox(set.box(0), {1, 0.75f, 1}, {2.5f, 2, 1.5f});
  // A face dragged through its opposite face stops min size short of it.
  set.moveHandle(0, BoxHandle::face(0, true), Vector3f(-9, 0, 0));
  expectBox(set.box(0), {1, 0.75f, 1}, {1.1f, 2, 1.5f});
  EXPECT_THROW(BoxHandle::face(3, true), std::invalid_argument);
  // Handle positions: face centre, corner, centre.
  const AlignedBox3f b(Vector3f(0, 0, 0), Vector3f(2, 4, 6));
  EXPECT_EQ(BoxHandle::face(2, true).position(b), Vector3f(1, 2, 6));
  EXPECT_EQ(BoxHandle::corner(true, false, true).position(b), Vector3f(2, 0, 6));
  EXPECT_EQ(BoxHandle::centre().position(b), Vector3f(1, 2, 3));
}

TEST(SpotlightEditor, FaceDragFollowsThePointOfItsAxisNearestThePointerRay) {
  const AlignedBox3f start(Vector3f(0, 0, 0), Vector3f(1, 1, 1));
  // Looking straight down at the max-x face's centre (1, 0.5, 0.5).
  const BoxDrag drag(start, BoxHandle::face(0, true), Ray{{1, 0.5f, 5}, {0, 0, -1}});
  // The pointer moved 0.5 along x (and some along y, which a face ignores).
  expectBox(drag.update(Ray{{1.5f, 0.9f, 5}, {0, 0, -1}}), {0, 0, 0}, {1.5f, 1, 1});
  // An oblique ray along +y through x = 1.3: nearest point of the axis line is x = 1.3.
  expectBox(drag.update(Ray{{1.3f, -5, 0.5f}, {0, 1, 0}}), {0, 0, 0}, {1.3f, 1, 1});
  // A ray along the axis itself says nothing: the box stays as it was at the grab.
  EXPECT_FALSE(drag.displacement(Ray{{0, 0.5f, 0.5f}, {1, 0, 0}}).has_value());
  expectBox(drag.update(Ray{{0, 0.5f, 0.5f}, {1, 0, 0}}), {0, 0, 0}, {1, 1, 1});
  // Dragged back past the min face: stops min size (0.01) short of it.
  expectBox(drag.update(Ray{{-3, 0.5f, 5}, {0, 0, -1}}), {0, 0, 0}, {0.01f, 1, 1});
  // Applied to a set: box i takes the dragged bounds.
  SpotlightSet set({start, start});
  drag.apply(set, 1, Ray{{1.25f, 0.5f, 5}, {0, 0, -1}});
  expectBox(set.box(0), {0, 0, 0}, {1, 1, 1});
  expectBox(set.box(1), {0, 0, 0}, {1.25f, 1, 1});
}

TEST(SpotlightEditor, CornerAndCentreDragsMoveInThePlaneFacingTheViewer) {
  const AlignedBox3f start(Vector3f(0, 0, 0), Vector3f(1, 1, 1));
  // Grab the (max, max, max) corner looking down -z: the drag plane is z = 1.
  const BoxDrag corner(start, BoxHandle::corner(true, true, true), Ray{{1, 1, 5}, {0, 0, -1}});
  expectBox(corner.update(Ray{{1.2f, 1.4f, 5}, {0, 0, -1}}), {0, 0, 0}, {1.2f, 1.4f, 1});
  // A slanted ray from (0, 0, 2) through (1.5, 1, 1) hits z = 1 at (1.5, 1).
  expectBox(corner.update(Ray{{0, 0, 2}, {1.5f, 1, -1}}), {0, 0, 0}, {1.5f, 1, 1});
  // The centre, grabbed looking along +y: the drag plane is y = 0.5, the box moves in x and z.
  const BoxDrag centre(start, BoxHandle::centre(), Ray{{0.5f, -4, 0.5f}, {0, 1, 0}});
  expectBox(centre.update(Ray{{1.5f, -4, 0.25f}, {0, 1, 0}}), {1, 0, -0.25f}, {2, 1, 0.75f});
  // A ray in the drag plane never meets it.
  EXPECT_FALSE(centre.displacement(Ray{{0, 0.5f, 0}, {1, 0, 0}}).has_value());
}
