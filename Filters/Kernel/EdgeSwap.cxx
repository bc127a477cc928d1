// Edge and face swaps: the shell of an interior edge (or the two tets of an
// interior face) is a cavity reconnected without the edge (with a new edge).
// The new configuration with the best worst quality is taken when it beats
// the old worst quality.
#include "Interface.h"
#include "Predicates.h"
#include "RemeshState.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
namespace
{
const int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr int MaxRing = 8;
constexpr double Gain = 1e-3; // the least improvement worth a swap

/// Worst quality of the two tets that the triangle (i, j, k) of the ring
/// makes with a and b, or -1 if one of them is not positive or not above
/// `threshold`: a swap must beat the old worst quality, so a triangle at or
/// below it can be in no triangulation worth taking, and pruning it leaves
/// the best triangulation, when one beats the threshold, as it was.
struct RingTriangulation
{
  RemeshState* state;
  Index a, b;
  const Index* ring;
  int n;
  double threshold = -1.0; // all qualities here are cubed (no cube root in the loop)
  double cost[MaxRing][MaxRing][MaxRing];
  double withB[MaxRing][MaxRing][MaxRing], withA[MaxRing][MaxRing][MaxRing]; // its two tets' (cubed)
  double best[MaxRing][MaxRing];
  int split[MaxRing][MaxRing];

  double Triangle(int i, int j, int k)
  {
    double& c = cost[i][j][k];
    if (c > -2.0)
      return c;
    const Index x = ring[i], y = ring[j], z = ring[k];
    // The (signed) qualities first: most candidates fail them, and a quality
    // above the threshold leaves the exact orientation to confirm.
    const double q1 = state->QualityCubed(x, y, z, b);
    if (!(q1 > threshold))
      return c = -1.0;
    const double q2 = state->QualityCubed(x, z, y, a);
    if (!(q2 > threshold) || !state->Positive(x, y, z, b) || !state->Positive(x, z, y, a))
      return c = -1.0;
    withB[i][j][k] = q1;
    withA[i][j][k] = q2;
    return c = std::min(q1, q2);
  }

  /// Best worst quality over the triangulations of the polygon ring[i..j].
  double Solve()
  {
    // Only cost[i][k][j] with i < k < j is ever read.
    for (int i = 0; i < n; ++i)
      for (int k = i + 1; k < n; ++k)
        for (int j = k + 1; j < n; ++j)
          cost[i][k][j] = -3.0;
    for (int gap = 1; gap < n; ++gap)
      for (int i = 0; i + gap < n; ++i)
      {
        const int j = i + gap;
        if (gap == 1)
        {
          best[i][j] = 2.0;
          continue;
        }
        best[i][j] = -1.0;
        split[i][j] = -1;
        for (int k = i + 1; k < j; ++k)
        {
          // The triangle is measured only if both sides can still beat the
          // best so far and the threshold: no choice below either matters.
          const double sides = std::min(best[i][k], best[k][j]);
          if (!(sides > std::max(best[i][j], threshold)))
            continue;
          const double q = std::min(sides, this->Triangle(i, k, j));
          if (q > best[i][j])
          {
            best[i][j] = q;
            split[i][j] = k;
          }
        }
      }
    return best[0][n - 1];
  }

  void Emit(int i, int j, LocalChange& change, int ref)
  {
    if (j - i < 2)
      return;
    const int k = split[i][j];
    const Index x = ring[i], y = ring[k], z = ring[j];
    change.newTets.push_back({ x, y, z, b });
    change.newTets.push_back({ x, z, y, a });
    change.newTetQualitiesCubed.push_back(withB[i][k][j]);
    change.newTetQualitiesCubed.push_back(withA[i][k][j]);
    change.newTetRefs.push_back(ref);
    change.newTetRefs.push_back(ref);
    this->Emit(i, k, change, ref);
    this->Emit(k, j, change, ref);
  }
};

/// The best reconnection of the shell of ab without ab, in state.Change,
/// if it beats the shell's worst quality (the ring closed by its ends).
bool PlanShellSwap(RemeshState& state, RingTriangulation& solver, Index a, Index b,
  const std::vector<Index>& shell, const std::vector<Index>& ring)
{
  const TetMesh& mesh = state.Mesh;
  const int ref = mesh.tetRefs[shell[0]];
  double oldWorst = 8.0; // cubed
  for (const Index s : shell)
  {
    if (mesh.tetRefs[s] != ref)
      return false;
    oldWorst = std::min(oldWorst, state.TetQualityCubed(s));
  }
  // Orient the ring so that (a, b, ring[i], ring[i+1]) are positive.
  if (!state.Positive(a, b, ring[0], ring[1]))
    std::swap(a, b);
  solver.state = &state;
  solver.a = a;
  solver.b = b;
  solver.ring = ring.data();
  solver.n = static_cast<int>(ring.size());
  const double bar = std::cbrt(oldWorst) + Gain;
  solver.threshold = bar * bar * bar;
  if (!(solver.Solve() > solver.threshold))
    return false;
  LocalChange& change = state.Change;
  change.Clear();
  change.oldTets = shell;
  solver.Emit(0, solver.n - 1, change, ref);
  return true;
}

bool SwapEdge(RemeshState& state, RingTriangulation& solver, Index a, Index b, Index t)
{
  std::vector<Index>& shell = state.TetsA;
  std::vector<Index>& ring = state.RingA;
  bool closed = false;
  if (!state.Shell(a, b, t, shell, ring, closed, MaxRing) || !closed || ring.size() < 3 ||
    ring.size() > static_cast<std::size_t>(MaxRing))
    return false;
  // Surface and constrained edges are not swapped here. An Interior end is
  // on no triangle (CheckTopology), so most edges need no face lookups.
  const PointKind interior = PointKind::Interior;
  if (state.Features.Kind(a) != interior && state.Features.Kind(b) != interior &&
    state.EdgeOnTriangle(a, b, shell, nullptr))
    return false;
  return PlanShellSwap(state, solver, a, b, shell, ring) && state.Apply(state.Change);
}

/// Swaps the surface edge ab (two coplanar triangles of one reference, no
/// ridge) for the edge cd between their apexes: the open shell from c to d,
/// closed by cd, is triangulated as a closed one, and the two triangles
/// become (c, d, a) and (c, d, b).
bool SwapSurfaceEdge(RemeshState& state, RingTriangulation& solver, Index a, Index b, Index t)
{
  TetMesh& mesh = state.Mesh;
  if (state.Features.IsRidgeEdge(a, b))
    return false;
  const PointKind ka = state.Features.Kind(a), kb = state.Features.Kind(b);
  if (ka == PointKind::Frozen || kb == PointKind::Frozen || ka == PointKind::Interior ||
    kb == PointKind::Interior)
    return false;
  std::vector<Index>& shell = state.TetsA;
  std::vector<Index>& ring = state.RingA;
  bool closed = false;
  if (!state.Shell(a, b, t, shell, ring, closed, MaxRing) || closed || ring.size() < 3 ||
    ring.size() > static_cast<std::size_t>(MaxRing))
    return false;
  const Index c = ring.front(), d = ring.back();
  // The shell's two end faces (a, b, c) and (a, b, d) carry the triangles;
  // no other face around ab may carry one.
  const Index sc = state.TriangleOn(a, b, c), sd = state.TriangleOn(a, b, d);
  if (sc == InvalidIndex || sd == InvalidIndex || mesh.triRefs[sc] != mesh.triRefs[sd] ||
    IsConstrainedRef(mesh.triRefs[sc]))
    return false;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i)
    if (state.TriangleOn(a, b, ring[i]) != InvalidIndex)
      return false;
  if (!CoplanarToRounding(mesh.PointPtr(a), mesh.PointPtr(b), mesh.PointPtr(c), mesh.PointPtr(d)))
    return false; // not planar: the surface would change
  // cd must not be an edge already.
  std::vector<Index>& ballC = state.TetsB;
  if (!state.Ball(c, ballC, 512))
    return false;
  for (const Index u : ballC)
  {
    const Index* w = mesh.Tet(u);
    if (w[0] == d || w[1] == d || w[2] == d || w[3] == d)
      return false;
  }
  if (!PlanShellSwap(state, solver, a, b, shell, ring))
    return false;
  LocalChange& change = state.Change;
  // The new triangles keep the orientation convention of the old ones: a
  // triangle facing out of its tet stays so.
  const bool outward = [&]
  {
    const Index* u = mesh.Triangle(sc);
    const Index other = [&]
    {
      for (const Index s : shell)
      {
        const Index* w = mesh.Tet(s);
        for (int k = 0; k < 4; ++k)
          if (w[k] != a && w[k] != b && w[k] != c)
            if (std::count(w, w + 4, c) == 1)
              return w[k];
      }
      return InvalidIndex;
    }();
    return Orient3d(mesh.PointPtr(u[0]), mesh.PointPtr(u[1]), mesh.PointPtr(u[2]),
             mesh.PointPtr(other)) < 0;
  }();
  const int surfaceRef = mesh.triRefs[sc];
  change.oldTriangles = { sc, sd };
  for (const Index apex : { a, b })
  {
    // The new tet holding c, d and apex gives the face's outward order.
    for (const auto& w : change.newTets)
    {
      int f = -1;
      bool hasC = false, hasD = false, hasApex = false;
      for (int k = 0; k < 4; ++k)
      {
        hasC = hasC || w[k] == c;
        hasD = hasD || w[k] == d;
        hasApex = hasApex || w[k] == apex;
        if (w[k] != c && w[k] != d && w[k] != apex)
          f = k;
      }
      if (!hasC || !hasD || !hasApex)
        continue;
      std::array<Index, 3> tri{ w[TetMesh::FaceVertex(f, 0)], w[TetMesh::FaceVertex(f, 1)],
        w[TetMesh::FaceVertex(f, 2)] };
      if (!outward)
        std::swap(tri[1], tri[2]);
      change.newTriangles.push_back(tri);
      change.newTriangleRefs.push_back(surfaceRef);
      break;
    }
  }
  if (change.newTriangles.size() != 2)
    return false;
  return state.Apply(change);
}

bool SwapFace(RemeshState& state, Index t, int f)
{
  TetMesh& mesh = state.Mesh;
  const Index code = mesh.tetNeighbors[4 * t + f];
  if (code == InvalidIndex)
    return false;
  const Index u = code / 4;
  const Index* v = mesh.Tet(t);
  const Index x = v[TetMesh::FaceVertex(f, 0)], y = v[TetMesh::FaceVertex(f, 1)],
              z = v[TetMesh::FaceVertex(f, 2)];
  if (mesh.tetRefs[t] != mesh.tetRefs[u] || state.TriangleOn(x, y, z) != InvalidIndex)
    return false;
  const Index p = v[f], q = mesh.Tet(u)[code % 4];
  const double bar = std::cbrt(std::min(state.TetQualityCubed(t), state.TetQualityCubed(u))) + Gain;
  // (x, y, z) faces out of t towards q: the new tets turn around pq.
  const std::array<Index, 4> w[3] = { { x, y, p, q }, { y, z, p, q }, { z, x, p, q } };
  // The qualities first: most faces fail them, and the exact orientations
  // then only confirm the few that pass.
  double q3[3];
  for (int i = 0; i < 3; ++i)
  {
    q3[i] = state.QualityCubed(w[i][0], w[i][1], w[i][2], w[i][3]);
    if (!(q3[i] > bar * bar * bar))
      return false;
  }
  for (const auto& n : w)
    if (!state.Positive(n[0], n[1], n[2], n[3]))
      return false;
  LocalChange& change = state.Change;
  change.Clear();
  change.oldTets = { t, u };
  for (int i = 0; i < 3; ++i)
  {
    change.newTets.push_back(w[i]);
    change.newTetRefs.push_back(mesh.tetRefs[t]);
    change.newTetQualitiesCubed.push_back(q3[i]);
  }
  return state.Apply(change);
}
} // namespace

std::int64_t SwapEdgesAndFaces(RemeshState& state, double qualityBelow)
{
  TetMesh& mesh = state.Mesh;
  std::int64_t applied = 0;
  RingTriangulation solver;
  // Edges refused in this sweep: the tets of a shell would each ask again for
  // the same answer (up to the rounding of where the ring starts). It holds
  // while neither end has changed (PointChange): every tet of the shell holds
  // both ends, and a ring point that moves marks them. The tets are in the order of their
  // smallest vertex, so the tets of a shell come close together in the sweep
  // and a small window of recent refusals catches nearly every repeat.
  RemeshState::RefusedEdges refusedEdges;
  constexpr std::size_t RefusedWindow = 16384;
  const double below3 = qualityBelow * qualityBelow * qualityBelow;
  const double bad = state.Options.badQuality, bad3 = bad * bad * bad;
  const Index capacity = mesh.TetCapacity();
  for (Index t = 0; t < capacity; ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    // A tet below badQuality is a candidate even where nothing was touched
    // lately: a move next to it may have opened a swap. (No memo of refused
    // tets: candidates are the tets touched lately, hence changed, and one
    // skipped almost none; Documentation/Benchmarks.md.)
    const double q3 = state.TetQualityCubed(t);
    // So is a tet left to the next level (TetIsActive is false there): its
    // shells reach the finished tets beside it (leaving those too gave the
    // 1.5 M-tet loop a slower slowest part and edges up to 2.15 against 1.99).
    if (q3 >= below3 || (q3 >= bad3 && !state.TetIsActive(t)))
      continue;
    ++state.Counts.swapCandidates;
    bool done = false;
    for (int e = 0; e < 6 && !done; ++e)
    {
      const Index* v = mesh.Tet(t);
      const Index a = v[TetEdges[e][0]], b = v[TetEdges[e][1]];
      if (state.KnownRefused(refusedEdges, a, b))
        continue;
      ++state.Counts.swapEdgesTried;
      done = SwapEdge(state, solver, a, b, t);
      if (!done && state.Options.swapSurface)
        done = SwapSurfaceEdge(state, solver, a, b, t);
      if (!done)
      {
        if (refusedEdges.Size() >= RefusedWindow)
          refusedEdges.Clear();
        state.NoteRefused(refusedEdges, a, b);
      }
    }
    for (int f = 0; f < 4 && !done; ++f)
      done = SwapFace(state, t, f);
    if (done)
    {
      ++state.Counts.swaps;
      ++applied;
    }
  }
  return applied;
}
} // namespace paraadapt
