// Edge split: a point on every edge longer than the split length, inserted
// by the anisotropic Delaunay cavity in the volume, by splitting the shell
// and its two triangles on the surface. One sweep inserts an independent
// set: the points of a new ball wait for the next sweep.
#include "Interface.h"
#include "Metric.h"
#include "RemeshState.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace paraadapt
{
namespace
{
const int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

/// The point of ab at half its metric length when the size varies linearly
/// along the edge: at s = sqrt(lb) / (sqrt(la) + sqrt(lb)) from a, moved by
/// `offset` (a fraction of the edge, towards the end of larger id if > 0).
Point3 MetricMidpoint(const RemeshState& state, Index a, Index b, double offset = 0.0)
{
  if (a > b) // the same point, to the last bit, whichever way the edge is met
    std::swap(a, b);
  const double* xa = state.Mesh.PointPtr(a);
  const double* xb = state.Mesh.PointPtr(b);
  const double v[3] = { xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2] };
  const double la = LengthAt(state.MetricRef(a), v);
  const double lb = LengthAt(state.MetricRef(b), v);
  double s = 0.5;
  if (la > 0 && lb > 0)
    s = std::sqrt(lb) / (std::sqrt(la) + std::sqrt(lb));
  s = std::min(0.75, std::max(0.25, s)) + offset;
  Point3 p;
  for (int k = 0; k < 3; ++k)
    // Equal coordinates stay exactly equal: a point of an axis-aligned face
    // or ridge stays on it.
    p[k] = xa[k] == xb[k] ? xa[k] : xa[k] + s * v[k];
  return p;
}

/// The shell of an edge to split, as TooClose reads it: its ring is in
/// state.RingA (its tets in state.TetsA), and whether the edge is on a
/// ridge or a surface.
struct SplitShell
{
  bool ridge = false, surface = false;
};

/// Reads the shell of ab into state.TetsA and state.RingA; false if it has
/// more than 64 tets (the split is then refused as too close).
bool ReadSplitShell(RemeshState& state, Index a, Index b, Index t, SplitShell& shell)
{
  bool closed = false;
  if (!state.Shell(a, b, t, state.TetsA, state.RingA, closed))
  {
    if (state.Options.verbosity >= 3 && state.Options.log)
      *state.Options.log << "split refused: shell over 64 tets\n";
    return false;
  }
  shell.ridge = state.Features.IsRidgeEdge(a, b);
  shell.surface = shell.ridge ||
    (state.Features.Kind(a) != PointKind::Interior &&
      state.Features.Kind(b) != PointKind::Interior &&
      state.EdgeOnTriangle(a, b, state.TetsA, nullptr));
  return true;
}

/// Whether the vertex c around the edge lies closer to p than the least
/// insertion distance in the metric at p: the point would make a short edge.
bool VertexTooClose(const RemeshState& state, const SplitShell& shell, Index c, const Point3& p,
  const SymTensor& m)
{
  const double* x = state.Mesh.PointPtr(c);
  const double d[3] = { x[0] - p[0], x[1] - p[1], x[2] - p[2] };
  // On a ridge (a surface), a vertex off it is held to a smaller distance:
  // such a vertex hugging the feature would otherwise keep the feature's
  // edge long for good, and the flat tets between them would stay.
  const PointKind kc = state.Features.Kind(c);
  const bool offFeature = shell.ridge
    ? kc != PointKind::Ridge && kc != PointKind::Corner && kc != PointKind::Frozen
    : shell.surface && kc == PointKind::Interior;
  const double least =
    offFeature ? state.Options.featureInsertionDistance : state.Options.insertionDistance;
  return LengthAt(m, d) < least;
}

/// Whether a vertex of the shell's ring (the points nearest to the edge's
/// midpoint) is too close to p.
bool TooClose(
  const RemeshState& state, const SplitShell& shell, const Point3& p, const SymTensor& m)
{
  for (const Index c : state.RingA)
    if (VertexTooClose(state, shell, c, p, m))
      return true;
  return false;
}

/// The one vertex of the shell's ring too close to p, if it is interior;
/// InvalidIndex when there is none, several, or one on a feature.
Index OnlyTooClose(
  const RemeshState& state, const SplitShell& shell, const Point3& p, const SymTensor& m)
{
  Index found = InvalidIndex;
  for (const Index c : state.RingA)
    if (VertexTooClose(state, shell, c, p, m))
    {
      if (found != InvalidIndex || state.Features.Kind(c) != PointKind::Interior)
        return InvalidIndex;
      found = c;
    }
  return found;
}

/// Whether the ball that P would get is no worse than the cavity it
/// replaces, or good anyway: a valid cavity can still make flat tets when P
/// comes close to a face of its boundary.
bool GoodBall(RemeshState& state, const Point3& p, const SymTensor& m)
{
  const TetMesh& mesh = state.Mesh;
  // Compared cubed, with the cached qualities and metric determinants.
  double oldWorst = 8.0;
  for (const Index t : state.Cavity.Tets())
    oldWorst = std::min(oldWorst, state.TetQualityCubed(t));
  const double least = state.Options.insertionQuality;
  const double floor = std::min(oldWorst, least * least * least);
  const double detP = Determinant(m);
  for (const Index code : state.Cavity.BoundaryFaces())
  {
    const Index* v = mesh.Tet(code / 4);
    const int f = code % 4;
    const double* x[4];
    const SymTensor* metrics[4];
    double dets[4];
    for (int k = 0; k < 4; ++k)
    {
      x[k] = k == f ? p.data() : mesh.PointPtr(v[k]);
      metrics[k] = k == f ? &m : &state.MetricRef(v[k]);
      dets[k] = k == f ? detP : state.MetricDeterminant(v[k]);
    }
    if (MeanRatioQualityCubed(x, metrics, dets) < floor)
      return false;
  }
  return true;
}

/// Bisects the edge ab: each tet of its shell in two, each triangle on ab in
/// two. The point stays on the edge, so on the edge's planes. Used on the
/// surface, and in the volume too when delaunayInsertion is off. (Not as a
/// fallback for a poor Delaunay ball: tried with random_case_survey.sh, it
/// made the random cases' edges longer and tets worse; issue note, 2026-12-25.)
bool BisectShell(RemeshState& state, Index a, Index b, Index t, const Point3& p,
  const SymTensor& m, Index hint)
{
  TetMesh& mesh = state.Mesh;
  std::vector<Index>& shell = state.TetsA;
  bool closed = false;
  if (!state.Shell(a, b, t, shell, state.RingA, closed))
    return false;
  bool constrained = false;
  const bool onSurface = state.EdgeOnTriangle(a, b, shell, &constrained);
  if (constrained)
    return false;
  const PointKind ka = state.Features.Kind(a), kb = state.Features.Kind(b);
  if (onSurface && ka == PointKind::Frozen && kb == PointKind::Frozen)
    return false;
  const bool ridge = state.Features.IsRidgeEdge(a, b);
  // The new point first (dropped again if the split is refused).
  const Index q = mesh.AddPoint(p);
  std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(q));
  state.MetricChanged(q); // q may reuse the index of a refused point
  LocalChange& change = state.Change;
  change.Clear();
  bool valid = true;
  for (const Index s : shell)
  {
    const Index* v = mesh.Tet(s);
    change.oldTets.push_back(s);
    for (const Index replaced : { a, b })
    {
      std::array<Index, 4> w{ v[0], v[1], v[2], v[3] };
      for (Index& x : w)
        if (x == replaced)
          x = q;
      valid = valid && state.Positive(w[0], w[1], w[2], w[3]);
      change.newTets.push_back(w);
      change.newTetRefs.push_back(mesh.tetRefs[s]);
    }
    for (int f = 0; f < 4; ++f)
    {
      if (v[f] == a || v[f] == b)
        continue;
      const Index x = v[TetMesh::FaceVertex(f, 0)], y = v[TetMesh::FaceVertex(f, 1)],
                  z = v[TetMesh::FaceVertex(f, 2)];
      const Index tri = state.TriangleOn(x, y, z);
      if (tri == InvalidIndex ||
        std::find(change.oldTriangles.begin(), change.oldTriangles.end(), tri) !=
          change.oldTriangles.end())
        continue;
      change.oldTriangles.push_back(tri);
      const Index* u = mesh.Triangle(tri);
      for (const Index replaced : { a, b })
      {
        std::array<Index, 3> w{ u[0], u[1], u[2] };
        for (Index& c : w)
          if (c == replaced)
            c = q;
        change.newTriangles.push_back(w);
        change.newTriangleRefs.push_back(mesh.triRefs[tri]);
      }
    }
  }
  // The per-point arrays must hold q before Apply records its tets.
  state.NotePoint(
    q, !onSurface ? PointKind::Interior : ridge ? PointKind::Ridge : PointKind::Surface, hint);
  // Like a Delaunay ball (GoodBall): no new tet below the shell's worst
  // unless still above insertionQuality, so that repeated bisections of one
  // neighbourhood cannot drive its tets flat.
  bool good = valid;
  if (valid)
  {
    double oldWorst = 8.0;
    for (const Index s : shell)
      oldWorst = std::min(oldWorst, state.TetQualityCubed(s));
    const double least = state.Options.insertionQuality;
    const double floor = std::min(oldWorst, least * least * least);
    for (const auto& w : change.newTets)
    {
      const double q3 = state.QualityCubed(w[0], w[1], w[2], w[3]);
      if (q3 < floor)
      {
        good = false;
        break;
      }
      change.newTetQualitiesCubed.push_back(q3);
    }
  }
  const bool applied = good && state.Apply(change);
  if (!applied && state.Options.verbosity >= 3 && state.Options.log)
    *state.Options.log << "surface split refused: "
                       << (!valid ? "orientation" : !good ? "quality" : "topology") << "\n";
  if (!applied)
  {
    mesh.coords.resize(3 * std::size_t(q));
    mesh.metric.resize(6 * std::size_t(q));
    if (!mesh.pointGlobalIds.empty())
      mesh.pointGlobalIds.resize(q);
    return false;
  }
  if (ridge)
  {
    state.Features.RemoveRidgeEdge(a, b);
    state.Features.AddRidgeEdge(a, q);
    state.Features.AddRidgeEdge(q, b);
  }
  return true;
}

/// The points of the cavity built last, each once (in state.PointsA).
const std::vector<Index>& CavityPoints(RemeshState& state)
{
  std::vector<Index>& points = state.PointsA;
  points.clear();
  for (const Index t : state.Cavity.Tets())
    points.insert(points.end(), state.Mesh.Tet(t), state.Mesh.Tet(t) + 4);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

/// Splits the edge ab of tet t at its metric midpoint: by the Delaunay
/// cavity in the volume, by the shell on the surface. `shellRefused` tells a
/// refusal that depends on the shell of ab alone (a point too close, or a
/// refused bisection); a refusal for a poor ball is noted with its cavity
/// (state.PoorBallRefused).
bool SplitEdge(RemeshState& state, Index a, Index b, Index t, bool& shellRefused)
{
  TetMesh& mesh = state.Mesh;
  Point3 p = MetricMidpoint(state, a, b);
  Index hint = state.BackgroundHint[std::min(a, b)];
  SymTensor m = state.Background.Evaluate(p.data(), hint);
  Index q = InvalidIndex;
  SplitShell shell;
  const bool shellRead = ReadSplitShell(state, a, b, t, shell);
  bool tooClose = !shellRead || TooClose(state, shell, p, m);
  // A vertex of the shell near the midpoint (an anisotropic shell is often
  // flat around its edge) refuses the split, and a long edge then stays; a
  // point a little to either side may be far enough from it. Only on edges
  // long enough that both parts keep the collapse length: a shorter part
  // would be collapsed in the same pass, and the edge split again in the next.
  const double offset = state.Options.splitOffset;
  const double length = tooClose && shellRead && offset > 0 ? state.Length(a, b) : 0.0;
  if (length * (0.5 - offset) >= state.Options.collapseLength)
    for (const double side : { -offset, offset })
    {
      const Point3 moved = MetricMidpoint(state, a, b, side);
      Index movedHint = hint;
      const SymTensor movedMetric = state.Background.Evaluate(moved.data(), movedHint);
      if (!TooClose(state, shell, moved, movedMetric))
      {
        p = moved;
        m = movedMetric;
        hint = movedHint;
        tooClose = false;
        break;
      }
    }
  // One interior vertex of the ring too close to the midpoint of a volume
  // edge: split anyway, and collapse that vertex onto the new point, so that
  // neither the long edge nor a short one stays (if the collapse is refused,
  // the short edge is left to the collapse pass).
  Index close = InvalidIndex;
  if (tooClose && shellRead && !shell.surface && state.CollapseCloseOn &&
    state.Options.collapse)
  {
    close = OnlyTooClose(state, shell, p, m);
    if (close != InvalidIndex)
      tooClose = false;
  }
  if (tooClose && shellRead && state.Options.verbosity >= 3 && state.Options.log)
    *state.Options.log << "split refused: too close\n";
  shellRefused = tooClose;
  if (tooClose)
    return false;
  CavityState result = state.Options.delaunayInsertion
    ? state.Cavity.BuildEdgeCavity(mesh, p.data(), m, a, b, t)
    : CavityState::OnSurface;
  if (result == CavityState::Ok && !GoodBall(state, p, m))
  {
    // A poor ball: another sweep may find a better point, once the cavity
    // has changed.
    state.PoorBallRefused.Note(a, b, state.ChangeCount, CavityPoints(state));
    return false;
  }
  if (result == CavityState::Ok)
    result = state.Cavity.InsertIntoCavity(mesh, p, m, &q);
  if (result == CavityState::Ok)
  {
    state.NotePoint(q, PointKind::Interior, hint);
    state.Created = state.Cavity.NewTets();
    state.NoteNewTets(state.Created);
    ++state.Counts.splits;
    if (close != InvalidIndex)
      CollapsePointOnto(state, close, q);
    return true;
  }
  if (close != InvalidIndex)
    return false; // the close vertex is only allowed with the Delaunay cavity
  if (result == CavityState::OnSurface)
  {
    if (BisectShell(state, a, b, t, p, m, hint))
    {
      ++state.Counts.surfaceSplits;
      return true;
    }
    // The bisection sees the shell of ab and the midpoint alone, as "too
    // close" does: it was asked again in every sweep of every pass (the same
    // edge up to 30 times in a random case of 16 000 tets).
    shellRefused = true;
  }
  if (state.Options.verbosity >= 3 && state.Options.log)
    *state.Options.log << "split refused: " << CavityStateName(result) << "\n";
  return false;
}
} // namespace

std::int64_t SplitLongEdges(RemeshState& state)
{
  TetMesh& mesh = state.Mesh;
  const double limit = state.Options.splitLength;
  std::int64_t applied = 0;
  // The ends of split edges and the new points wait for the next sweep, so
  // that a sweep does not split the same neighbourhood over and over.
  const std::uint32_t locked = state.NextSweepStamp();
  const Index capacity = mesh.TetCapacity();
  for (Index t = 0; t < capacity; ++t)
  {
    if (!mesh.IsTetAlive(t) || !state.TetIsActive(t) ||
      state.TetLengthsKnown(t, RemeshState::NoLongEdge))
      continue;
    const Index* v = mesh.Tet(t);
    std::pair<double, int> candidates[6];
    int count = 0;
    bool anyLocked = false;
    for (int e = 0; e < 6; ++e)
    {
      const Index a = v[TetEdges[e][0]], b = v[TetEdges[e][1]];
      if (state.SweepLock[a] == locked || state.SweepLock[b] == locked)
      {
        anyLocked = true;
        continue;
      }
      const double l = state.LengthIfAbove(a, b, limit);
      if (l > limit && !state.IsFrozenEdge(a, b))
        candidates[count++] = { l, e };
    }
    if (count == 0)
    {
      if (!anyLocked) // a locked edge was not measured: it may still be long
        state.NoteTetLengths(t, RemeshState::NoLongEdge);
      continue;
    }
    // Longest first, ties by the later edge (at most 6: an insertion sort).
    for (int i = 1; i < count; ++i)
      for (int j = i; j > 0 && candidates[j] > candidates[j - 1]; --j)
        std::swap(candidates[j], candidates[j - 1]);
    bool done = false;
    Index a = InvalidIndex, b = InvalidIndex;
    for (int i = 0; i < count && !done; ++i)
    {
      a = v[TetEdges[candidates[i].second][0]];
      b = v[TetEdges[candidates[i].second][1]];
      // Refusals that see the shell of ab only: not asked again until it changes.
      if (state.KnownRefused(state.SplitRefused, a, b) || state.PoorBallKnown(a, b))
        continue;
      bool shellRefused = false;
      done = SplitEdge(state, a, b, t, shellRefused);
      if (shellRefused)
        state.NoteRefused(state.SplitRefused, a, b);
    }
    if (!done)
    {
      ++state.Counts.refused;
      continue;
    }
    ++applied;
    state.LockForSweep(a);
    state.LockForSweep(b);
    state.LockForSweep(mesh.NumberOfPoints() - 1);
  }
  return applied;
}
} // namespace paraadapt
