#include "TetMesh.h"

#include "Permutation.h"

#include "HugePages.h"
#include "TriangleBuckets.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace paraadapt
{
// Face f is opposite vertex f; each triple is ordered so that its normal
// (right-hand rule) points out of a positive tet.
const int TetMesh::FaceTable[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

namespace
{
/// Sorted vertices of face f of tet t.
void SortedFace(const Index* tet, int f, Index& a, Index& b, Index& c)
{
  a = tet[TetMesh::FaceVertex(f, 0)];
  b = tet[TetMesh::FaceVertex(f, 1)];
  c = tet[TetMesh::FaceVertex(f, 2)];
  SortThree(a, b, c);
}

/// Exclusive prefix sum of per-bucket counts stored at offsets[b+1].
void PrefixSum(std::vector<Index>& offsets)
{
  for (std::size_t i = 1; i < offsets.size(); ++i)
  {
    offsets[i] += offsets[i - 1];
  }
}

/// Counting sort of the live tets' faces (4t+f) into buckets keyed by their
/// smallest vertex (CSR). Only the face id is stored, 4 bytes a face: the two
/// other vertices are read again at matching time, which is cheaper than
/// moving three times the memory.
void BucketTetFaces(const TetMesh& mesh, std::vector<Index>& offsets, std::vector<Index>& faces)
{
  const Index nt = mesh.TetCapacity();
  const Index np = mesh.NumberOfPoints();
  ReserveHuge(offsets, static_cast<std::size_t>(np) + 1);
  offsets.assign(static_cast<std::size_t>(np) + 1, 0);
  for (Index t = 0; t < nt; ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    for (int f = 0; f < 4; ++f)
    {
      Index a, b, c;
      SortedFace(mesh.Tet(t), f, a, b, c);
      ++offsets[a + 1];
    }
  }
  PrefixSum(offsets);
  ReserveHuge(faces, static_cast<std::size_t>(offsets[np]));
  faces.resize(offsets[np]);
  std::vector<Index> cursor(offsets.begin(), offsets.end() - 1);
  for (Index t = 0; t < nt; ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    for (int f = 0; f < 4; ++f)
    {
      Index a, b, c;
      SortedFace(mesh.Tet(t), f, a, b, c);
      faces[cursor[a]++] = 4 * t + f;
    }
  }
}

/// Pairs the faces of one bucket through a small open-addressing table keyed
/// by their two larger vertices: O(1) a face, and fewer unpredictable branches
/// than sorting the bucket.
class BucketMatcher
{
public:
  /// Links the pairs in `neighbors`; returns the number of faces met 3+ times.
  Index Match(const TetMesh& mesh, const Index* faces, Index size, std::vector<Index>& neighbors)
  {
    int logSlots = 3;
    while ((Index(1) << logSlots) < 2 * size)
      ++logSlots;
    const std::size_t slots = std::size_t(1) << logSlots;
    if (this->Count.size() < slots)
    {
      this->Key.resize(slots);
      this->Face.resize(slots);
      this->Count.resize(slots);
    }
    std::fill_n(this->Count.begin(), slots, 0);
    Index overShared = 0;
    for (Index k = 0; k < size; ++k)
    {
      const Index face = faces[k];
      Index a, b, c;
      SortedFace(mesh.Tet(face / 4), face % 4, a, b, c);
      const std::uint64_t key = (std::uint64_t(std::uint32_t(b)) << 32) | std::uint32_t(c);
      std::size_t h = (key * 0x9E3779B97F4A7C15ULL) >> (64 - logSlots);
      while (this->Count[h] != 0 && this->Key[h] != key)
        h = (h + 1) & (slots - 1);
      const int seen = this->Count[h]++;
      if (seen == 0)
      {
        this->Key[h] = key;
        this->Face[h] = face;
      }
      else if (seen == 1)
      {
        neighbors[face] = this->Face[h];
        neighbors[this->Face[h]] = face;
      }
      else if (seen == 2)
      {
        ++overShared; // non-manifold: undo the first pair, leave every copy unmatched
        neighbors[neighbors[this->Face[h]]] = InvalidIndex;
        neighbors[this->Face[h]] = InvalidIndex;
      }
    }
    return overShared;
  }

private:
  std::vector<std::uint64_t> Key;
  std::vector<Index> Face;
  std::vector<int> Count;
};
} // namespace

SymTensor TetMesh::Metric(Index p) const
{
  const double* m = metric.data() + 6 * p;
  return { m[0], m[1], m[2], m[3], m[4], m[5] };
}

Index TetMesh::AddPoint(const Point3& x)
{
  const Index p = NumberOfPoints();
  // Optional arrays grow only if they are in use, to stay in step with coords.
  if (!metric.empty() && metric.size() == 6 * static_cast<std::size_t>(p))
  {
    metric.insert(metric.end(), { 1.0, 1.0, 1.0, 0.0, 0.0, 0.0 });
  }
  if (!pointGlobalIds.empty() && pointGlobalIds.size() == static_cast<std::size_t>(p))
  {
    pointGlobalIds.push_back(-1);
  }
  coords.insert(coords.end(), x.begin(), x.end());
  return p;
}

Index TetMesh::AddTet(Index a, Index b, Index c, Index d, int ref)
{
  const bool adjacency = HasAdjacency();
  Index t;
  if (!freeTets.empty())
  {
    t = freeTets.back();
    freeTets.pop_back();
  }
  else
  {
    t = TetCapacity();
    tetVertices.resize(tetVertices.size() + 4);
    tetRefs.push_back(0);
    if (adjacency)
    {
      tetNeighbors.resize(tetNeighbors.size() + 4);
    }
  }
  Index* v = tetVertices.data() + 4 * t;
  v[0] = a;
  v[1] = b;
  v[2] = c;
  v[3] = d;
  tetRefs[t] = ref;
  if (adjacency)
  {
    std::fill_n(tetNeighbors.begin() + 4 * t, 4, InvalidIndex);
  }
  return t;
}

Index TetMesh::AddTriangle(Index a, Index b, Index c, int ref)
{
  Index s;
  if (!freeTriangles.empty())
  {
    s = freeTriangles.back();
    freeTriangles.pop_back();
  }
  else
  {
    s = TriangleCapacity();
    triVertices.resize(triVertices.size() + 3);
    triRefs.push_back(0);
  }
  Index* v = triVertices.data() + 3 * s;
  v[0] = a;
  v[1] = b;
  v[2] = c;
  triRefs[s] = ref;
  return s;
}

void TetMesh::RemoveTet(Index t)
{
  if (!IsTetAlive(t))
  {
    return; // a second removal must not put the slot twice on the free list
  }
  if (HasAdjacency())
  {
    for (int f = 0; f < 4; ++f)
    {
      Index& n = tetNeighbors[4 * t + f];
      if (n != InvalidIndex)
      {
        tetNeighbors[n] = InvalidIndex;
        n = InvalidIndex;
      }
    }
  }
  std::fill_n(tetVertices.begin() + 4 * t, 4, InvalidIndex);
  freeTets.push_back(t);
}

void TetMesh::RemoveTriangle(Index s)
{
  if (!IsTriangleAlive(s))
  {
    return;
  }
  std::fill_n(triVertices.begin() + 3 * s, 3, InvalidIndex);
  freeTriangles.push_back(s);
}

Index TetMesh::BuildAdjacency()
{
  ReserveHuge(tetNeighbors, tetVertices.size());
  tetNeighbors.assign(tetVertices.size(), InvalidIndex);
  std::vector<Index> offsets, faces;
  BucketTetFaces(*this, offsets, faces);
  // A bucket holds the faces of one vertex's ball: small, so O(n) in all.
  BucketMatcher matcher;
  Index overShared = 0;
  const Index np = NumberOfPoints();
  for (Index p = 0; p < np; ++p)
  {
    const Index size = offsets[p + 1] - offsets[p];
    if (size > 1)
      overShared += matcher.Match(*this, faces.data() + offsets[p], size, tetNeighbors);
  }
  return overShared;
}

Index TetMesh::AddMissingBoundaryTriangles(int ref)
{
  if (!HasAdjacency())
  {
    BuildAdjacency();
  }
  const TriangleBuckets known(*this);
  Index added = 0;
  const Index nt = TetCapacity();
  for (Index t = 0; t < nt; ++t)
  {
    if (!IsTetAlive(t))
      continue;
    for (int f = 0; f < 4; ++f)
    {
      if (tetNeighbors[4 * t + f] != InvalidIndex)
        continue;
      Index a, b, c;
      SortedFace(Tet(t), f, a, b, c);
      if (known.Contains(a, b, c))
        continue;
      const Index* v = Tet(t);
      AddTriangle(v[FaceTable[f][0]], v[FaceTable[f][1]], v[FaceTable[f][2]], ref);
      ++added;
    }
  }
  return added;
}

std::vector<Index> TetMesh::TetOfEachTriangle() const
{
  std::vector<Index> tetOf(TriangleCapacity(), InvalidIndex);
  const TriangleBuckets known(*this);
  Index open = known.Size();
  const Index nt = TetCapacity();
  const bool adjacency = HasAdjacency();
  // In increasing tet order, so the first tet found is the smallest.
  const auto visit = [&](bool boundary)
  {
    for (Index t = 0; t < nt && open > 0; ++t)
    {
      if (!IsTetAlive(t))
        continue;
      for (int f = 0; f < 4; ++f)
      {
        if (adjacency && (tetNeighbors[4 * t + f] == InvalidIndex) != boundary)
          continue;
        Index a, b, c;
        SortedFace(Tet(t), f, a, b, c);
        known.ForEach(a, b, c, [&](Index s) {
          if (tetOf[s] == InvalidIndex)
          {
            tetOf[s] = t;
            --open;
          }
        });
      }
    }
  };
  // Most triangles are on the boundary, where a face has one tet: with the
  // adjacency the interior faces are visited only for triangles still open.
  visit(true);
  if (adjacency)
    visit(false);
  return tetOf;
}

void TetMesh::MoveTet(Index from, Index to)
{
  std::copy_n(tetVertices.begin() + 4 * from, 4, tetVertices.begin() + 4 * to);
  tetRefs[to] = tetRefs[from];
  if (HasAdjacency())
  {
    for (int f = 0; f < 4; ++f)
    {
      const Index n = tetNeighbors[4 * from + f];
      tetNeighbors[4 * to + f] = n;
      if (n != InvalidIndex)
        tetNeighbors[n] = 4 * to + f;
    }
  }
}

// Holes are filled from the end, so only the moved tets and their neighbours
// are touched: O(holes log holes), independent of the mesh size.
void TetMesh::CompactTets()
{
  if (freeTets.empty())
    return;
  std::sort(freeTets.begin(), freeTets.end());
  Index end = TetCapacity();
  std::size_t lo = 0, hi = freeTets.size();
  while (lo < hi)
  {
    if (freeTets[hi - 1] == end - 1)
    {
      --hi; // trailing hole: just drop it
    }
    else
    {
      MoveTet(end - 1, freeTets[lo++]);
    }
    --end;
  }
  const bool adjacency = HasAdjacency();
  tetVertices.resize(4 * static_cast<std::size_t>(end));
  tetRefs.resize(end);
  if (adjacency)
    tetNeighbors.resize(4 * static_cast<std::size_t>(end));
  freeTets.clear();
}

void TetMesh::CompactTriangles()
{
  if (freeTriangles.empty())
    return;
  std::sort(freeTriangles.begin(), freeTriangles.end());
  Index end = TriangleCapacity();
  std::size_t lo = 0, hi = freeTriangles.size();
  while (lo < hi)
  {
    if (freeTriangles[hi - 1] == end - 1)
    {
      --hi;
    }
    else
    {
      const Index to = freeTriangles[lo++];
      std::copy_n(triVertices.begin() + 3 * (end - 1), 3, triVertices.begin() + 3 * to);
      triRefs[to] = triRefs[end - 1];
    }
    --end;
  }
  triVertices.resize(3 * static_cast<std::size_t>(end));
  triRefs.resize(end);
  freeTriangles.clear();
}

void TetMesh::Compact()
{
  CompactTets();
  CompactTriangles();
}

void TetMesh::PermuteTets(const std::vector<Index>& newToOld)
{
  const Index nt = TetCapacity();
  const std::size_t nn = newToOld.size();
  // In place, along the cycles of the whole permutation: the arrays keep
  // their capacity (a caller's reserve survives) and are never copied.
  std::vector<Index> perm;
  if (!CompletePermutation(newToOld, nt, perm))
    throw std::invalid_argument("TetMesh::PermuteTets: not a live tet, or listed twice");
  for (const Index o : newToOld)
    if (!IsTetAlive(o))
      throw std::invalid_argument("TetMesh::PermuteTets: not a live tet, or listed twice");
  // Everything allocated before the first array changes: no half-permuted
  // mesh if memory runs out (the arrays themselves only shrink).
  std::vector<bool> placed(static_cast<std::size_t>(nt), false);
  if (HasAdjacency())
  {
    std::vector<Index> oldToNew(static_cast<std::size_t>(nt), InvalidIndex);
    for (std::size_t i = 0; i < nn; ++i)
      oldToNew[newToOld[i]] = static_cast<Index>(i);
    KeepInOrder(tetNeighbors, perm, placed, nn, InvalidIndex, 4);
    for (Index& n : tetNeighbors)
      if (n != InvalidIndex)
        n = oldToNew[n / 4] == InvalidIndex ? InvalidIndex : 4 * oldToNew[n / 4] + n % 4;
  }
  else
  {
    tetNeighbors.clear();
  }
  KeepInOrder(tetVertices, perm, placed, nn, InvalidIndex, 4);
  KeepInOrder(tetRefs, perm, placed, nn, 0);
  freeTets.clear();
}

void TetMesh::Clear()
{
  coords.clear();
  metric.clear();
  pointGlobalIds.clear();
  tetVertices.clear();
  tetNeighbors.clear();
  tetRefs.clear();
  triVertices.clear();
  triRefs.clear();
  freeTets.clear();
  freeTriangles.clear();
}
} // namespace paraadapt
