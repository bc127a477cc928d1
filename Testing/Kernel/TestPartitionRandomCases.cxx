// The partitioner on random cases: boxes of 384 to 16 000 tets, their points
// shaken, Hilbert-renumbered or not, sometimes one layer of cells thick, in
// two pieces, or with a hollow (a ball of tets removed); work all ones, all
// zeros, random, heavy-tailed (log-normal) or with a few tets a thousand
// times heavier; 1 to 100 parts; every method. Every result must be valid:
// each live tet in a part, no part empty, the part works the sums of their
// tets', the components per part as counted independently and never more
// than the cut made. Where the case leaves room (one piece, unit work, at
// least 300 tets a part, a method other than BFS, whose layers are not meant
// to be compact), every part must come out connected and within the
// tolerance of 1.02.
//
// PARAADAPT_RANDOM_CASES=N (default 24) and PARAADAPT_RANDOM_FIRST=K choose the
// seeds.
#include "ConnectedComponents.h"
#include "Hilbert.h"
#include "Partition.h"
#include "RandomCases.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace paraadapt;
using namespace paraadapt_test;

namespace
{
const PartitionMethod Methods[] = { PartitionMethod::Hilbert, PartitionMethod::BFS,
  PartitionMethod::BFSRestart, PartitionMethod::BFSRestartHilbert };

double Imbalance(const std::vector<double>& work)
{
  const double total = std::accumulate(work.begin(), work.end(), 0.0);
  return total > 0 ? *std::max_element(work.begin(), work.end()) * work.size() / total : 1.0;
}
} // namespace

TEST(PartitionRandomCases, EveryResultIsValidAndBalancedWhereTheCaseAllows)
{
  int checkedBalance = 0;
  for (const unsigned k : RandomSeeds(24))
  {
    std::mt19937 rng(7919u * k + 1u);
    const int n = std::uniform_int_distribution<int>(4, 14)(rng);
    TetMesh mesh = MakeCubeMesh(n);
    std::ostringstream what;
    what << "seed " << k << ": cube n=" << n;
    if (Chance(rng, 0.6))
    {
      const double amount = std::uniform_real_distribution<double>(0.1, 0.45)(rng);
      ShakePoints(mesh, n, amount, false, rng);
      what << ", shaken " << amount;
    }
    if (Chance(rng, 0.5))
    {
      HilbertRenumber(mesh);
      what << ", renumbered";
    }
    // One layer of cells (a slab: every tet on the boundary), or two pieces
    // (a slab removed across the middle), or a hollow ball inside.
    const int shape = std::uniform_int_distribution<int>(0, 9)(rng);
    bool connected = true;
    if (shape == 0 || shape == 1)
    {
      const double below = shape == 0 ? 1.0 / n : 0.4, above = shape == 0 ? 2.0 : 0.6;
      for (Index t = 0; t < mesh.TetCapacity(); ++t)
      {
        const double z = Centroid(mesh, t)[2];
        if (shape == 0 ? z > below : (z > below && z < above))
          mesh.RemoveTet(t);
      }
      connected = shape == 0;
      what << (shape == 0 ? ", one layer" : ", two pieces");
    }
    if (shape >= 7)
    {
      // A ball inside the cube, away from its faces: the mesh stays one piece.
      const double r = std::uniform_real_distribution<double>(0.1, 0.3)(rng);
      Index removed = 0;
      for (Index t = 0; t < mesh.TetCapacity(); ++t)
      {
        const Point3 c = Centroid(mesh, t);
        const double d = std::hypot(c[0] - 0.5, c[1] - 0.5, c[2] - 0.5);
        if (d < r && removed + 1 < mesh.NumberOfTets())
        {
          mesh.RemoveTet(t);
          ++removed;
        }
      }
      what << ", hollow of radius " << r << " (" << removed << " tets)";
    }
    mesh.BuildAdjacency();
    const Index tets = mesh.NumberOfTets();
    // The work.
    const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
    std::vector<double> work(mesh.TetCapacity(), 0.0);
    std::lognormal_distribution<double> heavy(0.0, 1.5);
    std::uniform_real_distribution<double> uniform(0.0, 2.0);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      if (mesh.IsTetAlive(t))
        work[t] = kind == 0 ? 1.0
          : kind == 1       ? 0.0
          : kind == 2       ? uniform(rng)
          : kind == 3       ? heavy(rng)
                            : (Chance(rng, 0.002) ? 1000.0 : 1.0);
    static const char* kinds[] = { "ones", "zeros", "uniform", "log-normal", "a few heavy" };
    const int parts = std::uniform_int_distribution<int>(1, std::min<int>(100, tets / 4))(rng);
    what << ", " << tets << " tets, work " << kinds[kind] << ", " << parts << " parts";
    for (const PartitionMethod method : Methods)
    {
      SCOPED_TRACE(what.str() + ", " + PartitionMethodName(method));
      PartitionResult r;
      ASSERT_TRUE(PartitionTets(mesh, work, parts, method, r)) << r.error;
      std::vector<double> sums(parts, 0.0);
      std::vector<Index> counts(parts, 0);
      for (Index t = 0; t < mesh.TetCapacity(); ++t)
      {
        if (!mesh.IsTetAlive(t))
        {
          ASSERT_EQ(r.part[t], -1) << "hole " << t;
          continue;
        }
        ASSERT_GE(r.part[t], 0) << "tet " << t;
        ASSERT_LT(r.part[t], parts) << "tet " << t;
        sums[r.part[t]] += r.unitWork ? 1.0 : work[t];
        ++counts[r.part[t]];
      }
      ASSERT_EQ(r.componentsAfter.size(), std::size_t(parts));
      for (int p = 0; p < parts; ++p)
      {
        EXPECT_GT(counts[p], 0) << "part " << p << " is empty";
        EXPECT_NEAR(sums[p], r.partWork[p], 1e-9 * (1 + sums[p])) << "part " << p;
        EXPECT_GE(r.componentsAfter[p], 1) << "part " << p;
        EXPECT_LE(r.componentsAfter[p], r.componentsBefore[p]) << "part " << p;
      }
      EXPECT_EQ(ComponentsPerPart(mesh, r.part, parts), r.componentsAfter);
      const bool room = connected && (kind == 0 || kind == 1) && tets >= 300 * parts &&
        method != PartitionMethod::BFS;
      if (room)
      {
        ++checkedBalance;
        EXPECT_EQ(r.componentsAfter, std::vector<int>(parts, 1));
        EXPECT_LE(Imbalance(r.partWork), 1.02);
      }
    }
  }
  EXPECT_GT(checkedBalance, 0); // some cases had room to balance
}
