// Point smoothing: a point moves towards the place where its edges have unit
// length (the mean of the points at unit metric distance from each
// neighbour), which is its re-insertion into its own ball: the ball is the
// cavity, reconnected to the moved point. Surface points move in their
// plane, ridge points along their line; the move is kept only if every tet
// of the ball stays positive and the worst quality improves, by a margin or
// with the point's worst edge length nearer to 1 (see LengthDeviation). A
// poor ball whose lengths are settled also tries the mean of its tets'
// ideal apexes, which aims at their shape rather than at their lengths.
#include "Metric.h"
#include "Predicates.h"
#include "RemeshState.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

/// Applies M to v (SymTensor order XX, YY, ZZ, XY, YZ, XZ).
void Multiply(const SymTensor& m, const double v[3], double out[3])
{
  out[0] = m[0] * v[0] + m[3] * v[1] + m[5] * v[2];
  out[1] = m[3] * v[0] + m[1] * v[1] + m[4] * v[2];
  out[2] = m[5] * v[0] + m[4] * v[1] + m[2] * v[2];
}

/// The displacement of p towards the mean of its ball's ideal apexes: for
/// each tet, the point over the centroid of the face opposite p, along the
/// face's normal in the metric M (M^-1 n), at the height of a regular tet of
/// the face's mean metric edge length. Moving p there makes the ball's tets
/// nearer to regular in M, where the length target makes its edges nearer to
/// unit: the two agree on a good ball and differ on a poor one.
void IdealApexDisplacement(
  const RemeshState& state, Index p, const std::vector<Index>& ball, double d[3])
{
  const TetMesh& mesh = state.Mesh;
  const SymTensor& m = state.MetricRef(p);
  const SymTensor inverse = Inverse(m);
  const double* x = mesh.PointPtr(p);
  double sum[3] = { 0, 0, 0 };
  for (const Index t : ball)
  {
    const Index* v = mesh.Tet(t);
    const int k = static_cast<int>(std::find(v, v + 4, p) - v);
    const double* a = mesh.PointPtr(v[TetMesh::FaceVertex(k, 0)]);
    const double* b = mesh.PointPtr(v[TetMesh::FaceVertex(k, 1)]);
    const double* c = mesh.PointPtr(v[TetMesh::FaceVertex(k, 2)]);
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double bc[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
    double n[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
      ab[0] * ac[1] - ab[1] * ac[0] };
    // n towards p's side (the tet is positive, so p is strictly on one side).
    if (n[0] * (x[0] - a[0]) + n[1] * (x[1] - a[1]) + n[2] * (x[2] - a[2]) < 0)
      for (double& w : n)
        w = -w;
    double normal[3];
    Multiply(inverse, n, normal);
    const double norm = LengthAt(m, normal);
    const double edge = (LengthAt(m, ab) + LengthAt(m, ac) + LengthAt(m, bc)) / 3.0;
    const double height = edge * std::sqrt(2.0 / 3.0);
    for (int i = 0; i < 3; ++i)
      sum[i] += (a[i] + b[i] + c[i]) / 3.0 + (norm > 0 ? height * normal[i] / norm : 0.0);
  }
  for (int i = 0; i < 3; ++i)
    d[i] = sum[i] / static_cast<double>(ball.size()) - x[i];
}

/// The direction a surface point moves across (its plane's normal, from a
/// triangle on a face of its ball) or a ridge point moves along (one of its
/// ridge edges), normalized; false if none is found. Nothing for an
/// interior point (true).
bool FeatureDirection(
  RemeshState& state, Index p, PointKind kind, const std::vector<Index>& ball, double feature[3])
{
  const TetMesh& mesh = state.Mesh;
  feature[0] = feature[1] = feature[2] = 0.0;
  if (kind == PointKind::Interior)
    return true;
  const double* x = mesh.PointPtr(p);
  for (const Index t : ball)
  {
    const Index* v = mesh.Tet(t);
    for (int f = 0; f < 4; ++f)
    {
      if (v[f] == p)
        continue;
      if (kind == PointKind::Ridge)
      {
        if (!state.Features.IsRidgeEdge(p, v[f]))
          continue;
        const double* y = mesh.PointPtr(v[f]);
        for (int c = 0; c < 3; ++c)
          feature[c] = y[c] - x[c];
      }
      else
      {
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
      }
      Normalize(feature);
      return true;
    }
  }
  return false;
}

/// Puts p at `moved`, with the background metric there, and tests its ball:
/// true when every tet beats `oldWorst` (cubed) and is positive by the exact
/// predicate (the first that fails ends the test). The qualities go to
/// state.QualitiesA, their least to newWorst; p stays where it was put.
bool PlaceAndTest(RemeshState& state, Index p, const Point3& moved, const std::vector<Index>& ball,
  double oldWorst, Index& hint, double& newWorst)
{
  TetMesh& mesh = state.Mesh;
  hint = state.BackgroundHint[p];
  const SymTensor m = state.Background.Evaluate(moved.data(), hint);
  std::copy(moved.begin(), moved.end(), mesh.coords.begin() + 3 * std::size_t(p));
  std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(p));
  state.MetricChanged(p);
  newWorst = 8.0;
  std::vector<double>& qualities = state.QualitiesA;
  qualities.clear();
  for (const Index t : ball)
  {
    const Index* v = mesh.Tet(t);
    const double q3 = state.QualityCubed(v[0], v[1], v[2], v[3]);
    qualities.push_back(q3);
    newWorst = std::min(newWorst, q3);
    if (!(q3 > oldWorst) ||
      Orient3d(
        mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]), mesh.PointPtr(v[3])) <= 0)
      return false;
  }
  return true;
}

/// Keeps the move PlaceAndTest made: the locating hint, the changed balls,
/// the ball's new qualities in the cache.
void KeepMove(RemeshState& state, Index p, Index hint, const std::vector<Index>& ball,
  const std::vector<Index>& neighbours)
{
  state.BackgroundHint[p] = hint;
  state.NoteMoved(p, ball, neighbours);
  for (std::size_t i = 0; i < ball.size(); ++i)
    state.KnowTetQualityCubed(ball[i], state.QualitiesA[i]);
}

/// Puts p back where it was, with its metric.
void PutBack(RemeshState& state, Index p, const Point3& old, const SymTensor& oldMetric)
{
  TetMesh& mesh = state.Mesh;
  std::copy(old.begin(), old.end(), mesh.coords.begin() + 3 * std::size_t(p));
  std::copy(oldMetric.begin(), oldMetric.end(), mesh.metric.begin() + 6 * std::size_t(p));
  state.MetricChanged(p);
}

/// The points sharing a tet of `ball` with p, each once, in `neighbours`.
void BallNeighbours(
  RemeshState& state, Index p, const std::vector<Index>& ball, std::vector<Index>& neighbours)
{
  const std::uint32_t seen = state.NextPointStamp();
  neighbours.clear();
  for (const Index t : ball)
  {
    const Index* v = state.Mesh.Tet(t);
    for (int k = 0; k < 4; ++k)
      if (v[k] != p && state.PointMark[v[k]] != seen)
      {
        state.PointMark[v[k]] = seen;
        neighbours.push_back(v[k]);
      }
  }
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
  std::vector<Index>& neighbours = state.PointsA;
  BallNeighbours(state, p, ball, neighbours);
  const double* x = mesh.PointPtr(p);
  double feature[3];
  if (!FeatureDirection(state, p, kind, ball, feature) || neighbours.empty())
    return false;
  // Target: mean of the points at unit length from each neighbour along
  // the edge towards p.
  double target[3] = { 0, 0, 0 };
  double oldDeviation = 0.0;
  double longest = 0.0;
  for (const Index y : neighbours)
  {
    const double l = state.Length(p, y);
    oldDeviation = std::max(oldDeviation, LengthDeviation(l));
    longest = std::max(longest, l);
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
  // A poor ball also tries the ideal apexes, after the length target's
  // steps, once its point's edges are near unit: in a one-shot refinement
  // from a coarse mesh every ball starts poor, and moves made before the
  // splits left long edges that no later split could take. Near, not below
  // splitLength: a sliver beside an edge a little too long to split without
  // a too-close point stayed (Remesher.h).
  const double bar = state.Options.smoothIdealApexQuality;
  const bool poor = oldWorst < bar * bar * bar && longest <= state.Options.smoothIdealApexLength;
  double ideal[3] = { 0, 0, 0 };
  if (poor)
  {
    IdealApexDisplacement(state, p, ball, ideal);
    if (kind != PointKind::Interior)
      Project(ideal, feature, kind == PointKind::Ridge);
  }
  for (int attempt = 0; attempt < (poor ? 6 : 3); ++attempt)
  {
    const double step = attempt % 3 == 0 ? 1.0 : attempt % 3 == 1 ? 0.5 : 0.25;
    const double* towards = attempt < 3 ? d : ideal;
    Point3 moved;
    for (int c = 0; c < 3; ++c)
      moved[c] = old[c] + step * towards[c];
    if (moved == old)
      continue;
    // Every tet must beat the old worst, then be positive.
    Index hint = InvalidIndex;
    double newWorst = 8.0;
    bool better = PlaceAndTest(state, p, moved, ball, oldWorst, hint, newWorst);
    // A move towards the ideal apexes aims at shape; it must not buy it
    // with the point's worst edge further from unit.
    if (better && !(newWorst > clearBar))
      better = WorstDeviation(state, p, neighbours) < lengthBar;
    else if (better && attempt >= 3)
      better = WorstDeviation(state, p, neighbours) <= oldDeviation;
    if (better)
    {
      KeepMove(state, p, hint, ball, neighbours);
      return true;
    }
  }
  PutBack(state, p, old, oldMetric);
  return false;
}

/// Moves p up the gradient of its ball's worst quality (the quality of the
/// ball's worst tet in the metric at its corners, the metric at p held while
/// the gradient is taken), by a line search: kept when every tet of the
/// ball beats the old worst and stays positive by the exact predicate.
/// Surface points move in their plane, ridge points along their line, as
/// in the smoothing. Returns whether p moved.
bool ClimbWorstQuality(RemeshState& state, Index p)
{
  TetMesh& mesh = state.Mesh;
  const PointKind kind = state.Features.Kind(p);
  if (kind != PointKind::Interior && kind != PointKind::Surface && kind != PointKind::Ridge)
    return false;
  std::vector<Index>& ball = state.TetsA;
  double feature[3];
  if (!state.Ball(p, ball, 512) || !FeatureDirection(state, p, kind, ball, feature))
    return false;
  double* x = mesh.coords.data() + 3 * std::size_t(p);
  Index worstTet = InvalidIndex;
  double oldWorst = 8.0;
  for (const Index t : ball)
  {
    const double q3 = state.TetQualityCubed(t);
    if (q3 < oldWorst)
    {
      oldWorst = q3;
      worstTet = t;
    }
  }
  // The point's edges, and the shortest of them (the scale of the steps).
  std::vector<Index>& neighbours = state.PointsA;
  BallNeighbours(state, p, ball, neighbours);
  double shortest = std::numeric_limits<double>::infinity();
  for (const Index n : neighbours)
  {
    const double* y = mesh.PointPtr(n);
    const double d2 =
      (y[0] - x[0]) * (y[0] - x[0]) + (y[1] - x[1]) * (y[1] - x[1]) + (y[2] - x[2]) * (y[2] - x[2]);
    shortest = std::min(shortest, d2);
  }
  if (worstTet == InvalidIndex || !(shortest > 0))
    return false;
  shortest = std::sqrt(shortest);
  // The worst tet's quality (not cubed: its gradient is better scaled)
  // against p's position, by central differences.
  const Index* w = mesh.Tet(worstTet);
  const double h = 1e-4 * shortest;
  double gradient[3];
  const Point3 old{ x[0], x[1], x[2] };
  for (int c = 0; c < 3; ++c)
  {
    x[c] = old[c] + h;
    const double up = std::cbrt(state.QualityCubed(w[0], w[1], w[2], w[3]));
    x[c] = old[c] - h;
    const double down = std::cbrt(state.QualityCubed(w[0], w[1], w[2], w[3]));
    x[c] = old[c];
    gradient[c] = (up - down) / (2 * h);
  }
  if (kind != PointKind::Interior)
    Project(gradient, feature, kind == PointKind::Ridge);
  const double norm =
    std::sqrt(gradient[0] * gradient[0] + gradient[1] * gradient[1] + gradient[2] * gradient[2]);
  if (!(norm > 0) || !std::isfinite(norm))
    return false;
  // A climb may not take the point's worst edge further from unit length,
  // nor leave fewer of its edges in the unit range [collapseLength,
  // splitLength]: the climb is for the worst tet, not bought with lengths.
  const double unitBound = LengthDeviation(state.Options.splitLength);
  const double lengthBar = std::max(WorstDeviation(state, p, neighbours), unitBound);
  const auto unitEdges = [&]()
  {
    int count = 0;
    for (const Index y : neighbours)
    {
      const double l = state.Length(p, y);
      count += l >= state.Options.collapseLength && l <= state.Options.splitLength;
    }
    return count;
  };
  const int oldUnitEdges = unitEdges();
  const SymTensor oldMetric = state.MetricRef(p);
  for (double step = 0.2 * shortest; step > 1e-3 * shortest; step *= 0.5)
  {
    Point3 moved;
    for (int c = 0; c < 3; ++c)
      moved[c] = old[c] + step * gradient[c] / norm;
    Index hint = InvalidIndex;
    double newWorst = 8.0;
    if (PlaceAndTest(state, p, moved, ball, oldWorst, hint, newWorst) &&
      WorstDeviation(state, p, neighbours) <= lengthBar && unitEdges() >= oldUnitEdges)
    {
      KeepMove(state, p, hint, ball, neighbours);
      return true;
    }
  }
  PutBack(state, p, old, oldMetric);
  return false;
}
} // namespace

std::int64_t ClimbWorstTets(RemeshState& state, double qualityBelow, int rounds)
{
  TetMesh& mesh = state.Mesh;
  const double below3 = qualityBelow * qualityBelow * qualityBelow;
  std::int64_t applied = 0;
  std::vector<Index> points, tets;
  // The first round finds the tets below the bar in the whole mesh; a later
  // one only in the balls of the last round's points: a move changes only
  // its ball's tets, and a tet still below the bar holds one of those points.
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t) && state.TetQualityCubed(t) < below3)
      tets.push_back(t);
  for (int round = 0; round < rounds; ++round)
  {
    points.clear();
    for (const Index t : tets)
      points.insert(points.end(), mesh.Tet(t), mesh.Tet(t) + 4);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::int64_t moved = 0;
    for (const Index p : points)
      for (int step = 0; step < 4 && ClimbWorstQuality(state, p); ++step)
        ++moved;
    applied += moved;
    if (moved == 0 || round + 1 == rounds)
      break;
    tets.clear();
    std::vector<Index>& ball = state.TetsB;
    for (const Index p : points)
    {
      if (!state.Ball(p, ball, 512))
        continue; // the climb did not move p either (it needs the ball)
      for (const Index t : ball)
        if (state.TetQualityCubed(t) < below3)
          tets.push_back(t);
    }
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  }
  return applied;
}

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
