// The memo of splits refused for their cavity's ball: a refusal holds while
// none of the cavity's points has changed, and the memo's memory is bounded.
#include "RefusedCavities.h"

#include <gtest/gtest.h>

#include <vector>

using namespace paraadapt;

TEST(RefusedCavities, HoldsUntilAnyPointOfTheCavityChanges)
{
  std::vector<std::int64_t> change(20, 0);
  auto changeOf = [&change](Index p) { return change[p]; };
  RefusedCavities memo;
  EXPECT_FALSE(memo.Known(1, 2, changeOf));
  change[1] = change[2] = 3;
  memo.Note(1, 2, /*time*/ 5, { 1, 2, 7, 9, 11 });
  EXPECT_TRUE(memo.Known(1, 2, changeOf));
  EXPECT_TRUE(memo.Known(2, 1, changeOf)) << "either order";
  EXPECT_FALSE(memo.Known(1, 7, changeOf)) << "another edge";
  change[13] = 6; // not in the cavity
  EXPECT_TRUE(memo.Known(1, 2, changeOf));
  change[9] = 5; // changed by the refusal's own time: nothing new
  EXPECT_TRUE(memo.Known(1, 2, changeOf));
  change[11] = 6; // a point far from the edge, in the cavity
  EXPECT_FALSE(memo.Known(1, 2, changeOf));
  // Noted again with the new cavity, it holds again.
  memo.Note(2, 1, 6, { 1, 2, 9, 11 });
  EXPECT_TRUE(memo.Known(1, 2, changeOf));
  EXPECT_EQ(memo.Size(), 2u);
}

TEST(RefusedCavities, StartsAgainEmptyWhenThePoolIsFull)
{
  std::vector<std::int64_t> change(100, 0);
  auto changeOf = [&change](Index p) { return change[p]; };
  RefusedCavities memo(/*poolSize*/ 10);
  memo.Note(0, 1, 1, { 0, 1, 2, 3 });
  memo.Note(4, 5, 1, { 4, 5, 6, 7 });
  EXPECT_TRUE(memo.Known(0, 1, changeOf));
  EXPECT_TRUE(memo.Known(4, 5, changeOf));
  memo.Note(8, 9, 1, { 8, 9, 10, 11 }); // 12 points: over the pool
  EXPECT_EQ(memo.Size(), 1u);
  EXPECT_FALSE(memo.Known(0, 1, changeOf));
  EXPECT_FALSE(memo.Known(4, 5, changeOf));
  EXPECT_TRUE(memo.Known(8, 9, changeOf));
  memo.Note(20, 21, 1, std::vector<Index>(11, 20)); // larger than the pool: not kept
  EXPECT_FALSE(memo.Known(20, 21, changeOf));
  memo.Clear();
  EXPECT_FALSE(memo.Known(8, 9, changeOf));
  EXPECT_EQ(memo.Size(), 0u);
}
