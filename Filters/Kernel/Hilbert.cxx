#include "Hilbert.h"

#include "HugePages.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <type_traits>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#endif

// Inlined into each instruction-set copy of the key loop (below).
#if defined(__GNUC__)
#define PARAADAPT_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PARAADAPT_ALWAYS_INLINE inline
#endif

namespace paraadapt
{
namespace
{
constexpr int MaxBits = 21;

/// Moves the low 21 bits of v to every third bit (bit i goes to bit 3i).
PARAADAPT_ALWAYS_INLINE std::uint64_t SpreadBits3(std::uint64_t v)
{
  v &= 0x1fffffULL;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Full unrolling of the 20 levels lets GCC vectorise over points (clang unrolls
// constant-count loops unasked, and warns on the runtime-count ones).
#if defined(__GNUC__) && !defined(__clang__)
#define PARAADAPT_UNROLL _Pragma("GCC unroll 32")
#else
#define PARAADAPT_UNROLL
#endif

// Skilling's transform ("Programming the Hilbert curve", 2004): the axes are
// turned in place into the "transposed" Hilbert index, whose bits, read across
// the three axes from the most significant level down, form the key.
// Branch-free: the bits of random points are unpredictable, and mispredictions
// would cost more than the arithmetic.
PARAADAPT_ALWAYS_INLINE void TransposeToHilbert(
  std::uint32_t& x0, std::uint32_t& x1, std::uint32_t& x2, int bits)
{
  // Undo the reflections and axis exchanges of the coarser levels.
  PARAADAPT_UNROLL
  for (int level = bits - 1; level > 0; --level)
  {
    const std::uint32_t p = (1u << level) - 1u;
    x0 ^= p & (0u - ((x0 >> level) & 1u)); // reflect if the bit is set
    std::uint32_t set = 0u - ((x1 >> level) & 1u);
    std::uint32_t t = (x0 ^ x1) & p & ~set; // else exchange the low bits
    x0 ^= (p & set) | t;
    x1 ^= t;
    set = 0u - ((x2 >> level) & 1u);
    t = (x0 ^ x2) & p & ~set;
    x0 ^= (p & set) | t;
    x2 ^= t;
  }
  // Gray encoding.
  x1 ^= x0;
  x2 ^= x1;
  std::uint32_t t = 0;
  PARAADAPT_UNROLL
  for (int level = bits - 1; level > 0; --level)
    t ^= ((1u << level) - 1u) & (0u - ((x2 >> level) & 1u));
  x0 ^= t;
  x1 ^= t;
  x2 ^= t;
}

PARAADAPT_ALWAYS_INLINE std::uint64_t Interleave(
  std::uint32_t x0, std::uint32_t x1, std::uint32_t x2)
{
  return (SpreadBits3(x0) << 2) | (SpreadBits3(x1) << 1) | SpreadBits3(x2);
}
} // namespace

std::uint64_t HilbertIndex(std::uint32_t x, std::uint32_t y, std::uint32_t z, int bits)
{
  if (bits < 1 || bits > MaxBits)
    throw std::invalid_argument("HilbertIndex: bits must be in 1..21");
  const std::uint32_t mask = (1u << bits) - 1u;
  x &= mask;
  y &= mask;
  z &= mask;
  TransposeToHilbert(x, y, z, bits);
  return Interleave(x, y, z);
}

std::vector<std::uint64_t> HilbertKeys(const std::vector<double>& coords)
{
  const std::size_t n = coords.size() / 3;
  if (n == 0)
    return {};
  double box[6];
  for (int c = 0; c < 3; ++c)
  {
    box[2 * c] = box[2 * c + 1] = coords[c];
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[2 * c] = std::min(box[2 * c], coords[3 * i + c]);
      box[2 * c + 1] = std::max(box[2 * c + 1], coords[3 * i + c]);
    }
  }
  return HilbertKeys(coords, box);
}

namespace
{
/// The keys of n points, by blocks that keep each step a simple loop the
/// compiler vectorises (the points are independent: this is also the loop to
/// parallelise).
PARAADAPT_ALWAYS_INLINE void HilbertKeyBlocks(
  const double* coords, std::size_t n, const double lo[3], double scale, std::uint64_t* keys)
{
  const double last = double((1u << MaxBits) - 1u); // NaN also lands here
  constexpr std::size_t Block = 256;
  std::uint32_t q[3][Block];
  for (std::size_t begin = 0; begin < n; begin += Block)
  {
    const std::size_t m = std::min(Block, n - begin);
    const double* x = coords + 3 * begin;
    for (std::size_t i = 0; i < m; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double s = (x[3 * i + c] - lo[c]) * scale;
        q[c][i] = static_cast<std::uint32_t>(static_cast<std::int32_t>(s < last ? s : last));
      }
    }
    for (std::size_t i = 0; i < m; ++i)
      TransposeToHilbert(q[0][i], q[1][i], q[2][i], MaxBits);
    for (std::size_t i = 0; i < m; ++i)
      keys[begin + i] = Interleave(q[0][i], q[1][i], q[2][i]);
  }
}

// The transform is 20 levels of vector integer logic: 729 000 points take
// 0.048 s with the x86-64 baseline's SSE2 and 0.030 s with AVX2
// (BenchPartition --steps-n=89). The AVX2 copy runs where the processor has
// it, so the build stays portable.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PARAADAPT_AVX2_HILBERT 1
__attribute__((target("avx2"))) void HilbertKeyBlocksAvx2(
  const double* coords, std::size_t n, const double lo[3], double scale, std::uint64_t* keys)
{
  HilbertKeyBlocks(coords, n, lo, scale, keys);
  // Clean upper register halves for the SSE code that follows: GCC 12 left
  // them dirty in a target_clones copy, and the remesher then ran 1.6x slower.
  _mm256_zeroupper();
}
#endif
} // namespace

std::vector<std::uint64_t> HilbertKeys(const std::vector<double>& coords, const double box[6])
{
  const std::size_t n = coords.size() / 3;
  std::vector<std::uint64_t> keys(n);
  if (n == 0)
    return keys;
  const double lo[3] = { box[0], box[2], box[4] }, hi[3] = { box[1], box[3], box[5] };
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const double cells = double(1u << MaxBits);
  const double scale = extent > 0 ? cells / extent : 0.0;
#ifdef PARAADAPT_AVX2_HILBERT
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2)
  {
    HilbertKeyBlocksAvx2(coords.data(), n, lo, scale, keys.data());
    return keys;
  }
#endif
  HilbertKeyBlocks(coords.data(), n, lo, scale, keys.data());
  return keys;
}

// LSD radix sort of (key, index) pairs over the 64-bit keys: 8 passes of 8 bits
// (measured faster than 6 of 11: 256 scatter streams stay in L1). All histograms
// come from one read; a pass whose digit is the same for every key is skipped.
// The input keys are the first ping-pong buffer, so one more key array is needed.
std::vector<Index> SortByKey(std::vector<std::uint64_t> keys)
{
  constexpr int DigitBits = 8;
  constexpr int Passes = 64 / DigitBits;
  constexpr std::size_t Radix = std::size_t(1) << DigitBits;
  constexpr std::uint64_t DigitMask = Radix - 1;
  const std::size_t n = keys.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw std::length_error("SortByKey: too many keys for Index");

  std::vector<std::size_t> counts(Passes * Radix, 0);
  for (const std::uint64_t key : keys)
  {
    for (int p = 0; p < Passes; ++p)
      ++counts[p * Radix + ((key >> (DigitBits * p)) & DigitMask)];
  }
  std::vector<int> passes;
  for (int p = 0; p < Passes; ++p)
  {
    const std::size_t* count = counts.data() + p * Radix;
    if (std::find(count, count + Radix, n) == count + Radix)
      passes.push_back(p); // else one bucket holds everything: nothing would move
  }

  std::vector<Index> order(n), orderTmp(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = static_cast<Index>(i);
  std::vector<std::uint64_t> keysTmp(passes.size() > 1 ? n : 0);
  for (std::size_t k = 0; k < passes.size(); ++k)
  {
    const int p = passes[k];
    std::size_t* count = counts.data() + p * Radix;
    std::size_t sum = 0;
    for (std::size_t b = 0; b < Radix; ++b)
    {
      const std::size_t c = count[b];
      count[b] = sum;
      sum += c;
    }
    const int shift = DigitBits * p;
    if (k + 1 == passes.size()) // the last pass only needs the order
    {
      for (std::size_t i = 0; i < n; ++i)
        orderTmp[count[(keys[i] >> shift) & DigitMask]++] = order[i];
    }
    else
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint64_t key = keys[i];
        const std::size_t dst = count[(key >> shift) & DigitMask]++;
        keysTmp[dst] = key;
        orderTmp[dst] = order[i];
      }
      keys.swap(keysTmp);
    }
    order.swap(orderTmp);
  }
  return order;
}

std::vector<Index> HilbertOrder(const std::vector<double>& coords)
{
  return SortByKey(HilbertKeys(coords)); // the keys are moved in
}

void RenumberPoints(TetMesh& mesh, const std::vector<Index>& newToOld)
{
  const Index np = mesh.NumberOfPoints();
  if (newToOld.size() != static_cast<std::size_t>(np))
    throw std::invalid_argument("RenumberPoints: newToOld must list every point");
  std::vector<Index> oldToNew(np, InvalidIndex);
  for (Index i = 0; i < np; ++i)
  {
    const Index o = newToOld[i];
    if (o < 0 || o >= np || oldToNew[o] != InvalidIndex)
      throw std::invalid_argument("RenumberPoints: newToOld is not a permutation");
    oldToNew[o] = i;
  }

  auto permute = [&](auto& values, int width) {
    if (values.size() != static_cast<std::size_t>(np) * width)
      return; // optional array not in use
    std::remove_reference_t<decltype(values)> out(values.size());
    for (Index i = 0; i < np; ++i)
      std::copy_n(values.begin() + std::size_t(width) * newToOld[i], width,
        out.begin() + std::size_t(width) * i);
    values.swap(out);
  };
  permute(mesh.coords, 3);
  permute(mesh.metric, 6);
  permute(mesh.pointGlobalIds, 1);

  // Holes have InvalidIndex vertices: leave them as they are.
  for (Index& v : mesh.tetVertices)
    v = v == InvalidIndex ? InvalidIndex : oldToNew[v];
  for (Index& v : mesh.triVertices)
    v = v == InvalidIndex ? InvalidIndex : oldToNew[v];
}

std::vector<Index> TetsByMinVertex(const TetMesh& mesh)
{
  const Index nt = mesh.TetCapacity();
  const Index np = mesh.NumberOfPoints();
  auto minVertex = [&mesh](Index t) {
    const Index* v = mesh.Tet(t);
    return std::min({ v[0], v[1], v[2], v[3] });
  };
  std::vector<Index> offsets;
  ReserveHuge(offsets, static_cast<std::size_t>(np) + 1);
  offsets.assign(static_cast<std::size_t>(np) + 1, 0);
  for (Index t = 0; t < nt; ++t)
  {
    if (mesh.IsTetAlive(t))
      ++offsets[minVertex(t) + 1];
  }
  for (Index p = 0; p < np; ++p)
    offsets[p + 1] += offsets[p];
  std::vector<Index> order;
  ReserveHuge(order, offsets[np]);
  order.resize(offsets[np]);
  for (Index t = 0; t < nt; ++t) // increasing t: the sort is stable
  {
    if (mesh.IsTetAlive(t))
      order[offsets[minVertex(t)]++] = t;
  }
  return order;
}

void RenumberTetsByMinVertex(TetMesh& mesh)
{
  mesh.PermuteTets(TetsByMinVertex(mesh));
}

void HilbertRenumber(TetMesh& mesh)
{
  RenumberPoints(mesh, HilbertOrder(mesh.coords));
  RenumberTetsByMinVertex(mesh);
}
} // namespace paraadapt
