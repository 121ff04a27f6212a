#include <gtest/gtest.h>

#include "ui/timeline/TimelineCut.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
Frame frame(double stamp, std::size_t offset, std::size_t count) {
  Frame f;
  f.meta.stamp = stamp;
  f.offset = offset;
  f.count = count;
  return f;
}
}  // namespace

TEST(TimelineCut, InOrderFramesGiveAPrefix) {
  const std::vector<Frame> frames{frame(0.0, 0, 10), frame(0.5, 10, 20), frame(1.0, 30, 5)};
  const TimelineCut cut(frames);
  EXPECT_EQ(cut.start(), 0.0);
  EXPECT_EQ(cut.end(), 1.0);
  EXPECT_EQ(cut.pointsUpTo(-1), 0u);
  EXPECT_EQ(cut.pointsUpTo(0.0), 10u);  // a frame stamped exactly t is included
  EXPECT_EQ(cut.pointsUpTo(0.7), 30u);
  EXPECT_EQ(cut.pointsUpTo(5), 35u);
  EXPECT_EQ(cut.rangesUpTo(0.7), (std::vector<PointRange>{{0, 30}}));
  EXPECT_EQ(cut.framesUpTo(0.49), 1u);
}

TEST(TimelineCut, OutOfOrderFramesGiveRanges) {
  // Two logs merged: robot A's frames first (t = 0, 2), then robot B's (t = 1, 3).
  const std::vector<Frame> frames{frame(0, 0, 4), frame(2, 4, 6), frame(1, 10, 3), frame(3, 13, 7)};
  const TimelineCut cut(frames);
  EXPECT_EQ(cut.pointsUpTo(1.5), 7u);
  EXPECT_EQ(cut.rangesUpTo(1.5), (std::vector<PointRange>{{0, 4}, {10, 13}}));
  // At t = 2 the first three frames are in, and [0,4) + [4,10) + [10,13) merge into one range.
  EXPECT_EQ(cut.rangesUpTo(2.0), (std::vector<PointRange>{{0, 13}}));
  EXPECT_TRUE(cut.includes(2, 1.0));
  EXPECT_FALSE(cut.includes(3, 2.9));
  EXPECT_FALSE(cut.includes(99, 10));
}

TEST(TimelineCut, EqualStampsAndEmptyFrames) {
  const std::vector<Frame> frames{frame(1, 0, 3), frame(1, 3, 0), frame(1, 3, 2)};
  const TimelineCut cut(frames);
  EXPECT_EQ(cut.framesUpTo(1), 3u);
  EXPECT_EQ(cut.rangesUpTo(1), (std::vector<PointRange>{{0, 5}}));
  EXPECT_EQ(cut.framesUpTo(0.999), 0u);
  EXPECT_TRUE(cut.rangesUpTo(0).empty());
}

TEST(TimelineCut, EmptySession) {
  const TimelineCut cut(std::vector<Frame>{});
  EXPECT_EQ(cut.pointsUpTo(100), 0u);
  EXPECT_TRUE(cut.rangesUpTo(100).empty());
}

TEST(TimelinePlayer, PlaysAtSpeedAndStopsAtTheEnd) {
  TimelinePlayer p;
  p.setRange(0, 10);
  p.seek(2);
  p.setSpeed(4);
  EXPECT_FALSE(p.advance(1));  // paused: nothing moves
  p.play();
  EXPECT_TRUE(p.advance(0.5));
  EXPECT_DOUBLE_EQ(p.time(), 4);
  p.advance(10);
  EXPECT_DOUBLE_EQ(p.time(), 10);
  EXPECT_FALSE(p.playing());
  p.play();  // from the end, play starts over
  EXPECT_DOUBLE_EQ(p.time(), 0);
}

TEST(TimelinePlayer, LoopsAndClamps) {
  TimelinePlayer p;
  p.setRange(1, 3);
  p.setLooping(true);
  p.seek(2.5);
  p.play();
  p.advance(1.0);  // 3.5 wraps to 1.5
  EXPECT_NEAR(p.time(), 1.5, 1e-12);
  EXPECT_TRUE(p.playing());
  p.seek(-5);
  EXPECT_DOUBLE_EQ(p.time(), 1);
  p.setSpeed(-1);  // refused: speed stays
  EXPECT_DOUBLE_EQ(p.speed(), 1);
}
