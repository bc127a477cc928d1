#include "SurfaceFeatures.h"

#include "Predicates.h"

#include "Interface.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
namespace
{
void TriangleNormal(const TetMesh& mesh, const Index* v, double n[3])
{
  const double* a = mesh.PointPtr(v[0]);
  const double* b = mesh.PointPtr(v[1]);
  const double* c = mesh.PointPtr(v[2]);
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  n[0] = u[1] * w[2] - u[2] * w[1];
  n[1] = u[2] * w[0] - u[0] * w[2];
  n[2] = u[0] * w[1] - u[1] * w[0];
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (int k = 0; k < 3; ++k)
      n[k] /= len;
}

/// Whether two triangles sharing an edge lie in one plane (to rounding). A
/// fold below the ridge angle is a ridge too: with planar patches only (no
/// curved surface model yet), a point moved in the plane of one side, or
/// collapsed across the fold, would leave the input surface (and change the
/// volume of a region behind it; kernel test RemesherRandomCases).
bool Coplanar(const TetMesh& mesh, const Index* s0, const Index* s1)
{
  const Index* d = s1;
  while (*d == s0[0] || *d == s0[1] || *d == s0[2])
    ++d;
  return CoplanarToRounding(
    mesh.PointPtr(s0[0]), mesh.PointPtr(s0[1]), mesh.PointPtr(s0[2]), mesh.PointPtr(*d));
}
} // namespace

std::uint64_t SurfaceFeatures::Key(Index a, Index b)
{
  if (a > b)
    std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

void SurfaceFeatures::Build(const TetMesh& mesh, double ridgeAngleDegrees, bool freezeSurface)
{
  const Index np = mesh.NumberOfPoints();
  this->Kinds.assign(np, PointKind::Interior);
  this->Ridges.clear();
  // Edges of the triangles, sorted by key: each run is one surface edge.
  struct EdgeUse
  {
    std::uint64_t key;
    Index triangle;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * std::size_t(mesh.NumberOfTriangles()));
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s))
      continue;
    const Index* v = mesh.Triangle(s);
    const bool frozen = freezeSurface || IsConstrainedRef(mesh.triRefs[s]);
    for (int k = 0; k < 3; ++k)
    {
      uses.push_back({ Key(v[k], v[(k + 1) % 3]), s });
      if (frozen)
        this->Kinds[v[k]] = PointKind::Frozen;
      else if (this->Kinds[v[k]] == PointKind::Interior)
        this->Kinds[v[k]] = PointKind::Surface;
    }
  }
  std::sort(uses.begin(), uses.end(),
    [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });
  const double cosLimit = std::cos(ridgeAngleDegrees * M_PI / 180.0);
  std::vector<Index> ridgeCount(np, 0);
  std::vector<Index> ridgeEnds(2 * std::size_t(np), InvalidIndex); // a point's first two
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key)
      ++j;
    bool ridge = j - i != 2;
    // Constrained copies of a face do not make a ridge with their twin.
    if (!ridge)
    {
      const Index s0 = uses[i].triangle, s1 = uses[i + 1].triangle;
      if (mesh.triRefs[s0] != mesh.triRefs[s1])
        ridge = true;
      else
      {
        double n0[3], n1[3];
        TriangleNormal(mesh, mesh.Triangle(s0), n0);
        TriangleNormal(mesh, mesh.Triangle(s1), n1);
        ridge = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < cosLimit ||
          !Coplanar(mesh, mesh.Triangle(s0), mesh.Triangle(s1));
      }
    }
    if (ridge)
    {
      this->Ridges.insert(uses[i].key);
      const Index a = static_cast<Index>(uses[i].key >> 32);
      const Index b = static_cast<Index>(uses[i].key & 0xFFFFFFFFu);
      for (const auto& [p, q] : { std::pair<Index, Index>{ a, b }, std::pair<Index, Index>{ b, a } })
      {
        if (ridgeCount[p] < 2)
          ridgeEnds[2 * std::size_t(p) + ridgeCount[p]] = q;
        ++ridgeCount[p];
      }
    }
    i = j;
  }
  // A point on two ridge edges is a ridge point only where they continue one
  // line (to rounding: the edges of a turned box): at a bend of the ridge it
  // is a corner, or moving it along one edge would change the ridge and the
  // surfaces it bounds.
  for (Index p = 0; p < np; ++p)
  {
    if (this->Kinds[p] != PointKind::Surface || ridgeCount[p] == 0)
      continue;
    const bool straight = ridgeCount[p] == 2 &&
      CollinearToRounding(mesh.PointPtr(ridgeEnds[2 * std::size_t(p)]), mesh.PointPtr(p),
        mesh.PointPtr(ridgeEnds[2 * std::size_t(p) + 1]));
    this->Kinds[p] = straight ? PointKind::Ridge : PointKind::Corner;
  }
}

void SurfaceFeatures::SetKind(Index p, PointKind kind)
{
  if (p >= static_cast<Index>(this->Kinds.size()))
    this->Kinds.resize(static_cast<std::size_t>(p) + 1,
      PointKind::Interior);
  this->Kinds[p] = kind;
}

bool SurfaceFeatures::IsRidgeEdge(Index a, Index b) const
{
  return !this->Ridges.empty() && this->Ridges.count(Key(a, b)) != 0;
}

void SurfaceFeatures::AddRidgeEdge(Index a, Index b)
{
  this->Ridges.insert(Key(a, b));
}

void SurfaceFeatures::RemoveRidgeEdge(Index a, Index b)
{
  this->Ridges.erase(Key(a, b));
}

void SurfaceFeatures::Renumber(const std::vector<Index>& oldToNew, Index count)
{
  std::vector<PointKind> kinds(static_cast<std::size_t>(count), PointKind::Interior);
  for (std::size_t p = 0; p < oldToNew.size() && p < this->Kinds.size(); ++p)
    if (oldToNew[p] != InvalidIndex)
      kinds[oldToNew[p]] = this->Kinds[p];
  this->Kinds.swap(kinds);
  std::unordered_set<std::uint64_t> ridges;
  ridges.reserve(this->Ridges.size());
  for (const std::uint64_t key : this->Ridges)
  {
    const Index a = oldToNew[static_cast<Index>(key >> 32)];
    const Index b = oldToNew[static_cast<Index>(key & 0xffffffffu)];
    if (a != InvalidIndex && b != InvalidIndex)
      ridges.insert(Key(a, b));
  }
  this->Ridges.swap(ridges);
}

std::vector<Index> SurfaceFeatures::KindCounts() const
{
  std::vector<Index> counts(6, 0);
  for (const PointKind k : this->Kinds)
    ++counts[static_cast<int>(k)];
  return counts;
}
} // namespace paraadapt
