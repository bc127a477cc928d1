// The remesher on random cases (RandomCases.h): each must end valid
// (CheckTopology after every pass, and the independent EvaluateConformity),
// with every region's volume, the constrained triangles and (when frozen)
// the whole surface as they were.
//
// PARAADAPT_RANDOM_CASES=N (default 16) and PARAADAPT_RANDOM_FIRST=K (default
// 0) choose the seeds, so that a long run (hundreds of cases) can be made by
// hand and a failing seed replayed alone; PARAADAPT_RANDOM_REPORT prints
// each case's figures (in its own metric).
#include "ConformityReport.h"
#include "RandomCases.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace paraadapt;
using namespace paraadapt_test;

TEST(RemesherRandomCases, EveryCaseEndsValidWithItsVolumesAndConstraintsKept)
{
  const std::vector<unsigned> seeds = RandomSeeds(16);
  Index grown = 0;
  for (const unsigned k : seeds)
  {
    RandomCase c = MakeRandomCase(k);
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
    if (std::getenv("PARAADAPT_RANDOM_REPORT")) // one line per case, for surveys by hand
      std::printf("%s\n  -> %lld tets, unit %.2f %%, lengths %.3f-%.3f, min q %.4f\n",
        c.what.c_str(), static_cast<long long>(mesh.NumberOfTets()),
        100.0 * double(report.lengthUnit) / double(std::max<std::int64_t>(report.edges, 1)),
        report.lengthMin, report.lengthMax, report.qualityMin);
    EXPECT_TRUE(SameVolumes(volumes, RegionVolumes(mesh), 1e-9)) << "regions";
    EXPECT_EQ(Triangles(mesh, true), constrained);
    if (c.options.freezeSurface)
      EXPECT_EQ(Triangles(mesh, false), surface);
    grown += mesh.NumberOfTets() > tetsIn;
  }
  // The cases do adapt: most refine (the sizes are below the input's).
  EXPECT_GT(grown, Index(seeds.size() / 2));
}
