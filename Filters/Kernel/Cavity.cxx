#include "Cavity.h"

#include "Interface.h"
#include "Locate.h"
#include "Metric.h"
#include "Predicates.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace paraadapt
{
namespace
{
inline double Det3(const double* u, const double* v, const double* w)
{
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}

inline std::size_t PowerOfTwoAtLeast(std::size_t n)
{
  std::size_t s = 16;
  while (s < n)
    s <<= 1;
  return s;
}

constexpr Index Matched = -2; // a pair slot whose two faces are linked
} // namespace

const char* CavityStateName(CavityState state)
{
  switch (state)
  {
    case CavityState::Ok:
      return "ok";
    case CavityState::Blocked:
      return "blocked";
    case CavityState::Constrained:
      return "constrained";
    case CavityState::OnSurface:
      return "on-surface";
    case CavityState::Degenerate:
      return "degenerate";
    case CavityState::Inconsistent:
      return "inconsistent";
  }
  return "unknown";
}

// ---- TriangleFaceIndex ----

TriangleFaceIndex::Key TriangleFaceIndex::SortedKey(Index a, Index b, Index c)
{
  SortThree(a, b, c);
  return Key{ a, b, c };
}

std::size_t TriangleFaceIndex::Slot(const Key& k) const
{
  std::uint64_t h = std::uint64_t(std::uint32_t(k.a)) * 0x9E3779B97F4A7C15ULL ^
    std::uint64_t(std::uint32_t(k.b)) * 0xC2B2AE3D27D4EB4FULL ^
    std::uint64_t(std::uint32_t(k.c)) * 0x165667B19E3779F9ULL;
  h ^= h >> 29;
  return static_cast<std::size_t>(h) & (this->Keys.size() - 1);
}

void TriangleFaceIndex::Build(const TetMesh& mesh)
{
  this->PointTriangles.assign(mesh.NumberOfPoints(), 0);
  const std::size_t slots = PowerOfTwoAtLeast(2 * std::size_t(mesh.NumberOfTriangles()) + 1);
  this->Keys.assign(slots, Key{ InvalidIndex, InvalidIndex, InvalidIndex });
  this->Values.assign(slots, InvalidIndex);
  this->ConstrainedValue.assign(slots, 0);
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s))
      continue;
    const Index* v = mesh.Triangle(s);
    this->Insert(s, v[0], v[1], v[2], IsConstrainedRef(mesh.triRefs[s]));
  }
  this->IndexedCapacity = mesh.TriangleCapacity();
  this->IndexedCount = mesh.NumberOfTriangles();
}

bool TriangleFaceIndex::Matches(const TetMesh& mesh) const
{
  return this->IndexedCapacity == mesh.TriangleCapacity() &&
    this->IndexedCount == mesh.NumberOfTriangles();
}

Index TriangleFaceIndex::Find(Index a, Index b, Index c) const
{
  // Cheap rejection first: a face with a vertex off every surface.
  const Index np = static_cast<Index>(this->PointTriangles.size());
  if (a >= np || b >= np || c >= np || this->PointTriangles[a] == 0 ||
    this->PointTriangles[b] == 0 || this->PointTriangles[c] == 0)
    return InvalidIndex;
  const Key k = SortedKey(a, b, c);
  const std::size_t mask = this->Keys.size() - 1;
  for (std::size_t h = this->Slot(k); this->Keys[h].a != InvalidIndex; h = (h + 1) & mask)
  {
    if (this->Keys[h].a == k.a && this->Keys[h].b == k.b && this->Keys[h].c == k.c)
      return this->Values[h];
  }
  return InvalidIndex;
}

void TriangleFaceIndex::Rehash(std::size_t slots)
{
  std::vector<Key> keys(slots, Key{ InvalidIndex, InvalidIndex, InvalidIndex });
  std::vector<Index> values(slots, InvalidIndex);
  std::vector<char> constrained(slots, 0);
  this->Keys.swap(keys);
  this->Values.swap(values);
  this->ConstrainedValue.swap(constrained);
  const std::size_t mask = slots - 1;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (keys[i].a == InvalidIndex)
      continue;
    std::size_t h = this->Slot(keys[i]);
    while (this->Keys[h].a != InvalidIndex)
      h = (h + 1) & mask;
    this->Keys[h] = keys[i];
    this->Values[h] = values[i];
    this->ConstrainedValue[h] = constrained[i];
  }
}

void TriangleFaceIndex::Add(const TetMesh& mesh, Index s)
{
  const std::size_t used = static_cast<std::size_t>(std::max<Index>(this->IndexedCount, 0));
  if (this->Keys.empty() || 2 * (used + 1) >= this->Keys.size())
    this->Rehash(PowerOfTwoAtLeast(4 * (used + 1)));
  const Index* v = mesh.Triangle(s);
  this->Insert(s, v[0], v[1], v[2], IsConstrainedRef(mesh.triRefs[s]));
  ++this->IndexedCount;
}

void TriangleFaceIndex::Remove(const TetMesh& mesh, Index s)
{
  const Index* v = mesh.Triangle(s);
  const Key k = SortedKey(v[0], v[1], v[2]);
  const std::size_t mask = this->Keys.size() - 1;
  std::size_t h = this->Slot(k);
  for (; this->Keys[h].a != InvalidIndex; h = (h + 1) & mask)
    if (this->Keys[h].a == k.a && this->Keys[h].b == k.b && this->Keys[h].c == k.c)
      break;
  if (this->Keys[h].a == InvalidIndex || this->Values[h] != s)
    return; // not indexed (a second copy on the same face)
  --this->PointTriangles[k.a];
  --this->PointTriangles[k.b];
  --this->PointTriangles[k.c];
  --this->IndexedCount;
  // Backward-shift deletion keeps every probe sequence unbroken.
  std::size_t hole = h;
  for (std::size_t j = (h + 1) & mask; this->Keys[j].a != InvalidIndex; j = (j + 1) & mask)
  {
    const std::size_t home = this->Slot(this->Keys[j]);
    const bool movable = hole <= j ? (home <= hole || home > j) : (home <= hole && home > j);
    if (!movable)
      continue;
    this->Keys[hole] = this->Keys[j];
    this->Values[hole] = this->Values[j];
    this->ConstrainedValue[hole] = this->ConstrainedValue[j];
    hole = j;
  }
  this->Keys[hole] = Key{ InvalidIndex, InvalidIndex, InvalidIndex };
  this->Values[hole] = InvalidIndex;
  this->ConstrainedValue[hole] = 0;
}

void TriangleFaceIndex::Sync(const TetMesh& mesh)
{
  this->IndexedCapacity = mesh.TriangleCapacity();
  this->IndexedCount = mesh.NumberOfTriangles();
}

void TriangleFaceIndex::Insert(Index s, Index a, Index b, Index c, bool constrained)
{
  const Key k = SortedKey(a, b, c);
  const std::size_t mask = this->Keys.size() - 1;
  std::size_t h = this->Slot(k);
  for (; this->Keys[h].a != InvalidIndex; h = (h + 1) & mask)
  {
    if (this->Keys[h].a == k.a && this->Keys[h].b == k.b && this->Keys[h].c == k.c)
    {
      if (constrained && !this->ConstrainedValue[h])
      {
        this->Values[h] = s; // the constrained copy decides what may cross
        this->ConstrainedValue[h] = 1;
      }
      return;
    }
  }
  this->Keys[h] = k;
  this->Values[h] = s;
  this->ConstrainedValue[h] = constrained ? 1 : 0;
  const Index top = std::max(k.a, std::max(k.b, k.c));
  if (top >= static_cast<Index>(this->PointTriangles.size()))
    this->PointTriangles.resize(static_cast<std::size_t>(top) + 1, 0);
  ++this->PointTriangles[a];
  ++this->PointTriangles[b];
  ++this->PointTriangles[c];
}

// ---- CavityOperator: set-up ----

CavityOperator::CavityOperator(const CavityOptions& options)
  : Opts(options)
{
}

void CavityOperator::Attach(const TetMesh& mesh)
{
  this->TriangleIndex.Build(mesh);
  this->AttachedMesh = &mesh;
}

bool CavityOperator::MetricFrame::Set(const SymTensor& m)
{
  // M = R^T R with R upper triangular: |R (x - p)| is the length in M.
  this->r00 = std::sqrt(m[XX]);
  this->r01 = m[XY] / this->r00;
  this->r02 = m[XZ] / this->r00;
  this->r11 = std::sqrt(m[YY] - this->r01 * this->r01);
  this->r12 = (m[YZ] - this->r01 * this->r02) / this->r11;
  this->r22 = std::sqrt(m[ZZ] - this->r02 * this->r02 - this->r12 * this->r12);
  return this->r00 > 0 && this->r11 > 0 && this->r22 > 0 && std::isfinite(this->r01) &&
    std::isfinite(this->r02) && std::isfinite(this->r12) && std::isfinite(this->r22);
}

void CavityOperator::Reserve(std::size_t tets, std::size_t points)
{
  this->TetMark.reserve(tets);
  this->TetReach.reserve(tets);
  this->PointMark.reserve(points);
}

CavityState CavityOperator::Refuse(CavityState state)
{
  ++this->Totals.refused;
  return state;
}

CavityState CavityOperator::Begin(const TetMesh& mesh)
{
  this->CavityMesh = nullptr;
  this->CavityTets.clear();
  this->Boundary.clear();
  this->RequiredCount = 0;
  this->TouchesConstrained = false;
  this->BoundaryVerified = false;
  if (!mesh.HasAdjacency())
    return CavityState::Inconsistent;
  if (this->AttachedMesh != &mesh || !this->TriangleIndex.Matches(mesh))
    this->Attach(mesh);
  const std::size_t capacity = static_cast<std::size_t>(mesh.TetCapacity());
  if (this->TetMark.size() < capacity)
  {
    // To the size needed only: the vector's capacity grows geometrically, and
    // slack filled here would be resident memory for nothing.
    this->TetMark.resize(capacity, 0);
    this->TetReach.resize(this->TetMark.size(), 0);
  }
  if (this->Stamp >= 0xFFFFFFF0u) // wrapped: old marks could alias, clear once
  {
    std::fill(this->TetMark.begin(), this->TetMark.end(), 0u);
    this->Stamp = 0;
  }
  this->Stamp += 4;
  this->CavityMesh = &mesh;
  return CavityState::Ok;
}

CavityOperator::Wall CavityOperator::FaceWall(const TetMesh& mesh, Index t, int f) const
{
  // Triangles first: a piece's cut faces carry a constrained triangle and
  // have no neighbour, and must read as constrained, not as the boundary.
  const Index* v = mesh.Tet(t);
  const Index s = this->TriangleIndex.Find(
    v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)], v[TetMesh::FaceVertex(f, 2)]);
  if (s != InvalidIndex)
    return IsConstrainedRef(mesh.triRefs[s]) ? Wall::Constrained : Wall::Surface;
  const Index n = mesh.tetNeighbors[4 * t + f];
  if (n == InvalidIndex)
    return Wall::Boundary;
  if (mesh.tetRefs[t] != mesh.tetRefs[n / 4])
    return Wall::Region;
  return Wall::None;
}

CavityState CavityOperator::WallState(Wall wall)
{
  switch (wall)
  {
    case Wall::None:
      return CavityState::Ok;
    case Wall::Constrained:
      return CavityState::Constrained;
    default:
      return CavityState::OnSurface;
  }
}

// ---- the required tets ----

CavityState CavityOperator::SeedPoint(const TetMesh& mesh, const double* p, Index seedTet)
{
  if (seedTet < 0 || seedTet >= mesh.TetCapacity() || !mesh.IsTetAlive(seedTet))
    return CavityState::Inconsistent;
  this->SetTetState(seedTet, Required);
  this->CavityTets.push_back(seedTet);
  // Every tet whose closure holds p must go: walk the faces p lies on.
  for (std::size_t i = 0; i < this->CavityTets.size(); ++i)
  {
    const Index t = this->CavityTets[i];
    const Index* v = mesh.Tet(t);
    int side[4];
    int zeros = 0;
    for (int f = 0; f < 4; ++f)
    {
      side[f] = FaceSide(mesh, v, f, p);
      if (side[f] < 0)
        return CavityState::Inconsistent; // p is not in this tet's closure
      zeros += side[f] == 0;
    }
    if (zeros >= 3)
      return CavityState::Degenerate;
    for (int f = 0; f < 4; ++f)
    {
      if (side[f] != 0)
        continue;
      const CavityState state = this->RequireAcross(mesh, t, f);
      if (state != CavityState::Ok)
        return state;
    }
  }
  this->RequiredCount = static_cast<Index>(this->CavityTets.size());
  return CavityState::Ok;
}

CavityState CavityOperator::RequireAcross(const TetMesh& mesh, Index t, int f)
{
  const Wall wall = this->FaceWall(mesh, t, f);
  if (wall != Wall::None)
    return WallState(wall);
  const Index n = mesh.NeighborTet(t, f);
  if (this->TetState(n) == 0)
  {
    this->SetTetState(n, Required);
    this->CavityTets.push_back(n);
  }
  return CavityState::Ok;
}

CavityState CavityOperator::SeedEdge(const TetMesh& mesh, Index a, Index b, Index tetOfEdge)
{
  if (a == b || tetOfEdge < 0 || tetOfEdge >= mesh.TetCapacity() ||
    !mesh.IsTetAlive(tetOfEdge))
    return CavityState::Inconsistent;
  const Index* v0 = mesh.Tet(tetOfEdge);
  if (std::count(v0, v0 + 4, a) != 1 || std::count(v0, v0 + 4, b) != 1)
    return CavityState::Inconsistent;
  this->SetTetState(tetOfEdge, Required);
  this->CavityTets.push_back(tetOfEdge);
  // The shell: turn around ab through the faces containing it, i.e. the faces
  // opposite the two other vertices.
  for (std::size_t i = 0; i < this->CavityTets.size(); ++i)
  {
    const Index t = this->CavityTets[i];
    const Index* v = mesh.Tet(t);
    for (int f = 0; f < 4; ++f)
    {
      if (v[f] == a || v[f] == b)
        continue;
      const CavityState state = this->RequireAcross(mesh, t, f);
      if (state != CavityState::Ok)
        return state;
    }
  }
  // The growth visits the cavity in this order, and stops at the size limit:
  // in index order the cavity is the same from whichever tet of the shell
  // the edge was found (so a refusal holds for the edge, not for the tet).
  std::sort(this->CavityTets.begin(), this->CavityTets.end());
  this->RequiredCount = static_cast<Index>(this->CavityTets.size());
  return CavityState::Ok;
}

// ---- Delaunay growth ----

double CavityOperator::Conflict(const TetMesh& mesh, Index t, const double* p) const
{
  // Lifted in-sphere determinant of the 4 vertices mapped by R, relative to
  // p: positive when p is strictly inside the circumsphere of a positive tet.
  const Index* v = mesh.Tet(t);
  const MetricFrame& r = this->Frame;
  double q[4][3];
  double w[4];
  for (int i = 0; i < 4; ++i)
  {
    const double* x = mesh.PointPtr(v[i]);
    const double dx = x[0] - p[0], dy = x[1] - p[1], dz = x[2] - p[2];
    q[i][0] = r.r00 * dx + r.r01 * dy + r.r02 * dz;
    q[i][1] = r.r11 * dy + r.r12 * dz;
    q[i][2] = r.r22 * dz;
    w[i] = q[i][0] * q[i][0] + q[i][1] * q[i][1] + q[i][2] * q[i][2];
  }
  return w[0] * Det3(q[1], q[2], q[3]) - w[1] * Det3(q[0], q[2], q[3]) +
    w[2] * Det3(q[0], q[1], q[3]) - w[3] * Det3(q[0], q[1], q[2]);
}

bool CavityOperator::TouchesCavityThroughWall(const TetMesh& mesh, Index t) const
{
  for (int f = 0; f < 4; ++f)
  {
    const Index n = mesh.NeighborTet(t, f);
    if (n != InvalidIndex && this->InCavity(n) && this->FaceWall(mesh, t, f) != Wall::None)
      return true;
  }
  return false;
}

void CavityOperator::Grow(const TetMesh& mesh, const double* p)
{
  const std::size_t maxTets = static_cast<std::size_t>(std::max<Index>(this->Opts.maxTets, 1));
  for (std::size_t i = 0; i < this->CavityTets.size(); ++i)
  {
    const Index t = this->CavityTets[i];
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      if (n == InvalidIndex || this->TetState(n) != 0)
        continue;
      // Not marked: another cavity tet may reach n through a face that is no wall.
      if (this->FaceWall(mesh, t, f) != Wall::None)
        continue;
      // A tet joins only if none of its faces with the cavity carries a
      // triangle, so no triangle ever ends up inside the cavity.
      if (this->CavityTets.size() >= maxTets || this->Conflict(mesh, n, p) <= 0.0 ||
        this->TouchesCavityThroughWall(mesh, n))
      {
        this->SetTetState(n, Outside);
        continue;
      }
      this->SetTetState(n, Inside);
      this->CavityTets.push_back(n);
    }
  }
}

// ---- star-shape correction ----

void CavityOperator::CollectBoundary(const TetMesh& mesh)
{
  this->Boundary.clear();
  for (const Index t : this->CavityTets)
  {
    if (!this->InCavity(t))
      continue;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      if (n == InvalidIndex || !this->InCavity(n))
        this->Boundary.push_back(4 * t + f);
    }
  }
}

bool CavityOperator::ExposeSwallowedVertices(const TetMesh& mesh, bool& removed)
{
  // A vertex on no boundary face would vanish from the mesh: give it back a
  // boundary face by taking one of its tets out, the latest added (the
  // farthest from P) first.
  if (this->PointMark.size() < static_cast<std::size_t>(mesh.NumberOfPoints()))
    this->PointMark.resize(mesh.NumberOfPoints(), 0);
  if (++this->PointStamp == 0)
  {
    std::fill(this->PointMark.begin(), this->PointMark.end(), 0u);
    this->PointStamp = 1;
  }
  const std::uint32_t mark = this->PointStamp;
  for (const Index code : this->Boundary)
  {
    const Index* v = mesh.Tet(code / 4);
    for (int k = 0; k < 3; ++k)
      this->PointMark[v[TetMesh::FaceVertex(code % 4, k)]] = mark;
  }
  for (std::size_t i = this->CavityTets.size(); i-- > std::size_t(this->RequiredCount);)
  {
    const Index t = this->CavityTets[i];
    const Index* v = mesh.Tet(t);
    bool swallows = false;
    for (int k = 0; k < 4; ++k)
      swallows = swallows || this->PointMark[v[k]] != mark;
    if (!swallows)
      continue;
    this->SetTetState(t, Outside);
    ++this->Totals.correctedTets;
    removed = true;
    for (int k = 0; k < 4; ++k)
      this->PointMark[v[k]] = mark;
  }
  for (Index i = 0; i < this->RequiredCount; ++i)
  {
    const Index* v = mesh.Tet(this->CavityTets[i]);
    for (int k = 0; k < 4; ++k)
      if (this->PointMark[v[k]] != mark)
        return false;
  }
  return true;
}

void CavityOperator::KeepConnectedPart(const TetMesh& mesh)
{
  if (++this->ReachStamp == 0)
  {
    std::fill(this->TetReach.begin(), this->TetReach.end(), 0u);
    this->ReachStamp = 1;
  }
  const std::uint32_t reach = this->ReachStamp;
  this->Scratch.clear();
  for (Index i = 0; i < this->RequiredCount; ++i)
  {
    this->Scratch.push_back(this->CavityTets[i]);
    this->TetReach[this->CavityTets[i]] = reach;
  }
  // Faces between cavity tets never carry a triangle (Grow), so the sweep
  // needs no wall test.
  for (std::size_t i = 0; i < this->Scratch.size(); ++i)
  {
    const Index t = this->Scratch[i];
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      if (n != InvalidIndex && this->InCavity(n) && this->TetReach[n] != reach)
      {
        this->TetReach[n] = reach;
        this->Scratch.push_back(n);
      }
    }
  }
  for (const Index t : this->CavityTets)
  {
    if (this->InCavity(t) && this->TetReach[t] != reach)
    {
      this->SetTetState(t, Outside);
      ++this->Totals.correctedTets;
    }
  }
  this->CavityTets.swap(this->Scratch);
}

CavityState CavityOperator::Correct(const TetMesh& mesh, const double* p)
{
  // Each round takes at least one tet out, and required tets never go.
  for (;;)
  {
    this->CollectBoundary(mesh);
    bool removed = false;
    for (const Index code : this->Boundary)
    {
      const Index t = code / 4;
      if (FaceSide(mesh, mesh.Tet(t), code % 4, p) > 0)
        continue;
      const std::uint32_t state = this->TetState(t);
      if (state == Required)
        return CavityState::Blocked;
      if (state == Inside)
      {
        this->SetTetState(t, Outside);
        ++this->Totals.correctedTets;
        removed = true;
      }
    }
    if (!removed && !this->ExposeSwallowedVertices(mesh, removed))
      return CavityState::Blocked;
    if (!removed)
      break;
    this->KeepConnectedPart(mesh);
  }
  for (const Index code : this->Boundary)
  {
    const Index* v = mesh.Tet(code / 4);
    const int f = code % 4;
    const Index s = this->TriangleIndex.Find(
      v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)], v[TetMesh::FaceVertex(f, 2)]);
    if (s != InvalidIndex && IsConstrainedRef(mesh.triRefs[s]))
      this->TouchesConstrained = true;
  }
  this->BoundaryVerified = true;
  std::copy(p, p + 3, this->VerifiedPoint);
  return CavityState::Ok;
}

// ---- public builders ----

CavityState CavityOperator::GrowAndCorrect(const TetMesh& mesh, const double* p, CavityState seeded)
{
  CavityState state = seeded;
  if (state == CavityState::Ok)
  {
    this->Grow(mesh, p);
    state = this->Correct(mesh, p);
  }
  if (state == CavityState::Ok)
    return state;
  this->CavityMesh = nullptr;
  return this->Refuse(state);
}

CavityState CavityOperator::BuildDelaunayCavity(
  const TetMesh& mesh, const double p[3], const SymTensor& metricAtP, Index seedTet)
{
  CavityState state = this->Begin(mesh);
  if (state == CavityState::Ok && !this->Frame.Set(metricAtP))
    state = CavityState::Inconsistent;
  if (state == CavityState::Ok)
    state = this->SeedPoint(mesh, p, seedTet);
  return this->GrowAndCorrect(mesh, p, state);
}

CavityState CavityOperator::BuildEdgeCavity(const TetMesh& mesh, const double p[3],
  const SymTensor& metricAtP, Index a, Index b, Index tetOfEdge)
{
  CavityState state = this->Begin(mesh);
  if (state == CavityState::Ok && !this->Frame.Set(metricAtP))
    state = CavityState::Inconsistent;
  if (state == CavityState::Ok)
    state = this->SeedEdge(mesh, a, b, tetOfEdge);
  return this->GrowAndCorrect(mesh, p, state);
}

CavityState CavityOperator::SetCavity(const TetMesh& mesh, const Index* tets, Index count)
{
  CavityState state = this->Begin(mesh);
  for (Index i = 0; state == CavityState::Ok && i < count; ++i)
  {
    const Index t = tets[i];
    if (t < 0 || t >= mesh.TetCapacity() || !mesh.IsTetAlive(t) || this->TetState(t) != 0)
      state = CavityState::Inconsistent; // dead or repeated
    else
    {
      this->SetTetState(t, Inside);
      this->CavityTets.push_back(t);
    }
  }
  if (state == CavityState::Ok && count <= 0)
    state = CavityState::Inconsistent;
  for (std::size_t i = 0; state == CavityState::Ok && i < this->CavityTets.size(); ++i)
  {
    const Index t = this->CavityTets[i];
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      if (n != InvalidIndex && this->InCavity(n) && this->FaceWall(mesh, t, f) != Wall::None)
        state = CavityState::Inconsistent; // a triangle inside the cavity
    }
  }
  if (state == CavityState::Ok)
  {
    this->RequiredCount = 1; // connected iff everything is reached from the first
    const std::int64_t corrected = this->Totals.correctedTets;
    this->KeepConnectedPart(mesh);
    this->Totals.correctedTets = corrected;
    if (static_cast<Index>(this->CavityTets.size()) != count)
      state = CavityState::Inconsistent;
  }
  if (state != CavityState::Ok)
  {
    this->CavityMesh = nullptr;
    return this->Refuse(state);
  }
  this->RequiredCount = 0;
  this->CollectBoundary(mesh);
  return state;
}

// ---- reconnection ----

bool CavityOperator::PairNewFaces(const TetMesh& mesh, Index p)
{
  // New tet i keeps the boundary face f_i and gets p for vertex f_i; its
  // three other faces contain p and one boundary edge {x, y}: two new tets
  // share such a face exactly when they share {x, y}.
  const std::size_t faces = this->Boundary.size();
  const std::size_t slots = PowerOfTwoAtLeast(6 * faces);
  if (this->PairKey.size() < slots)
  {
    this->PairKey.resize(slots);
    this->PairFirst.resize(slots);
  }
  std::fill_n(this->PairFirst.begin(), slots, InvalidIndex);
  if (this->PairOf.size() < 4 * faces)
    this->PairOf.resize(4 * faces); // every entry read below is written first
  const std::size_t mask = slots - 1;
  std::size_t matches = 0;
  for (std::size_t i = 0; i < faces; ++i)
  {
    const int f = this->Boundary[i] % 4;
    Index w[4];
    std::copy_n(mesh.Tet(this->Boundary[i] / 4), 4, w);
    w[f] = p;
    for (int g = 0; g < 4; ++g)
    {
      if (g == f)
        continue;
      // The two vertices of face g other than p: local ids not f and not g.
      const int k1 = (g + 1) % 4 == f ? (g + 2) % 4 : (g + 1) % 4;
      const int k2 = 6 - f - g - k1;
      const Index x = std::min(w[k1], w[k2]), y = std::max(w[k1], w[k2]);
      const std::uint64_t key = (std::uint64_t(std::uint32_t(x)) << 32) | std::uint32_t(y);
      std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 40) & mask;
      while (this->PairFirst[h] != InvalidIndex && this->PairKey[h] != key)
        h = (h + 1) & mask;
      const Index self = static_cast<Index>(4 * i + g);
      if (this->PairFirst[h] == InvalidIndex)
      {
        this->PairKey[h] = key;
        this->PairFirst[h] = self;
      }
      else if (this->PairFirst[h] == Matched)
        return false; // an edge of three or more boundary faces
      else
      {
        this->PairOf[self] = this->PairFirst[h];
        this->PairOf[this->PairFirst[h]] = self;
        this->PairFirst[h] = Matched;
        ++matches;
      }
    }
  }
  // Fewer matches: an edge of a single boundary face, not a closed surface.
  return 2 * matches == 3 * faces;
}

CavityState CavityOperator::CheckReconnection(const TetMesh& mesh, Index p)
{
  if (this->CavityMesh != &mesh || this->CavityTets.empty() || p < 0 ||
    p >= mesh.NumberOfPoints())
    return CavityState::Inconsistent;
  for (const Index t : this->CavityTets)
    if (!mesh.IsTetAlive(t))
      return CavityState::Inconsistent; // the mesh changed since the cavity was built
#ifndef NDEBUG
  for (const Index t : this->CavityTets)
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      assert(n == InvalidIndex || !this->InCavity(n) || this->FaceWall(mesh, t, f) == Wall::None);
    }
#endif
  const double* x = mesh.PointPtr(p);
  // The same doubles give the same exact signs: skip what Correct checked.
  const bool verified = this->BoundaryVerified && x[0] == this->VerifiedPoint[0] &&
    x[1] == this->VerifiedPoint[1] && x[2] == this->VerifiedPoint[2];
  for (const Index code : this->Boundary)
  {
    const Index* v = mesh.Tet(code / 4);
    const int f = code % 4;
    // p on the cavity boundary (a collapse onto it) is not handled yet.
    for (int k = 0; k < 4; ++k)
      if (k != f && v[k] == p)
        return CavityState::Inconsistent;
    if (!verified && FaceSide(mesh, v, f, x) <= 0)
      return CavityState::Blocked;
  }
  return this->PairNewFaces(mesh, p) ? CavityState::Ok : CavityState::Inconsistent;
}

CavityState CavityOperator::Reconnect(TetMesh& mesh, Index p)
{
  const CavityState state = this->CheckReconnection(mesh, p);
  if (state != CavityState::Ok)
    return this->Refuse(state);
  // Record the new tets while the cavity still exists.
  this->Pending.resize(this->Boundary.size());
  for (std::size_t i = 0; i < this->Boundary.size(); ++i)
  {
    const Index code = this->Boundary[i];
    PendingTet& n = this->Pending[i];
    std::copy_n(mesh.Tet(code / 4), 4, n.v);
    n.face = code % 4;
    n.v[n.face] = p;
    n.outer = mesh.tetNeighbors[code];
    n.ref = mesh.tetRefs[code / 4];
  }
  for (const Index t : this->CavityTets)
    mesh.RemoveTet(t); // cuts the outside links; the slots are reused below
  this->Created.resize(this->Pending.size());
  for (std::size_t i = 0; i < this->Pending.size(); ++i)
  {
    const PendingTet& n = this->Pending[i];
    const Index t = mesh.AddTet(n.v[0], n.v[1], n.v[2], n.v[3], n.ref);
    this->Created[i] = t;
    mesh.tetNeighbors[4 * t + n.face] = n.outer;
    if (n.outer != InvalidIndex)
      mesh.tetNeighbors[n.outer] = 4 * t + n.face;
  }
  for (std::size_t i = 0; i < this->Pending.size(); ++i)
  {
    const Index t = this->Created[i];
    for (int g = 0; g < 4; ++g)
    {
      if (g == this->Pending[i].face)
        continue;
      const Index other = this->PairOf[4 * i + g];
      mesh.tetNeighbors[4 * t + g] = 4 * this->Created[other / 4] + other % 4;
    }
  }
  ++this->Totals.applied;
  this->Totals.tetsCreated += static_cast<std::int64_t>(this->Created.size());
  this->Totals.tetsRemoved += static_cast<std::int64_t>(this->CavityTets.size());
  this->CavityMesh = nullptr; // consumed: its tet ids are now holes or new tets
  return CavityState::Ok;
}

// ---- point insertion ----

CavityState CavityOperator::Commit(
  TetMesh& mesh, const Point3& p, const SymTensor& metricAtP, Index* newPoint)
{
  const std::size_t metricSize = mesh.metric.size();
  const std::size_t idSize = mesh.pointGlobalIds.size();
  const Index q = mesh.AddPoint(p);
  if (mesh.metric.size() > metricSize)
    std::copy(metricAtP.begin(), metricAtP.end(), mesh.metric.begin() + 6 * std::size_t(q));
  const CavityState state = this->Reconnect(mesh, q);
  if (state != CavityState::Ok)
  {
    // Cannot happen after a successful build (same point, same signs), but
    // the mesh must come back unchanged whatever happens.
    mesh.coords.resize(3 * std::size_t(q));
    mesh.metric.resize(metricSize);
    mesh.pointGlobalIds.resize(idSize);
  }
  if (newPoint)
    *newPoint = state == CavityState::Ok ? q : InvalidIndex;
  return state;
}

CavityState CavityOperator::InsertPoint(TetMesh& mesh, const Point3& p,
  const SymTensor& metricAtP, Index seedTet, Index* newPoint)
{
  if (newPoint)
    *newPoint = InvalidIndex;
  const CavityState state = this->BuildDelaunayCavity(mesh, p.data(), metricAtP, seedTet);
  if (state != CavityState::Ok)
    return state;
  return this->Commit(mesh, p, metricAtP, newPoint);
}

CavityState CavityOperator::SplitEdgeAt(TetMesh& mesh, Index a, Index b, Index tetOfEdge,
  const Point3& p, const SymTensor& metricAtP, Index* newPoint)
{
  if (newPoint)
    *newPoint = InvalidIndex;
  const CavityState state = this->BuildEdgeCavity(mesh, p.data(), metricAtP, a, b, tetOfEdge);
  if (state != CavityState::Ok)
    return state;
  return this->Commit(mesh, p, metricAtP, newPoint);
}

Index CavityOperator::AddTriangle(TetMesh& mesh, Index a, Index b, Index c, int ref)
{
  if (this->AttachedMesh != &mesh || !this->TriangleIndex.Matches(mesh))
    this->Attach(mesh);
  const Index s = mesh.AddTriangle(a, b, c, ref);
  this->TriangleIndex.Add(mesh, s);
  this->TriangleIndex.Sync(mesh);
  return s;
}

void CavityOperator::RemoveTriangle(TetMesh& mesh, Index s)
{
  if (this->AttachedMesh != &mesh || !this->TriangleIndex.Matches(mesh))
    this->Attach(mesh);
  this->TriangleIndex.Remove(mesh, s);
  mesh.RemoveTriangle(s);
  this->TriangleIndex.Sync(mesh);
}

CavityState CavityOperator::SplitEdge(
  TetMesh& mesh, Index a, Index b, Index tetOfEdge, Index* newPoint)
{
  if (newPoint)
    *newPoint = InvalidIndex;
  const Index np = mesh.NumberOfPoints();
  if (!mesh.HasMetric() || a < 0 || b < 0 || a >= np || b >= np)
    return this->Refuse(CavityState::Inconsistent);
  const double* xa = mesh.PointPtr(a);
  const double* xb = mesh.PointPtr(b);
  const Point3 mid{ 0.5 * (xa[0] + xb[0]), 0.5 * (xa[1] + xb[1]), 0.5 * (xa[2] + xb[2]) };
  const SymTensor ends[2] = { mesh.Metric(a), mesh.Metric(b) };
  const double weights[2] = { 0.5, 0.5 };
  const SymTensor m = InterpolateLogEuclidean(ends, weights, 2);
  const CavityState state = this->BuildEdgeCavity(mesh, mid.data(), m, a, b, tetOfEdge);
  if (state != CavityState::Ok)
    return state;
  return this->Commit(mesh, mid, m, newPoint);
}
} // namespace paraadapt
