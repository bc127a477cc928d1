// Cavity operator: Delaunay cavity in the metric, star-shape correction,
// reconnection, edge split, point location, constrained faces, refusals.
#include "AnalyticMetric.h"
#include "Cavity.h"
#include "ConformityReport.h"
#include "Interface.h"
#include "Locate.h"
#include "MeshFixtures.h"
#include "Metric.h"
#include "Predicates.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <random>

using namespace paraadapt;

namespace paraadapt
{
// Readable states in gtest's failure messages.
void PrintTo(CavityState state, std::ostream* os)
{
  *os << CavityStateName(state);
}
} // namespace paraadapt

namespace
{
/// Cube mesh with adjacency and the analytic metric at every point.
TetMesh MakeCube(int n, AnalyticMetricKind kind)
{
  TetMesh mesh = MakeCubeMesh(n);
  mesh.BuildAdjacency();
  SetAnalyticMetric(mesh, kind);
  return mesh;
}

/// The same mesh with the identity metric.
TetMesh MakeIdentityCube(int n)
{
  TetMesh mesh = MakeCubeMesh(n);
  mesh.BuildAdjacency();
  mesh.metric.clear();
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.metric.insert(mesh.metric.end(), { 1.0, 1.0, 1.0, 0.0, 0.0, 0.0 });
  return mesh;
}

Index GridPoint(int n, int i, int j, int k)
{
  return i + (n + 1) * (j + (n + 1) * k);
}

/// Test-only whole-mesh scan for a tet holding the edge ab.
Index FindTetWithEdge(const TetMesh& mesh, Index a, Index b)
{
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    if (std::count(v, v + 4, a) && std::count(v, v + 4, b))
      return t;
  }
  return InvalidIndex;
}

int TetsWithFace(const TetMesh& mesh, Index a, Index b, Index c)
{
  int count = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    count += std::count(v, v + 4, a) && std::count(v, v + 4, b) && std::count(v, v + 4, c);
  }
  return count;
}

/// Independent validity: the conformity report, every tet positive by the
/// exact predicate, and the locally maintained adjacency equal to a rebuilt one.
::testing::AssertionResult MeshIsValid(const TetMesh& mesh)
{
  const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
  if (!report.IsValid())
    return ::testing::AssertionFailure() << report.Format();
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    if (Orient3d(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
          mesh.PointPtr(v[3])) <= 0)
      return ::testing::AssertionFailure() << "tet " << t << " is not positive";
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.tetNeighbors[4 * t + f];
      if (n != InvalidIndex && (!mesh.IsTetAlive(n / 4) || mesh.tetNeighbors[n] != 4 * t + f))
        return ::testing::AssertionFailure() << "link " << 4 * t + f << " is not symmetric";
    }
  }
  TetMesh rebuilt = mesh;
  rebuilt.BuildAdjacency();
  if (rebuilt.tetNeighbors != mesh.tetNeighbors)
    return ::testing::AssertionFailure() << "adjacency differs from a rebuilt one";
  return ::testing::AssertionSuccess();
}

bool SameArrays(const TetMesh& x, const TetMesh& y)
{
  return x.coords == y.coords && x.metric == y.metric && x.pointGlobalIds == y.pointGlobalIds &&
    x.tetVertices == y.tetVertices && x.tetNeighbors == y.tetNeighbors &&
    x.tetRefs == y.tetRefs && x.triVertices == y.triVertices && x.triRefs == y.triRefs &&
    x.NumberOfTets() == y.NumberOfTets() && x.NumberOfTriangles() == y.NumberOfTriangles();
}

/// Euclidean circumsphere (centre, squared radius) of tet t.
void Circumsphere(const TetMesh& mesh, Index t, double c[3], double& r2)
{
  const Index* v = mesh.Tet(t);
  const double* a = mesh.PointPtr(v[0]);
  double m[3][3], rhs[3];
  for (int i = 0; i < 3; ++i)
  {
    const double* x = mesh.PointPtr(v[i + 1]);
    rhs[i] = 0;
    for (int k = 0; k < 3; ++k)
    {
      m[i][k] = 2 * (x[k] - a[k]);
      rhs[i] += (x[k] - a[k]) * (x[k] - a[k]);
    }
  }
  auto det = [](const double (*q)[3]) {
    return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
      q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
      q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
  };
  const double d = det(m);
  r2 = 0;
  for (int k = 0; k < 3; ++k)
  {
    double mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        mk[i][j] = j == k ? rhs[i] : m[i][j];
    const double ck = det(mk) / d; // relative to a
    c[k] = a[k] + ck;
    r2 += ck * ck;
  }
}

/// No mesh point strictly inside the circumsphere of tet t (relative tolerance).
bool EmptyCircumsphere(const TetMesh& mesh, Index t)
{
  double c[3], r2;
  Circumsphere(mesh, t, c, r2);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double* x = mesh.PointPtr(p);
    const double d2 = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
      (x[2] - c[2]) * (x[2] - c[2]);
    if (d2 < r2 * (1 - 1e-9))
      return false;
  }
  return true;
}

bool ContainsPoint(const TetMesh& mesh, Index t, const double* p)
{
  for (int f = 0; f < 4; ++f)
    if (FaceSide(mesh, mesh.Tet(t), f, p) < 0)
      return false;
  return true;
}

Point3 RandomPoint(std::mt19937_64& rng, double lo, double hi)
{
  std::uniform_real_distribution<double> u(lo, hi);
  const double x = u(rng), y = u(rng), z = u(rng);
  return { x, y, z };
}

/// Inserts `count` random points of [lo, hi]^3 (z in [zlo, zhi]) with the
/// analytic metric at each (identity if none), walking from the last new tet.
int InsertRandom(TetMesh& mesh, CavityOperator& op, int count, unsigned seed, double lo,
  double hi, const AnalyticMetricKind* kind, bool checkEach)
{
  std::mt19937_64 rng(seed);
  Index start = 0;
  int inserted = 0;
  for (int i = 0; i < count; ++i)
  {
    Point3 p = RandomPoint(rng, lo, hi);
    const SymTensor m =
      kind ? EvaluateAnalyticMetric(*kind, p.data()) : SymTensor{ 1, 1, 1, 0, 0, 0 };
    const Index seedTet = LocateTet(mesh, p.data(), start);
    EXPECT_NE(seedTet, InvalidIndex);
    if (seedTet == InvalidIndex)
      return inserted;
    EXPECT_TRUE(ContainsPoint(mesh, seedTet, p.data()));
    const CavityState state = op.InsertPoint(mesh, p, m, seedTet);
    EXPECT_EQ(state, CavityState::Ok) << CavityStateName(state);
    if (state != CavityState::Ok)
      continue;
    ++inserted;
    start = op.NewTets().back();
    if (checkEach)
    {
      EXPECT_TRUE(MeshIsValid(mesh)) << "after point " << i;
      if (::testing::Test::HasFailure())
        return inserted;
    }
  }
  return inserted;
}
} // namespace

TEST(Cavity, TriangleFaceIndexFindsFacesInAnyOrder)
{
  TetMesh mesh = MakeCubeMesh(2);
  TriangleFaceIndex index;
  index.Build(mesh);
  EXPECT_TRUE(index.Matches(mesh));
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const Index* v = mesh.Triangle(s);
    EXPECT_EQ(index.Find(v[0], v[1], v[2]), s);
    EXPECT_EQ(index.Find(v[2], v[0], v[1]), s);
    EXPECT_EQ(index.Find(v[1], v[0], v[2]), s);
  }
  // The centre point is on no triangle: every face through it is unknown.
  const Index centre = GridPoint(2, 1, 1, 1);
  EXPECT_EQ(index.Find(centre, 0, 1), InvalidIndex);
  // A constrained copy of a surface triangle takes precedence.
  const Index* v = mesh.Triangle(3);
  const Index copy = mesh.AddTriangle(v[0], v[2], v[1], ConstrainedFaceRef);
  EXPECT_FALSE(index.Matches(mesh));
  index.Build(mesh);
  EXPECT_EQ(index.Find(v[0], v[1], v[2]), copy);
}

TEST(Cavity, LocateWalksToTheContainingTet)
{
  TetMesh mesh = MakeIdentityCube(6);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 500; ++i)
  {
    const Point3 p = RandomPoint(rng, 0.0, 1.0);
    const Index start = static_cast<Index>(rng() % mesh.TetCapacity());
    const Index t = LocateTet(mesh, p.data(), start);
    ASSERT_NE(t, InvalidIndex);
    EXPECT_TRUE(ContainsPoint(mesh, t, p.data()));
  }
  const double outside[3] = { 1.5, 0.5, 0.5 };
  EXPECT_EQ(LocateTet(mesh, outside, 0), InvalidIndex);
  TetMesh noAdjacency = MakeCubeMesh(2);
  EXPECT_EQ(LocateTet(noAdjacency, outside, 0), InvalidIndex);
}

TEST(Cavity, SplitInteriorEdgeUniformMetric)
{
  // The centre cube's main diagonal: its 6 Kuhn tets form the shell, and the
  // cube's centre is inside no other circumsphere, so 6 tets go, 12 come.
  const int n = 3;
  TetMesh mesh = MakeCube(n, AnalyticMetricKind::Uniform);
  const Index a = GridPoint(n, 1, 1, 1), b = GridPoint(n, 2, 2, 2);
  const Index tets = mesh.NumberOfTets();
  const Index points = mesh.NumberOfPoints();
  CavityOperator op;
  Index p = InvalidIndex;
  ASSERT_EQ(op.SplitEdge(mesh, a, b, FindTetWithEdge(mesh, a, b), &p), CavityState::Ok);
  EXPECT_EQ(p, points);
  EXPECT_EQ(mesh.NumberOfPoints(), points + 1);
  EXPECT_EQ(op.Tets().size(), 6u);
  EXPECT_EQ(op.NewTets().size(), 12u);
  EXPECT_EQ(mesh.NumberOfTets(), tets + 6);
  EXPECT_TRUE(MeshIsValid(mesh));
  EXPECT_EQ(FindTetWithEdge(mesh, a, b), InvalidIndex); // the edge is gone
  for (const Index t : op.NewTets())
    EXPECT_EQ(std::count(mesh.Tet(t), mesh.Tet(t) + 4, p), 1);
  const Point3 x = mesh.Point(p);
  EXPECT_DOUBLE_EQ(x[0], 0.5);
  EXPECT_DOUBLE_EQ(x[1], 0.5);
  EXPECT_DOUBLE_EQ(x[2], 0.5);
  EXPECT_EQ(op.Counters().applied, 1);
  EXPECT_EQ(op.Counters().tetsCreated - op.Counters().tetsRemoved, 6);
}

TEST(Cavity, SplitEdgeInterpolatesTheMetric)
{
  const int n = 4;
  TetMesh mesh = MakeCube(n, AnalyticMetricKind::CubeLinear);
  const Index a = GridPoint(n, 1, 1, 1), b = GridPoint(n, 2, 2, 2);
  const SymTensor ends[2] = { mesh.Metric(a), mesh.Metric(b) };
  const double w[2] = { 0.5, 0.5 };
  const SymTensor expected = InterpolateLogEuclidean(ends, w, 2);
  const Index tets = mesh.NumberOfTets();
  CavityOperator op;
  Index p = InvalidIndex;
  ASSERT_EQ(op.SplitEdge(mesh, a, b, FindTetWithEdge(mesh, a, b), &p), CavityState::Ok);
  EXPECT_TRUE(MeshIsValid(mesh));
  EXPECT_GE(op.Tets().size(), 6u); // at least the shell
  EXPECT_EQ(mesh.NumberOfTets(),
    tets + static_cast<Index>(op.NewTets().size()) - static_cast<Index>(op.Tets().size()));
  ASSERT_TRUE(mesh.HasMetric());
  const SymTensor m = mesh.Metric(p);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(m[k], expected[k], 1e-9 * std::fabs(expected[XX]));
}

TEST(Cavity, ThousandRandomInsertionsStayValid)
{
  TetMesh mesh = MakeCube(4, AnalyticMetricKind::Uniform);
  const Index tets = mesh.NumberOfTets();
  CavityOperator op;
  const AnalyticMetricKind kind = AnalyticMetricKind::Uniform;
  EXPECT_EQ(InsertRandom(mesh, op, 1000, 11, 0.0, 1.0, &kind, true), 1000);
  EXPECT_EQ(mesh.NumberOfPoints(), 125 + 1000);
  EXPECT_EQ(mesh.NumberOfTets() - tets, op.Counters().tetsCreated - op.Counters().tetsRemoved);
  EXPECT_EQ(op.Counters().applied, 1000);
}

TEST(Cavity, TruncatedCavitiesStayValid)
{
  // maxTets = 1: only the tets that must go (those holding the point), the
  // smallest cavity; the cube-linear metric makes the growth want more.
  CavityOptions options;
  options.maxTets = 1;
  CavityOperator op(options);
  TetMesh mesh = MakeCube(3, AnalyticMetricKind::CubeLinear);
  const AnalyticMetricKind kind = AnalyticMetricKind::CubeLinear;
  EXPECT_EQ(InsertRandom(mesh, op, 200, 13, 0.0, 1.0, &kind, true), 200);
  EXPECT_EQ(op.Counters().tetsRemoved, 200); // random points: one tet each
}

TEST(Cavity, InsertionIsDeterministic)
{
  TetMesh first = MakeCube(3, AnalyticMetricKind::CubeLinear);
  TetMesh second = first;
  const AnalyticMetricKind kind = AnalyticMetricKind::CubeLinear;
  CavityOperator op1, op2;
  InsertRandom(first, op1, 300, 5, 0.0, 1.0, &kind, false);
  InsertRandom(second, op2, 300, 5, 0.0, 1.0, &kind, false);
  EXPECT_TRUE(SameArrays(first, second));
}

TEST(Cavity, DelaunayInTheIdentityMetric)
{
  // Bowyer-Watson on a Delaunay mesh: every new ball is Delaunay, and so is
  // the whole mesh at the end; the correction never has to act.
  TetMesh mesh = MakeIdentityCube(3);
  CavityOperator op;
  std::mt19937_64 rng(3);
  Index start = 0;
  for (int i = 0; i < 300; ++i)
  {
    const Point3 p = RandomPoint(rng, 0.0, 1.0);
    const Index seed = LocateTet(mesh, p.data(), start);
    ASSERT_NE(seed, InvalidIndex);
    ASSERT_EQ(op.InsertPoint(mesh, p, SymTensor{ 1, 1, 1, 0, 0, 0 }, seed), CavityState::Ok);
    for (const Index t : op.NewTets())
      ASSERT_TRUE(EmptyCircumsphere(mesh, t)) << "point " << i << " tet " << t;
    start = op.NewTets().front();
  }
  EXPECT_EQ(op.Counters().correctedTets, 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
      ASSERT_TRUE(EmptyCircumsphere(mesh, t)) << "tet " << t;
  EXPECT_TRUE(MeshIsValid(mesh));
}

TEST(Cavity, DelaunayCriterionIgnoresTheMetricScale)
{
  TetMesh mesh = MakeIdentityCube(4);
  CavityOperator op;
  std::mt19937_64 rng(9);
  for (int i = 0; i < 50; ++i)
  {
    const Point3 p = RandomPoint(rng, 0.0, 1.0);
    const Index seed = LocateTet(mesh, p.data(), 0);
    ASSERT_EQ(op.BuildDelaunayCavity(mesh, p.data(), IsotropicMetric(1.0), seed), CavityState::Ok);
    std::vector<Index> unit = op.Tets();
    ASSERT_EQ(op.BuildDelaunayCavity(mesh, p.data(), IsotropicMetric(1e-3), seed), CavityState::Ok);
    std::vector<Index> fine = op.Tets();
    std::sort(unit.begin(), unit.end());
    std::sort(fine.begin(), fine.end());
    EXPECT_EQ(unit, fine);
  }
}

TEST(Cavity, AnisotropicMetricStretchesTheCavity)
{
  // A metric 100 times finer along z than along x and y sees the cube's
  // circumspheres as flat discs: the cavity differs from the Euclidean one
  // but the result is valid.
  TetMesh mesh = MakeIdentityCube(4);
  const double p[3] = { 0.51, 0.52, 0.53 };
  const Index seed = LocateTet(mesh, p, 0);
  CavityOperator op;
  ASSERT_EQ(op.BuildDelaunayCavity(mesh, p, SymTensor{ 1, 1, 1, 0, 0, 0 }, seed), CavityState::Ok);
  std::vector<Index> euclidean = op.Tets();
  const SymTensor stretch{ 1, 1, 1e4, 0, 0, 0 };
  ASSERT_EQ(op.BuildDelaunayCavity(mesh, p, stretch, seed), CavityState::Ok);
  std::vector<Index> stretched = op.Tets();
  std::sort(euclidean.begin(), euclidean.end());
  std::sort(stretched.begin(), stretched.end());
  EXPECT_NE(stretched, euclidean);
  ASSERT_EQ(op.InsertPoint(mesh, { p[0], p[1], p[2] }, stretch, seed), CavityState::Ok);
  EXPECT_TRUE(MeshIsValid(mesh));
}

TEST(Cavity, StronglyAnisotropicInsertionsStayValid)
{
  // Cube-linear: h_z = 0.001 at z = 0.5 against 0.1 in x and y.
  TetMesh mesh = MakeCube(4, AnalyticMetricKind::CubeLinear);
  CavityOperator op;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.02, 0.98), z(0.45, 0.55);
  Index start = 0;
  for (int i = 0; i < 400; ++i)
  {
    const Point3 p{ u(rng), u(rng), z(rng) };
    const SymTensor m = EvaluateAnalyticMetric(AnalyticMetricKind::CubeLinear, p.data());
    const Index seed = LocateTet(mesh, p.data(), start);
    ASSERT_NE(seed, InvalidIndex);
    ASSERT_EQ(op.InsertPoint(mesh, p, m, seed), CavityState::Ok) << "point " << i;
    ASSERT_TRUE(MeshIsValid(mesh)) << "after point " << i;
    start = op.NewTets().back();
  }
  EXPECT_GT(op.Counters().correctedTets, 0); // the correction did real work
}

TEST(Cavity, LongEdgeSplitsInAnAnisotropicMetricStayValid)
{
  TetMesh mesh = MakeCube(4, AnalyticMetricKind::CubeLinear);
  CavityOperator op;
  std::mt19937_64 rng(4);
  int splits = 0, onSurface = 0;
  for (int i = 0; i < 400; ++i)
  {
    const Index t = static_cast<Index>(rng() % mesh.TetCapacity());
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    int best[2] = { 0, 1 };
    double longest = -1;
    for (int x = 0; x < 4; ++x)
      for (int y = x + 1; y < 4; ++y)
      {
        const double l = EdgeLength(
          mesh.PointPtr(v[x]), mesh.PointPtr(v[y]), mesh.Metric(v[x]), mesh.Metric(v[y]));
        if (l > longest)
        {
          longest = l;
          best[0] = x;
          best[1] = y;
        }
      }
    const Index a = v[best[0]], b = v[best[1]];
    const CavityState state = op.SplitEdge(mesh, a, b, t);
    if (state == CavityState::OnSurface)
    {
      ++onSurface;
      continue;
    }
    ASSERT_EQ(state, CavityState::Ok) << CavityStateName(state);
    ASSERT_TRUE(MeshIsValid(mesh)) << "after split " << i;
    ++splits;
  }
  EXPECT_GT(splits, 100);
  EXPECT_GT(onSurface, 0);
}

TEST(Cavity, ConstrainedFaceIsNeverCrossed)
{
  // n = 4: coordinates are multiples of 1/4, so the points built on the
  // constrained face below are exactly on it.
  const int n = 4;
  TetMesh mesh = MakeCube(n, AnalyticMetricKind::Uniform);
  const Index t = LocateTet(mesh, std::array<double, 3>{ 0.4, 0.45, 0.55 }.data(), 0);
  ASSERT_NE(t, InvalidIndex);
  // An interior face of t, and a point just inside t next to it.
  int f = 0;
  while (mesh.NeighborTet(t, f) == InvalidIndex)
    ++f;
  const Index across = mesh.NeighborTet(t, f);
  const Index* v = mesh.Tet(t);
  const Index fa = v[TetMesh::FaceVertex(f, 0)], fb = v[TetMesh::FaceVertex(f, 1)],
              fc = v[TetMesh::FaceVertex(f, 2)];
  Point3 p{};
  for (int k = 0; k < 3; ++k)
  {
    const double centre = (mesh.PointPtr(fa)[k] + mesh.PointPtr(fb)[k] + mesh.PointPtr(fc)[k]) / 3;
    p[k] = centre + 1e-3 * (mesh.PointPtr(v[f])[k] - centre);
  }
  const SymTensor m = mesh.Metric(fa);
  CavityOperator op;
  // Without the triangle the cavity crosses the face.
  ASSERT_EQ(op.BuildDelaunayCavity(mesh, p.data(), m, t), CavityState::Ok);
  ASSERT_TRUE(std::count(op.Tets().begin(), op.Tets().end(), across));
  EXPECT_FALSE(op.TouchesConstrainedFace());

  mesh.AddTriangle(fa, fb, fc, ConstrainedFaceRef);
  ASSERT_TRUE(MeshIsValid(mesh));
  ASSERT_EQ(op.BuildDelaunayCavity(mesh, p.data(), m, t), CavityState::Ok);
  EXPECT_FALSE(std::count(op.Tets().begin(), op.Tets().end(), across));
  EXPECT_TRUE(op.TouchesConstrainedFace());
  ASSERT_EQ(op.InsertPoint(mesh, p, m, t), CavityState::Ok);
  EXPECT_TRUE(MeshIsValid(mesh));
  EXPECT_EQ(TetsWithFace(mesh, fa, fb, fc), 2);
  EXPECT_TRUE(mesh.IsTetAlive(across));

  // More points around it: the face survives them all.
  std::mt19937_64 rng(8);
  Index start = t;
  for (int i = 0; i < 200; ++i)
  {
    const Point3 q = RandomPoint(rng, 0.25, 0.75);
    const Index seed = LocateTet(mesh, q.data(), start);
    ASSERT_NE(seed, InvalidIndex);
    const CavityState state = op.InsertPoint(mesh, q, m, seed);
    ASSERT_EQ(state, CavityState::Ok) << CavityStateName(state);
    start = op.NewTets().back();
  }
  EXPECT_TRUE(MeshIsValid(mesh));
  EXPECT_EQ(TetsWithFace(mesh, fa, fb, fc), 2);

  // Points exactly on the face, or on its edges, need the face to go.
  const TetMesh before = mesh;
  const Index seedOfEdge = FindTetWithEdge(mesh, fa, fb);
  EXPECT_EQ(op.SplitEdge(mesh, fa, fb, seedOfEdge), CavityState::Constrained);
  Point3 onFace{};
  for (int k = 0; k < 3; ++k)
    onFace[k] =
      0.5 * mesh.PointPtr(fa)[k] + 0.25 * mesh.PointPtr(fb)[k] + 0.25 * mesh.PointPtr(fc)[k];
  const Index seedOfFace = LocateTet(mesh, onFace.data(), start);
  ASSERT_NE(seedOfFace, InvalidIndex);
  EXPECT_EQ(op.InsertPoint(mesh, onFace, m, seedOfFace), CavityState::Constrained);
  EXPECT_TRUE(SameArrays(mesh, before));
}

TEST(Cavity, PieceCutFacesAreConstrained)
{
  // A piece as the partitioner hands it over: the cut faces have no neighbour
  // and carry constrained triangles. Edges on the cut are the interface's.
  const int n = 4;
  const TetMesh whole = MakeCube(n, AnalyticMetricKind::CubeLinear);
  std::vector<char> keep(whole.TetCapacity(), 0);
  for (Index t = 0; t < whole.TetCapacity(); ++t)
  {
    double x = 0;
    for (int k = 0; k < 4; ++k)
      x += whole.PointPtr(whole.Tet(t)[k])[0] / 4;
    keep[t] = x < 0.5;
  }
  TetMesh piece = ExtractTets(whole, keep, nullptr);
  ASSERT_TRUE(MeshIsValid(piece));
  auto local = [&](Index global) {
    return static_cast<Index>(
      std::find(piece.pointGlobalIds.begin(), piece.pointGlobalIds.end(), global) -
      piece.pointGlobalIds.begin());
  };
  const Index a = local(GridPoint(n, 2, 1, 1)), b = local(GridPoint(n, 2, 2, 1));
  CavityOperator op;
  const TetMesh before = piece;
  EXPECT_EQ(op.SplitEdge(piece, a, b, FindTetWithEdge(piece, a, b)), CavityState::Constrained);
  EXPECT_TRUE(SameArrays(piece, before));

  const Index triangles = piece.NumberOfTriangles();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(0.3, 0.5), u(0.05, 0.95);
  bool touched = false;
  Index start = 0;
  for (int i = 0; i < 200; ++i)
  {
    const Point3 p{ ux(rng), u(rng), u(rng) };
    const SymTensor m = EvaluateAnalyticMetric(AnalyticMetricKind::CubeLinear, p.data());
    const Index seed = LocateTet(piece, p.data(), start);
    ASSERT_NE(seed, InvalidIndex);
    ASSERT_EQ(op.InsertPoint(piece, p, m, seed), CavityState::Ok);
    touched = touched || op.TouchesConstrainedFace();
    start = op.NewTets().back();
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(piece.NumberOfTriangles(), triangles);
  EXPECT_TRUE(MeshIsValid(piece));
}

TEST(Cavity, RefusalsLeaveTheMeshUnchanged)
{
  const int n = 4;
  TetMesh mesh = MakeCube(n, AnalyticMetricKind::CubeLinear);
  CavityOperator op;
  const TetMesh before = mesh;
  const SymTensor m = mesh.Metric(0);

  // A boundary edge: the surface step's job.
  const Index a = GridPoint(n, 0, 0, 0), b = GridPoint(n, 1, 0, 0);
  EXPECT_EQ(op.SplitEdge(mesh, a, b, FindTetWithEdge(mesh, a, b)), CavityState::OnSurface);
  // An existing vertex.
  const Index c = GridPoint(n, 2, 2, 2);
  const Point3 x = mesh.Point(c);
  EXPECT_EQ(op.InsertPoint(mesh, x, m, LocateTet(mesh, x.data(), 0)), CavityState::Degenerate);
  // A seed that does not contain the point, an edge not in the seed, a dead seed.
  const Point3 y{ 0.9, 0.9, 0.9 };
  const Point3 low{ 0.1, 0.1, 0.1 };
  EXPECT_EQ(op.InsertPoint(mesh, y, m, LocateTet(mesh, low.data(), 0)), CavityState::Inconsistent);
  EXPECT_EQ(op.SplitEdge(mesh, a, c, 0), CavityState::Inconsistent);
  EXPECT_EQ(op.InsertPoint(mesh, y, SymTensor{ 1, 1, -1, 0, 0, 0 }, LocateTet(mesh, y.data(), 0)),
    CavityState::Inconsistent); // not a metric
  // The shell of an interior edge seen from a point away from it: the shell
  // must go but cannot be reconnected to that point.
  const Index d = GridPoint(n, 1, 1, 1), e = GridPoint(n, 2, 2, 2);
  const double far[3] = { 0.9, 0.1, 0.5 };
  EXPECT_EQ(op.BuildEdgeCavity(mesh, far, m, d, e, FindTetWithEdge(mesh, d, e)),
    CavityState::Blocked);
  EXPECT_TRUE(SameArrays(mesh, before));
  EXPECT_EQ(op.Counters().refused, 6);
  EXPECT_EQ(op.Counters().applied, 0);

  // Reconnect's own guard: an explicit one-tet cavity and a point outside it.
  // Off the Kuhn diagonals, so strictly inside one tet.
  const Point3 q{ 0.3, 0.32, 0.37 };
  const Index t = LocateTet(mesh, q.data(), 0);
  ASSERT_EQ(op.SetCavity(mesh, &t, 1), CavityState::Ok);
  EXPECT_EQ(op.BoundaryFaces().size(), 4u);
  const Index p = mesh.AddPoint({ 0.8, 0.8, 0.8 });
  const TetMesh withPoint = mesh;
  EXPECT_EQ(op.Reconnect(mesh, p), CavityState::Blocked);
  EXPECT_TRUE(SameArrays(mesh, withPoint));
  // A cavity is consumed by a successful Reconnect and refused afterwards.
  const Index inside = mesh.AddPoint(q);
  ASSERT_EQ(op.SetCavity(mesh, &t, 1), CavityState::Ok);
  ASSERT_EQ(op.Reconnect(mesh, inside), CavityState::Ok);
  EXPECT_EQ(op.NewTets().size(), 4u);
  EXPECT_EQ(op.Reconnect(mesh, inside), CavityState::Inconsistent);
}

TEST(Cavity, SetCavityChecksItsInput)
{
  TetMesh mesh = MakeCube(3, AnalyticMetricKind::Uniform);
  CavityOperator op;
  // Two tets far apart are not connected; a repeated tet is refused.
  const Index far[2] = { 0, mesh.TetCapacity() - 1 };
  EXPECT_EQ(op.SetCavity(mesh, far, 2), CavityState::Inconsistent);
  const Index twice[2] = { 0, 0 };
  EXPECT_EQ(op.SetCavity(mesh, twice, 2), CavityState::Inconsistent);
  // A face with a triangle cannot be inside a cavity.
  const Index t = 0;
  const Index n = mesh.NeighborTet(t, 0) != InvalidIndex ? mesh.NeighborTet(t, 0)
                                                         : mesh.NeighborTet(t, 1);
  const Index pair[2] = { t, n };
  EXPECT_EQ(op.SetCavity(mesh, pair, 2), CavityState::Ok);
  const int f = mesh.NeighborTet(t, 0) == n ? 0 : 1;
  const Index* v = mesh.Tet(t);
  mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
    v[TetMesh::FaceVertex(f, 2)], 7);
  EXPECT_EQ(op.SetCavity(mesh, pair, 2), CavityState::Inconsistent);
  EXPECT_EQ(op.Counters().correctedTets, 0);
}

TEST(Cavity, ReconnectingABallSmoothsItsVertex)
{
  // The cavity of a vertex's ball reconnected to the same vertex moved
  // inside the ball: smoothing is the same operator.
  const int n = 3;
  TetMesh mesh = MakeCube(n, AnalyticMetricKind::Uniform);
  const Index c = GridPoint(n, 1, 1, 1);
  std::vector<Index> ball;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (std::count(mesh.Tet(t), mesh.Tet(t) + 4, c))
      ball.push_back(t);
  CavityOperator op;
  ASSERT_EQ(op.SetCavity(mesh, ball.data(), static_cast<Index>(ball.size())), CavityState::Ok);
  mesh.coords[3 * c] += 0.02;
  mesh.coords[3 * c + 1] -= 0.01;
  ASSERT_EQ(op.Reconnect(mesh, c), CavityState::Ok);
  EXPECT_EQ(op.NewTets().size(), op.BoundaryFaces().size());
  EXPECT_EQ(op.NewTets().size(), ball.size()); // one boundary face a tet: opposite c
  EXPECT_EQ(ball.size(), 24u);
  EXPECT_TRUE(MeshIsValid(mesh));
}
