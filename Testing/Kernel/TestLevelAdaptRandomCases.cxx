// The parallel loop (AdaptInLevels) on random cases (RandomCases.h, without
// constrained boundary patches): 2 to 6 parts at level 1, 1 or 2 threads, a
// random number of interface layers and tets per part. The finished pieces,
// stitched by the coordinates of their points (not by the global ids under
// test), must be one valid conforming mesh with every region's volume kept.
//
// PARAADAPT_RANDOM_CASES=N (default 6) and PARAADAPT_RANDOM_FIRST=K (default
// 0) choose the seeds.
#include "ConformityReport.h"
#include "LevelAdapt.h"
#include "RandomCases.h"

#include <gtest/gtest.h>

#include <vector>

using namespace paraadapt;
using namespace paraadapt_test;

TEST(LevelAdaptRandomCases, ThePiecesOfEveryCaseFormOneValidMeshWithItsVolumes)
{
  int multiLevel = 0;
  for (const unsigned k : RandomSeeds(6))
  {
    RandomCase c = MakeRandomCase(k, false);
    std::mt19937 rng(1000003u * k + 7u);
    LevelAdaptOptions options;
    options.remesh = c.options;
    options.parts = std::uniform_int_distribution<int>(2, 6)(rng);
    options.threads = std::uniform_int_distribution<int>(1, 2)(rng);
    options.interfaceLayers = std::uniform_int_distribution<int>(1, 2)(rng);
    options.minTetsPerPart = std::uniform_int_distribution<int>(50, 800)(rng);
    SCOPED_TRACE(c.what + "; loop: " + std::to_string(options.parts) + " parts, " +
      std::to_string(options.threads) + " threads, " + std::to_string(options.interfaceLayers) +
      " layers, " + std::to_string(options.minTetsPerPart) + " tets per part");
    TetMesh& mesh = c.mesh;
    mesh.BuildAdjacency();
    const std::map<int, double> volumes = RegionVolumes(mesh);
    std::vector<TetMesh> pieces;
    const LevelAdaptResult result = AdaptKeepingPieces(mesh, options, pieces);
    ASSERT_TRUE(result.ok) << result.error;
    multiLevel += result.levels.size() >= 2;
    // The constrained triangles too: an L puts part of the region interface
    // on the boundary.
    const TetMesh all = StitchByCoordinates(pieces, true);
    EXPECT_EQ(all.NumberOfTets(), result.finishedTets);
    const ConformityReport report = EvaluateConformity(all, nullptr, nullptr);
    ASSERT_TRUE(report.IsValid()) << report.Format();
    EXPECT_TRUE(SameVolumes(volumes, RegionVolumes(all), 1e-9)) << "regions";
  }
  EXPECT_GT(multiLevel, 0); // the loop did run its levels
}
