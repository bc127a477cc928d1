#include "PointNeighbours.h"

#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

using namespace paraadapt;

TEST(PointNeighbours, AreTheEndsOfEveryEdgeOnceAndSorted)
{
  TetMesh mesh = MakeCubeMesh(3);
  mesh.RemoveTet(5); // a hole: its edges count only where another tet holds them
  std::set<std::pair<Index, Index>> edges;
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (i != j)
            edges.emplace(mesh.Tet(t)[i], mesh.Tet(t)[j]);
  const PointNeighbours n(mesh);
  ASSERT_EQ(n.begin.size(), static_cast<std::size_t>(mesh.NumberOfPoints() + 1));
  std::set<std::pair<Index, Index>> listed;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    EXPECT_TRUE(std::is_sorted(n.First(p), n.Last(p))) << "point " << p;
    EXPECT_EQ(std::adjacent_find(n.First(p), n.Last(p)), n.Last(p)) << "point " << p;
    for (const Index* q = n.First(p); q != n.Last(p); ++q)
      listed.emplace(p, *q);
  }
  EXPECT_EQ(listed, edges);
  EXPECT_EQ(n.list.size(), edges.size());
}
