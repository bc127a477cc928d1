// The remesher on random cases (RandomCases.h): each must end valid
// (CheckTopology after every pass, and the independent EvaluateConformity),
// with every region's volume, the constrained triangles and (when frozen)
// the whole surface as they were.
//
// PARAADAPT_RANDOM_CASES=N (default 16) and PARAADAPT_RANDOM_FIRST=K (default
// 0) choose the seeds, so that a long run (hundreds of cases) can be made by
// hand and a failing seed replayed alone.
#include "ConformityReport.h"
#include "RandomCases.h"

#include <gtest/gtest.h>

using namespace paraadapt;
using namespace paraadapt_test;

TEST(RemesherRandomCases, EveryCaseEndsValidWithItsVolumesAndConstraintsKept)
{
  const int first = EnvCount("PARAADAPT_RANDOM_FIRST", 0);
  const int cases = EnvCount("PARAADAPT_RANDOM_CASES", 16);
  Index grown = 0;
  for (int k = first; k < first + cases; ++k)
  {
    RandomCase c = MakeRandomCase(static_cast<unsigned>(k));
    SCOPED_TRACE(c.what);
    TetMesh& mesh = c.mesh;
    const Index tetsIn = mesh.NumberOfTets();
    const std::map<int, double> volumes = RegionVolumes(mesh);
    const auto constrained = Triangles(mesh, true);
    const auto surface = Triangles(mesh, false);
    const RemeshResult result = Remesh(mesh, c.options);
    ASSERT_TRUE(result.ok) << result.error;
    const ConformityReport report = EvaluateConformity(mesh, nullptr, nullptr);
    ASSERT_TRUE(report.IsValid()) << report.Format();
    const std::map<int, double> after = RegionVolumes(mesh);
    ASSERT_EQ(after.size(), volumes.size());
    for (const auto& [ref, volume] : volumes)
      EXPECT_NEAR(after.at(ref), volume, 1e-9 * volume) << "region " << ref;
    EXPECT_EQ(Triangles(mesh, true), constrained);
    if (c.options.freezeSurface)
      EXPECT_EQ(Triangles(mesh, false), surface);
    grown += mesh.NumberOfTets() > tetsIn;
  }
  // The cases do adapt: most refine (the sizes are below the input's).
  EXPECT_GT(grown, cases / 2);
}
