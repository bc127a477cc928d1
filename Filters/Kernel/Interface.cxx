#include "Interface.h"

#include "HugePages.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace paraadapt
{
namespace
{
using SortedTriple = std::array<Index, 3>;

SortedTriple Sorted(Index a, Index b, Index c)
{
  SortedTriple s{ a, b, c };
  std::sort(s.begin(), s.end());
  return s;
}

/// New id of every point the kept tets use, in the old order (InvalidIndex
/// for the others), and the kept points in that order.
void MapKeptPoints(const TetMesh& mesh, const std::vector<char>& keep, std::vector<Index>& newId,
  std::vector<Index>& keptPoints)
{
  const Index np = mesh.NumberOfPoints();
  ReserveHuge(newId, np);
  newId.assign(np, InvalidIndex);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (mesh.IsTetAlive(t) && keep[t])
      for (int k = 0; k < 4; ++k)
        newId[mesh.Tet(t)[k]] = 0;
  }
  keptPoints.clear();
  for (Index p = 0; p < np; ++p)
    if (newId[p] == 0)
    {
      newId[p] = static_cast<Index>(keptPoints.size());
      keptPoints.push_back(p);
    }
}

/// The source triangles that are a face of a kept tet, in source order, with
/// their new vertices. `candidates` are the live source triangles with 3
/// kept points, in source order; they are bucketed by smallest new vertex,
/// then every face of the new tets looks its bucket up.
void CopySurfaceTriangles(const TetMesh& mesh, const std::vector<Index>& newId,
  const std::vector<Index>& candidates, TetMesh& out)
{
  if (candidates.empty())
    return;
  const Index np = out.NumberOfPoints();
  std::vector<SortedTriple> keys(candidates.size());
  std::vector<Index> offsets(std::size_t(np) + 1, 0);
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    const Index* v = mesh.Triangle(candidates[i]);
    keys[i] = Sorted(newId[v[0]], newId[v[1]], newId[v[2]]);
    ++offsets[keys[i][0] + 1];
  }
  for (Index p = 0; p < np; ++p)
    offsets[p + 1] += offsets[p];
  std::vector<Index> bucket(candidates.size()), cursor(offsets.begin(), offsets.end() - 1);
  for (Index i = 0; i < Index(candidates.size()); ++i)
    bucket[cursor[keys[i][0]]++] = i;
  // Only a tet with three points on candidates can hold one as a face: the
  // others (most tets: the candidates are a surface) cost four flag reads.
  std::vector<char> onCandidate(std::size_t(np), 0);
  for (const SortedTriple& k : keys)
    onCandidate[k[0]] = onCandidate[k[1]] = onCandidate[k[2]] = 1;

  std::vector<char> onTetFace(candidates.size(), 0);
  for (Index t = 0; t < out.TetCapacity(); ++t)
  {
    const Index* v = out.Tet(t);
    if (onCandidate[v[0]] + onCandidate[v[1]] + onCandidate[v[2]] + onCandidate[v[3]] < 3)
      continue;
    for (int f = 0; f < 4; ++f)
    {
      const SortedTriple face = Sorted(v[TetMesh::FaceVertex(f, 0)],
        v[TetMesh::FaceVertex(f, 1)], v[TetMesh::FaceVertex(f, 2)]);
      for (Index b = offsets[face[0]]; b < offsets[face[0] + 1]; ++b)
        if (keys[bucket[b]] == face)
          onTetFace[bucket[b]] = 1;
    }
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    if (!onTetFace[i])
      continue;
    const Index s = candidates[i];
    const Index* v = mesh.Triangle(s);
    out.AddTriangle(newId[v[0]], newId[v[1]], newId[v[2]], mesh.triRefs[s]);
  }
}
} // namespace

std::vector<char> PointsOfSeveralParts(
  const TetMesh& mesh, const std::vector<int>& part, std::vector<int>* firstPartOut)
{
  const Index nt = mesh.TetCapacity();
  if (part.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("PointsOfSeveralParts: one part per tet slot expected");
  // Per point, the first part seen and whether another one was seen too.
  std::vector<int> firstPart(mesh.NumberOfPoints(), -1);
  std::vector<char> shared(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < nt; ++t)
  {
    if (!mesh.IsTetAlive(t) || part[t] < 0)
      continue;
    for (int k = 0; k < 4; ++k)
    {
      int& first = firstPart[mesh.Tet(t)[k]];
      if (first < 0)
        first = part[t];
      else if (first != part[t])
        shared[mesh.Tet(t)[k]] = 1;
    }
  }
  if (firstPartOut)
    firstPartOut->swap(firstPart);
  return shared;
}

std::vector<char> TetsTouchingPoints(const TetMesh& mesh, const std::vector<char>& pointFlag)
{
  std::vector<char> keep(mesh.TetCapacity(), 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    keep[t] = pointFlag[v[0]] | pointFlag[v[1]] | pointFlag[v[2]] | pointFlag[v[3]];
  }
  return keep;
}

std::vector<char> InterfaceTets(const TetMesh& mesh, const std::vector<int>& part)
{
  std::vector<char> keep = TetsTouchingPoints(mesh, PointsOfSeveralParts(mesh, part, nullptr));
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    keep[t] = keep[t] && part[t] >= 0;
  return keep;
}

namespace
{
/// ExtractTets on a list: `oldTets` (ascending, live), `isKept(n)` for the
/// neighbours, `keptPoints` the points they use in the old order and `newId`
/// their new ids (InvalidIndex elsewhere), `candidates` as
/// CopySurfaceTriangles takes them; `newTet` (one per old tet slot) is
/// scratch, written only at `oldTets`. Costs the kept tets, their points and
/// the candidates.
template <typename IsKept>
TetMesh ExtractListed(const TetMesh& mesh, const std::vector<Index>& oldTets, IsKept isKept,
  const std::vector<Index>& keptPoints, const std::vector<Index>& newId,
  const std::vector<Index>& candidates, int constrainedRef, const std::vector<char>* cutFaces,
  std::vector<Index>& newTet)
{
  TetMesh out;
  const Index count = static_cast<Index>(keptPoints.size());
  const bool metric = mesh.HasMetric();
  const bool globalIds = mesh.pointGlobalIds.size() == std::size_t(mesh.NumberOfPoints());
  // Huge pages for the large arrays: they are written once, in full.
  ReserveHuge(out.coords, 3 * std::size_t(count));
  out.coords.resize(3 * std::size_t(count));
  if (metric)
    ReserveHuge(out.metric, 6 * std::size_t(count));
  out.metric.resize(metric ? 6 * std::size_t(count) : 0);
  ReserveHuge(out.pointGlobalIds, count);
  out.pointGlobalIds.resize(count);
  for (Index q = 0; q < count; ++q)
  {
    const Index p = keptPoints[q];
    std::copy_n(
      mesh.coords.begin() + 3 * std::size_t(p), 3, out.coords.begin() + 3 * std::size_t(q));
    if (metric)
      std::copy_n(
        mesh.metric.begin() + 6 * std::size_t(p), 6, out.metric.begin() + 6 * std::size_t(q));
    out.pointGlobalIds[q] = globalIds ? mesh.pointGlobalIds[p] : GlobalId(p);
  }
  // Tets written in place (AddTet grows the arrays one tet at a time).
  ReserveHuge(out.tetVertices, 4 * oldTets.size());
  out.tetVertices.resize(4 * oldTets.size());
  ReserveHuge(out.tetRefs, oldTets.size());
  out.tetRefs.resize(oldTets.size());
  for (std::size_t i = 0; i < oldTets.size(); ++i)
  {
    const Index* v = mesh.Tet(oldTets[i]);
    for (int k = 0; k < 4; ++k)
      out.tetVertices[4 * i + k] = newId[v[k]];
    out.tetRefs[i] = mesh.tetRefs[oldTets[i]];
  }
  CopySurfaceTriangles(mesh, newId, candidates, out);

  // The cut: faces whose other side is dropped become constrained triangles.
  for (Index i = 0; i < Index(oldTets.size()); ++i)
  {
    const Index t = oldTets[i];
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      const bool remoteCut = n == InvalidIndex && cutFaces && (*cutFaces)[4 * std::size_t(t) + f];
      if (!remoteCut && (n == InvalidIndex || isKept(n)))
        continue;
      const Index* v = out.Tet(i);
      out.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
        v[TetMesh::FaceVertex(f, 2)], constrainedRef);
    }
  }
  // The links, read off the old ones: a copied tet keeps its vertex order, so
  // a face keeps its number on both sides. (Building them again by matching
  // faces cost as much as the rest of the extraction.)
  for (Index i = 0; i < Index(oldTets.size()); ++i)
    newTet[oldTets[i]] = i;
  ReserveHuge(out.tetNeighbors, out.tetVertices.size());
  out.tetNeighbors.assign(out.tetVertices.size(), InvalidIndex);
  for (Index i = 0; i < Index(oldTets.size()); ++i)
    for (int f = 0; f < 4; ++f)
    {
      const Index link = mesh.tetNeighbors[4 * std::size_t(oldTets[i]) + f];
      if (link != InvalidIndex && isKept(link >> 2))
        out.tetNeighbors[4 * std::size_t(i) + f] = 4 * newTet[link >> 2] + (link & 3);
    }
  return out;
}
} // namespace

TetMesh ExtractTets(const TetMesh& mesh, const std::vector<char>& keep,
  std::vector<Index>* oldTetOfNew, int constrainedRef, const std::vector<char>* cutFaces)
{
  const Index nt = mesh.TetCapacity();
  if (keep.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("ExtractTets: one flag per tet slot expected");
  if (mesh.TetCapacity() > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("ExtractTets needs the mesh adjacency");
  std::vector<Index> newId, keptPoints;
  MapKeptPoints(mesh, keep, newId, keptPoints);
  std::vector<Index> oldTet;
  ReserveHuge(oldTet, nt);
  for (Index t = 0; t < nt; ++t)
    if (mesh.IsTetAlive(t) && keep[t])
      oldTet.push_back(t);
  std::vector<Index> candidates; // source triangle ids
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s))
      continue;
    const Index* v = mesh.Triangle(s);
    if (newId[v[0]] != InvalidIndex && newId[v[1]] != InvalidIndex && newId[v[2]] != InvalidIndex)
      candidates.push_back(s);
  }
  std::vector<Index> newTet;
  ReserveHuge(newTet, std::size_t(nt));
  newTet.assign(std::size_t(nt), InvalidIndex);
  TetMesh out = ExtractListed(mesh, oldTet, [&keep](Index n) { return keep[n] != 0; }, keptPoints,
    newId, candidates, constrainedRef, cutFaces, newTet);
  if (oldTetOfNew)
    oldTetOfNew->swap(oldTet);
  return out;
}

std::vector<TetMesh> ExtractTetParts(
  const TetMesh& mesh, const std::vector<int>& part, int parts, int constrainedRef)
{
  const Index nt = mesh.TetCapacity();
  if (part.size() != static_cast<std::size_t>(nt))
    throw std::invalid_argument("ExtractTetParts: one part per tet slot expected");
  if (nt > 0 && !mesh.HasAdjacency())
    throw std::invalid_argument("ExtractTetParts needs the mesh adjacency");
  const std::size_t np = static_cast<std::size_t>(mesh.NumberOfPoints());
  // The live tets of each part, in order (a counting sort).
  std::vector<Index> tetStart(std::size_t(std::max(parts, 0)) + 1, 0);
  for (Index t = 0; t < nt; ++t)
    if (mesh.IsTetAlive(t) && part[t] >= 0 && part[t] < parts)
      ++tetStart[part[t] + 1];
  for (int k = 0; k < parts; ++k)
    tetStart[k + 1] += tetStart[k];
  std::vector<Index> tetsByPart(tetStart.back()), cursor(tetStart.begin(), tetStart.end() - 1);
  for (Index t = 0; t < nt; ++t)
    if (mesh.IsTetAlive(t) && part[t] >= 0 && part[t] < parts)
      tetsByPart[cursor[part[t]]++] = t;
  // The live triangles at each point (by their smallest point: a candidate
  // has all three points kept, so its smallest one is kept too).
  std::vector<Index> triStart(np + 1, 0);
  auto smallest = [&mesh](Index s) {
    const Index* v = mesh.Triangle(s);
    return std::min(v[0], std::min(v[1], v[2]));
  };
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.IsTriangleAlive(s))
      ++triStart[smallest(s) + 1];
  for (std::size_t p = 0; p < np; ++p)
    triStart[p + 1] += triStart[p];
  std::vector<Index> trianglesAt(triStart.back()), triCursor(triStart.begin(), triStart.end() - 1);
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.IsTriangleAlive(s))
      trianglesAt[triCursor[smallest(s)]++] = s;

  std::vector<TetMesh> out(std::size_t(std::max(parts, 0)));
  std::vector<Index> newId(np, InvalidIndex), oldTets, keptPoints, candidates;
  std::vector<Index> newTet(std::size_t(nt), InvalidIndex);
  for (int k = 0; k < parts; ++k)
  {
    oldTets.assign(tetsByPart.begin() + tetStart[k], tetsByPart.begin() + tetStart[k + 1]);
    keptPoints.clear();
    for (const Index t : oldTets)
      for (int i = 0; i < 4; ++i)
      {
        const Index p = mesh.Tet(t)[i];
        if (newId[p] == InvalidIndex)
        {
          newId[p] = 0; // seen
          keptPoints.push_back(p);
        }
      }
    // In the old order: a large part reads the flags in order, a small one sorts.
    if (keptPoints.size() * 16 > np)
    {
      keptPoints.clear();
      for (std::size_t p = 0; p < np; ++p)
        if (newId[p] != InvalidIndex)
          keptPoints.push_back(static_cast<Index>(p));
    }
    else
      std::sort(keptPoints.begin(), keptPoints.end());
    for (Index q = 0; q < Index(keptPoints.size()); ++q)
      newId[keptPoints[q]] = q;
    candidates.clear();
    for (const Index p : keptPoints)
      for (Index i = triStart[p]; i < triStart[p + 1]; ++i)
      {
        const Index* v = mesh.Triangle(trianglesAt[i]);
        if (newId[v[0]] != InvalidIndex && newId[v[1]] != InvalidIndex &&
          newId[v[2]] != InvalidIndex)
          candidates.push_back(trianglesAt[i]);
      }
    std::sort(candidates.begin(), candidates.end()); // source order
    out[k] = ExtractListed(mesh, oldTets, [&part, k](Index n) { return part[n] == k; },
      keptPoints, newId, candidates, constrainedRef, nullptr, newTet);
    for (const Index p : keptPoints)
      newId[p] = InvalidIndex;
  }
  return out;
}

void SplitByInterface(const TetMesh& mesh, const std::vector<int>& part, TetMesh& interfaceMesh,
  TetMesh& completed, int constrainedRef)
{
  std::vector<char> keep = InterfaceTets(mesh, part);
  interfaceMesh = ExtractTets(mesh, keep, nullptr, constrainedRef);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    keep[t] = mesh.IsTetAlive(t) && !keep[t];
  completed = ExtractTets(mesh, keep, nullptr, constrainedRef);
}
} // namespace paraadapt
