// Work-balanced partitioning (Hilbert, BFS, BFS with restart), the
// connected-components correction and the interface face count.
#include "ConnectedComponents.h"
#include "Hilbert.h"
#include "Interface.h"
#include "MeshFixtures.h"
#include "Partition.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

using namespace paraadapt;

namespace
{
const PartitionMethod AllMethods[] = { PartitionMethod::Hilbert, PartitionMethod::BFS,
  PartitionMethod::BFSRestart, PartitionMethod::BFSRestartHilbert };

/// The cube of the brief: Hilbert-renumbered, adjacency built.
TetMesh PreparedCube(int n)
{
  TetMesh mesh = MakeCubeMesh(n);
  HilbertRenumber(mesh);
  mesh.BuildAdjacency();
  return mesh;
}

/// Two (or more) cubes of side 1 side by side along x with a gap of 1:
/// disjoint connected components. Adjacency not built, not renumbered.
TetMesh DisjointCubes(int n, int copies)
{
  const TetMesh cube = MakeCubeMesh(n);
  TetMesh mesh;
  for (int c = 0; c < copies; ++c)
  {
    const Index offset = mesh.NumberOfPoints();
    for (Index p = 0; p < cube.NumberOfPoints(); ++p)
    {
      const double* x = cube.PointPtr(p);
      mesh.AddPoint({ x[0] + 2.0 * c, x[1], x[2] });
    }
    for (Index t = 0; t < cube.TetCapacity(); ++t)
    {
      const Index* v = cube.Tet(t);
      mesh.AddTet(v[0] + offset, v[1] + offset, v[2] + offset, v[3] + offset);
    }
  }
  return mesh;
}

using paraadapt_test::Centroid;

std::vector<double> UnitWork(const TetMesh& mesh)
{
  return std::vector<double>(mesh.TetCapacity(), 1.0);
}

/// The interface mesh (level 2) of PreparedCube(n) cut into `parts` by
/// Hilbert: thin sheets whose breadth-first fronts leave stray pieces.
TetMesh InterfaceOfCube(int n, int parts)
{
  const TetMesh cube = PreparedCube(n);
  PartitionResult level1;
  EXPECT_TRUE(PartitionTets(cube, UnitWork(cube), parts, PartitionMethod::Hilbert, level1));
  TetMesh interfaceMesh, completed;
  SplitByInterface(cube, level1.part, interfaceMesh, completed);
  return interfaceMesh;
}

double Imbalance(const std::vector<double>& partWork)
{
  const double total = std::accumulate(partWork.begin(), partWork.end(), 0.0);
  return *std::max_element(partWork.begin(), partWork.end()) / (total / partWork.size());
}

/// Checks every invariant a partition result must satisfy whatever the method.
void ExpectValidResult(const TetMesh& mesh, const std::vector<double>& work, int parts,
  const PartitionResult& r)
{
  ASSERT_EQ(r.part.size(), std::size_t(mesh.TetCapacity()));
  std::vector<Index> tets(parts, 0);
  std::vector<double> partWork(parts, 0.0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
    {
      EXPECT_EQ(r.part[t], -1) << "hole " << t;
      continue;
    }
    ASSERT_GE(r.part[t], 0) << "tet " << t;
    ASSERT_LT(r.part[t], parts) << "tet " << t;
    ++tets[r.part[t]];
    partWork[r.part[t]] += r.unitWork ? 1.0 : work[t];
  }
  for (int p = 0; p < parts; ++p)
  {
    EXPECT_GT(tets[p], 0) << "part " << p << " is empty";
    EXPECT_NEAR(partWork[p], r.partWork[p], 1e-9 * (1 + partWork[p])) << "part " << p;
    EXPECT_LE(r.componentsAfter[p], r.componentsBefore[p]) << "part " << p;
    EXPECT_GE(r.componentsAfter[p], 1) << "part " << p;
  }
  EXPECT_EQ(ComponentsPerPart(mesh, r.part, parts), r.componentsAfter);
}

/// Interface faces per part by brute force: faces keyed by their sorted
/// vertices in a map, independent of the adjacency.
std::vector<std::int64_t> BruteInterfaceFaces(
  const TetMesh& mesh, const std::vector<int>& part, int parts)
{
  std::map<std::array<Index, 3>, std::vector<int>> faces;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      std::array<Index, 3> key;
      for (int k = 0; k < 3; ++k)
        key[k] = mesh.Tet(t)[TetMesh::FaceVertex(f, k)];
      std::sort(key.begin(), key.end());
      faces[key].push_back(part[t]);
    }
  }
  std::vector<std::int64_t> counts(parts, 0);
  for (const auto& face : faces)
  {
    if (face.second.size() == 2 && face.second[0] != face.second[1])
    {
      ++counts[face.second[0]];
      ++counts[face.second[1]];
    }
  }
  return counts;
}
} // namespace

TEST(Partition, MethodNamesRoundTrip)
{
  for (const PartitionMethod m : AllMethods)
  {
    PartitionMethod parsed = m == PartitionMethod::BFS ? PartitionMethod::Hilbert
                                                       : PartitionMethod::BFS;
    EXPECT_TRUE(ParsePartitionMethod(PartitionMethodName(m), parsed));
    EXPECT_EQ(parsed, m);
  }
  PartitionMethod kept = PartitionMethod::BFSRestart;
  EXPECT_FALSE(ParsePartitionMethod("bfs", kept));
  EXPECT_FALSE(ParsePartitionMethod("", kept));
  EXPECT_EQ(kept, PartitionMethod::BFSRestart);
  EXPECT_STREQ(PartitionMethodName(PartitionMethod::BFSRestart), "BFSRestart");
}

TEST(Partition, TetsByMinVertexIsAStableCountingSort)
{
  const TetMesh mesh = PreparedCube(5);
  const std::vector<Index> order = TetsByMinVertex(mesh);
  ASSERT_EQ(order.size(), std::size_t(mesh.NumberOfTets()));
  auto minVertex = [&](Index t) { return *std::min_element(mesh.Tet(t), mesh.Tet(t) + 4); };
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    const Index a = minVertex(order[i - 1]), b = minVertex(order[i]);
    EXPECT_TRUE(a < b || (a == b && order[i - 1] < order[i])) << "position " << i;
  }
}

// 6 * 26^3 = 105,456 tets: the brief's 10^5-tet balance check, 8 to 64 parts.
// Every cut is balanced. The correction keeps Hilbert blocks balanced (they
// are connected but for a few tets); breadth-first cuts leave pockets behind,
// mostly in the last parts (§2.2: "except the last one(s)"), and moving whole
// pockets to a neighbour unbalances them: measured max/mean after the
// correction, BFS 2.3-7.2, BFSRestart 1.10-1.29, Hilbert <= 1.011. The
// paper's ranking holds: restarted fronts stay far better balanced than one
// front (Figure 4).
// BalanceParts then brings every method within 1.02 (PartitionBalance.h).
TEST(Partition, UniformWorkIsBalancedByEveryMethod)
{
  const TetMesh mesh = PreparedCube(26);
  const std::vector<double> work = UnitWork(mesh);
  for (const int parts : { 8, 16, 32, 64 })
  {
    std::map<PartitionMethod, double> corrected;
    for (const PartitionMethod method : AllMethods)
    {
      SCOPED_TRACE(std::string(PartitionMethodName(method)) + " " + std::to_string(parts));
      PartitionResult r;
      ASSERT_TRUE(PartitionTets(mesh, work, parts, method, r)) << r.error;
      EXPECT_FALSE(r.unitWork);
      ExpectValidResult(mesh, work, parts, r);
      EXPECT_LE(Imbalance(r.cutWork), 1.02);
      corrected[method] = Imbalance(r.correctedWork);
      EXPECT_LE(Imbalance(r.partWork), 1.02);
      if (method != PartitionMethod::BFS)
      {
        // Hilbert blocks and restarted fronts come out connected on the cube.
        EXPECT_EQ(r.componentsAfter, std::vector<int>(parts, 1));
      }
    }
    EXPECT_LE(corrected[PartitionMethod::Hilbert], 1.02) << parts << " parts";
    EXPECT_LT(corrected[PartitionMethod::BFSRestart], corrected[PartitionMethod::BFS])
      << parts << " parts";
  }
}

// The cut of a partition: CutTets is PartitionTets without the correction.
TEST(Partition, CutIsThePartitionBeforeCorrection)
{
  const TetMesh mesh = PreparedCube(10);
  for (const PartitionMethod method : AllMethods)
  {
    PartitionResult cut, full;
    ASSERT_TRUE(CutTets(mesh, UnitWork(mesh), 8, method, cut));
    ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 8, method, full));
    EXPECT_TRUE(cut.componentsBefore.empty());
    EXPECT_EQ(cut.cutWork, full.cutWork);
    EXPECT_EQ(cut.partWork, cut.cutWork);
    EXPECT_EQ(ComponentsPerPart(mesh, cut.part, 8), full.componentsBefore);
    // Contiguous runs of the order: every part's work is within one tet of the mean.
    for (const double w : cut.cutWork)
      EXPECT_NEAR(w, mesh.NumberOfTets() / 8.0, 1.0);
  }
}

// A FIFO front assigns tets by non-decreasing distance from the root: the
// cut's parts are layers of face distance around the root tet.
TEST(Partition, BreadthFirstPartsAreLayers)
{
  const TetMesh mesh = PreparedCube(16);
  const int parts = 8;
  PartitionResult r;
  ASSERT_TRUE(CutTets(mesh, UnitWork(mesh), parts, PartitionMethod::BFS, r)) << r.error;

  const Index root = TetsByMinVertex(mesh)[0];
  std::vector<int> distance(mesh.TetCapacity(), -1);
  std::vector<Index> front{ root };
  distance[root] = 0;
  for (std::size_t h = 0; h < front.size(); ++h)
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(front[h], f);
      if (n != InvalidIndex && distance[n] < 0)
      {
        distance[n] = distance[front[h]] + 1;
        front.push_back(n);
      }
    }
  std::vector<int> lo(parts, std::numeric_limits<int>::max()), hi(parts, -1);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    lo[r.part[t]] = std::min(lo[r.part[t]], distance[t]);
    hi[r.part[t]] = std::max(hi[r.part[t]], distance[t]);
  }
  EXPECT_EQ(lo[0], 0);
  for (int p = 0; p + 1 < parts; ++p)
    EXPECT_LE(hi[p], lo[p + 1]) << "parts " << p << " and " << p + 1 << " overlap in distance";
  // The first part holds the root's ball, the last the far corner.
  EXPECT_EQ(r.part[root], 0);
}

TEST(Partition, LinearWorkIsBalanced)
{
  const TetMesh mesh = PreparedCube(20);
  std::vector<double> work(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    work[t] = 1.0 + 9.0 * Centroid(mesh, t)[1]; // grows with y, from 1 to 10
  for (const PartitionMethod method : AllMethods)
  {
    SCOPED_TRACE(PartitionMethodName(method));
    PartitionResult r;
    ASSERT_TRUE(PartitionTets(mesh, work, 16, method, r)) << r.error;
    ExpectValidResult(mesh, work, 16, r);
    EXPECT_LE(Imbalance(r.cutWork), 1.02);
    if (method == PartitionMethod::Hilbert)
      EXPECT_LE(Imbalance(r.partWork), 1.02);
    // Equal work, unequal counts: the parts at large y hold fewer tets.
    std::vector<Index> tets(16, 0);
    for (const int p : r.part)
      ++tets[p];
    EXPECT_GT(*std::max_element(tets.begin(), tets.end()),
      1.5 * *std::min_element(tets.begin(), tets.end()));
  }
}

TEST(Partition, ZeroWorkFallsBackToUnitWork)
{
  const TetMesh mesh = PreparedCube(8);
  const std::vector<double> zero(mesh.TetCapacity(), 0.0);
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(mesh, zero, 6, PartitionMethod::Hilbert, r)) << r.error;
  EXPECT_TRUE(r.unitWork);
  ExpectValidResult(mesh, zero, 6, r);
  EXPECT_DOUBLE_EQ(std::accumulate(r.partWork.begin(), r.partWork.end(), 0.0),
    double(mesh.NumberOfTets()));
  EXPECT_LE(Imbalance(r.partWork), 1.02);
}

// Work of exactly 1 is cut by counting tets, without reading the array; work
// of 2 everywhere takes the array's path, whose sums are the same numbers
// doubled (exactly: a power of 2), so both must give the same parts.
TEST(Partition, WorkOfOnesCutsAsTheArrayPathDoes)
{
  const TetMesh mesh = PreparedCube(12);
  const std::vector<double> ones(mesh.TetCapacity(), 1.0), twos(mesh.TetCapacity(), 2.0),
    zeros(mesh.TetCapacity(), 0.0);
  bool balanced = false; // the balancing's moves are compared too
  for (const PartitionMethod method : AllMethods)
  {
    SCOPED_TRACE(PartitionMethodName(method));
    PartitionResult byOnes, byTwos, byZeros;
    ASSERT_TRUE(PartitionTets(mesh, ones, 16, method, byOnes)) << byOnes.error;
    ASSERT_TRUE(PartitionTets(mesh, twos, 16, method, byTwos)) << byTwos.error;
    ASSERT_TRUE(PartitionTets(mesh, zeros, 16, method, byZeros)) << byZeros.error;
    EXPECT_FALSE(byOnes.unitWork);
    EXPECT_EQ(byOnes.part, byTwos.part);
    EXPECT_EQ(byOnes.part, byZeros.part);
    ASSERT_EQ(byOnes.partWork.size(), byTwos.partWork.size());
    for (std::size_t p = 0; p < byOnes.partWork.size(); ++p)
      EXPECT_EQ(2.0 * byOnes.partWork[p], byTwos.partWork[p]) << "part " << p;
    EXPECT_EQ(byOnes.balance.movedTets, byTwos.balance.movedTets);
    balanced = balanced || byOnes.balance.movedTets > 0;
    ExpectValidResult(mesh, ones, 16, byOnes);
  }
  EXPECT_TRUE(balanced);
}

TEST(Partition, EveryPartGetsATetEvenWithOneHeavyTet)
{
  const TetMesh mesh = PreparedCube(2); // 48 tets
  std::vector<double> work(mesh.TetCapacity(), 1.0);
  work[TetsByMinVertex(mesh)[3]] = 1e6; // spans many thresholds
  for (const PartitionMethod method : AllMethods)
  {
    SCOPED_TRACE(PartitionMethodName(method));
    for (const int parts : { 2, 10, 47, 48 })
    {
      PartitionResult r;
      ASSERT_TRUE(PartitionTets(mesh, work, parts, method, r)) << r.error;
      ExpectValidResult(mesh, work, parts, r);
    }
  }
}

TEST(Partition, SinglePartTakesEverything)
{
  const TetMesh mesh = PreparedCube(4);
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 1, PartitionMethod::BFSRestart, r));
  EXPECT_TRUE(std::all_of(r.part.begin(), r.part.end(), [](int p) { return p == 0; }));
  EXPECT_EQ(r.componentsBefore, std::vector<int>{ 1 });
  EXPECT_EQ(r.componentsAfter, std::vector<int>{ 1 });
}

TEST(Partition, HolesAreSkipped)
{
  TetMesh mesh = PreparedCube(6);
  for (const Index t : { 0, 7, 100, 500 })
    mesh.RemoveTet(t);
  const std::vector<double> work = UnitWork(mesh);
  for (const PartitionMethod method : AllMethods)
  {
    PartitionResult r;
    ASSERT_TRUE(PartitionTets(mesh, work, 7, method, r)) << r.error;
    ExpectValidResult(mesh, work, 7, r);
  }
}

TEST(Partition, IsDeterministic)
{
  const TetMesh mesh = PreparedCube(10);
  for (const PartitionMethod method : AllMethods)
  {
    PartitionResult a, b;
    ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 12, method, a));
    ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 12, method, b));
    EXPECT_EQ(a.part, b.part);
  }
}

// ---- the connected-components correction ----

// A plane cut of the cube whose part 0 also holds the corner cell of part 1's
// side: the stray cell can only join part 1 back.
TEST(Partition, CorrectionMergesAStrayComponent)
{
  TetMesh mesh = MakeCubeMesh(4);
  mesh.BuildAdjacency();
  std::vector<int> plane(mesh.TetCapacity()), part(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Point3 c = Centroid(mesh, t);
    plane[t] = c[0] < 0.5 ? 0 : 1;
    part[t] = c[0] > 0.75 && c[1] > 0.75 && c[2] > 0.75 ? 0 : plane[t];
  }
  std::vector<int> before, after;
  CorrectComponents(mesh, UnitWork(mesh), 2, part, before, after);
  EXPECT_EQ(before, (std::vector<int>{ 2, 1 }));
  EXPECT_EQ(after, (std::vector<int>{ 1, 1 }));
  EXPECT_EQ(part, plane);
}

// A stray block touching two primaries joins the lighter one.
TEST(Partition, CorrectionPicksTheLightestNeighbour)
{
  TetMesh mesh = MakeCubeMesh(4);
  mesh.BuildAdjacency();
  std::vector<int> part(mesh.TetCapacity());
  std::vector<Index> stray;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Point3 c = Centroid(mesh, t);
    const int i = int(c[0] * 4), j = int(c[1] * 4), k = int(c[2] * 4);
    part[t] = i < 2 ? 0 : (j == 3 ? 2 : 1); // part 2: one row of 8 cells, the lightest
    if (i == 3 && (j == 1 || j == 2) && k == 1)
    {
      part[t] = 0; // touches parts 1 and 2, not part 0
      stray.push_back(t);
    }
  }
  std::vector<int> before, after;
  CorrectComponents(mesh, UnitWork(mesh), 3, part, before, after);
  EXPECT_EQ(before, (std::vector<int>{ 2, 1, 1 }));
  EXPECT_EQ(after, (std::vector<int>{ 1, 1, 1 }));
  for (const Index t : stray)
    EXPECT_EQ(part[t], 2) << "tet " << t;
}

// A chain: the stray block B of part 2 (the corner cell) touches only the
// three strays of part 0 around it, which touch part 1: B is reached through
// them once they have merged.
TEST(Partition, CorrectionSpreadsThroughMergedComponents)
{
  TetMesh mesh = MakeCubeMesh(6);
  mesh.BuildAdjacency();
  std::vector<int> part(mesh.TetCapacity());
  std::vector<Index> corner;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Point3 c = Centroid(mesh, t);
    const int i = int(c[0] * 6), j = int(c[1] * 6), k = int(c[2] * 6);
    part[t] = i < 3 ? 0 : 1;
    if (i + j + k == 14 && std::min({ i, j, k }) == 4)
      part[t] = 0; // the 3 cells face-adjacent to the corner cell
    if (i == 5 && j == 5 && k == 5)
    {
      part[t] = 2;
      corner.push_back(t);
    }
    if (i < 2 && j < 2 && k < 2)
      part[t] = 2; // part 2's primary, far away
  }
  std::vector<int> before, after;
  CorrectComponents(mesh, UnitWork(mesh), 3, part, before, after);
  EXPECT_EQ(before, (std::vector<int>{ 4, 1, 2 }));
  EXPECT_EQ(after, (std::vector<int>{ 1, 1, 1 }));
  EXPECT_EQ(ComponentsPerPart(mesh, part, 3), after);
  for (const Index t : corner)
    EXPECT_EQ(part[t], 1) << "tet " << t;
}

TEST(Partition, CorrectionOnDisjointCubes)
{
  TetMesh mesh = DisjointCubes(4, 3); // cubes A, B, C: 384 tets each
  mesh.BuildAdjacency();
  const Index perCube = 384;
  // Part 0 = A + the left half of C, part 1 = B + the right half of C: the
  // halves of C have no primary neighbour; the heavier (left) takes all of C.
  std::vector<int> part(mesh.TetCapacity());
  std::vector<double> work(mesh.TetCapacity(), 1.0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    const Index cube = t / perCube;
    const bool left = Centroid(mesh, t)[0] - 4.0 < 0.5;
    part[t] = cube == 0 ? 0 : cube == 1 ? 1 : (left ? 0 : 1);
    if (cube == 2 && left)
      work[t] = 1.5;
  }
  std::vector<int> before, after;
  CorrectComponents(mesh, work, 2, part, before, after);
  EXPECT_EQ(before, (std::vector<int>{ 2, 2 }));
  EXPECT_EQ(after, (std::vector<int>{ 2, 1 }));
  for (Index t = 2 * perCube; t < 3 * perCube; ++t)
    EXPECT_EQ(part[t], 0) << "tet " << t;

  // One part over three cubes: no cube has a neighbour, all stay.
  std::vector<int> one(mesh.TetCapacity(), 0);
  CorrectComponents(mesh, work, 1, one, before, after);
  EXPECT_EQ(before, std::vector<int>{ 3 });
  EXPECT_EQ(after, std::vector<int>{ 3 });
}

TEST(Partition, DisjointCubesAreSplitByEveryMethod)
{
  TetMesh mesh = DisjointCubes(8, 2);
  HilbertRenumber(mesh);
  mesh.BuildAdjacency();
  const std::vector<double> work = UnitWork(mesh);
  for (const PartitionMethod method : AllMethods)
  {
    for (const int parts : { 1, 2, 3, 5, 8 })
    {
      SCOPED_TRACE(std::string(PartitionMethodName(method)) + " " + std::to_string(parts));
      PartitionResult r;
      ASSERT_TRUE(PartitionTets(mesh, work, parts, method, r)) << r.error;
      ExpectValidResult(mesh, work, parts, r);
      if (parts == 1)
        EXPECT_EQ(r.componentsAfter, std::vector<int>{ 2 }); // nothing to join
      else if (method != PartitionMethod::BFS)
        EXPECT_EQ(r.componentsAfter, std::vector<int>(parts, 1));
      if (parts == 2)
        EXPECT_LE(Imbalance(r.partWork), 1.02); // one cube each
    }
  }
}

// ---- bad input ----

TEST(Partition, BadInputNamesTheTet)
{
  const TetMesh mesh = PreparedCube(3);
  const std::vector<double> unit = UnitWork(mesh);
  PartitionResult r;
  auto fails = [&](const std::vector<double>& work, int parts, const std::string& words) {
    r.part.assign(3, 7);
    EXPECT_FALSE(PartitionTets(mesh, work, parts, PartitionMethod::BFSRestart, r));
    EXPECT_NE(r.error.find(words), std::string::npos) << "error: " << r.error;
    EXPECT_TRUE(r.part.empty()); // nothing half-done
  };
  std::vector<double> w = unit;
  w[17] = -1.0;
  w[40] = -2.0;
  fails(w, 4, "tet 17 is negative");
  w = unit;
  w[5] = std::nan("");
  fails(w, 4, "tet 5 is NaN");
  w = unit;
  w[9] = std::numeric_limits<double>::infinity();
  fails(w, 4, "tet 9 is infinite");
  fails(unit, 0, "at least 1");
  fails(unit, -3, "at least 1");
  fails(unit, mesh.NumberOfTets() + 1, "more parts (163) than tets (162)");
  fails(std::vector<double>(10, 1.0), 4, "10 values for 162 tet slots");
  std::vector<double> huge(mesh.TetCapacity(), std::numeric_limits<double>::max());
  fails(huge, 4, "overflows");

  TetMesh noAdjacency = MakeCubeMesh(2);
  EXPECT_FALSE(PartitionTets(noAdjacency, UnitWork(noAdjacency), 2, PartitionMethod::Hilbert, r));
  EXPECT_NE(r.error.find("adjacency"), std::string::npos) << r.error;
}

TEST(Partition, BadWorkOnAHoleIsIgnored)
{
  TetMesh mesh = PreparedCube(3);
  mesh.RemoveTet(4);
  std::vector<double> work = UnitWork(mesh);
  work[4] = std::nan("");
  PartitionResult r;
  EXPECT_TRUE(PartitionTets(mesh, work, 3, PartitionMethod::Hilbert, r)) << r.error;
  EXPECT_EQ(r.part[4], -1);
}

// ---- interface faces ----

// Every plane x = i/n is cut by the Kuhn tets into 2 n^2 triangles.
TEST(Partition, InterfaceFacesOfPlaneCuts)
{
  const int n = 6;
  TetMesh mesh = MakeCubeMesh(n);
  mesh.BuildAdjacency();
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> slabs(mesh.TetCapacity());
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      slabs[t] = int(Centroid(mesh, t)[axis] * 3); // x < 1/3, < 2/3, the rest
    const std::int64_t plane = 2 * n * n;
    EXPECT_EQ(CountInterfaceFaces(mesh, slabs, 3),
      (std::vector<std::int64_t>{ plane, 2 * plane, plane }))
      << "axis " << axis;
  }
}

TEST(Partition, InterfaceFacesMatchABruteForceCount)
{
  const TetMesh mesh = PreparedCube(7);
  for (const PartitionMethod method : AllMethods)
  {
    PartitionResult r;
    ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 8, method, r));
    const std::vector<std::int64_t> faces = CountInterfaceFaces(mesh, r.part, 8);
    EXPECT_EQ(faces, BruteInterfaceFaces(mesh, r.part, 8)) << PartitionMethodName(method);
    EXPECT_EQ(std::accumulate(faces.begin(), faces.end(), std::int64_t(0)) % 2, 0);
  }
  std::vector<int> bad(mesh.TetCapacity(), 0);
  bad[3] = 8;
  EXPECT_THROW(CountInterfaceFaces(mesh, bad, 8), std::invalid_argument);
  EXPECT_THROW(CountInterfaceFaces(mesh, std::vector<int>(4, 0), 8), std::invalid_argument);
}

// The paper's ranking on level 1 (Table 2): BFS layers cut the most faces.
TEST(Partition, BreadthFirstCutsMoreFacesThanRestartedFronts)
{
  const TetMesh mesh = PreparedCube(20);
  std::map<PartitionMethod, std::int64_t> total;
  for (const PartitionMethod method : AllMethods)
  {
    PartitionResult r;
    ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 8, method, r));
    const std::vector<std::int64_t> faces = CountInterfaceFaces(mesh, r.part, 8);
    total[method] = std::accumulate(faces.begin(), faces.end(), std::int64_t(0)) / 2;
  }
  EXPECT_GT(total[PartitionMethod::BFS], total[PartitionMethod::BFSRestart]);
  EXPECT_GT(total[PartitionMethod::BFS], total[PartitionMethod::Hilbert]);
}

// LabelComponents against breadth-first walks: random labels (some negative)
// on a cube with holes make hundreds of components. Same components, numbered
// by their smallest tet; holes and negative labels get none.
TEST(Partition, LabelComponentsMatchesBreadthFirstWalks)
{
  TetMesh mesh = MakeCubeMesh(7); // 2058 tets, in generation order
  for (const Index t : { 5, 600, 601, 1500 })
    mesh.RemoveTet(t);
  mesh.BuildAdjacency();
  std::uint32_t state = 12345;
  std::vector<int> label(mesh.TetCapacity());
  for (int& l : label)
  {
    state = state * 1664525u + 1013904223u;
    l = static_cast<int>(state >> 29) % 4 - 1; // -1, 0, 1 or 2
  }
  std::vector<Index> component, front;
  const Index count = LabelComponents(mesh, label, component, front);

  std::vector<Index> expected(mesh.TetCapacity(), InvalidIndex);
  Index walks = 0;
  for (Index seed = 0; seed < mesh.TetCapacity(); ++seed)
  {
    if (!mesh.IsTetAlive(seed) || label[seed] < 0 || expected[seed] != InvalidIndex)
      continue;
    std::vector<Index> walk = { seed };
    expected[seed] = walks;
    for (std::size_t h = 0; h < walk.size(); ++h)
      for (int f = 0; f < 4; ++f)
      {
        const Index n = mesh.NeighborTet(walk[h], f);
        if (n != InvalidIndex && expected[n] == InvalidIndex && label[n] == label[seed])
        {
          expected[n] = walks;
          walk.push_back(n);
        }
      }
    ++walks;
  }
  EXPECT_GT(walks, 100);
  EXPECT_EQ(count, walks);
  EXPECT_EQ(component, expected);
}

// BFSRestartHilbert roots every part at the first unassigned tet in tet
// (Hilbert) order: every tet before a part's first tet belongs to an earlier
// part. The paper's restart, rooted at the head of the front, leaves tets
// behind, so the same check fails for it on an interface mesh.
TEST(Partition, RestartAtTheFirstFreeTetLeavesNoneBehind)
{
  const TetMesh interfaceMesh = InterfaceOfCube(20, 16);
  const std::vector<double> work(interfaceMesh.TetCapacity(), 1.0);
  const auto leftBehind = [&](PartitionMethod method) {
    PartitionResult cut;
    EXPECT_TRUE(CutTets(interfaceMesh, work, 16, method, cut)) << cut.error;
    std::vector<Index> first(16, InvalidIndex);
    for (Index t = interfaceMesh.TetCapacity(); t-- > 0;)
      first[cut.part[t]] = t;
    int behind = 0; // tets of a later part that come before an earlier part's first
    for (Index t = 0; t < interfaceMesh.TetCapacity(); ++t)
      for (int k = 0; k < cut.part[t]; ++k)
        behind += first[k] > t;
    return behind;
  };
  EXPECT_EQ(leftBehind(PartitionMethod::BFSRestartHilbert), 0);
  EXPECT_GT(leftBehind(PartitionMethod::BFSRestart), 0);
}

// BFS with restart lists the components of its parts as it cuts, and the
// correction then walks only the components that move. The result must be
// the labelling walk's: the cut, corrected by the public CorrectComponents
// (which labels every tet) and balanced, for both restarted methods, on an
// interface mesh whose fronts leave many stray pieces, with unit work and
// with uneven integer work, with holes, and with its tets out of min-vertex
// order (as a gathered level has them: the roots then come from the sorted
// order list). With fractional work the component works are summed in
// another order than the labelling walk's, so a near tie may fall the other
// way: that case is only checked for validity.
TEST(Partition, CorrectionOfListedComponentsIsTheLabellingOne)
{
  const TetMesh interfaceMesh = InterfaceOfCube(20, 16);
  TetMesh holed = interfaceMesh;
  for (Index t = 7; t < holed.TetCapacity(); t += 97)
    holed.RemoveTet(t);
  TetMesh shuffled; // the same tets, in an order far from min-vertex order
  shuffled.coords = interfaceMesh.coords;
  const Index nt = interfaceMesh.TetCapacity();
  for (Index i = 0; i < nt; ++i)
  {
    const Index* v = interfaceMesh.Tet((i * 7919) % nt); // 7919 is prime, nt is not a multiple
    shuffled.AddTet(v[0], v[1], v[2], v[3]);
  }
  shuffled.BuildAdjacency();
  ASSERT_NE(nt % 7919, 0);
  const std::vector<Index> order = TetsByMinVertex(shuffled);
  ASSERT_FALSE(std::is_sorted(order.begin(), order.end())); // not in min-vertex order
  std::vector<double> uneven(nt), fractional(nt);
  for (Index t = 0; t < nt; ++t)
  {
    uneven[t] = 1.0 + t % 5;
    fractional[t] = t % 7 == 0 ? 0.0 : 0.1 * (1 + t % 3);
  }
  const std::vector<double> ones = UnitWork(interfaceMesh);
  const std::vector<double>* works[] = { &ones, &uneven, &fractional };
  const char* workNames[] = { "unit work", "uneven work", "fractional work" };
  const TetMesh* meshes[] = { &interfaceMesh, &holed, &shuffled };
  for (const TetMesh* m : meshes)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::vector<double>& work = *works[k];
      const bool exact = k < 2; // sums of integers do not depend on their order
      for (const PartitionMethod method :
        { PartitionMethod::BFSRestart, PartitionMethod::BFSRestartHilbert })
      {
        SCOPED_TRACE(std::string(PartitionMethodName(method)) + (m == &holed ? ", holes" : "") +
          (m == &shuffled ? ", shuffled" : "") + ", " + workNames[k]);
        PartitionResult listed, cut;
        ASSERT_TRUE(PartitionTets(*m, work, 16, method, listed)) << listed.error;
        ASSERT_TRUE(CutTets(*m, work, 16, method, cut)) << cut.error;
        std::vector<int> before, after;
        CorrectComponents(*m, work, 16, cut.part, before, after);
        BalanceParts(*m, work, 16, cut.part);
        int strays = 0;
        for (const int c : before)
          strays += c - 1;
        EXPECT_GT(strays, 16); // the walk's listing is tested on stray pieces
        EXPECT_EQ(listed.componentsBefore, before);
        if (exact)
        {
          EXPECT_EQ(listed.componentsAfter, after);
          EXPECT_EQ(listed.part, cut.part);
        }
        ExpectValidResult(*m, work, 16, listed);
      }
    }
  }
}

// SummarizeParts is CountInterfaceFaces and the part of every triangle's
// TetOfEachTriangle tet, in one pass: checked against those on an interface
// mesh (constrained triangles on its boundary), with holes, tets outside every part, a triangle on an interior
// face, a duplicated triangle and a triangle that no tet bounds.
TEST(Partition, SummaryIsTheCountsAndTheTrianglesTets)
{
  TetMesh mesh = InterfaceOfCube(10, 8);
  ASSERT_GT(mesh.NumberOfTriangles(), 100);
  for (Index t = 3; t < mesh.TetCapacity(); t += 41)
    mesh.RemoveTet(t);
  mesh.BuildAdjacency();
  Index interior = InvalidIndex;
  for (Index t = 0; t < mesh.TetCapacity() && interior == InvalidIndex; ++t)
    if (mesh.IsTetAlive(t) && mesh.NeighborTet(t, 0) != InvalidIndex)
      interior = t;
  ASSERT_NE(interior, InvalidIndex);
  const Index* v = mesh.Tet(interior);
  mesh.AddTriangle(v[1], v[2], v[3], 0); // on an interior face
  const std::vector<Index> tetsBefore = mesh.TetOfEachTriangle();
  Index copied = 0; // a triangle that a tet bounds, copied reversed
  while (tetsBefore[copied] == InvalidIndex)
    ++copied;
  const Index* w = mesh.Triangle(copied);
  mesh.AddTriangle(w[0], w[2], w[1], -1);
  const Index alone = mesh.AddPoint({ 5.0, 5.0, 5.0 }); // in no tet
  mesh.AddTriangle(v[0], v[1], alone, 0);                // so on no face
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 6, PartitionMethod::BFSRestart, r));
  std::vector<int> part = r.part;
  for (Index t = 5; t < mesh.TetCapacity(); t += 13)
    if (mesh.IsTetAlive(t) && t != interior && t != tetsBefore[copied])
      part[t] = -1;
  ASSERT_GE(part[interior], 0);
  ASSERT_GE(part[tetsBefore[copied]], 0);

  const PartSummary summary = SummarizeParts(mesh, part, 6);
  EXPECT_EQ(summary.interfaceFaces, CountInterfaceFaces(mesh, part, 6));
  const std::vector<Index> tetOf = mesh.TetOfEachTriangle();
  std::vector<int> expected(mesh.TriangleCapacity(), -1);
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    if (tetOf[s] != InvalidIndex)
      expected[s] = part[tetOf[s]];
  EXPECT_EQ(summary.trianglePart, expected);
  EXPECT_EQ(tetOf[mesh.TriangleCapacity() - 3], interior);
  EXPECT_EQ(summary.trianglePart[mesh.TriangleCapacity() - 3], part[interior]);
  EXPECT_NE(tetOf[mesh.TriangleCapacity() - 2], InvalidIndex);
  EXPECT_EQ(tetOf[mesh.TriangleCapacity() - 2], tetOf[copied]);
  EXPECT_EQ(summary.trianglePart[mesh.TriangleCapacity() - 2], part[tetOf[copied]]);
  EXPECT_EQ(summary.trianglePart[copied], part[tetOf[copied]]);
  EXPECT_EQ(summary.trianglePart[mesh.TriangleCapacity() - 1], -1);
  EXPECT_THROW(SummarizeParts(mesh, std::vector<int>(mesh.TetCapacity(), 6), 6),
    std::invalid_argument);
}
