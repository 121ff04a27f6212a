#include "core/labels/LabelingClock.h"

#include <gtest/gtest.h>

namespace ghostlab::labels {
namespace {

TEST(LabelingClock, AddsTheGapsBetweenInputsUpToTheIdleGap) {
  LabelingClock c(100);  // continued labels: 100 s already
  c.input(10);           // the first input starts the count
  c.input(12.5);         // +2.5
  c.input(40);           // +27.5 (under 30 s)
  c.input(80);           // a 40 s gap: away, nothing
  c.input(81);           // +1
  EXPECT_DOUBLE_EQ(c.seconds(), 131.0);
  c.input(5);            // a clock that went back: a new start, nothing
  c.input(6);            // +1
  EXPECT_DOUBLE_EQ(c.seconds(), 132.0);
}

}  // namespace
}  // namespace ghostlab::labels
