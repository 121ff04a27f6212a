// A selection's bytes and the huge-page reserve they are made in (core/model/HugePages.h):
// a blank selection over n points is n zero bytes selecting nothing, whether made by the
// constructor, fromIndices with no index, or from bytes made elsewhere (a job thread's);
// reserving in huge pages keeps a buffer's contents and gives it the room asked for.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/model/HugePages.h"
#include "core/select/Selection.h"

namespace ghostlab {
namespace {

TEST(SelectionMemory, ABlankSelectionIsAZeroBytePerPointWhicheverWayItIsMade) {
  const std::size_t n = (std::size_t(5) << 20) + 3;  // over the 4 MB the advice starts at
  const select::Selection made(n), listed = select::Selection::fromIndices(n, {}),
                          given = select::Selection::fromCountedBits(std::vector<std::uint8_t>(n, 0), 0);
  for (const select::Selection* s : {&made, &listed, &given}) {
    EXPECT_EQ(s->size(), n);
    EXPECT_EQ(s->count(), 0u);
    EXPECT_TRUE(s->empty());
    ASSERT_EQ(s->bits().size(), n);
    std::size_t on = 0;
    for (std::uint8_t b : s->bits()) on += b != 0;
    EXPECT_EQ(on, 0u);
  }
  // Indices still count (a repeated one once).
  const select::Selection some = select::Selection::fromIndices(n, {7, 7, std::uint32_t(n - 1)});
  EXPECT_EQ(some.count(), 2u);
  EXPECT_TRUE(some.contains(7));
  EXPECT_TRUE(some.contains(n - 1));
  EXPECT_FALSE(some.contains(8));
}

TEST(SelectionMemory, AHugePageReserveKeepsTheContentsAndGivesTheRoom) {
  std::vector<std::uint8_t> v = {1, 2, 3};
  reserveInHugePages(v, std::size_t(16) << 20);
  EXPECT_GE(v.capacity(), std::size_t(16) << 20);
  EXPECT_EQ(v, (std::vector<std::uint8_t>{1, 2, 3}));
  const std::uint8_t* at = v.data();
  reserveInHugePages(v, 100);  // room enough already: no reallocation
  EXPECT_EQ(v.data(), at);
  v.resize(std::size_t(16) << 20, 9);
  EXPECT_EQ(v[3], 9);
  EXPECT_EQ(v.back(), 9);
  adviseHugePages(nullptr, 0);  // nothing to advise: no effect
  adviseHugePages(v.data(), 10);
}

}  // namespace
}  // namespace ghostlab
