// The remesher's working state: renumbering between passes keeps the mesh,
// its adjacency, the point kinds, the triangle index and the memos, and
// drops the removed points.
#include "AnalyticMetric.h"
#include "Hilbert.h"
#include "Interface.h"
#include "KernelTestUtilities.h"
#include "MeshFixtures.h"
#include "RemeshState.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace paraadapt;

namespace
{
using Coords = std::array<double, 3>;

std::set<std::array<Coords, 4>> TetsByCoordinates(const TetMesh& mesh)
{
  std::set<std::array<Coords, 4>> out;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      std::array<Coords, 4> v;
      for (int k = 0; k < 4; ++k)
        v[k] = mesh.Point(mesh.Tet(t)[k]);
      std::sort(v.begin(), v.end());
      out.insert(v);
    }
  return out;
}

/// A 3^3 cube with its boundary triangles: the face z = 1 a cut of the
/// parallel loop, x = 0 constrained for good, the rest ordinary surface.
TetMesh CubeWithACut()
{
  TetMesh mesh = MakeCubeMesh(3);
  paraadapt_test::SetUniformMetric(mesh, 0.25);
  mesh.BuildAdjacency();
  mesh.AddMissingBoundaryTriangles(1);
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const Index* v = mesh.Triangle(s);
    bool z1 = true, x0 = true;
    for (int k = 0; k < 3; ++k)
    {
      z1 = z1 && mesh.Point(v[k])[2] == 1.0;
      x0 = x0 && mesh.Point(v[k])[0] == 0.0;
    }
    if (z1)
      mesh.triRefs[s] = CutFaceRef;
    else if (x0)
      mesh.triRefs[s] = ConstrainedFaceRef;
  }
  return mesh;
}

std::map<Coords, Index> PointIds(const TetMesh& mesh)
{
  std::map<Coords, Index> out;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    out[mesh.Point(p)] = p;
  return out;
}
} // namespace

TEST(RemeshState, RenumberKeepsTheMeshAndItsStateAndDropsRemovedPoints)
{
  TetMesh mesh = MakeCubeMesh(4);
  paraadapt_test::SetUniformMetric(mesh, 0.25);
  // Scrambled points and a few holes: the renumbering has work to do.
  std::vector<Index> shuffle(mesh.NumberOfPoints());
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::mt19937 rng(7);
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  RenumberPoints(mesh, shuffle);
  ASSERT_EQ(mesh.BuildAdjacency(), 0);
  RemeshOptions options;
  RemeshState state(mesh, options);
  state.Start();
  const std::set<std::array<Coords, 4>> tetsBefore = TetsByCoordinates(mesh);
  std::map<Coords, PointKind> kindsBefore;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    kindsBefore[mesh.Point(p)] = state.Features.Kind(p);
  // An unused point marked removed, as a collapse leaves it.
  const Index removed = mesh.AddPoint({ 0.5, 0.5, 0.5001 });
  state.NotePoint(removed, PointKind::Removed, 0);
  // A memo on an edge and a flag on a tet, identified by coordinates.
  const Index t0 = 17;
  const Index a = mesh.Tet(t0)[0], b = mesh.Tet(t0)[1];
  const Coords xa = mesh.Point(a), xb = mesh.Point(b);
  std::array<Coords, 4> tetCoords;
  for (int k = 0; k < 4; ++k)
    tetCoords[k] = mesh.Point(mesh.Tet(t0)[k]);
  std::sort(tetCoords.begin(), tetCoords.end());
  state.NoteRefused(state.SplitRefused, a, b);
  state.NoteTetLengths(t0, RemeshState::NoLongEdge);
  ASSERT_TRUE(state.KnownRefused(state.SplitRefused, a, b));
  ASSERT_TRUE(state.TetLengthsKnown(t0, RemeshState::NoLongEdge));
  const Index points = mesh.NumberOfPoints();

  state.Renumber();

  EXPECT_EQ(mesh.NumberOfPoints(), points - 1) << "the removed point is dropped";
  EXPECT_EQ(TetsByCoordinates(mesh), tetsBefore);
  // Along the Hilbert curve.
  const std::vector<std::uint64_t> keys = HilbertKeys(mesh.coords);
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
  // Tets by smallest vertex.
  for (Index t = 1; t < mesh.TetCapacity(); ++t)
    ASSERT_LE(*std::min_element(mesh.Tet(t - 1), mesh.Tet(t - 1) + 4),
      *std::min_element(mesh.Tet(t), mesh.Tet(t) + 4));
  // The carried adjacency is the one the mesh has.
  TetMesh rebuilt = mesh;
  ASSERT_EQ(rebuilt.BuildAdjacency(), 0);
  EXPECT_EQ(rebuilt.tetNeighbors, mesh.tetNeighbors);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const Index t = state.PointTet[p];
    ASSERT_TRUE(t >= 0 && t < mesh.TetCapacity() && mesh.IsTetAlive(t));
    const Index* v = mesh.Tet(t);
    ASSERT_TRUE(std::find(v, v + 4, p) != v + 4) << "point " << p;
    EXPECT_EQ(state.Features.Kind(p), kindsBefore.at(mesh.Point(p))) << "point " << p;
  }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.IsTriangleAlive(s))
    {
      const Index* v = mesh.Triangle(s);
      EXPECT_EQ(state.TriangleOn(v[2], v[0], v[1]), s) << "triangle " << s;
    }
  // The memo follows its edge, the flag its tet.
  const std::map<Coords, Index> ids = PointIds(mesh);
  EXPECT_TRUE(state.KnownRefused(state.SplitRefused, ids.at(xa), ids.at(xb)));
  Index memoTet = InvalidIndex;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    std::array<Coords, 4> c;
    for (int k = 0; k < 4; ++k)
      c[k] = mesh.Point(mesh.Tet(t)[k]);
    std::sort(c.begin(), c.end());
    if (c == tetCoords)
      memoTet = t;
  }
  ASSERT_NE(memoTet, InvalidIndex);
  EXPECT_TRUE(state.TetLengthsKnown(memoTet, RemeshState::NoLongEdge));
  EXPECT_FALSE(state.TetLengthsKnown(memoTet == 0 ? 1 : 0, RemeshState::NoLongEdge));
}

TEST(RemeshState, FrozenEdgesAreTheConstrainedTrianglesEdgesBeforeAndAfterRenumbering)
{
  TetMesh mesh = MakeCubeMesh(3);
  paraadapt_test::SetUniformMetric(mesh, 0.25);
  ASSERT_EQ(mesh.BuildAdjacency(), 0);
  mesh.AddMissingBoundaryTriangles(1);
  // The face x = 0 constrained, the others ordinary surface.
  using Edge = std::pair<Coords, Coords>;
  auto edgeOf = [&mesh](Index a, Index b) {
    const Coords x = mesh.Point(a), y = mesh.Point(b);
    return x < y ? Edge(x, y) : Edge(y, x);
  };
  std::set<Edge> constrained;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const Index* v = mesh.Triangle(s);
    if (mesh.Point(v[0])[0] == 0.0 && mesh.Point(v[1])[0] == 0.0 && mesh.Point(v[2])[0] == 0.0)
    {
      mesh.triRefs[s] = ConstrainedFaceRef;
      for (int k = 0; k < 3; ++k)
        constrained.insert(edgeOf(v[k], v[(k + 1) % 3]));
    }
  }
  ASSERT_FALSE(constrained.empty());
  RemeshOptions options;
  RemeshState state(mesh, options);
  state.Start();
  auto check = [&](const char* when) {
    std::size_t frozen = 0;
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
    {
      if (!mesh.IsTetAlive(t))
        continue;
      const Index* v = mesh.Tet(t);
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
        {
          const bool expected = constrained.count(edgeOf(v[i], v[j])) != 0;
          ASSERT_EQ(state.IsFrozenEdge(v[i], v[j]), expected) << when;
          ASSERT_EQ(state.IsFrozenEdge(v[j], v[i]), expected) << when;
          frozen += expected;
        }
    }
    EXPECT_GT(frozen, 0u) << when;
  };
  check("after Start");
  state.Renumber();
  check("after Renumber");
}

TEST(RemeshState, OnCutMarksThePointsOfCutTrianglesBeforeAndAfterRenumbering)
{
  TetMesh mesh = CubeWithACut();
  std::set<Coords> onCut;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.triRefs[s] == CutFaceRef)
      for (int k = 0; k < 3; ++k)
        onCut.insert(mesh.Point(mesh.Triangle(s)[k]));
  ASSERT_EQ(onCut.size(), 16u);
  RemeshOptions options;
  RemeshState state(mesh, options);
  state.Start();
  auto check = [&](const char* when) {
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
      ASSERT_EQ(state.IsOnCut(p), onCut.count(mesh.Point(p)) != 0) << when;
  };
  check("after Start");
  state.Renumber();
  check("after Renumber");
  EXPECT_FALSE(state.IsOnCut(mesh.NumberOfPoints())) << "a point added later";
}

TEST(RemeshState, TetsWithAPointOnACutAreLeftToTheNextLevelFromTheSecondPass)
{
  TetMesh mesh = CubeWithACut();
  RemeshOptions options;
  RemeshState state(mesh, options);
  state.Start();
  std::size_t left = 0, kept = 0;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index* v = mesh.Tet(t);
    bool touchesCut = false;
    for (int k = 0; k < 4; ++k)
      touchesCut = touchesCut || mesh.Point(v[k])[2] == 1.0;
    state.Pass = 1; // the first pass still refines around the cut
    EXPECT_FALSE(state.LeftToNextLevel(t)) << "tet " << t;
    state.Pass = 2;
    EXPECT_EQ(state.LeftToNextLevel(t), touchesCut) << "tet " << t;
    (touchesCut ? left : kept) += 1;
  }
  EXPECT_GT(left, 0u);
  EXPECT_GT(kept, 0u);

  // Faces constrained for good are not cuts: nothing there goes anywhere.
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (mesh.triRefs[s] == CutFaceRef)
      mesh.triRefs[s] = ConstrainedFaceRef;
  RemeshState uncut(mesh, options);
  uncut.Start();
  uncut.Pass = 5;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    EXPECT_FALSE(uncut.LeftToNextLevel(t)) << "tet " << t;
}

TEST(RemeshState, CheckTopologyPassesAValidMeshAndNamesTheFirstDefect)
{
  TetMesh mesh = CubeWithACut();
  RemeshOptions options;
  options.checkEachPass = true; // Start keeps the constrained faces
  RemeshState state(mesh, options);
  state.Start();
  EXPECT_EQ(state.CheckTopology(), "");
  // An inverted tet: two vertices swapped, with the links of their opposite
  // faces, so that only the orientation is wrong.
  const auto flip = [&mesh](Index t)
  {
    Index* v = mesh.tetVertices.data() + 4 * t;
    Index* n = mesh.tetNeighbors.data() + 4 * t;
    std::swap(v[0], v[1]);
    std::swap(n[0], n[1]);
    for (int f = 0; f < 2; ++f)
      if (n[f] != InvalidIndex)
        mesh.tetNeighbors[n[f]] = 4 * t + f;
  };
  flip(5);
  EXPECT_EQ(state.CheckTopology(), "tet 5: not positive (exact orientation)");
  flip(5);
  EXPECT_EQ(state.CheckTopology(), "");
  // A neighbour link that the neighbour does not return.
  Index face = -1;
  for (int f = 0; f < 4 && face < 0; ++f)
    if (mesh.tetNeighbors[4 * 5 + f] != InvalidIndex)
      face = f;
  ASSERT_GE(face, 0);
  const Index link = mesh.tetNeighbors[4 * 5 + face];
  mesh.tetNeighbors[4 * 5 + face] = InvalidIndex;
  EXPECT_NE(state.CheckTopology().find("tet 5: a boundary face without a triangle"),
    std::string::npos)
    << state.CheckTopology();
  mesh.tetNeighbors[4 * 5 + face] = link;
  EXPECT_EQ(state.CheckTopology(), "");
  // A second triangle on a face that has one (as when a level's cut runs
  // along an internal triangle): the index keeps one of the two, and both
  // are valid.
  Index ordinary = -1;
  for (Index s = 0; s < mesh.TriangleCapacity() && ordinary < 0; ++s)
    if (mesh.IsTriangleAlive(s) && !IsConstrainedRef(mesh.triRefs[s]))
      ordinary = s;
  ASSERT_GE(ordinary, 0);
  const std::array<Index, 3> twin{ mesh.Triangle(ordinary)[0], mesh.Triangle(ordinary)[1],
    mesh.Triangle(ordinary)[2] };
  state.Cavity.AddTriangle(mesh, twin[0], twin[1], twin[2], mesh.triRefs[ordinary]);
  EXPECT_EQ(state.CheckTopology(), "");
  // A constrained point moved.
  Index frozen = -1;
  for (Index s = 0; s < mesh.TriangleCapacity() && frozen < 0; ++s)
    if (mesh.triRefs[s] == ConstrainedFaceRef)
      frozen = mesh.Triangle(s)[0];
  ASSERT_GE(frozen, 0);
  mesh.coords[3 * frozen + 1] += 1e-9;
  EXPECT_EQ(state.CheckTopology(), "the constrained faces changed");
}

// The collapse's link condition marks points with two stamps taken in turn
// and needs the second above the first: a sweep during which the point
// stamps wrap around must collapse what a sweep without the wrap does (before
// the fix, a wrap between the two stamps refused valid collapses and left
// marks above the stamp).
TEST(RemeshState, ACollapseSweepAcrossTheStampWrapDoesWhatOneWithoutItDoes)
{
  TetMesh base = MakeCubeMesh(8);
  const AnalyticMetricKind kind = AnalyticMetricKind::CubeLinear;
  SetAnalyticMetric(base, kind, ComplexityScaleFactor(kind, 3000));
  RemeshOptions adapt;
  adapt.passes = 3;
  ASSERT_TRUE(Remesh(base, adapt).ok);
  SetAnalyticMetric(base, kind, 1.3 * ComplexityScaleFactor(kind, 3000)); // short edges to collapse
  std::int64_t reference = -1;
  for (std::uint32_t k = 0; k < 100; ++k)
  {
    TetMesh mesh = base;
    RemeshOptions options;
    RemeshState state(mesh, options);
    state.Start();
    if (k > 0)
      state.PointStamp = 0xFFFFFFFFu - k; // wraps at the k-th stamp of the sweep
    const std::int64_t collapses = CollapseShortEdges(state);
    if (k == 0)
    {
      reference = collapses;
      ASSERT_GT(reference, 0);
      continue;
    }
    ASSERT_EQ(collapses, reference) << "wrap at stamp " << k;
    for (const std::uint32_t mark : state.PointMark)
      ASSERT_LE(mark, state.PointStamp) << "wrap at stamp " << k;
    ASSERT_EQ(state.CheckTopology(), "") << "wrap at stamp " << k;
  }
}
