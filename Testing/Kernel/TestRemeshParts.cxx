// RemeshParts: each part remeshed on its own, the faces between parts kept,
// the whole put back together valid; on a cube and on random cases
// (RandomCases.h) with random partitions.
//
// PARAADAPT_RANDOM_CASES=N (default 12) and PARAADAPT_RANDOM_FIRST=K choose
// the seeds of the random test.
#include "ConformityReport.h"
#include "Interface.h"
#include "KernelTestUtilities.h"
#include "MeshFixtures.h"
#include "Partition.h"
#include "RandomCases.h"
#include "RemeshParts.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <vector>

using namespace paraadapt;
using namespace paraadapt_test;

namespace
{
using Face = std::array<double, 9>;

/// The faces between tets of two different parts, as sorted coordinate
/// triples. Needs adjacency.
std::set<Face> FacesBetweenParts(const TetMesh& mesh, const std::vector<int>& part)
{
  std::set<Face> out;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    for (int f = 0; f < 4; ++f)
    {
      const Index u = mesh.NeighborTet(t, f);
      if (u == InvalidIndex || part[u] == part[t])
        continue;
      std::array<std::array<double, 3>, 3> x;
      for (int k = 0; k < 3; ++k)
      {
        const double* p = mesh.PointPtr(mesh.Tet(t)[TetMesh::FaceVertex(f, k)]);
        x[k] = { p[0], p[1], p[2] };
      }
      std::sort(x.begin(), x.end());
      out.insert({ x[0][0], x[0][1], x[0][2], x[1][0], x[1][1], x[1][2], x[2][0], x[2][1],
        x[2][2] });
    }
  }
  return out;
}

/// A cube of n^3 cells at size h, cut into four parts by the quadrants of x
/// and y, numbered 3, 5, 9, 11 (not densely, as a user's array may be); its
/// point ids are 100 + the point's index.
TetMesh QuadrantCube(int n, double h, std::vector<int>& part)
{
  TetMesh mesh = MakeCubeMesh(n);
  SetUniformMetric(mesh, h);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.pointGlobalIds.push_back(100 + p);
  mesh.BuildAdjacency();
  part.assign(mesh.TetCapacity(), 0);
  const int values[4] = { 3, 5, 9, 11 };
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Point3 c = Centroid(mesh, t);
    part[t] = values[(c[0] < 0.5 ? 0 : 1) + (c[1] < 0.5 ? 0 : 2)];
  }
  return mesh;
}
} // namespace

TEST(RemeshParts, TheFacesBetweenPartsAndEachPartsVolumeAreKept)
{
  std::vector<int> part;
  TetMesh mesh = QuadrantCube(4, 0.12, part);
  const std::set<Face> cuts = FacesBetweenParts(mesh, part);
  const std::map<int, double> volumes = VolumesBy(mesh, part);
  const TetMesh input = mesh;
  const PartsRemeshResult result = RemeshParts(mesh, part);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(result.partValues, (std::vector<int>{ 3, 5, 9, 11 }));
  ASSERT_EQ(result.parts.size(), 4u);
  EXPECT_GT(mesh.NumberOfTets(), 4 * result.inputTets); // the parts did refine
  ASSERT_EQ(result.partOfTet.size(), static_cast<std::size_t>(mesh.NumberOfTets()));
  ASSERT_EQ(result.partOfTriangle.size(), static_cast<std::size_t>(mesh.TriangleCapacity()));
  for (const int p : result.partOfTriangle)
    EXPECT_NE(p, -1);

  const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
  ASSERT_TRUE(report.IsValid()) << report.Format();
  EXPECT_GT(double(report.lengthUnit) / double(report.edges), 0.8);
  // The faces between parts are those of the input, and nothing else is.
  EXPECT_EQ(FacesBetweenParts(mesh, result.partOfTet), cuts);
  EXPECT_TRUE(SameVolumes(volumes, VolumesBy(mesh, result.partOfTet), 0.0, 1e-12)) << "parts";
  // Only the boundary has triangles: the cuts' are gone.
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    EXPECT_GE(mesh.triRefs[s], 0) << "triangle " << s;
  // Input points keep their ids (once each), new ones have -1; the points
  // of the cuts have not moved.
  std::set<GlobalId> ids;
  Index fresh = 0;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const GlobalId id = mesh.pointGlobalIds[p];
    if (id < 0)
      ++fresh;
    else
    {
      ASSERT_GE(id, 100);
      ASSERT_LT(id, 100 + input.NumberOfPoints());
      EXPECT_TRUE(ids.insert(id).second) << "id " << id << " twice";
      const double* x = mesh.PointPtr(p);
      const double* y = input.PointPtr(static_cast<Index>(id - 100));
      if (std::abs(x[0] - 0.5) < 1e-15 || std::abs(x[1] - 0.5) < 1e-15)
        EXPECT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "point " << id;
    }
  }
  EXPECT_EQ(fresh + Index(ids.size()), mesh.NumberOfPoints());
  EXPECT_GT(fresh, 0);
}

TEST(RemeshParts, TwoThreadsMakeTheMeshOfOne)
{
  std::vector<int> part;
  TetMesh one = QuadrantCube(3, 0.15, part);
  TetMesh two = one;
  ASSERT_TRUE(RemeshParts(one, part, RemeshOptions(), 1).ok);
  ASSERT_TRUE(RemeshParts(two, part, RemeshOptions(), 2).ok);
  EXPECT_EQ(one.coords, two.coords);
  EXPECT_EQ(one.tetVertices, two.tetVertices);
  EXPECT_EQ(one.triVertices, two.triVertices);
  EXPECT_EQ(one.pointGlobalIds, two.pointGlobalIds);
}

TEST(RemeshParts, OnePartIsTheRemesherAlone)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.2);
  TetMesh alone = mesh;
  const PartsRemeshResult result =
    RemeshParts(mesh, std::vector<int>(mesh.TetCapacity(), 0));
  ASSERT_TRUE(result.ok) << result.error;
  ASSERT_TRUE(Remesh(alone).ok);
  EXPECT_EQ(mesh.NumberOfTets(), alone.NumberOfTets());
  EXPECT_EQ(mesh.NumberOfPoints(), alone.NumberOfPoints());
  EXPECT_NEAR(TotalVolume(mesh), 1.0, 1e-12);
}

TEST(RemeshParts, BadPartsAreRefusedAndTheMeshIsLeftAsItWas)
{
  std::vector<int> part;
  TetMesh mesh = QuadrantCube(2, 0.2, part);
  const TetMesh before = mesh;
  part[5] = -1;
  part[7] = -2;
  PartsRemeshResult result = RemeshParts(mesh, part);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("tet 5 has part -1"), std::string::npos) << result.error;
  EXPECT_EQ(mesh.coords, before.coords);
  EXPECT_EQ(mesh.tetVertices, before.tetVertices);

  result = RemeshParts(mesh, std::vector<int>(3, 0));
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("3 values for"), std::string::npos) << result.error;

  // A part the remesher refuses (a metric that is not SPD) names the part.
  part.assign(mesh.TetCapacity(), 1);
  mesh.metric[0] = -1.0;
  result = RemeshParts(mesh, part);
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.error.rfind("part 1: ", 0), 0u) << result.error;
  EXPECT_EQ(mesh.tetVertices, before.tetVertices);
}

TEST(RemeshParts, ConstrainedTrianglesOnTheCutsStay)
{
  // A user's constrained triangles on the faces between two parts (and so
  // on both parts' boundary) must come out once, as they went in.
  std::vector<int> part;
  TetMesh mesh = QuadrantCube(4, 0.15, part);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    for (int f = 0; f < 4; ++f)
    {
      const Index u = mesh.NeighborTet(t, f);
      if (u == InvalidIndex || part[t] != 3 || part[u] != 5)
        continue;
      const Index* v = mesh.Tet(t);
      mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
        v[TetMesh::FaceVertex(f, 2)], ConstrainedFaceRef);
    }
  const auto constrained = Triangles(mesh, true);
  ASSERT_FALSE(constrained.empty());
  const Index triangles = mesh.NumberOfTriangles();
  const PartsRemeshResult result = RemeshParts(mesh, part, RemeshOptions(), 2);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(Triangles(mesh, true), constrained);
  Index constrainedOut = 0;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    constrainedOut += mesh.triRefs[s] == ConstrainedFaceRef;
  EXPECT_EQ(constrainedOut, Index(constrained.size())); // once each
  EXPECT_GT(mesh.NumberOfTriangles(), triangles / 2);
  const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
  EXPECT_TRUE(report.IsValid()) << report.Format();
}

TEST(RemeshParts, AStopFromProgressStopsEveryPart)
{
  std::vector<int> part;
  TetMesh mesh = QuadrantCube(3, 0.1, part);
  RemeshOptions options;
  int calls = 0;
  double last = -1.0;
  bool rising = true;
  options.progress = [&](double fraction)
  {
    rising = rising && fraction >= last;
    last = fraction;
    return ++calls < 3;
  };
  const PartsRemeshResult result = RemeshParts(mesh, part, options, 2);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_TRUE(result.aborted);
  EXPECT_TRUE(rising);
  for (const RemeshResult& r : result.parts)
    EXPECT_LE(r.passes.size(), 3u);
  EXPECT_TRUE(EvaluateConformity(mesh, nullptr, nullptr).IsValid());
}

TEST(RemeshPartsRandomCases, EveryCaseEndsValidWithItsCutsVolumesAndConstraintsKept)
{
  for (const unsigned k : RandomSeeds(12))
  {
    RandomCase c = MakeRandomCase(k);
    std::mt19937 rng(7919u * k + 11u);
    TetMesh& mesh = c.mesh;
    mesh.BuildAdjacency();
    // The parts: Hilbert blocks (cut only, so perhaps disconnected), or tets
    // dealt at random (most faces then between parts), numbered sparsely.
    const int parts = std::uniform_int_distribution<int>(1, 5)(rng);
    const bool dealt = Chance(rng, 0.3);
    std::vector<int> part(mesh.TetCapacity(), 0);
    if (dealt)
      for (int& p : part)
        p = std::uniform_int_distribution<int>(0, parts - 1)(rng);
    else
    {
      PartitionResult cut;
      ASSERT_TRUE(CutTets(mesh, std::vector<double>(mesh.TetCapacity(), 1.0),
        std::min<int>(parts, mesh.NumberOfTets()), PartitionMethod::Hilbert, cut))
        << cut.error;
      part = cut.part;
    }
    for (int& p : part)
      p = 4 * p + 1;
    const int threads = std::uniform_int_distribution<int>(1, 2)(rng);
    SCOPED_TRACE(c.what + "; " + std::to_string(parts) + (dealt ? " dealt" : " Hilbert") +
      " parts, " + std::to_string(threads) + " threads");
    const std::set<Face> cuts = FacesBetweenParts(mesh, part);
    const std::map<int, double> volumes = VolumesBy(mesh, part);
    const std::map<int, double> regions = RegionVolumes(mesh);
    const auto constrained = Triangles(mesh, true);
    const auto surface = Triangles(mesh, false);
    const PartsRemeshResult result = RemeshParts(mesh, part, c.options, threads);
    ASSERT_TRUE(result.ok) << result.error;
    const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
    ASSERT_TRUE(report.IsValid()) << report.Format();
    EXPECT_EQ(FacesBetweenParts(mesh, result.partOfTet), cuts);
    EXPECT_TRUE(SameVolumes(volumes, VolumesBy(mesh, result.partOfTet), 1e-9)) << "parts";
    EXPECT_TRUE(SameVolumes(regions, RegionVolumes(mesh), 1e-9)) << "regions";
    EXPECT_EQ(Triangles(mesh, true), constrained);
    if (c.options.freezeSurface)
      EXPECT_EQ(Triangles(mesh, false), surface);
  }
}
