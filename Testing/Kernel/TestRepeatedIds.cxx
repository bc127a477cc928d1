#include "RepeatedIds.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>

using namespace paraadapt;

namespace
{
/// The answer by a map, for comparison.
std::vector<Index> ByMap(const std::vector<GlobalId>& ids)
{
  std::map<GlobalId, Index> first;
  std::vector<Index> out(ids.size());
  bool repeated = false;
  for (std::size_t p = 0; p < ids.size(); ++p)
  {
    const auto it = first.emplace(ids[p], static_cast<Index>(p)).first;
    out[p] = it->second;
    repeated |= it->second != static_cast<Index>(p);
  }
  return repeated ? out : std::vector<Index>();
}
} // namespace

TEST(RepeatedIds, UniqueIdsGiveNothing)
{
  EXPECT_TRUE(FirstPointOfEachId({}).empty());
  EXPECT_TRUE(FirstPointOfEachId({ 7 }).empty());
  EXPECT_TRUE(FirstPointOfEachId({ 3, 1, 2, 0 }).empty());
  // A range far wider than the points: the hash set, not the bitmap.
  EXPECT_TRUE(FirstPointOfEachId({ 5, 4000000000000LL, -9, 12 }).empty());
}

TEST(RepeatedIds, EachCopyNamesTheFirstPointOfItsId)
{
  // Two pieces sharing the points of ids 2 and 3, the second listing them last.
  const std::vector<Index> first = FirstPointOfEachId({ 0, 1, 2, 3, 4, 5, 3, 2 });
  const std::vector<Index> expected{ 0, 1, 2, 3, 4, 5, 3, 2 };
  EXPECT_EQ(first, expected);
  const std::vector<Index> wide = FirstPointOfEachId({ 1LL << 40, 9, 1LL << 40, -3, 9 });
  const std::vector<Index> wideExpected{ 0, 1, 0, 3, 1 };
  EXPECT_EQ(wide, wideExpected);
  // The extremes of the id type, in the bitmap's range arithmetic and the hash set.
  const GlobalId low = INT64_MIN, high = INT64_MAX;
  const std::vector<Index> extremes = FirstPointOfEachId({ high, low, 0, low, high });
  const std::vector<Index> extremesExpected{ 0, 1, 2, 1, 0 };
  EXPECT_EQ(extremes, extremesExpected);
  EXPECT_TRUE(FirstPointOfEachId({ low, low + 1, high - 1, high }).empty());
  // Multiples of a large power of two all differ in their high bits only.
  std::vector<GlobalId> strided;
  for (GlobalId k = 0; k < 20000; ++k)
    strided.push_back(k << 40);
  EXPECT_TRUE(FirstPointOfEachId(strided).empty());
  strided.push_back(GlobalId(777) << 40);
  const std::vector<Index> last = FirstPointOfEachId(strided);
  ASSERT_EQ(last.size(), strided.size());
  EXPECT_EQ(last.back(), 777);
}

TEST(RepeatedIds, RandomIdsAgreeWithAMap)
{
  std::mt19937_64 random(17);
  for (int round = 0; round < 200; ++round)
  {
    const std::size_t n = random() % 300;
    // Narrow ranges take the bitmap, wide ones the hash set; some ids repeat
    // in every round but a few.
    const GlobalId range = round % 2 ? GlobalId(n) + 5 : GlobalId(1) << 50;
    std::vector<GlobalId> ids(n);
    for (GlobalId& id : ids)
      id = static_cast<GlobalId>(random() % static_cast<std::uint64_t>(range)) - range / 3;
    if (round % 5 == 0)
      for (std::size_t p = 0; p < n; ++p)
        ids[p] = static_cast<GlobalId>(p) * (round % 3 + 1); // unique
    ASSERT_EQ(FirstPointOfEachId(ids), ByMap(ids)) << "round " << round;
  }
}
