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

#include <mutex>

using namespace paraadapt;
using namespace paraadapt_test;

namespace
{
/// The union of the pieces, points matched by their exact coordinates, with
/// their metric, each tet's reference and each triangle but the loop's cuts
/// once (a constrained one may be on the boundary: the L-shaped cases have
/// their region interface there).
TetMesh Stitch(const std::vector<TetMesh>& pieces)
{
  TetMesh out;
  std::map<Point3, Index> id;
  std::set<std::array<Index, 3>> triangles;
  for (const TetMesh& piece : pieces)
  {
    std::vector<Index> local(piece.NumberOfPoints());
    for (Index p = 0; p < piece.NumberOfPoints(); ++p)
    {
      const auto it = id.emplace(piece.Point(p), out.NumberOfPoints());
      if (it.second)
      {
        out.coords.insert(
          out.coords.end(), piece.coords.begin() + 3 * p, piece.coords.begin() + 3 * p + 3);
        out.metric.insert(
          out.metric.end(), piece.metric.begin() + 6 * p, piece.metric.begin() + 6 * p + 6);
      }
      local[p] = it.first->second;
    }
    for (Index t = 0; t < piece.TetCapacity(); ++t)
      if (piece.IsTetAlive(t))
      {
        const Index* v = piece.Tet(t);
        const Index added = out.AddTet(local[v[0]], local[v[1]], local[v[2]], local[v[3]]);
        out.tetRefs[added] = piece.tetRefs[t];
      }
    for (Index s = 0; s < piece.TriangleCapacity(); ++s)
      if (piece.IsTriangleAlive(s) && piece.triRefs[s] != CutFaceRef)
      {
        const Index* v = piece.Triangle(s);
        std::array<Index, 3> key{ local[v[0]], local[v[1]], local[v[2]] };
        std::sort(key.begin(), key.end());
        if (triangles.insert(key).second)
          out.AddTriangle(local[v[0]], local[v[1]], local[v[2]], piece.triRefs[s]);
      }
  }
  out.BuildAdjacency();
  return out;
}
} // namespace

TEST(LevelAdaptRandomCases, ThePiecesOfEveryCaseFormOneValidMeshWithItsVolumes)
{
  const int first = EnvCount("PARAADAPT_RANDOM_FIRST", 0);
  const int cases = EnvCount("PARAADAPT_RANDOM_CASES", 6);
  int multiLevel = 0;
  for (int k = first; k < first + cases; ++k)
  {
    RandomCase c = MakeRandomCase(static_cast<unsigned>(k), false);
    std::mt19937 rng(1000003u * static_cast<unsigned>(k) + 7u);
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
    std::mutex mutex;
    const LevelAdaptResult result = AdaptInLevels(mesh, options,
      [&](TetMesh& piece, int, int)
      {
        std::lock_guard<std::mutex> lock(mutex);
        pieces.push_back(std::move(piece));
        return true;
      });
    ASSERT_TRUE(result.ok) << result.error;
    multiLevel += result.levels.size() >= 2;
    const TetMesh all = Stitch(pieces);
    EXPECT_EQ(all.NumberOfTets(), result.finishedTets);
    const ConformityReport report = EvaluateConformity(all, nullptr, nullptr);
    ASSERT_TRUE(report.IsValid()) << report.Format();
    const std::map<int, double> after = RegionVolumes(all);
    ASSERT_EQ(after.size(), volumes.size());
    for (const auto& [ref, volume] : volumes)
      EXPECT_NEAR(after.at(ref), volume, 1e-9 * volume) << "region " << ref;
  }
  EXPECT_GT(multiLevel, 0); // the loop did run its levels
}
