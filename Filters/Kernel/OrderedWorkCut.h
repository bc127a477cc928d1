// Cutting a globally ordered, weighted list of elements into parts of equal
// work, when the list is spread over several processes and never gathered.
#ifndef paraadapt_OrderedWorkCut_h
#define paraadapt_OrderedWorkCut_h

#include "TetMesh.h"
#include "Types.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace paraadapt
{
/// A 192-bit sort key, compared word by word: e.g. (Hilbert key of the
/// element's first vertex, global id of that vertex, global id of the element).
using OrderKey = std::array<std::uint64_t, 3>;

/// The level-1 order key of every tet slot: the Hilbert key of its first
/// vertex (the vertex of least key in `pointKeys`, ties by global id), that
/// vertex's global id (`mesh.pointGlobalIds`), then `tetIds[t]`. The same
/// keys on every process for the same tets, so the order is global.
std::vector<OrderKey> TetOrderKeys(const TetMesh& mesh,
  const std::vector<std::uint64_t>& pointKeys, const std::vector<long long>& tetIds);

/// Sums a vector element-wise over all processes, in place (identity on one process).
using AllReduceSum = std::function<void(std::vector<std::int64_t>& values)>;

/**
 * Elements of integer work w >= 1, ordered by their (unique) keys across all
 * processes, get the part min(P-1, floor(P C / W)), C being the work of all
 * elements before them in the global order and W the total work: consecutive
 * runs of equal work, exactly as a serial walk over the sorted list.
 *
 * Nothing is sorted or moved. Work is summed per digit bucket of the keys
 * (16 bits in the first round, then 8 at a time, most significant first), and
 * only buckets that straddle a part boundary are refined: at most 23 rounds,
 * the first one `reduce` of 65536 integers, each later one of (number of
 * straddling buckets) x 256, and each element is looked at again only while
 * its bucket straddles a boundary (after the first round, about parts / 65536
 * of the elements when the keys spread over the curve). The result is the
 * same for any distribution of the elements over processes.
 *
 * Every process must call it (it is collective through `reduce`).
 */
void CutOrderedWork(const std::vector<OrderKey>& keys, const std::vector<std::int64_t>& work,
  int parts, const AllReduceSum& reduce, std::vector<int>& part);

/**
 * Integer work for CutOrderedWork: w * 2^k rounded, plus 1 so that no element
 * weighs 0, with the largest k that keeps the global total below 2^62.
 * `globalMax` and `globalCount` must be the same on every process (a max and a
 * sum reduction are exact), so the quantisation is too.
 */
std::vector<std::int64_t> QuantizeWork(
  const std::vector<double>& work, double globalMax, std::int64_t globalCount);
} // namespace paraadapt

#endif
