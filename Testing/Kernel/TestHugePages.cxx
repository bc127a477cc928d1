// ReserveHuge: room before a fill, and the advice never breaks the array.
#include "HugePages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

using namespace paraadapt;

TEST(HugePages, ReserveHugeGivesRoomAndTheFillIsWhole)
{
  // 48 MB: several whole 2 MB pages inside, advised.
  const std::size_t n = std::size_t(12) << 20;
  std::vector<std::int32_t> v;
  ReserveHuge(v, n);
  EXPECT_GE(v.capacity(), n);
  EXPECT_TRUE(v.empty());
  v.resize(n);
  std::iota(v.begin(), v.end(), 0);
  EXPECT_EQ(v[n - 1], static_cast<std::int32_t>(n - 1));
  // Enough room already: the vector and its contents are kept.
  const std::int32_t* data = v.data();
  ReserveHuge(v, n / 2);
  EXPECT_EQ(v.data(), data);
  EXPECT_EQ(v.size(), n);
  EXPECT_EQ(v[12345], 12345);
  // Not enough: fresh room, the contents dropped (the call is made before a fill).
  ReserveHuge(v, 2 * n);
  EXPECT_GE(v.capacity(), 2 * n);
  EXPECT_TRUE(v.empty());
}

TEST(HugePages, AdviceOnSmallOrNullRangesIsHarmless)
{
  AdviseHugePages(nullptr, 0);
  AdviseHugePages(nullptr, std::size_t(1) << 22);
  std::vector<char> small(100, 7);
  AdviseHugePages(small.data(), small.size());
  EXPECT_EQ(small[99], 7);
  std::vector<double> empty;
  ReserveHuge(empty, 0);
  EXPECT_TRUE(empty.empty());
}
