// The remesher: valid conforming output on every case, unit edges on a
// simple metric, boundary and constrained faces preserved, degenerate and bad
// input, abort.
#include "ConformityReport.h"
#include "Interface.h"
#include "KernelTestUtilities.h"
#include "MeshFixtures.h"
#include "Metric.h"
#include "Remesher.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace paraadapt;

using paraadapt_test::SetUniformMetric;
using paraadapt_test::TotalVolume;

namespace
{
/// Every surface triangle of the unit cube lies on one face plane, with the
/// reference of that face (MakeCubeMesh: 1..6 for x=0, x=1, y=0, ...).
void ExpectCubeSurface(const TetMesh& mesh)
{
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s) || mesh.triRefs[s] == ConstrainedFaceRef)
      continue;
    const int ref = mesh.triRefs[s];
    ASSERT_GE(ref, 1);
    const int axis = (ref - 1) / 2;
    const double plane = (ref - 1) % 2;
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(mesh.PointPtr(mesh.Triangle(s)[k])[axis], plane) << "triangle " << s;
  }
}

std::set<std::array<double, 9>> ConstrainedTriangles(const TetMesh& mesh)
{
  std::set<std::array<double, 9>> out;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    if (!mesh.IsTriangleAlive(s) || mesh.triRefs[s] != ConstrainedFaceRef)
      continue;
    std::array<std::array<double, 3>, 3> v;
    for (int k = 0; k < 3; ++k)
      v[k] = mesh.Point(mesh.Triangle(s)[k]);
    std::sort(v.begin(), v.end());
    out.insert({ v[0][0], v[0][1], v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2] });
  }
  return out;
}

ConformityReport Report(const TetMesh& mesh)
{
  return EvaluateConformity(mesh, nullptr, nullptr);
}
} // namespace

TEST(Remesher, UniformMetricGivesUnitEdgesAndKeepsTheCube)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.15);
  const RemeshResult result = Remesh(mesh);
  ASSERT_TRUE(result.ok) << result.error;
  const ConformityReport r = Report(mesh);
  EXPECT_TRUE(r.IsValid()) << r.Format();
  EXPECT_GT(mesh.NumberOfTets(), 1500);
  EXPECT_GT(double(r.lengthUnit) / r.edges, 0.93) << r.Format();
  EXPECT_GT(r.qualityMin, 0.3) << r.Format();
  EXPECT_NEAR(TotalVolume(mesh), 1.0, 1e-12);
  ExpectCubeSurface(mesh);
  // The 8 corners are still vertices.
  int corners = 0;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double* x = mesh.PointPtr(p);
    corners += (x[0] == 0 || x[0] == 1) && (x[1] == 0 || x[1] == 1) && (x[2] == 0 || x[2] == 1);
  }
  EXPECT_EQ(corners, 8);
  ASSERT_FALSE(result.passes.empty());
  EXPECT_GT(result.passes.front().splits + result.passes.front().surfaceSplits, 0);
  // Each pass's sweeps account for its time (renumbering aside), none negative.
  for (const RemeshPassCounts& c : result.passes)
  {
    const double sweeps = c.splitSeconds + c.collapseSeconds + c.swapSeconds + c.smoothSeconds;
    EXPECT_GE(std::min({ c.splitSeconds, c.collapseSeconds, c.swapSeconds, c.smoothSeconds }), 0.0);
    EXPECT_GT(c.splitSeconds, 0.0);
    EXPECT_LE(sweeps, c.seconds) << FormatPassCounts(c);
    // The swap sweep's counts nest: a swap needs a candidate tet, and a tet
    // tries at most its six edges.
    EXPECT_LE(c.swaps, c.swapCandidates) << FormatPassCounts(c);
    EXPECT_LE(c.swapEdgesTried, 6 * c.swapCandidates) << FormatPassCounts(c);
    // A move needs a candidate point.
    EXPECT_LE(c.moves, c.smoothCandidates) << FormatPassCounts(c);
  }
  // A cube this coarse for the metric has poor tets to swap in its first pass.
  EXPECT_GT(result.passes.front().swapCandidates, 0);
  EXPECT_GT(result.passes.front().swapEdgesTried, 0);
  EXPECT_GT(result.passes.front().smoothCandidates, 0);
}

TEST(Remesher, AnisotropicMetricStaysValid)
{
  TetMesh mesh = MakeCubeMesh(3);
  for (int adaptation = 0; adaptation < 2; ++adaptation)
  {
    // A quarter of the metric (an eighth of the complexity): a small, fast case.
    SetAnalyticMetric(mesh, AnalyticMetricKind::CubeLinear, 0.25);
    const RemeshResult result = Remesh(mesh);
    ASSERT_TRUE(result.ok) << result.error;
    const ConformityReport r = Report(mesh);
    ASSERT_TRUE(r.IsValid()) << r.Format();
    EXPECT_NEAR(TotalVolume(mesh), 1.0, 1e-12);
    ExpectCubeSurface(mesh);
  }
}

TEST(Remesher, ConstrainedFacesAreUntouched)
{
  TetMesh mesh = MakeCubeMesh(3);
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.triRefs[s] == 1)
      mesh.triRefs[s] = ConstrainedFaceRef; // the face x = 0
  SetUniformMetric(mesh, 0.12);
  const auto before = ConstrainedTriangles(mesh);
  ASSERT_EQ(before.size(), 18u);
  const RemeshResult result = Remesh(mesh);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_TRUE(Report(mesh).IsValid());
  EXPECT_EQ(ConstrainedTriangles(mesh), before);
  EXPECT_GT(mesh.NumberOfTets(), 1000); // the rest was refined
}

TEST(Remesher, WholeBoundaryConstrainedStillAdaptsTheVolume)
{
  TetMesh mesh = MakeCubeMesh(3);
  for (int& ref : mesh.triRefs)
    ref = ConstrainedFaceRef;
  SetUniformMetric(mesh, 0.15);
  const auto before = ConstrainedTriangles(mesh);
  const Index tets = mesh.NumberOfTets();
  ASSERT_TRUE(Remesh(mesh).ok);
  EXPECT_TRUE(Report(mesh).IsValid());
  EXPECT_EQ(ConstrainedTriangles(mesh), before);
  EXPECT_GT(mesh.NumberOfTets(), tets);
}

TEST(Remesher, FrozenSurfaceKeepsEveryTriangle)
{
  TetMesh mesh = MakeCubeMesh(2);
  SetUniformMetric(mesh, 0.15);
  const Index triangles = mesh.NumberOfTriangles();
  RemeshOptions options;
  options.freezeSurface = true;
  ASSERT_TRUE(Remesh(mesh, options).ok);
  EXPECT_TRUE(Report(mesh).IsValid());
  EXPECT_EQ(mesh.NumberOfTriangles(), triangles);
}

TEST(Remesher, AMeshThatIsAlreadyAdaptedStaysAlmostTheSame)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.15);
  ASSERT_TRUE(Remesh(mesh).ok);
  const Index tets = mesh.NumberOfTets();
  SetUniformMetric(mesh, 0.15);
  const RemeshResult again = Remesh(mesh);
  ASSERT_TRUE(again.ok);
  EXPECT_TRUE(Report(mesh).IsValid());
  EXPECT_NEAR(mesh.NumberOfTets(), tets, 0.1 * tets);
}

TEST(Remesher, AMetricFarCoarserThanTheMeshCoarsens)
{
  TetMesh mesh = MakeCubeMesh(6);
  SetUniformMetric(mesh, 2.0);
  const Index tets = mesh.NumberOfTets();
  ASSERT_TRUE(Remesh(mesh).ok);
  EXPECT_TRUE(Report(mesh).IsValid()) << Report(mesh).Format();
  EXPECT_LT(mesh.NumberOfTets(), tets / 4);
  EXPECT_NEAR(TotalVolume(mesh), 1.0, 1e-12);
  ExpectCubeSurface(mesh);
}

TEST(Remesher, OneTetMesh)
{
  TetMesh mesh;
  for (const Point3& x : { Point3{ 0, 0, 0 }, Point3{ 1, 0, 0 }, Point3{ 0, 1, 0 }, Point3{ 0, 0, 1 } })
    mesh.AddPoint(x);
  mesh.AddTet(0, 1, 2, 3);
  SetUniformMetric(mesh, 0.3);
  const RemeshResult result = Remesh(mesh);
  ASSERT_TRUE(result.ok) << result.error;
  const ConformityReport r = Report(mesh);
  EXPECT_TRUE(r.IsValid()) << r.Format();
  EXPECT_GT(mesh.NumberOfTets(), 10);
  EXPECT_NEAR(TotalVolume(mesh), 1.0 / 6.0, 1e-12);
}

TEST(Remesher, BadInputIsRefusedAndTheMeshIsUntouched)
{
  TetMesh mesh = MakeCubeMesh(2);
  RemeshResult result = Remesh(mesh);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("no metric"), std::string::npos) << result.error;

  SetUniformMetric(mesh, 0.2);
  mesh.metric[6 * 5 + 1] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Index> tetsBefore = mesh.tetVertices;
  result = Remesh(mesh);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("point 5"), std::string::npos) << result.error;
  EXPECT_EQ(mesh.tetVertices, tetsBefore);

  SetUniformMetric(mesh, 0.2);
  mesh.metric[6 * 7 + 0] = -1.0; // not positive definite
  result = Remesh(mesh);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("point 7"), std::string::npos) << result.error;

  SetUniformMetric(mesh, 0.2);
  std::swap(mesh.tetVertices[4 * 3], mesh.tetVertices[4 * 3 + 1]); // tet 3 inverted
  result = Remesh(mesh);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("tet 3"), std::string::npos) << result.error;

  // hmin above hmax would clip every size to hmin: refused.
  SetUniformMetric(mesh, 0.2);
  RemeshOptions crossed;
  crossed.hmin = 0.5;
  crossed.hmax = 0.1;
  const std::vector<Index> beforeCrossed = mesh.tetVertices;
  result = Remesh(mesh, crossed);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("hmin (0.5) is above hmax (0.1)"), std::string::npos) << result.error;
  EXPECT_EQ(mesh.tetVertices, beforeCrossed);

  // A tet given twice: its faces are each shared by three tets, and the
  // error names the first such face and its tets.
  std::swap(mesh.tetVertices[4 * 3], mesh.tetVertices[4 * 3 + 1]);
  const Index* first = mesh.Tet(0);
  const Index copy = mesh.AddTet(first[0], first[1], first[2], first[3]);
  result = Remesh(mesh);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("shared by more than two tets; the first"), std::string::npos)
    << result.error;
  EXPECT_NE(result.error.find(" and " + std::to_string(copy)), std::string::npos) << result.error;
}

TEST(Remesher, AbortLeavesAValidMesh)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.1);
  RemeshOptions options;
  int calls = 0;
  options.progress = [&calls](double) { return ++calls < 2; };
  const RemeshResult result = Remesh(mesh, options);
  ASSERT_TRUE(result.ok);
  EXPECT_TRUE(result.aborted);
  EXPECT_EQ(result.passes.size(), 2u);
  EXPECT_TRUE(Report(mesh).IsValid());
}

TEST(Remesher, GradationBoundsTheSizeGrowth)
{
  // A fine point in a coarse field: graded, its neighbours get finer.
  TetMesh mesh = MakeCubeMesh(4);
  SetUniformMetric(mesh, 1.0);
  const SymTensor fine = IsotropicMetric(0.01);
  std::copy(fine.begin(), fine.end(), mesh.metric.begin() + 6 * 62); // the centre (2,2,2)
  TetMesh graded = mesh;
  GradeMetric(graded, 1.5);
  EXPECT_GT(graded.Metric(61)[XX], 10.0 * mesh.Metric(61)[XX]);
  EXPECT_EQ(graded.Metric(62)[XX], mesh.Metric(62)[XX]);
}

TEST(Remesher, ReadaptingSettlesTheSmoothing)
{
  // Moves of ever smaller gains kept many points of an adapted mesh moving
  // in every pass; with the margin (RemeshOptions::smoothQualityGain) fewer
  // points move in each pass of a re-adaptation. The mean moves per pass
  // after the first, as a fraction of the points, without and with it.
  double moved[2] = { 0.0, 0.0 };
  for (int margin = 0; margin < 2; ++margin)
  {
    RemeshOptions options;
    if (margin == 0)
      options.smoothQualityGain = options.smoothLengthGain = 0.0;
    TetMesh mesh = MakeCubeMesh(3);
    SetUniformMetric(mesh, 0.12);
    ASSERT_TRUE(Remesh(mesh, options).ok);
    SetUniformMetric(mesh, 0.12);
    const RemeshResult again = Remesh(mesh, options);
    ASSERT_TRUE(again.ok);
    EXPECT_TRUE(Report(mesh).IsValid());
    ASSERT_GE(again.passes.size(), 2u);
    std::int64_t moves = 0;
    for (std::size_t i = 1; i < again.passes.size(); ++i)
      moves += again.passes[i].moves;
    moved[margin] = double(moves) / double(again.passes.size() - 1) / mesh.NumberOfPoints();
  }
  // 38 % a pass without the margin, 18 % with it.
  EXPECT_LT(moved[1], 0.25) << "with the margin";
  EXPECT_LT(moved[1], 0.6 * moved[0]) << "without " << moved[0] << ", with " << moved[1];
}

// The shell of a long edge ab (length 2, unit metric) whose ring has one
// vertex 0.59 from the midpoint, closer than insertionDistance (0.6), but
// 0.61 from the point a tenth of the edge towards b: with splitOffset the
// edge is split there, without it the split is refused as too close.
TEST(Remesher, LongEdgeBesideARingVertexIsSplitOffCentre)
{
  for (const double offset : { 0.0, 0.05 })
  {
    SCOPED_TRACE("splitOffset " + std::to_string(offset));
    TetMesh mesh;
    const Index a = mesh.AddPoint({ 0.0, 0.0, 0.0 });
    const Index b = mesh.AddPoint({ 2.0, 0.0, 0.0 });
    const Index ring[4] = { mesh.AddPoint({ 0.9, 0.58, 0.0 }), mesh.AddPoint({ 1.0, 0.0, 0.95 }),
      mesh.AddPoint({ 1.0, -0.95, 0.0 }), mesh.AddPoint({ 1.0, 0.0, -0.95 }) };
    for (int k = 0; k < 4; ++k)
    {
      Index c = ring[k], d = ring[(k + 1) % 4];
      if (TetVolume(mesh.PointPtr(a), mesh.PointPtr(b), mesh.PointPtr(c), mesh.PointPtr(d)) < 0)
        std::swap(c, d);
      mesh.AddTet(a, b, c, d);
    }
    SetUniformMetric(mesh, 1.0);
    RemeshOptions options;
    options.splitOffset = offset;
    options.passes = 1;
    options.splitSweeps = 1;
    options.collapse = options.swap = options.smooth = false;
    options.renumber = false;
    const RemeshResult result = Remesh(mesh, options);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(Report(mesh).IsValid());
    ASSERT_EQ(result.passes.size(), 1u);
    EXPECT_EQ(result.passes[0].splits, offset > 0 ? 1 : 0);
    ASSERT_EQ(mesh.NumberOfPoints(), offset > 0 ? 7 : 6);
    if (offset > 0)
    {
      const double* p = mesh.PointPtr(6); // on ab, a tenth of it past the middle
      EXPECT_DOUBLE_EQ(p[0], 1.1);
      EXPECT_EQ(p[1], 0.0);
      EXPECT_EQ(p[2], 0.0);
    }
  }
}

// The shell of a long edge ab (length 2, unit metric) whose ring has one
// interior vertex c 0.5 from the midpoint: closer than insertionDistance
// (0.6) there and at every offset the edge may try. A fifth point d closes
// c's ball. With splitCollapseClose the edge is split at its midpoint and c
// is collapsed onto the new point; without it, ab and c stay. So they do in
// a first pass with the default splitCollapseCloseAfter, which waits for a
// pass that split few edges.
TEST(Remesher, ACloseInteriorVertexIsCollapsedOntoTheSplitPoint)
{
  for (const int mode : { 0, 1, 2 }) // off, on in every pass, on with its default gate
  {
    const bool enabled = mode == 1;
    SCOPED_TRACE(mode == 0 ? "no splitCollapseClose"
                           : mode == 1 ? "splitCollapseClose in every pass"
                                       : "splitCollapseClose, pass 1 with the default gate");
    TetMesh mesh;
    const Index a = mesh.AddPoint({ 0.0, 0.0, 0.0 });
    const Index b = mesh.AddPoint({ 2.0, 0.0, 0.0 });
    const Index c = mesh.AddPoint({ 1.0, 0.5, 0.0 });
    const Index ring[4] = { c, mesh.AddPoint({ 1.0, 0.0, 0.95 }), mesh.AddPoint({ 1.0, -0.95, 0.0 }),
      mesh.AddPoint({ 1.0, 0.0, -0.95 }) };
    const Index d = mesh.AddPoint({ 1.0, 1.25, 0.0 });
    auto addPositive = [&mesh](Index p, Index q, Index r, Index s) {
      if (TetVolume(mesh.PointPtr(p), mesh.PointPtr(q), mesh.PointPtr(r), mesh.PointPtr(s)) < 0)
        std::swap(r, s);
      mesh.AddTet(p, q, r, s);
    };
    for (int k = 0; k < 4; ++k)
      addPositive(a, b, ring[k], ring[(k + 1) % 4]);
    for (const Index end : { a, b })
      for (const Index r : { ring[1], ring[3] })
        addPositive(d, end, c, r);
    SetUniformMetric(mesh, 1.0);
    RemeshOptions options;
    options.splitCollapseClose = mode != 0;
    if (mode == 1)
      options.splitCollapseCloseAfter = std::numeric_limits<double>::infinity(); // pass 1 too
    options.passes = 1;
    options.splitSweeps = 1;
    options.swap = options.smooth = false;
    options.renumber = false;
    const RemeshResult result = Remesh(mesh, options);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(Report(mesh).IsValid()) << Report(mesh).Format();
    bool usesC = false, hasAB = false;
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
    {
      if (!mesh.IsTetAlive(t))
        continue;
      const Index* v = mesh.Tet(t);
      const bool withA = std::find(v, v + 4, a) != v + 4, withB = std::find(v, v + 4, b) != v + 4;
      for (int k = 0; k < 4; ++k) // by place: a later split may reuse c's index
      {
        const double* x = mesh.PointPtr(v[k]);
        usesC = usesC || (x[0] == 1.0 && x[1] == 0.5 && x[2] == 0.0);
      }
      hasAB = hasAB || (withA && withB);
    }
    EXPECT_EQ(usesC, !enabled);
    EXPECT_EQ(hasAB, !enabled);
  }
}

// The ball of one point p: the 8 tets of the regular octahedron of vertices
// (+-1, 0, 0), (0, +-1, 0), (0, 0, +-1) (corners, which stay), p off its centre
// at (0.4, 0.2, 0.1), in a uniform metric of size 2. Every edge is short (about
// 0.5), so the unit-length target lies far outside the ball and its three steps
// are refused; the mean of the ideal apexes of the 8 faces is the centre, where
// the ball is as good as it gets.
namespace
{
/// The octahedron ball above; returns p.
Index MakePoorOctahedronBall(TetMesh& mesh)
{
  const Index p = mesh.AddPoint({ 0.4, 0.2, 0.1 });
  Index v[6];
  for (int k = 0; k < 6; ++k)
  {
    Point3 x{ 0.0, 0.0, 0.0 };
    x[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
    v[k] = mesh.AddPoint(x);
  }
  for (const int a : { 0, 1 })
    for (const int b : { 2, 3 })
      for (const int c : { 4, 5 })
      {
        Index t[4] = { p, v[a], v[b], v[c] };
        if (TetVolume(mesh.PointPtr(t[0]), mesh.PointPtr(t[1]), mesh.PointPtr(t[2]),
              mesh.PointPtr(t[3])) < 0)
          std::swap(t[2], t[3]);
        mesh.AddTet(t[0], t[1], t[2], t[3]);
      }
  SetUniformMetric(mesh, 2.0);
  return p;
}

/// Smoothing alone, one pass.
RemeshOptions SmoothingOnly()
{
  RemeshOptions options;
  options.insert = options.collapse = options.swap = false;
  options.passes = 1;
  options.renumber = false;
  options.climbQuality = 0.0; // the smoothing's own targets only
  return options;
}
} // namespace

TEST(Remesher, APoorBallWhoseLengthTargetFailsMovesToItsIdealApexes)
{
  for (const bool ideal : { false, true })
  {
    SCOPED_TRACE(ideal ? "ideal apexes" : "no ideal apexes");
    TetMesh mesh;
    const Index p = MakePoorOctahedronBall(mesh);
    const double before = Report(mesh).qualityMin;
    ASSERT_LT(before, 0.5); // below smoothIdealApexQuality: a poor ball
    RemeshOptions options = SmoothingOnly();
    options.smoothIdealApexQuality = ideal ? 0.5 : 0.0;
    const RemeshResult result = Remesh(mesh, options);
    ASSERT_TRUE(result.ok) << result.error;
    const ConformityReport report = Report(mesh);
    EXPECT_TRUE(report.IsValid()) << report.Format();
    ASSERT_EQ(result.passes.size(), 1u);
    EXPECT_EQ(result.passes[0].moves, ideal ? 1 : 0);
    const double* x = mesh.PointPtr(p);
    if (ideal)
    {
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(x[c], 0.0, 1e-12);
      EXPECT_GT(report.qualityMin, 0.8);
    }
    else
    {
      EXPECT_EQ(x[0], 0.4);
      EXPECT_EQ(report.qualityMin, before);
    }
  }
}

// The same ball: p's longest edge, to (-1, 0, 0), is sqrt(2.01) / 2 = 0.709
// long. The ideal apexes are tried only while no edge of p is longer than
// smoothIdealApexLength.
TEST(Remesher, IdealApexesWaitForTheLongEdgesOfThePoint)
{
  for (const double bound : { 0.70, 0.72 })
  {
    SCOPED_TRACE(bound);
    TetMesh mesh;
    const Index p = MakePoorOctahedronBall(mesh);
    RemeshOptions options = SmoothingOnly();
    options.smoothIdealApexLength = bound;
    const RemeshResult result = Remesh(mesh, options);
    ASSERT_TRUE(result.ok) << result.error;
    ASSERT_EQ(result.passes.size(), 1u);
    const bool tried = bound > 0.709;
    EXPECT_EQ(result.passes[0].moves, tried ? 1 : 0);
    EXPECT_EQ(mesh.PointPtr(p)[0] == 0.4, !tried);
  }
}

TEST(Remesher, TheChecksAfterEveryPassFindNothingOnAnAdaptationWithConstrainedFaces)
{
  // A refinement and a coarsening of a cube whose x = 0 face is constrained:
  // splits, collapses, swaps and smoothing all act beside frozen faces.
  for (const double size : { 0.12, 0.6 })
  {
    TetMesh mesh = MakeCubeMesh(4);
    paraadapt_test::SetUniformMetric(mesh, size);
    mesh.BuildAdjacency();
    mesh.AddMissingBoundaryTriangles(1);
    for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    {
      const Index* v = mesh.Triangle(s);
      if (mesh.Point(v[0])[0] == 0.0 && mesh.Point(v[1])[0] == 0.0 && mesh.Point(v[2])[0] == 0.0)
        mesh.triRefs[s] = ConstrainedFaceRef;
    }
    RemeshOptions options;
    options.checkEachPass = true;
    const RemeshResult result = Remesh(mesh, options);
    EXPECT_TRUE(result.ok) << "size " << size << ": " << result.error;
    EXPECT_GE(result.passes.size(), 2u) << "size " << size;
  }
}

// A patch of another reference on a face (the square [0.25, 0.75]^2 of
// z = 1, ref 7): its corners are bends of the ridge that bounds it, so they
// are corners and never move, and the patch keeps its area whether the mesh
// is refined or coarsened (a review found it shrunk to nothing at size 0.5).
TEST(Remesher, ABendInARidgeIsACornerAndThePatchKeepsItsArea)
{
  for (const double size : { 0.1, 0.5 })
  {
    TetMesh mesh = MakeCubeMesh(4);
    const auto inSquare = [&](Index s) {
      const Index* v = mesh.Triangle(s);
      double c[3] = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i)
          c[i] += mesh.PointPtr(v[k])[i] / 3.0;
      return c[2] == 1.0 && c[0] > 0.25 && c[0] < 0.75 && c[1] > 0.25 && c[1] < 0.75;
    };
    for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
      if (mesh.IsTriangleAlive(s) && inSquare(s))
        mesh.triRefs[s] = 7;
    const auto areaOf = [](const TetMesh& m, int ref) {
      double area = 0.0;
      for (Index s = 0; s < m.TriangleCapacity(); ++s)
      {
        if (!m.IsTriangleAlive(s) || m.triRefs[s] != ref)
          continue;
        const double* a = m.PointPtr(m.Triangle(s)[0]);
        const double* b = m.PointPtr(m.Triangle(s)[1]);
        const double* c = m.PointPtr(m.Triangle(s)[2]);
        const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
          u[0] * w[1] - u[1] * w[0] };
        area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      }
      return area;
    };
    ASSERT_NEAR(areaOf(mesh, 7), 0.25, 1e-12);
    SetUniformMetric(mesh, size);
    const RemeshResult result = Remesh(mesh);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(Report(mesh).IsValid());
    EXPECT_NEAR(areaOf(mesh, 7), 0.25, 1e-12) << "size " << size;
    for (const Point3 corner : { Point3{ 0.25, 0.25, 1 }, Point3{ 0.75, 0.25, 1 },
           Point3{ 0.25, 0.75, 1 }, Point3{ 0.75, 0.75, 1 } })
    {
      bool found = false;
      for (Index p = 0; p < mesh.NumberOfPoints() && !found; ++p)
        found = mesh.Point(p) == corner;
      EXPECT_TRUE(found) << "size " << size << ": the patch corner (" << corner[0] << ", "
                         << corner[1] << ") moved or went";
    }
  }
}

// A tent on the face z = 1: its centre lifted by 0.1, so the face folds by
// about 11 degrees at the edges around it, below the ridge angle.
// A fold of any angle is a ridge (SurfaceFeatures.h): the apex is a corner
// and stays, and the volume under the tent is kept, whether the metric
// refines or coarsens. Before, the apex and the fold points slid in the
// plane of one side: the apex moved, and the volume changed by -0.07 % at
// size 0.1 and +0.14 % at size 0.5.
TEST(Remesher, AFoldBelowTheRidgeAngleIsKept)
{
  for (const double size : { 0.1, 0.5 })
  {
    TetMesh mesh = MakeCubeMesh(2);
    const Index apex = 1 + 3 * (1 + 3 * 2); // point (1, 1, 2) of the 3^3 grid
    ASSERT_EQ(mesh.Point(apex), (Point3{ 0.5, 0.5, 1.0 }));
    mesh.coords[3 * apex + 2] = 1.1;
    const double volume = paraadapt_test::TotalVolume(mesh);
    ASSERT_NEAR(volume, 1.0 + 0.1 * 0.75 / 3.0, 1e-12); // its star covers 3/4 of the face
    SetUniformMetric(mesh, size);
    const RemeshResult result = Remesh(mesh);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(Report(mesh).IsValid());
    EXPECT_NEAR(paraadapt_test::TotalVolume(mesh), volume, 1e-12) << "size " << size;
    bool found = false;
    for (Index p = 0; p < mesh.NumberOfPoints() && !found; ++p)
      found = mesh.Point(p) == Point3{ 0.5, 0.5, 1.1 };
    EXPECT_TRUE(found) << "size " << size << ": the apex moved or went";
  }
}

// A cube turned about an oblique axis: its faces are planes whose points are
// coplanar only to rounding. Surface swaps must still happen there (they
// needed exact coplanarity, and the worst tet fell from 0.61 to 0.25), and
// the surface must stay on its planes to rounding.
TEST(Remesher, ARotatedCubeAdaptsAsWellAsAnAlignedOne)
{
  TetMesh mesh = MakeCubeMesh(3);
  const double c = std::cos(0.7), s = std::sin(0.7), k = 1.0 / std::sqrt(3.0);
  const double axis[3] = { k, k, k };
  // Rodrigues' rotation matrix about `axis` by 0.7 rad.
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (i == j ? c : 0.0) + (1 - c) * axis[i] * axis[j];
  r[0][1] -= s * axis[2];
  r[0][2] += s * axis[1];
  r[1][0] += s * axis[2];
  r[1][2] -= s * axis[0];
  r[2][0] -= s * axis[1];
  r[2][1] += s * axis[0];
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const Point3 x = mesh.Point(p);
    for (int i = 0; i < 3; ++i)
      mesh.coords[3 * p + i] = r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2];
  }
  SetUniformMetric(mesh, 0.12);
  const RemeshResult result = Remesh(mesh);
  ASSERT_TRUE(result.ok) << result.error;
  const ConformityReport report = Report(mesh);
  ASSERT_TRUE(report.IsValid()) << report.Format();
  EXPECT_GT(report.qualityMin, 0.5) << report.Format();
  // Each surface triangle on its face's plane: normal R e_axis, offset 0 or 1.
  double worst = 0.0;
  for (Index t = 0; t < mesh.TriangleCapacity(); ++t)
  {
    if (!mesh.IsTriangleAlive(t) || mesh.triRefs[t] < 1)
      continue;
    const int a = (mesh.triRefs[t] - 1) / 2;
    const double offset = (mesh.triRefs[t] - 1) % 2;
    for (int v = 0; v < 3; ++v)
    {
      const double* x = mesh.PointPtr(mesh.Triangle(t)[v]);
      const double along = r[0][a] * x[0] + r[1][a] * x[1] + r[2][a] * x[2];
      worst = std::max(worst, std::fabs(along - offset));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// A turned cube of 6^3 cells coarsened to size 0.5: its edges' lines hold
// only to rounding, and their inner points must still count as ridge points
// (SurfaceFeatures), which may go: 12 are left, one an edge. As corners
// (exact collinearity), 53 of the 60 stayed.
TEST(Remesher, ATurnedCubeCoarsensAlongItsEdges)
{
  TetMesh mesh = MakeCubeMesh(6);
  std::mt19937 rng(11);
  const paraadapt_test::Mat3 r = paraadapt_test::RandomRotation(rng);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const Point3 x = mesh.Point(p);
    for (int i = 0; i < 3; ++i)
      mesh.coords[3 * p + i] = r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2];
  }
  // Points on two of the cube's face planes (in its own frame), corners aside.
  const auto onEdges = [&r](const TetMesh& m)
  {
    int count = 0;
    for (Index p = 0; p < m.NumberOfPoints(); ++p)
    {
      int planes = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double* x = m.PointPtr(p);
        const double u = r[0][a] * x[0] + r[1][a] * x[1] + r[2][a] * x[2];
        planes += std::fabs(u) < 1e-9 || std::fabs(u - 1.0) < 1e-9;
      }
      count += planes == 2;
    }
    return count;
  };
  ASSERT_EQ(onEdges(mesh), 60);
  SetUniformMetric(mesh, 0.5);
  const double volume = TotalVolume(mesh);
  const RemeshResult result = Remesh(mesh);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_TRUE(Report(mesh).IsValid());
  EXPECT_NEAR(TotalVolume(mesh), volume, 1e-12);
  EXPECT_LT(onEdges(mesh), 30) << "on the edges: " << onEdges(mesh);
}

// Two regions (tet refs 1 for x < 0.5, 2 beyond) and no triangle between
// them: the interface is kept as if it were a surface, each region keeps its
// volume, and no triangle the input did not have is added to the output
// (a review found region 1 at 0.431 of 0.5 after a coarsening to size 0.6).
TEST(Remesher, RegionsWithoutTrianglesBetweenThemKeepTheirVolumes)
{
  for (const double size : { 0.1, 0.6 })
  {
    TetMesh mesh = MakeCubeMesh(4);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
    {
      double x = 0.0;
      for (int k = 0; k < 4; ++k)
        x += mesh.PointPtr(mesh.Tet(t)[k])[0] / 4.0;
      mesh.tetRefs[t] = x < 0.5 ? 1 : 2;
    }
    SetUniformMetric(mesh, size);
    const RemeshResult result = Remesh(mesh);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_TRUE(Report(mesh).IsValid());
    double volume[3] = { 0, 0, 0 };
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      if (mesh.IsTetAlive(t))
      {
        const Index* v = mesh.Tet(t);
        volume[mesh.tetRefs[t]] +=
          TetVolume(mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]), mesh.PointPtr(v[3]));
      }
    EXPECT_NEAR(volume[1], 0.5, 1e-12) << "size " << size;
    EXPECT_NEAR(volume[2], 0.5, 1e-12) << "size " << size;
    for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
      if (mesh.IsTriangleAlive(s))
        ASSERT_GE(mesh.triRefs[s], 1) << "a triangle the input did not have";
  }
}

// A cube cut into 12 tets around one interior point pushed towards a corner:
// the climb of the worst tets (RemeshOptions::climbQuality) moves that
// point, alone, up the gradient of its ball's worst quality, and nothing
// else changes (no pass runs).
TEST(Remesher, TheClimbRaisesTheWorstTetOfAPoorBall)
{
  for (const bool climb : { false, true })
  {
    SCOPED_TRACE(climb ? "climb" : "no climb");
    TetMesh mesh;
    Index corner[8];
    for (int k = 0; k < 8; ++k)
      corner[k] = mesh.AddPoint({ double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1) });
    const Index p = mesh.AddPoint({ 0.8, 0.7, 0.65 });
    // The six faces, each as two triangles, joined to p.
    const int faces[6][4] = { { 0, 1, 3, 2 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
      { 0, 2, 6, 4 }, { 1, 3, 7, 5 } };
    for (const auto& f : faces)
      for (const auto& tri :
        { std::array<int, 3>{ f[0], f[1], f[2] }, std::array<int, 3>{ f[0], f[2], f[3] } })
      {
        Index a = corner[tri[0]], b = corner[tri[1]];
        const Index c = corner[tri[2]];
        if (TetVolume(mesh.PointPtr(a), mesh.PointPtr(b), mesh.PointPtr(c), mesh.PointPtr(p)) < 0)
          std::swap(a, b);
        mesh.AddTet(a, b, c, p);
      }
    SetUniformMetric(mesh, 1.0);
    const double before = Report(mesh).qualityMin;
    RemeshOptions options;
    options.passes = 0;
    options.renumber = false;
    options.climbQuality = climb ? 0.9 : 0.0;
    const RemeshResult result = Remesh(mesh, options);
    ASSERT_TRUE(result.ok) << result.error;
    const ConformityReport after = Report(mesh);
    EXPECT_TRUE(after.IsValid());
    ASSERT_EQ(mesh.NumberOfTets(), 12);
    for (int k = 0; k < 8; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(mesh.PointPtr(corner[k])[c], double((k >> c) & 1)) << "corner " << k;
    if (!climb)
      EXPECT_EQ(after.qualityMin, before);
    else
    {
      // 0.44 before; 0.76 with p at the centre, where the climb takes it.
      EXPECT_GT(after.qualityMin, 0.7) << "before " << before;
      const double* x = mesh.PointPtr(p);
      EXPECT_LT(std::fabs(x[0] - 0.5) + std::fabs(x[1] - 0.5) + std::fabs(x[2] - 0.5), 0.01);
    }
  }
}
