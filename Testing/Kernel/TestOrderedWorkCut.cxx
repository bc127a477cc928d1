// CutOrderedWork against a sort-and-walk reference, on one process and on
// simulated processes (the reduction sums the histograms of every "rank").
#include "OrderedWorkCut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <condition_variable>
#include <mutex>
#include <thread>

using namespace paraadapt;

namespace
{
std::vector<int> ReferenceCut(
  const std::vector<OrderKey>& keys, const std::vector<std::int64_t>& work, int parts)
{
  std::vector<size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return keys[a] < keys[b]; });
  const std::int64_t W = std::accumulate(work.begin(), work.end(), std::int64_t(0));
  std::vector<int> part(keys.size());
  std::int64_t before = 0;
  for (size_t i : order)
  {
    part[i] = static_cast<int>(
      std::min<std::int64_t>(parts - 1, static_cast<__int128>(before) * parts / W));
    before += work[i];
  }
  return part;
}

struct Case
{
  std::vector<OrderKey> keys;
  std::vector<std::int64_t> work;
};

/// A reusable barrier for the simulated ranks (std::barrier is C++20).
class Barrier
{
public:
  explicit Barrier(int count)
    : Count(count)
  {
  }
  void ArriveAndWait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const int generation = this->Generation;
    if (++this->Arrived == this->Count)
    {
      this->Arrived = 0;
      ++this->Generation;
      this->Wake.notify_all();
      return;
    }
    this->Wake.wait(lock, [&] { return generation != this->Generation; });
  }

private:
  std::mutex Mutex;
  std::condition_variable Wake;
  int Count, Arrived = 0, Generation = 0;
};

Case RandomCase(size_t n, unsigned seed, bool heavyTies)
{
  std::mt19937_64 rng(seed);
  Case c;
  for (size_t i = 0; i < n; ++i)
  {
    // Few distinct first words: many elements share a vertex key, as tets share vertices.
    const std::uint64_t vertex = heavyTies ? rng() % (n / 8 + 1) : rng() >> 1;
    c.keys.push_back({ vertex * 0x9E3779B97F4A7C15ULL >> 1, vertex, i });
    c.work.push_back(1 + static_cast<std::int64_t>(rng() % 1000));
  }
  return c;
}
} // namespace

TEST(OrderedWorkCut, MatchesTheSerialWalkOnOneProcess)
{
  for (bool ties : { false, true })
  {
    for (int parts : { 1, 2, 7, 64 })
    {
      Case c = RandomCase(5000, 17 + parts, ties);
      std::vector<int> part;
      CutOrderedWork(c.keys, c.work, parts, [](std::vector<std::int64_t>&) {}, part);
      EXPECT_EQ(part, ReferenceCut(c.keys, c.work, parts)) << parts << " parts";
    }
  }
}

TEST(OrderedWorkCut, HeavyElementAndEmptyParts)
{
  // One element heavier than several parts: the parts it covers stay empty.
  Case c;
  for (std::uint64_t i = 0; i < 10; ++i)
  {
    c.keys.push_back({ i, 0, 0 });
    c.work.push_back(i == 3 ? 1000 : 1);
  }
  std::vector<int> part;
  CutOrderedWork(c.keys, c.work, 8, [](std::vector<std::int64_t>&) {}, part);
  EXPECT_EQ(part, ReferenceCut(c.keys, c.work, 8));
}

TEST(OrderedWorkCut, SameResultSpreadOverSimulatedProcesses)
{
  const int ranks = 3, parts = 16;
  Case c = RandomCase(6000, 5, true);
  const std::vector<int> expected = ReferenceCut(c.keys, c.work, parts);

  // Deal the elements to ranks at random; each rank runs in a thread and the
  // reduction sums the contributions of all ranks, as MPI_Allreduce would.
  std::vector<Case> local(ranks);
  std::vector<std::vector<size_t>> index(ranks);
  std::mt19937 rng(3);
  for (size_t i = 0; i < c.keys.size(); ++i)
  {
    const int r = static_cast<int>(rng() % ranks);
    local[r].keys.push_back(c.keys[i]);
    local[r].work.push_back(c.work[i]);
    index[r].push_back(i);
  }
  std::mutex mutex;
  Barrier sync(ranks);
  std::vector<std::int64_t> shared;
  AllReduceSum reduce = [&](std::vector<std::int64_t>& v) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (shared.size() != v.size())
      {
        shared.assign(v.size(), 0);
      }
    }
    sync.ArriveAndWait();
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (size_t i = 0; i < v.size(); ++i)
      {
        shared[i] += v[i];
      }
    }
    sync.ArriveAndWait();
    v = shared;
    sync.ArriveAndWait();
    {
      std::lock_guard<std::mutex> lock(mutex);
      shared.clear();
    }
    sync.ArriveAndWait();
  };
  std::vector<std::vector<int>> parted(ranks);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
  {
    threads.emplace_back(
      [&, r] { CutOrderedWork(local[r].keys, local[r].work, parts, reduce, parted[r]); });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  for (int r = 0; r < ranks; ++r)
  {
    for (size_t k = 0; k < index[r].size(); ++k)
    {
      ASSERT_EQ(parted[r][k], expected[index[r][k]]);
    }
  }
}

TEST(OrderedWorkCut, QuantizedWorkIsPositiveAndProportional)
{
  const std::vector<double> work = { 0.0, 1.0, 2.0, 1e-30 };
  const std::vector<std::int64_t> q = QuantizeWork(work, 2.0, 1000000000);
  EXPECT_EQ(q[0], 1);
  EXPECT_EQ(q[3], 1);
  EXPECT_NEAR(static_cast<double>(q[2] - 1) / (q[1] - 1), 2.0, 1e-12);
  EXPECT_LT(static_cast<double>(q[2]) * 1e9, std::ldexp(1.0, 62));
}

TEST(OrderedWorkCut, QuantizedWorkIsTheWorkScaledByAPowerOfTwoAndRounded)
{
  // Work from tiny to the maximum, for a maximum of ordinary size (one
  // multiply by 2^e) and of extreme sizes (e beyond a double's range: two
  // half steps). Each value must be 1 + round(w 2^e), with e the largest
  // exponent keeping count * (max 2^e + 2) under 2^62.
  std::uint64_t seed = 12345;
  const auto next = [&seed]
  {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0; // [0, 1)
  };
  for (const double max : { 2.0, 3.7e5, 1e-300, 1e300 })
  {
    std::vector<double> work = { 0.0, max, max * 0.5, max * 1e-20 };
    for (int i = 0; i < 2000; ++i)
      work.push_back(max * std::pow(next(), 1.0 + 40.0 * next()));
    const std::int64_t count = 1000;
    const std::vector<std::int64_t> q = QuantizeWork(work, max, count);
    const int e = static_cast<int>(
      std::floor(std::log2(std::ldexp(1.0, 61) / static_cast<double>(count)) - std::log2(max)));
    for (size_t i = 0; i < work.size(); ++i)
    {
      // 2^e as a long double: exact for every e here (its exponent range is wider).
      const long double scaled = static_cast<long double>(work[i]) * std::ldexp(1.0L, e);
      ASSERT_EQ(q[i], 1 + std::llround(scaled)) << "max " << max << ", work " << work[i];
    }
    EXPECT_LT(static_cast<double>(q[1]) * count, std::ldexp(1.0, 62));
    EXPECT_GT(static_cast<double>(q[1]) * count, std::ldexp(1.0, 59)) << "max " << max;
  }
}
