// Interface tets of a partition, extraction of tet subsets as closed meshes
// with constrained faces, and the shrinking of the interface over levels.
#include "ConformityReport.h"
#include "Hilbert.h"
#include "Interface.h"
#include "MeshFixtures.h"
#include "Metric.h"
#include "Partition.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <set>

using namespace paraadapt;

namespace
{
/// Hilbert-renumbered cube with adjacency and a uniform metric of size 1/n.
TetMesh PreparedCube(int n)
{
  TetMesh mesh = MakeCubeMesh(n);
  HilbertRenumber(mesh);
  mesh.BuildAdjacency();
  const SymTensor m = IsotropicMetric(1.0 / n);
  mesh.metric.clear();
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.metric.insert(mesh.metric.end(), m.begin(), m.end());
  return mesh;
}

using paraadapt_test::Centroid;

/// Part 0 for x < 1/2, part 1 beyond.
std::vector<int> HalvesInX(const TetMesh& mesh)
{
  std::vector<int> part(mesh.TetCapacity(), -1);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
      part[t] = Centroid(mesh, t)[0] < 0.5 ? 0 : 1;
  return part;
}

Index CountTrianglesWithRef(const TetMesh& mesh, int ref)
{
  Index count = 0;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    count += mesh.IsTriangleAlive(s) && mesh.triRefs[s] == ref;
  return count;
}

/// Faces between a flagged and an unflagged live tet of `mesh`.
Index CountCutFaces(const TetMesh& mesh, const std::vector<char>& keep)
{
  Index count = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t) || !keep[t])
      continue;
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      count += n != InvalidIndex && !keep[n];
    }
  }
  return count;
}

void ExpectValidMesh(const TetMesh& mesh)
{
  ASSERT_TRUE(mesh.HasAdjacency());
  const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
  EXPECT_TRUE(report.IsValid()) << report.Format();
  EXPECT_EQ(report.tets, mesh.NumberOfTets());
}

/// Each tet of `piece` has, through the global ids, the vertices of its source.
void ExpectSameTets(const TetMesh& source, const TetMesh& piece, const std::vector<Index>& oldTet)
{
  ASSERT_EQ(oldTet.size(), std::size_t(piece.NumberOfTets()));
  for (Index i = 0; i < piece.NumberOfTets(); ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      const Index q = piece.Tet(i)[k];
      const GlobalId g = piece.pointGlobalIds[q];
      const GlobalId expected = source.pointGlobalIds.empty()
        ? source.Tet(oldTet[i])[k]
        : source.pointGlobalIds[source.Tet(oldTet[i])[k]];
      ASSERT_EQ(g, expected) << "tet " << i << " vertex " << k;
      for (int d = 0; d < 3; ++d)
        ASSERT_EQ(piece.PointPtr(q)[d], source.PointPtr(source.Tet(oldTet[i])[k])[d]);
    }
    EXPECT_EQ(piece.tetRefs[i], source.tetRefs[oldTet[i]]);
  }
}
} // namespace

TEST(Interface, PlaneCutKeepsTheTetsTouchingThePlane)
{
  const TetMesh mesh = PreparedCube(8);
  const std::vector<char> keep = InterfaceTets(mesh, HalvesInX(mesh));
  Index kept = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    bool touches = false;
    for (int k = 0; k < 4; ++k)
      touches = touches || mesh.PointPtr(mesh.Tet(t)[k])[0] == 0.5;
    EXPECT_EQ(bool(keep[t]), touches) << "tet " << t;
    kept += keep[t];
  }
  // Every tet of the two cell layers x in [3/8, 5/8] has a vertex on the plane.
  EXPECT_EQ(kept, 6 * 2 * 8 * 8);
}

TEST(Interface, ExtractedSidesAreValidAndComplementary)
{
  const TetMesh mesh = PreparedCube(8);
  const std::vector<char> keep = InterfaceTets(mesh, HalvesInX(mesh));
  std::vector<char> rest(keep.size());
  for (std::size_t t = 0; t < keep.size(); ++t)
    rest[t] = !keep[t];

  std::vector<Index> oldInterface, oldCompleted;
  const TetMesh interfaceMesh = ExtractTets(mesh, keep, &oldInterface);
  const TetMesh completed = ExtractTets(mesh, rest, &oldCompleted, -7);
  ExpectValidMesh(interfaceMesh);
  ExpectValidMesh(completed);
  EXPECT_EQ(interfaceMesh.NumberOfTets() + completed.NumberOfTets(), mesh.NumberOfTets());
  ExpectSameTets(mesh, interfaceMesh, oldInterface);
  ExpectSameTets(mesh, completed, oldCompleted);

  // The cut: x = 3/8 and x = 5/8, 2 * 8^2 faces each, seen from both sides.
  const Index cut = CountCutFaces(mesh, keep);
  EXPECT_EQ(cut, 2 * 2 * 8 * 8);
  EXPECT_EQ(CountTrianglesWithRef(interfaceMesh, ConstrainedFaceRef), cut);
  EXPECT_EQ(CountTrianglesWithRef(completed, -7), cut);
  EXPECT_EQ(CountTrianglesWithRef(completed, ConstrainedFaceRef), 0);
  // Every boundary triangle of the cube lies on exactly one side.
  EXPECT_EQ(interfaceMesh.NumberOfTriangles() - cut + completed.NumberOfTriangles() - cut,
    mesh.NumberOfTriangles());
  for (int ref = 1; ref <= 6; ++ref)
    EXPECT_EQ(CountTrianglesWithRef(interfaceMesh, ref) + CountTrianglesWithRef(completed, ref),
      CountTrianglesWithRef(mesh, ref))
      << "ref " << ref;

  // Points: only the used ones, in the source's order, metric carried.
  std::set<Index> used;
  for (const Index t : oldInterface)
    used.insert(mesh.Tet(t), mesh.Tet(t) + 4);
  ASSERT_EQ(std::size_t(interfaceMesh.NumberOfPoints()), used.size());
  EXPECT_TRUE(std::is_sorted(
    interfaceMesh.pointGlobalIds.begin(), interfaceMesh.pointGlobalIds.end()));
  EXPECT_TRUE(interfaceMesh.HasMetric());
  EXPECT_EQ(interfaceMesh.Metric(0), mesh.Metric(0));
}

TEST(Interface, SourceGlobalIdsAreCarried)
{
  TetMesh mesh = PreparedCube(4);
  mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.pointGlobalIds[p] = 1000 + 3 * GlobalId(p);
  std::vector<Index> oldTet;
  const TetMesh piece = ExtractTets(mesh, InterfaceTets(mesh, HalvesInX(mesh)), &oldTet);
  ExpectSameTets(mesh, piece, oldTet);
  EXPECT_GE(piece.pointGlobalIds[0], 1000);
}

TEST(Interface, SplitByInterfaceGivesBothSides)
{
  const TetMesh mesh = PreparedCube(10);
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(
    mesh, std::vector<double>(mesh.TetCapacity(), 1.0), 8, PartitionMethod::Hilbert, r));
  TetMesh interfaceMesh, completed;
  SplitByInterface(mesh, r.part, interfaceMesh, completed);
  ExpectValidMesh(interfaceMesh);
  ExpectValidMesh(completed);
  const std::vector<char> keep = InterfaceTets(mesh, r.part);
  EXPECT_EQ(interfaceMesh.NumberOfTets(), std::accumulate(keep.begin(), keep.end(), Index(0)));
  EXPECT_EQ(interfaceMesh.NumberOfTets() + completed.NumberOfTets(), mesh.NumberOfTets());
  const Index cut = CountCutFaces(mesh, keep);
  EXPECT_GT(cut, 0);
  EXPECT_EQ(CountTrianglesWithRef(interfaceMesh, ConstrainedFaceRef), cut);
  EXPECT_EQ(CountTrianglesWithRef(completed, ConstrainedFaceRef), cut);

  // The global ids of both sides cover every source point; shared ones are
  // exactly the points of the cut.
  std::set<GlobalId> a(interfaceMesh.pointGlobalIds.begin(), interfaceMesh.pointGlobalIds.end());
  std::set<GlobalId> b(completed.pointGlobalIds.begin(), completed.pointGlobalIds.end());
  std::set<GlobalId> all = a;
  all.insert(b.begin(), b.end());
  EXPECT_EQ(all.size(), std::size_t(mesh.NumberOfPoints()));
  std::set<GlobalId> cutPoints;
  for (Index s = 0; s < interfaceMesh.TriangleCapacity(); ++s)
    if (interfaceMesh.triRefs[s] == ConstrainedFaceRef)
      for (int k = 0; k < 3; ++k)
        cutPoints.insert(interfaceMesh.pointGlobalIds[interfaceMesh.Triangle(s)[k]]);
  std::vector<GlobalId> shared;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(shared));
  EXPECT_EQ(shared, std::vector<GlobalId>(cutPoints.begin(), cutPoints.end()));
}

TEST(Interface, HolesAndEmptySelections)
{
  TetMesh mesh = PreparedCube(4);
  mesh.RemoveTet(10);
  mesh.RemoveTet(11);
  std::vector<int> part = HalvesInX(mesh);
  EXPECT_EQ(part[10], -1);
  const std::vector<char> keep = InterfaceTets(mesh, part);
  EXPECT_EQ(keep[10], 0);
  std::vector<char> all(mesh.TetCapacity(), 1); // holes flagged too: still skipped
  const TetMesh copy = ExtractTets(mesh, all, nullptr);
  EXPECT_EQ(copy.NumberOfTets(), mesh.NumberOfTets());
  EXPECT_EQ(CountTrianglesWithRef(copy, ConstrainedFaceRef), 0);

  const TetMesh none = ExtractTets(mesh, std::vector<char>(mesh.TetCapacity(), 0), nullptr);
  EXPECT_EQ(none.NumberOfTets(), 0);
  EXPECT_EQ(none.NumberOfPoints(), 0);
  EXPECT_EQ(none.NumberOfTriangles(), 0);

  // One part only: no interface.
  const std::vector<char> single = InterfaceTets(mesh, std::vector<int>(mesh.TetCapacity(), 0));
  EXPECT_EQ(std::count(single.begin(), single.end(), 1), 0);

  EXPECT_THROW(InterfaceTets(mesh, std::vector<int>(3, 0)), std::invalid_argument);
  EXPECT_THROW(ExtractTets(mesh, std::vector<char>(3, 1), nullptr), std::invalid_argument);
  TetMesh noAdjacency = MakeCubeMesh(2);
  EXPECT_THROW(ExtractTets(noAdjacency, std::vector<char>(noAdjacency.TetCapacity(), 1), nullptr),
    std::invalid_argument);
}

// A source triangle whose 3 points are kept but that is no face of a kept tet
// is dropped: here the boundary triangles of a cell whose tets are dropped
// while their neighbours keep all the points.
TEST(Interface, SurfaceTrianglesMustBeAFaceOfAKeptTet)
{
  TetMesh mesh = MakeCubeMesh(1); // 6 tets, 12 boundary triangles
  mesh.BuildAdjacency();
  for (Index drop = 0; drop < 6; ++drop)
  {
    std::vector<char> keep(6, 1);
    keep[drop] = 0;
    const TetMesh piece = ExtractTets(mesh, keep, nullptr);
    EXPECT_EQ(piece.NumberOfPoints(), 8); // the 5 other tets use every corner
    Index boundaryFaces = 0;
    for (int f = 0; f < 4; ++f)
      boundaryFaces += mesh.NeighborTet(drop, f) == InvalidIndex;
    EXPECT_EQ(piece.NumberOfTriangles() - CountTrianglesWithRef(piece, ConstrainedFaceRef),
      12 - boundaryFaces);
    EXPECT_EQ(CountTrianglesWithRef(piece, ConstrainedFaceRef), 4 - boundaryFaces);
    const ConformityReport report = [&] {
      TetMesh withMetric = piece;
      withMetric.metric.assign(6 * 8, 0.0);
      for (int p = 0; p < 8; ++p)
        for (int d = 0; d < 3; ++d)
          withMetric.metric[6 * p + d] = 1.0;
      return EvaluateConformity(withMetric, nullptr, nullptr);
    }();
    EXPECT_TRUE(report.IsValid()) << report.Format();
  }
}

// Figure 1: the interface shrinks level after level (Hilbert at level 1,
// BFS with restart after).
TEST(Interface, InterfaceShrinksOverLevels)
{
  for (const int parts : { 8, 32 })
  {
    SCOPED_TRACE(std::to_string(parts) + " parts");
    TetMesh level = PreparedCube(24);
    std::vector<Index> sizes{ level.NumberOfTets() };
    for (int k = 1; k <= 3 && level.NumberOfTets() >= parts; ++k)
    {
      PartitionResult r;
      const PartitionMethod method =
        k == 1 ? PartitionMethod::Hilbert : PartitionMethod::BFSRestart;
      ASSERT_TRUE(PartitionTets(
        level, std::vector<double>(level.TetCapacity(), 1.0), parts, method, r))
        << r.error;
      TetMesh next, completed;
      SplitByInterface(level, r.part, next, completed);
      ExpectValidMesh(next);
      ExpectValidMesh(completed);
      level = std::move(next);
      sizes.push_back(level.NumberOfTets());
    }
    ASSERT_EQ(sizes.size(), 4u);
    EXPECT_LT(sizes[1], sizes[0]);
    EXPECT_LT(sizes[2], sizes[1]) << "level 2 interface not smaller";
    EXPECT_LT(sizes[3], sizes[2]) << "level 3 interface not smaller";
  }
}

TEST(Interface, ExtractTetPartsEqualsExtractTetsPerPart)
{
  // A cube with its boundary triangles, a dead tet and a triangle on a cut,
  // in five parts along x, one of them empty, and tets of no part (-1).
  TetMesh mesh = PreparedCube(5);
  mesh.AddMissingBoundaryTriangles(3);
  mesh.RemoveTet(7);
  std::vector<int> part(mesh.TetCapacity(), -1);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      const double x = Centroid(mesh, t)[0];
      part[t] = x < 0.1 ? -1 : x < 0.4 ? 0 : x < 0.7 ? 1 : 3; // part 2 stays empty
    }
  [&mesh, &part]
  {
    // A surface triangle on the 0-1 cut: both sides must carry it.
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      for (int f = 0; f < 4 && mesh.IsTetAlive(t) && part[t] == 0; ++f)
      {
        const Index n = mesh.NeighborTet(t, f);
        if (n == InvalidIndex || part[n] != 1)
          continue;
        const Index* v = mesh.Tet(t);
        mesh.AddTriangle(v[TetMesh::FaceVertex(f, 0)], v[TetMesh::FaceVertex(f, 1)],
          v[TetMesh::FaceVertex(f, 2)], 9);
        return;
      }
  }();
  const int parts = 4;
  const std::vector<TetMesh> pieces = ExtractTetParts(mesh, part, parts, -5);
  ASSERT_EQ(pieces.size(), std::size_t(parts));
  Index tets = 0;
  for (int k = 0; k < parts; ++k)
  {
    std::vector<char> keep(mesh.TetCapacity(), 0);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      keep[t] = mesh.IsTetAlive(t) && part[t] == k;
    const TetMesh expected = ExtractTets(mesh, keep, nullptr, -5);
    const TetMesh& got = pieces[k];
    EXPECT_EQ(got.coords, expected.coords) << "part " << k;
    EXPECT_EQ(got.metric, expected.metric) << "part " << k;
    EXPECT_EQ(got.pointGlobalIds, expected.pointGlobalIds) << "part " << k;
    EXPECT_EQ(got.tetVertices, expected.tetVertices) << "part " << k;
    EXPECT_EQ(got.tetRefs, expected.tetRefs) << "part " << k;
    EXPECT_EQ(got.tetNeighbors, expected.tetNeighbors) << "part " << k;
    EXPECT_EQ(got.triVertices, expected.triVertices) << "part " << k;
    EXPECT_EQ(got.triRefs, expected.triRefs) << "part " << k;
    tets += got.NumberOfTets();
    if (k == 2)
      EXPECT_EQ(got.NumberOfTets(), 0);
    else
      EXPECT_GT(got.NumberOfTriangles(), 0) << "part " << k;
  }
  Index kept = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    kept += mesh.IsTetAlive(t) && part[t] >= 0;
  EXPECT_EQ(tets, kept);
  EXPECT_EQ(CountTrianglesWithRef(pieces[0], 9), 1);
  EXPECT_EQ(CountTrianglesWithRef(pieces[1], 9), 1);
  EXPECT_THROW(ExtractTetParts(mesh, std::vector<int>(3, 0), 2, -5), std::invalid_argument);
}

// The extracted meshes' links are taken from the source's: they must be the
// links that matching the faces again gives, for the split's two sides and
// for every part, on a mesh with a hole and the boundary triangles.
TEST(Interface, ExtractedLinksAreThoseOfMatchingTheFaces)
{
  TetMesh mesh = PreparedCube(6);
  mesh.AddMissingBoundaryTriangles(3);
  mesh.RemoveTet(11);
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(mesh, std::vector<double>(mesh.TetCapacity(), 1.0), 5,
    PartitionMethod::Hilbert, r)) << r.error;
  TetMesh interfaceMesh, completed;
  SplitByInterface(mesh, r.part, interfaceMesh, completed);
  std::vector<const TetMesh*> meshes = { &interfaceMesh, &completed };
  const std::vector<TetMesh> pieces = ExtractTetParts(mesh, r.part, 5, ConstrainedFaceRef);
  for (const TetMesh& piece : pieces)
    meshes.push_back(&piece);
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    ASSERT_TRUE(meshes[i]->HasAdjacency()) << "mesh " << i;
    TetMesh rebuilt = *meshes[i];
    EXPECT_EQ(rebuilt.BuildAdjacency(), 0) << "mesh " << i;
    EXPECT_GT(meshes[i]->NumberOfTets(), 0) << "mesh " << i;
    EXPECT_EQ(meshes[i]->tetNeighbors, rebuilt.tetNeighbors) << "mesh " << i;
  }
}
