// Point smoothing: a point moves towards the place where its edges have unit
// length (the mean of the points at unit metric distance from each
// neighbour), which is its re-insertion into its own ball: the ball is the
// cavity, reconnected to the moved point. Surface points move in their
// plane, ridge points along their line; the move is kept only if every tet
// of the ball stays positive and the worst quality improves, by a margin or
// with the point's worst edge length nearer to 1 (see LengthDeviation).
#include "Metric.h"
#include "Predicates.h"
#include "RemeshState.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
namespace
{
/// Removes from d its component along the unit vector n (in the plane) or
/// keeps only it (along the line). On a feature along an axis or normal to
/// one, n has exact zeros and a unit component, so the coordinates that must
/// not change get an exact zero displacement.
void Project(double d[3], const double n[3], bool keepAlong)
{
  const double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  for (int k = 0; k < 3; ++k)
    d[k] = keepAlong ? dn * n[k] : d[k] - dn * n[k];
}

void Normalize(double n[3])
{
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
    for (int k = 0; k < 3; ++k)
      n[k] /= l;
}

/// How far a metric length is from 1, the same for l and 1/l: |l - 1/l|.
double LengthDeviation(double l)
{
  return std::fabs(l - 1.0 / l);
}

/// The largest LengthDeviation over the edges from p to its neighbours.
double WorstDeviation(const RemeshState& state, Index p, const std::vector<Index>& neighbours)
{
  double worst = 0.0;
  for (const Index y : neighbours)
    worst = std::max(worst, LengthDeviation(state.Length(p, y)));
  return worst;
}

bool Smooth(RemeshState& state, Index p)
{
  TetMesh& mesh = state.Mesh;
  const PointKind kind = state.Features.Kind(p);
  if (kind != PointKind::Interior && kind != PointKind::Surface && kind != PointKind::Ridge)
    return false;
  std::vector<Index>& ball = state.TetsA;
  if (!state.Ball(p, ball, 512))
    return false;
  // Qualities are compared cubed (the cube keeps their order).
  double oldWorst = 8.0;
  for (const Index t : ball)
    oldWorst = std::min(oldWorst, state.TetQualityCubed(t));
  // Neighbours, and the feature direction for surface and ridge points.
  const std::uint32_t seen = state.NextPointStamp();
  std::vector<Index>& neighbours = state.PointsA;
  neighbours.clear();
  double feature[3] = { 0, 0, 0 };
  bool haveFeature = kind == PointKind::Interior;
  const double* x = mesh.PointPtr(p);
  for (const Index t : ball)
  {
    const Index* v = mesh.Tet(t);
    for (int k = 0; k < 4; ++k)
      if (v[k] != p && state.PointMark[v[k]] != seen)
      {
        state.PointMark[v[k]] = seen;
        neighbours.push_back(v[k]);
        if (kind == PointKind::Ridge && !haveFeature && state.Features.IsRidgeEdge(p, v[k]))
        {
          const double* y = mesh.PointPtr(v[k]);
          for (int c = 0; c < 3; ++c)
            feature[c] = y[c] - x[c];
          haveFeature = true;
        }
      }
    if (kind == PointKind::Surface && !haveFeature)
      for (int f = 0; f < 4 && !haveFeature; ++f)
      {
        if (v[f] == p)
          continue;
        const Index s = state.TriangleOn(
          v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)], v[TetMesh::FaceVertex(f, 2)]);
        if (s == InvalidIndex)
          continue;
        const Index* u = mesh.Triangle(s);
        const double* a = mesh.PointPtr(u[0]);
        const double* b = mesh.PointPtr(u[1]);
        const double* c = mesh.PointPtr(u[2]);
        const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        feature[0] = e1[1] * e2[2] - e1[2] * e2[1];
        feature[1] = e1[2] * e2[0] - e1[0] * e2[2];
        feature[2] = e1[0] * e2[1] - e1[1] * e2[0];
        haveFeature = true;
      }
  }
  if (!haveFeature || neighbours.empty())
    return false;
  Normalize(feature);
  // Target: mean of the points at unit length from each neighbour along
  // the edge towards p.
  double target[3] = { 0, 0, 0 };
  double oldDeviation = 0.0;
  for (const Index y : neighbours)
  {
    const double l = state.Length(p, y);
    oldDeviation = std::max(oldDeviation, LengthDeviation(l));
    const double* z = mesh.PointPtr(y);
    for (int c = 0; c < 3; ++c)
      target[c] += z[c] + (x[c] - z[c]) / std::max(l, 1e-12);
  }
  double d[3];
  for (int c = 0; c < 3; ++c)
    d[c] = target[c] / static_cast<double>(neighbours.size()) - x[c];
  if (kind != PointKind::Interior)
    Project(d, feature, kind == PointKind::Ridge);
  // A move that raises the worst quality by less than the margin must also
  // bring the point's worst edge nearer to unit length: moves of ever smaller
  // gains otherwise kept most points of an adapted mesh moving pass after
  // pass, and every move re-opens the swaps and smoothing of its neighbours
  // (Documentation/Benchmarks.md).
  const double margin = 1.0 + state.Options.smoothQualityGain;
  const double clearBar = oldWorst * margin * margin * margin; // cubed, as oldWorst
  const double lengthBar = oldDeviation * (1.0 - state.Options.smoothLengthGain);
  const Point3 old{ x[0], x[1], x[2] };
  const SymTensor oldMetric = state.MetricRef(p);
  for (const double step : { 1.0, 0.5, 0.25 })
  {
    Point3 moved;
    for (int c = 0; c < 3; ++c)
      moved[c] = old[c] + step * d[c];
    if (moved == old)
      return false;
    Index hint = state.BackgroundHint[p];
    const SymTensor m = state.Background.Evaluate(moved.data(), hint);
    std::copy(moved.begin(), moved.end(), mesh.coords.begin() + 3 * std::size_t(p));
    std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(p));
    state.MetricChanged(p);
    // Every tet must beat the old worst (the first that does not ends the
    // test), then be positive by the exact predicate.
    bool better = true;
    double newWorst = 8.0;
    for (const Index t : ball)
    {
      const Index* v = mesh.Tet(t);
      const double q3 = state.QualityCubed(v[0], v[1], v[2], v[3]);
      newWorst = std::min(newWorst, q3);
      if (!(q3 > oldWorst) ||
        Orient3d(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
          mesh.PointPtr(v[3])) <= 0)
      {
        better = false;
        break;
      }
    }
    if (better && !(newWorst > clearBar))
      better = WorstDeviation(state, p, neighbours) < lengthBar;
    if (better)
    {
      state.BackgroundHint[p] = hint;
      state.NoteMoved(p, ball, neighbours);
      return true;
    }
  }
  std::copy(old.begin(), old.end(), mesh.coords.begin() + 3 * std::size_t(p));
  std::copy(oldMetric.begin(), oldMetric.end(), mesh.metric.begin() + 6 * std::size_t(p));
  state.MetricChanged(p);
  return false;
}
} // namespace

std::int64_t SmoothPoints(RemeshState& state)
{
  std::int64_t applied = 0;
  const Index np = state.Mesh.NumberOfPoints();
  for (Index p = 0; p < np; ++p)
  {
    if (!state.IsActive(p) || state.SmoothKnownRefused(p))
      continue;
    ++state.Counts.smoothCandidates;
    if (Smooth(state, p))
    {
      ++state.Counts.moves;
      ++applied;
    }
    else
      state.NoteSmoothRefused(p);
  }
  return applied;
}
} // namespace paraadapt
