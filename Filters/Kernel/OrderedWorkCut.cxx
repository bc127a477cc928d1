#include "OrderedWorkCut.h"

#include "HugePages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace paraadapt
{
namespace
{
/// The first round reads 16 bits of the key, the later ones 8: a histogram of
/// 65536 sums (512 KB) still fits in cache, and after it only the elements of
/// the few buckets that straddle a part boundary (about parts / 65536 of
/// them on a spread-out key) are looked at again.
constexpr int FirstBits = 16;
constexpr int LaterBits = 8;
constexpr int KeyBits = 3 * 64;

/// Bits [position, position + bits) of the key, counted from its most
/// significant end; every digit lies within one word (64 is a multiple of both).
int Digit(const OrderKey& key, int position, int bits)
{
  const int shift = 64 - bits - position % 64;
  return static_cast<int>((key[position / 64] >> shift) & ((std::uint64_t(1) << bits) - 1));
}

/// An element not yet given a part, and the open bucket it is in.
struct Pending
{
  std::size_t element;
  int bucket;
};
} // namespace

std::vector<OrderKey> TetOrderKeys(const TetMesh& mesh,
  const std::vector<std::uint64_t>& pointKeys, const std::vector<long long>& tetIds)
{
  std::vector<OrderKey> order;
  ReserveHuge(order, static_cast<std::size_t>(mesh.TetCapacity()));
  order.resize(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index* v = mesh.Tet(t);
    std::pair<std::uint64_t, GlobalId> first{ std::numeric_limits<std::uint64_t>::max(), 0 };
    for (int k = 0; k < 4; ++k)
      first = std::min(first, std::make_pair(pointKeys[v[k]], mesh.pointGlobalIds[v[k]]));
    order[t] = { first.first, static_cast<std::uint64_t>(first.second),
      static_cast<std::uint64_t>(tetIds[t]) };
  }
  return order;
}

void CutOrderedWork(const std::vector<OrderKey>& keys, const std::vector<std::int64_t>& work,
  int parts, const AllReduceSum& reduce, std::vector<int>& part)
{
  const size_t n = keys.size();
  part.assign(n, -1);
  std::vector<std::int64_t> total = { 0 };
  for (std::int64_t w : work)
  {
    total[0] += w;
  }
  reduce(total);
  const std::int64_t W = total[0];
  auto partAt = [&](std::int64_t before) {
    if (W <= 0)
    {
      return 0;
    }
    const auto p = static_cast<std::int64_t>(
      (static_cast<__int128>(before) * parts) / static_cast<__int128>(W));
    return static_cast<int>(std::min<std::int64_t>(parts - 1, p));
  };

  // Open buckets by the work of all elements before them; round 0 has one,
  // holding every element, which is then read directly (no pending list).
  std::vector<std::int64_t> open = { 0 };
  std::vector<Pending> pending, stillPending;
  std::vector<std::int64_t> sums;
  std::vector<int> decided, reopened;
  for (int position = 0, round = 0; position < KeyBits && !open.empty(); ++round)
  {
    const int bits = round == 0 ? FirstBits : LaterBits;
    const int digits = 1 << bits;
    // Calls f(element, its sub-bucket) for every element still open.
    const auto forOpen = [&](auto&& f) {
      if (round == 0)
        for (size_t i = 0; i < n; ++i)
          f(i, std::size_t(Digit(keys[i], position, bits)));
      else
        for (const Pending& e : pending)
          f(e.element, std::size_t(e.bucket) * digits + Digit(keys[e.element], position, bits));
    };
    sums.assign(open.size() * digits, 0);
    forOpen([&](size_t i, size_t slot) { sums[slot] += work[i]; });
    reduce(sums);
    // Decide each sub-bucket: one part, or open again at the next round.
    const bool last = position + bits >= KeyBits;
    decided.assign(sums.size(), -1);
    reopened.assign(sums.size(), -1);
    std::vector<std::int64_t> next;
    for (size_t b = 0; b < open.size(); ++b)
    {
      std::int64_t before = open[b];
      for (int d = 0; d < digits; ++d)
      {
        const std::int64_t s = sums[b * digits + d];
        if (s == 0)
        {
          continue;
        }
        const int lo = partAt(before), hi = partAt(before + s - 1);
        if (lo == hi || last)
        {
          decided[b * digits + d] = lo;
        }
        else
        {
          reopened[b * digits + d] = static_cast<int>(next.size());
          next.push_back(before);
        }
        before += s;
      }
    }
    stillPending.clear();
    forOpen([&](size_t i, size_t slot) {
      if (decided[slot] >= 0)
      {
        part[i] = decided[slot];
      }
      else
      {
        stillPending.push_back({ i, reopened[slot] });
      }
    });
    pending.swap(stillPending);
    open.swap(next);
    position += bits;
  }
}

std::vector<std::int64_t> QuantizeWork(
  const std::vector<double>& work, double globalMax, std::int64_t globalCount)
{
  // Largest power of two s with globalCount * (globalMax * s + 2) < 2^62.
  // Work scaled by 2^e, e from the log of the room left: computed on the
  // exponent, never as a power of two of its own (2^e alone overflows for a
  // tiny maximum), and applied in two halves for the same reason.
  int exponent = 0;
  if (globalMax > 0 && globalCount > 0)
  {
    const double room = std::log2(std::ldexp(1.0, 61) / static_cast<double>(globalCount));
    exponent = static_cast<int>(std::floor(room - std::log2(globalMax)));
  }
  // The halves as factors: two exact multiplies a tet, not two ldexp calls,
  // which cost more than the cut on 2.5 M tets.
  const int first = exponent / 2, second = exponent - first;
  const double scaleFirst = std::ldexp(1.0, first), scaleSecond = std::ldexp(1.0, second);
  std::vector<std::int64_t> q(work.size());
  for (size_t i = 0; i < work.size(); ++i)
    q[i] = 1 + static_cast<std::int64_t>(
                 std::llround(std::max(0.0, work[i]) * scaleFirst * scaleSecond));
  return q;
}
} // namespace paraadapt
