// BalanceParts: the boundary diffusion that restores the work balance after
// the connected-components correction (our addition to the seed paper's §2).
#include "ConnectedComponents.h"
#include "Hilbert.h"
#include "Interface.h"
#include "MeshFixtures.h"
#include "Partition.h"
#include "PartitionBalance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

using namespace paraadapt;

namespace
{
TetMesh PreparedCube(int n)
{
  TetMesh mesh = MakeCubeMesh(n);
  HilbertRenumber(mesh);
  mesh.BuildAdjacency();
  return mesh;
}

std::vector<double> UnitWork(const TetMesh& mesh)
{
  return std::vector<double>(mesh.TetCapacity(), 1.0);
}

/// The domain of partitioning level `level` (seed paper §2, Figure 1): the
/// cube at level 1, then the interface mesh of the previous level's
/// partition (Hilbert at level 1, BFS with restart after, as in §2.4).
TetMesh LevelMesh(int n, int parts, int level)
{
  TetMesh mesh = PreparedCube(n);
  for (int l = 1; l < level; ++l)
  {
    PartitionResult r;
    const PartitionMethod method = l == 1 ? PartitionMethod::Hilbert : PartitionMethod::BFSRestart;
    EXPECT_TRUE(PartitionTets(mesh, UnitWork(mesh), parts, method, r)) << r.error;
    TetMesh next, completed;
    SplitByInterface(mesh, r.part, next, completed);
    mesh = std::move(next);
  }
  return mesh;
}

/// The cut and its correction: what PartitionTets hands to BalanceParts.
std::vector<int> Corrected(
  const TetMesh& mesh, const std::vector<double>& work, int parts, PartitionMethod method)
{
  PartitionResult r;
  EXPECT_TRUE(CutTets(mesh, work, parts, method, r)) << r.error;
  std::vector<int> before, after;
  CorrectComponents(mesh, work, parts, r.part, before, after);
  return r.part;
}

std::vector<double> PartWork(
  const TetMesh& mesh, const std::vector<int>& part, const std::vector<double>& work, int parts)
{
  std::vector<double> sums(parts, 0.0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t) && part[t] >= 0)
      sums[part[t]] += work[t];
  return sums;
}

double Imbalance(const std::vector<double>& partWork)
{
  const double total = std::accumulate(partWork.begin(), partWork.end(), 0.0);
  return *std::max_element(partWork.begin(), partWork.end()) * partWork.size() / total;
}

/// Balancing must keep every tet in a part (holes at -1), every part
/// non-empty, and the components of every part (one where there was one).
void ExpectSamePartsAndComponents(const TetMesh& mesh, const std::vector<int>& before,
  const std::vector<int>& after, int parts)
{
  ASSERT_EQ(after.size(), before.size());
  std::vector<Index> tets(parts, 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t) || before[t] < 0)
    {
      EXPECT_EQ(after[t], before[t]) << "tet " << t << " is not in a part: it must stay so";
      continue;
    }
    ASSERT_GE(after[t], 0) << "tet " << t << " lost its part";
    ASSERT_LT(after[t], parts) << "tet " << t;
    ++tets[after[t]];
  }
  for (int p = 0; p < parts; ++p)
    EXPECT_GT(tets[p], 0) << "part " << p << " is empty";
  EXPECT_EQ(ComponentsPerPart(mesh, after, parts), ComponentsPerPart(mesh, before, parts));
}

/// Balances the corrected partition of `method` and checks it all.
void ExpectBalanced(const TetMesh& mesh, int parts, PartitionMethod method)
{
  SCOPED_TRACE(std::string(PartitionMethodName(method)) + ", " + std::to_string(parts) +
    " parts, " + std::to_string(mesh.NumberOfTets()) + " tets");
  const std::vector<double> work = UnitWork(mesh);
  const std::vector<int> corrected = Corrected(mesh, work, parts, method);
  std::vector<int> part = corrected;
  BalanceStats stats;
  BalanceParts(mesh, work, parts, part, DefaultBalanceTolerance, &stats);
  ExpectSamePartsAndComponents(mesh, corrected, part, parts);
  const double imbalance = Imbalance(PartWork(mesh, part, work, parts));
  EXPECT_LE(imbalance, DefaultBalanceTolerance);
  EXPECT_TRUE(stats.balanced);
  EXPECT_NEAR(stats.imbalanceAfter, imbalance, 1e-9);
  EXPECT_NEAR(stats.imbalanceBefore, Imbalance(PartWork(mesh, corrected, work, parts)), 1e-9);
  if (stats.imbalanceBefore > DefaultBalanceTolerance)
  {
    EXPECT_GE(stats.passes, 1);
    EXPECT_GT(stats.movedTets, 0);
  }
}
} // namespace

// Levels 2 and 3 of §2.4 on a cube: the correction leaves BFS with restart
// 1.2-1.7 off the mean there (whole pockets join a neighbour); one pass
// brings every part within 1.02 (the pass aims at 1.01, and the last
// smoothing fills the rest of the tolerance).
TEST(PartitionBalance, RestartedFrontsOnInterfaceMeshes)
{
  for (const int parts : { 8, 16, 32, 64 })
    for (const int level : { 2, 3 })
      ExpectBalanced(LevelMesh(26, parts, level), parts, PartitionMethod::BFSRestart);
}

// One front (BFS) leaves far worse pockets, Figure 4 (b): 1.2-7.2 off the
// mean on these meshes, the worst at 64 parts of the cube, whose layers are
// one or two tets thick and whose work must cross tens of parts. Still
// balanced, in up to 7 passes.
TEST(PartitionBalance, SingleFrontOnCubeAndInterfaceMeshes)
{
  const TetMesh cube = PreparedCube(26);
  for (const int parts : { 8, 16, 32, 64 })
  {
    ExpectBalanced(cube, parts, PartitionMethod::BFS);
    for (const int level : { 2, 3 })
      ExpectBalanced(LevelMesh(26, parts, level), parts, PartitionMethod::BFS);
  }
}

// Balancing moves only what the tolerance needs, through fronts that cut
// thin meshes across: on restarted fronts it does not add interface faces.
TEST(PartitionBalance, InterfacesStayShort)
{
  for (const int level : { 2, 3 })
  {
    const TetMesh mesh = LevelMesh(26, 32, level);
    const std::vector<double> work = UnitWork(mesh);
    const std::vector<int> corrected = Corrected(mesh, work, 32, PartitionMethod::BFSRestart);
    std::vector<int> part = corrected;
    BalanceParts(mesh, work, 32, part);
    auto faces = [&](const std::vector<int>& p) {
      const std::vector<std::int64_t> f = CountInterfaceFaces(mesh, p, 32);
      return std::accumulate(f.begin(), f.end(), std::int64_t(0)) / 2;
    };
    EXPECT_LE(faces(part), faces(corrected)) << "level " << level;
  }
}

TEST(PartitionBalance, IsDeterministic)
{
  const TetMesh mesh = LevelMesh(20, 16, 2);
  const std::vector<double> work = UnitWork(mesh);
  const std::vector<int> corrected = Corrected(mesh, work, 16, PartitionMethod::BFSRestart);
  std::vector<int> a = corrected, b = corrected;
  BalanceStats sa, sb;
  BalanceParts(mesh, work, 16, a, DefaultBalanceTolerance, &sa);
  BalanceParts(mesh, work, 16, b, DefaultBalanceTolerance, &sb);
  EXPECT_NE(a, corrected);
  EXPECT_EQ(a, b);
  EXPECT_EQ(sa.movedTets, sb.movedTets);
  EXPECT_EQ(sa.passes, sb.passes);
  EXPECT_EQ(sa.imbalanceAfter, sb.imbalanceAfter);
}

// A balanced partition is left alone, without a pass over the mesh.
TEST(PartitionBalance, BalancedPartitionIsUntouched)
{
  const TetMesh mesh = PreparedCube(12);
  const std::vector<double> work = UnitWork(mesh);
  const std::vector<int> corrected = Corrected(mesh, work, 8, PartitionMethod::Hilbert);
  std::vector<int> part = corrected;
  BalanceStats stats;
  BalanceParts(mesh, work, 8, part, DefaultBalanceTolerance, &stats);
  EXPECT_EQ(part, corrected);
  EXPECT_EQ(stats.passes, 0);
  EXPECT_EQ(stats.movedTets, 0);
  EXPECT_TRUE(stats.balanced);
}

// One tet holds most of the work: no move can balance that. The balancing
// must end (within its bounds), keep every part and its tets' components,
// and leave the heavy part no heavier.
TEST(PartitionBalance, ImpossibleBalanceTerminates)
{
  const TetMesh mesh = PreparedCube(3); // 162 tets
  std::vector<double> work = UnitWork(mesh);
  work[TetsByMinVertex(mesh)[40]] = 1e6;
  for (const PartitionMethod method : { PartitionMethod::Hilbert, PartitionMethod::BFSRestart })
  {
    const std::vector<int> corrected = Corrected(mesh, work, 10, method);
    std::vector<int> part = corrected;
    BalanceStats stats;
    BalanceParts(mesh, work, 10, part, DefaultBalanceTolerance, &stats);
    ExpectSamePartsAndComponents(mesh, corrected, part, 10);
    EXPECT_FALSE(stats.balanced);
    EXPECT_LE(stats.passes, 24);
    EXPECT_GT(stats.imbalanceAfter, 9.0); // the huge tet's part: 1e6 of 1.0002e6 / 10
    EXPECT_LE(stats.imbalanceAfter, stats.imbalanceBefore);
  }
}

// Holes, and tets without a part, neither move nor receive.
TEST(PartitionBalance, HolesAndUnassignedTetsStayOut)
{
  TetMesh mesh = LevelMesh(16, 8, 2);
  for (const Index t : { 3, 50, 400 })
    mesh.RemoveTet(t);
  const std::vector<double> work = UnitWork(mesh);
  std::vector<int> corrected = Corrected(mesh, work, 8, PartitionMethod::BFSRestart);
  corrected[700] = -1; // unassigned: a barrier for the moves
  std::vector<int> part = corrected;
  BalanceStats stats;
  BalanceParts(mesh, work, 8, part, DefaultBalanceTolerance, &stats);
  ExpectSamePartsAndComponents(mesh, corrected, part, 8);
  EXPECT_EQ(part[3], -1);
  EXPECT_EQ(part[700], -1);
}

// Two disjoint cubes: cube A is part 0 alone, cube B holds parts 1 and 2
// split 1:3. No move links the cubes, so each balances to its own mean: B's
// parts end even, A is untouched, and the parts are "balanced" although the
// overall imbalance (A holds half the work) stays 1.5.
TEST(PartitionBalance, DisjointPiecesBalanceToTheirOwnMean)
{
  const TetMesh cube = MakeCubeMesh(6);
  TetMesh mesh;
  for (int c = 0; c < 2; ++c)
  {
    const Index offset = mesh.NumberOfPoints();
    for (Index p = 0; p < cube.NumberOfPoints(); ++p)
      mesh.AddPoint({ cube.PointPtr(p)[0] + 2.0 * c, cube.PointPtr(p)[1], cube.PointPtr(p)[2] });
    for (Index t = 0; t < cube.TetCapacity(); ++t)
    {
      const Index* v = cube.Tet(t);
      mesh.AddTet(v[0] + offset, v[1] + offset, v[2] + offset, v[3] + offset);
    }
  }
  mesh.BuildAdjacency();
  std::vector<int> part(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    double x = 0;
    for (int k = 0; k < 4; ++k)
      x += 0.25 * mesh.PointPtr(mesh.Tet(t)[k])[0];
    part[t] = x < 1.5 ? 0 : (x < 2.25 ? 1 : 2);
  }
  const std::vector<double> work = UnitWork(mesh);
  const std::vector<int> before = part;
  BalanceStats stats;
  BalanceParts(mesh, work, 3, part, DefaultBalanceTolerance, &stats);
  ExpectSamePartsAndComponents(mesh, before, part, 3);
  for (Index t = 0; t < cube.TetCapacity(); ++t)
    EXPECT_EQ(part[t], 0);
  const std::vector<double> w = PartWork(mesh, part, work, 3);
  EXPECT_LE(std::max(w[1], w[2]) / (0.5 * (w[1] + w[2])), DefaultBalanceTolerance);
  EXPECT_TRUE(stats.balanced);
  EXPECT_NEAR(stats.imbalanceAfter, 1.5, 1e-12);
}

// Non-uniform work: parts end even in work, not in tets.
TEST(PartitionBalance, BalancesWorkNotTets)
{
  const TetMesh mesh = LevelMesh(20, 16, 2);
  std::vector<double> work(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    work[t] = 1.0 + 4.0 * mesh.PointPtr(mesh.Tet(t)[0])[1]; // 1 to 5, growing with y
  const std::vector<int> corrected = Corrected(mesh, work, 16, PartitionMethod::BFSRestart);
  std::vector<int> part = corrected;
  BalanceStats stats;
  BalanceParts(mesh, work, 16, part, DefaultBalanceTolerance, &stats);
  ExpectSamePartsAndComponents(mesh, corrected, part, 16);
  EXPECT_LE(Imbalance(PartWork(mesh, part, work, 16)), DefaultBalanceTolerance);
  std::vector<Index> tets(16, 0);
  for (const int p : part)
    ++tets[p];
  EXPECT_GT(*std::max_element(tets.begin(), tets.end()),
    1.5 * *std::min_element(tets.begin(), tets.end()));
}

// PartitionTets balances every method: its result keeps the corrected works.
TEST(PartitionBalance, PartitionTetsBalancesAfterTheCorrection)
{
  const TetMesh mesh = LevelMesh(26, 32, 2);
  PartitionResult r;
  ASSERT_TRUE(PartitionTets(mesh, UnitWork(mesh), 32, PartitionMethod::BFSRestart, r)) << r.error;
  EXPECT_GT(Imbalance(r.correctedWork), 1.1);
  EXPECT_LE(Imbalance(r.partWork), DefaultBalanceTolerance);
  EXPECT_NEAR(r.balance.imbalanceBefore, Imbalance(r.correctedWork), 1e-12);
  EXPECT_NEAR(r.balance.imbalanceAfter, Imbalance(r.partWork), 1e-9);
  EXPECT_EQ(ComponentsPerPart(mesh, r.part, 32), r.componentsAfter);
  EXPECT_EQ(r.componentsAfter, std::vector<int>(32, 1));
  EXPECT_EQ(r.partWork, PartWork(mesh, r.part, UnitWork(mesh), 32));
}

TEST(PartitionBalance, BadInputThrows)
{
  const TetMesh mesh = PreparedCube(3);
  std::vector<int> part(mesh.TetCapacity(), 0);
  EXPECT_THROW(BalanceParts(mesh, std::vector<double>(5, 1.0), 2, part), std::invalid_argument);
  part[7] = 2;
  EXPECT_THROW(BalanceParts(mesh, UnitWork(mesh), 2, part), std::invalid_argument);
  TetMesh noAdjacency = MakeCubeMesh(2);
  std::vector<int> half(noAdjacency.TetCapacity(), 0);
  half[0] = 1;
  EXPECT_THROW(BalanceParts(noAdjacency, UnitWork(noAdjacency), 2, half), std::invalid_argument);
}

// The last smoothing fills the room up to the tolerance: after balancing, no
// tet with one face on its own part (a leaf, whose leaving cannot split it)
// and more on another part is left where that part has room for it.
TEST(PartitionBalance, NoRaggedLeafWhereTheToleranceHasRoom)
{
  for (const int parts : { 8, 16, 32, 64 })
    for (const int level : { 2, 3 })
    {
      const TetMesh mesh = LevelMesh(26, parts, level);
      const std::vector<double> work = UnitWork(mesh);
      std::vector<int> part = Corrected(mesh, work, parts, PartitionMethod::BFSRestart);
      BalanceStats stats;
      BalanceParts(mesh, work, parts, part, DefaultBalanceTolerance, &stats);
      ASSERT_GT(stats.movedTets, 0) << "the smoothing runs only after a balancing pass";
      const std::vector<double> w = PartWork(mesh, part, work, parts);
      const double limit =
        DefaultBalanceTolerance * std::accumulate(w.begin(), w.end(), 0.0) / parts;
      int ragged = 0;
      for (Index t = 0; t < mesh.TetCapacity(); ++t)
      {
        int own = 0, faces[4] = {}, other[4] = { -1, -1, -1, -1 };
        for (int f = 0; f < 4; ++f)
        {
          const Index n = mesh.NeighborTet(t, f);
          if (n == InvalidIndex)
            continue;
          own += part[n] == part[t];
          for (int k = 0; k < 4 && part[n] != part[t]; ++k)
            if (other[k] == part[n] || other[k] < 0)
            {
              other[k] = part[n];
              ++faces[k];
              break;
            }
        }
        for (int k = 0; k < 4 && other[k] >= 0; ++k)
          ragged += own == 1 && faces[k] > 1 && w[other[k]] + 1.0 <= limit;
      }
      EXPECT_EQ(ragged, 0) << parts << " parts, level " << level;
    }
}
