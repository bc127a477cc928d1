#include "EdgeMemo.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

using namespace paraadapt;

TEST(EdgeMemo, AnEdgeIsFoundInEitherOrderAndAbsentOnesAreNot)
{
  EdgeMemo memo;
  EXPECT_EQ(memo.Find(3, 7, -1), -1);
  memo.Set(7, 3, 42);
  EXPECT_EQ(memo.Find(3, 7, -1), 42);
  EXPECT_EQ(memo.Find(7, 3, -1), 42);
  EXPECT_EQ(memo.Find(3, 8, -1), -1);
  memo.Set(3, 7, 5); // replaces, does not add
  EXPECT_EQ(memo.Find(7, 3, -1), 5);
  EXPECT_EQ(memo.Size(), 1u);
}

TEST(EdgeMemo, AgreesWithAMapThroughGrowth)
{
  // Far more edges than the first table holds, with repeats and large ids.
  EdgeMemo memo;
  std::map<std::pair<Index, Index>, std::int64_t> reference;
  std::mt19937 random(7);
  std::uniform_int_distribution<Index> id(0, 2000000000);
  for (std::int64_t k = 0; k < 50000; ++k)
  {
    Index a = id(random) % 3000, b = id(random);
    if (k % 3 == 0)
      b = a + 1 + (b % 5); // neighbours of a: many keys sharing one end
    if (a == b)
      continue;
    memo.Set(a, b, k);
    reference[{ std::min(a, b), std::max(a, b) }] = k;
  }
  EXPECT_EQ(memo.Size(), reference.size());
  for (const auto& [edge, value] : reference)
  {
    ASSERT_EQ(memo.Find(edge.first, edge.second, -1), value);
    ASSERT_EQ(memo.Find(edge.second, edge.first, -1), value);
  }
}
