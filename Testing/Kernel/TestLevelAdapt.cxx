// The level loop: parts extracted with their cuts, merged back by global id,
// next interfaces with the cavity correction, and the whole loop, whose
// finished pieces, stitched by coordinates (not by the ids under test), must
// be one valid conforming mesh of the cube.
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "Interface.h"
#include "KernelTestUtilities.h"
#include "LevelAdapt.h"
#include "MeshFixtures.h"
#include "MeshPacking.h"
#include "Metric.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>

using namespace paraadapt;

namespace
{
/// The metric of the size h everywhere, and the adjacency the steps need.
void SetUniformMetric(TetMesh& mesh, double h)
{
  paraadapt_test::SetUniformMetric(mesh, h);
  if (!mesh.HasAdjacency())
    mesh.BuildAdjacency();
}

int CountRef(const TetMesh& mesh, int ref)
{
  int n = 0;
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
    n += mesh.IsTriangleAlive(s) && mesh.triRefs[s] == ref;
  return n;
}

using paraadapt_test::StitchByCoordinates;

struct LoopRun
{
  LevelAdaptResult result;
  std::vector<TetMesh> pieces;
};

LoopRun AdaptCube(int n, double h, int parts, int threads, double minTets = 50.0,
  int interfaceLayers = LevelAdaptOptions().interfaceLayers)
{
  TetMesh mesh = MakeCubeMesh(n);
  SetUniformMetric(mesh, h);
  LevelAdaptOptions options;
  options.interfaceLayers = interfaceLayers;
  options.parts = parts;
  options.threads = threads;
  options.minTetsPerPart = minTets;
  LoopRun run;
  run.result = paraadapt_test::AdaptKeepingPieces(mesh, options, run.pieces);
  return run;
}
/// The two halves x < 0.5 and x >= 0.5 (by each tet's first vertex) of `mesh`.
std::vector<TetMesh> HalvesOf(const TetMesh& mesh)
{
  std::vector<int> part(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    part[t] = mesh.PointPtr(mesh.Tet(t)[0])[0] < 0.5 ? 0 : 1;
  return ExtractParts(mesh, part, 2);
}
} // namespace

TEST(LevelAdapt, ExtractPartsThenMergeGivesTheMeshBack)
{
  TetMesh mesh = MakeCubeMesh(4);
  SetUniformMetric(mesh, 0.3);
  std::vector<TetMesh> pieces = HalvesOf(mesh);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_GT(CountRef(pieces[0], CutFaceRef), 0);
  EXPECT_EQ(CountRef(pieces[0], CutFaceRef), CountRef(pieces[1], CutFaceRef));
  EXPECT_EQ(pieces[0].NumberOfTets() + pieces[1].NumberOfTets(), mesh.NumberOfTets());

  TetMesh merged = MergeByGlobalId(pieces);
  EXPECT_EQ(merged.NumberOfTets(), mesh.NumberOfTets());
  EXPECT_EQ(merged.NumberOfPoints(), mesh.NumberOfPoints());
  EXPECT_EQ(CountRef(merged, CutFaceRef), 0) << "the cut is interior once merged";
  EXPECT_EQ(merged.NumberOfTriangles(), mesh.NumberOfTriangles());
  EXPECT_TRUE(EvaluateConformity(merged, nullptr, nullptr).IsValid());
}

TEST(LevelAdapt, MergeKeepsFacesAgainstFinishedPiecesConstrained)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.3);
  mesh.pointGlobalIds.resize(mesh.NumberOfPoints());
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    mesh.pointGlobalIds[p] = p;
  std::vector<char> keep(mesh.TetCapacity(), 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    keep[t] = mesh.PointPtr(mesh.Tet(t)[0])[2] < 0.5;
  std::vector<TetMesh> pieces;
  pieces.push_back(ExtractTets(mesh, keep, nullptr, ConstrainedFaceRef));
  const int constrained = CountRef(pieces[0], ConstrainedFaceRef);
  ASSERT_GT(constrained, 0);
  TetMesh merged = MergeByGlobalId(pieces);
  EXPECT_EQ(CountRef(merged, ConstrainedFaceRef), constrained);
}

TEST(LevelAdapt, MergeKeepsOneTrianglePerFaceOrientationAndKind)
{
  TetMesh mesh = MakeCubeMesh(2);
  SetUniformMetric(mesh, 0.3);
  std::vector<TetMesh> pieces = HalvesOf(mesh);
  TetMesh& piece = pieces[0];
  Index surface = InvalidIndex;
  for (Index s = 0; s < piece.TriangleCapacity() && surface == InvalidIndex; ++s)
    if (piece.IsTriangleAlive(s) && piece.triRefs[s] >= 0)
      surface = s;
  ASSERT_NE(surface, InvalidIndex);
  const Index a = piece.Triangle(surface)[0], b = piece.Triangle(surface)[1],
              c = piece.Triangle(surface)[2];
  const int ref = piece.triRefs[surface];
  std::vector<TetMesh> copies = pieces;
  const TetMesh plain = MergeByGlobalId(copies);
  piece.AddTriangle(b, c, a, ref);                // the same face and orientation: dropped
  piece.AddTriangle(a, c, b, ref);                // the other orientation: kept
  piece.AddTriangle(c, b, a, ConstrainedFaceRef); // constrained, on a boundary face: kept
  const TetMesh merged = MergeByGlobalId(pieces);
  EXPECT_EQ(CountRef(merged, ref), CountRef(plain, ref) + 1);
  EXPECT_EQ(CountRef(merged, ConstrainedFaceRef), CountRef(plain, ConstrainedFaceRef) + 1);
  EXPECT_EQ(merged.NumberOfTriangles(), plain.NumberOfTriangles() + 2);
}

TEST(LevelAdapt, DropMirroredTrianglesKeepsASurfaceOnOneSideOfACut)
{
  // An internal surface on the plane x = 1/2, cut there: only the side its
  // triangles face out of keeps them.
  TetMesh mesh = MakeCubeMesh(2);
  SetUniformMetric(mesh, 0.3);
  const Index before = mesh.NumberOfTriangles();
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.NeighborTet(t, f);
      const Index* v = mesh.Tet(t);
      const Index a = v[TetMesh::FaceVertex(f, 0)], b = v[TetMesh::FaceVertex(f, 1)],
                  c = v[TetMesh::FaceVertex(f, 2)];
      const bool onPlane =
        mesh.PointPtr(a)[0] == 0.5 && mesh.PointPtr(b)[0] == 0.5 && mesh.PointPtr(c)[0] == 0.5;
      if (n != InvalidIndex && onPlane && mesh.PointPtr(v[f])[0] < 0.5)
        mesh.AddTriangle(a, b, c, 7); // faces out of the x < 1/2 tet
    }
  const Index internal = mesh.NumberOfTriangles() - before;
  ASSERT_GT(internal, 0);
  std::vector<int> part(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    double x = 0;
    for (int k = 0; k < 4; ++k)
      x += mesh.PointPtr(mesh.Tet(t)[k])[0];
    part[t] = x < 2.0 ? 0 : 1;
  }
  std::vector<TetMesh> pieces = ExtractParts(mesh, part, 2);
  EXPECT_EQ(CountRef(pieces[0], 7), internal);
  EXPECT_EQ(CountRef(pieces[1], 7), 0);
  TetMesh merged = MergeByGlobalId(pieces);
  EXPECT_EQ(CountRef(merged, 7), internal);
}

TEST(LevelAdapt, CavityCorrectionEnlargesTheInterfaceWhereTheMeshIsTooCoarse)
{
  // Cells of 1/8 against a size of 0.08: every edge too long (insertions
  // everywhere), on a part wide enough for the cavities to stay near the cut.
  TetMesh mesh = MakeCubeMesh(8);
  SetUniformMetric(mesh, 0.08);
  std::vector<TetMesh> pieces = HalvesOf(mesh);
  const RemeshOptions options;
  const std::vector<char> plain = NextInterfaceTets(pieces[0], options, false);
  const std::vector<char> corrected = NextInterfaceTets(pieces[0], options, true);
  int nPlain = 0, nCorrected = 0;
  for (std::size_t t = 0; t < plain.size(); ++t)
  {
    nPlain += plain[t];
    nCorrected += corrected[t];
    EXPECT_TRUE(!plain[t] || corrected[t]) << "tet " << t;
  }
  EXPECT_GT(nPlain, 0);
  EXPECT_GT(nCorrected, nPlain);
  // The correction adds cavities around the cut, not the whole part.
  EXPECT_LT(nCorrected, pieces[0].NumberOfTets()) << nPlain << " plain";
  // A part without cut faces has no next interface.
  TetMesh whole = MakeCubeMesh(2);
  SetUniformMetric(whole, 0.3);
  const std::vector<char> none = NextInterfaceTets(whole, options, true);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

TEST(LevelAdapt, EachInterfaceLayerAddsTheTetsSharingAPointWithTheLast)
{
  TetMesh mesh = MakeCubeMesh(8);
  SetUniformMetric(mesh, 0.125);
  std::vector<TetMesh> pieces = HalvesOf(mesh);
  const TetMesh& piece = pieces[0];
  const RemeshOptions options;
  for (const bool correction : { false, true })
  {
    std::vector<char> previous = NextInterfaceTets(piece, options, correction, 1);
    for (int layers = 2; layers <= 3; ++layers)
    {
      const std::vector<char> grown = NextInterfaceTets(piece, options, correction, layers);
      // Exactly the tets with a point of a tet of the layer before.
      std::vector<char> points(piece.NumberOfPoints(), 0);
      for (Index t = 0; t < piece.TetCapacity(); ++t)
        if (previous[t])
          for (int k = 0; k < 4; ++k)
            points[piece.Tet(t)[k]] = 1;
      int added = 0;
      for (Index t = 0; t < piece.TetCapacity(); ++t)
      {
        const Index* v = piece.Tet(t);
        const bool near = points[v[0]] || points[v[1]] || points[v[2]] || points[v[3]];
        EXPECT_EQ(grown[t] != 0, near) << "tet " << t << ", " << layers << " layers";
        added += grown[t] && !previous[t];
      }
      EXPECT_GT(added, 0) << layers << " layers, correction " << correction;
      previous = grown;
    }
  }
  // No cut, no interface, however many layers.
  TetMesh whole = MakeCubeMesh(2);
  SetUniformMetric(whole, 0.3);
  const std::vector<char> none = NextInterfaceTets(whole, options, true, 3);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

TEST(LevelAdapt, NewPointIdsAreDisjointAcrossPartsAndLevels)
{
  EXPECT_EQ(NewPointIdBase(100, 1, 0), 100);
  EXPECT_EQ(NewPointIdBase(100, 1, 1), 100 + (GlobalId(1) << 32));
  EXPECT_EQ(NewPointIdBase(100, 2, 0), 100 + (GlobalId(1) << 48));
  EXPECT_THROW(NewPointIdBase(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(NewPointIdBase(0, 1, 1 << 16), std::invalid_argument);
}

TEST(LevelAdapt, PartsShrinkWithTheWork)
{
  EXPECT_EQ(PartsForLevel(1e6, 1e5, 64), 10);
  EXPECT_EQ(PartsForLevel(1e6, 1e5, 4), 4);
  EXPECT_EQ(PartsForLevel(10.0, 1e5, 4), 1);
  EXPECT_EQ(PartsForLevel(1e6, 0.0, 4), 4);
}

TEST(LevelAdapt, AnInterfaceLargerThanTheCoarseInputStillShrinks)
{
  // Level 1 refined a coarse domain: its interface outnumbers the level's input
  // but is a small share of what the level made, so level 2 keeps its parts.
  TetMesh interface = MakeCubeMesh(4); // 384 tets
  paraadapt_test::SetUniformMetric(interface, 0.02);
  LevelAdaptOptions options;
  options.minTetsPerPart = 1000;
  const double estimate = EstimatedTets(interface);
  ASSERT_GT(estimate, 4 * options.minTetsPerPart);
  EXPECT_EQ(NextLevelParts(384, estimate, 100 * 384, 1, 4, options), 4);
  // Nearly all of the level carried over: one part, so the loop ends.
  EXPECT_EQ(NextLevelParts(384, estimate, 400, 1, 4, options), 1);
  EXPECT_EQ(NextLevelParts(0, 0.0, 400, 1, 4, options), 0);
  // The loop itself: a 162-tet cube refined into 4 parts, with the paper's
  // one interface layer (with two, so small a cube hands over 90 % of the
  // level and the loop rightly ends in one part).
  const LoopRun run = AdaptCube(3, 0.12, 4, 1, 50.0, 1);
  ASSERT_TRUE(run.result.ok) << run.result.error;
  ASSERT_GE(run.result.levels.size(), 2u);
  ASSERT_GT(run.result.levels[0].interfaceTets, run.result.levels[0].domainTets);
  EXPECT_GT(run.result.levels[1].parts, 1);
}

TEST(LevelAdapt, PiecesFormOneConformingMeshOfTheCube)
{
  const LoopRun run = AdaptCube(3, 0.12, 4, 2);
  ASSERT_TRUE(run.result.ok) << run.result.error;
  ASSERT_GE(run.result.levels.size(), 2u);
  EXPECT_EQ(run.result.levels.front().parts, 4);
  EXPECT_EQ(run.result.levels.back().interfaceTets, 0);
  std::int64_t finished = 0;
  for (std::size_t k = 0; k < run.result.levels.size(); ++k)
  {
    const LevelStats& s = run.result.levels[k];
    finished += s.finishedTets;
    EXPECT_EQ(s.totalFinished, finished);
    if (k > 0)
      EXPECT_EQ(s.domainTets, run.result.levels[k - 1].interfaceTets);
  }
  const TetMesh all = StitchByCoordinates(run.pieces);
  EXPECT_EQ(all.NumberOfTets(), finished);
  const ConformityReport r = EvaluateConformity(all, nullptr, nullptr);
  EXPECT_TRUE(r.IsValid()) << r.Format();
  EXPECT_NEAR(paraadapt_test::TotalVolume(all), 1.0, 1e-12);
  EXPECT_GT(double(r.lengthUnit) / r.edges, 0.9) << r.Format();
  EXPECT_GT(r.qualityMin, 0.15) << r.Format(); // no degenerate tet along the frozen cuts
  // The surface is the cube's, each of its triangles once.
  for (Index s = 0; s < all.TriangleCapacity(); ++s)
  {
    const int axis = (all.triRefs[s] - 1) / 2;
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(all.PointPtr(all.Triangle(s)[k])[axis], (all.triRefs[s] - 1) % 2);
  }
}

TEST(LevelAdapt, FrozenCutsLeaveNoDegenerateEdgeInAStrongAnisotropicStep)
{
  // One step from the 162-tet cube to cube-linear's layer at a complexity of
  // 20 000: beside the frozen cuts, surface bisections and collapses that
  // could each make a bad ball a little worse went on until two surface
  // points stood 1e-14 apart (shortest edge 0.00 in the metric, quality 0).
  TetMesh mesh = MakeCubeMesh(3);
  const double scale = ComplexityScaleFactor(AnalyticMetricKind::CubeLinear, 20000.0);
  SetAnalyticMetric(mesh, AnalyticMetricKind::CubeLinear, scale);
  LevelAdaptOptions options;
  options.parts = 2;
  options.threads = 2;
  options.minTetsPerPart = 1000.0;
  std::vector<TetMesh> pieces;
  const LevelAdaptResult result = paraadapt_test::AdaptKeepingPieces(mesh, options, pieces);
  ASSERT_TRUE(result.ok) << result.error;
  TetMesh all = StitchByCoordinates(pieces);
  SetAnalyticMetric(all, AnalyticMetricKind::CubeLinear, scale);
  const ConformityReport r = EvaluateConformity(all, nullptr, nullptr);
  EXPECT_TRUE(r.IsValid()) << r.Format();
  // The serial remesher's shortest edge on this step is 0.55.
  EXPECT_GT(r.lengthMin, 0.3) << r.Format();
  EXPECT_GT(r.qualityMin, 0.001) << r.Format();
}

TEST(LevelAdapt, ThreadsDoNotChangeTheMesh)
{
  const LoopRun one = AdaptCube(3, 0.15, 3, 1);
  const LoopRun two = AdaptCube(3, 0.15, 3, 2);
  ASSERT_TRUE(one.result.ok && two.result.ok);
  ASSERT_EQ(one.result.levels.size(), two.result.levels.size());
  for (std::size_t k = 0; k < one.result.levels.size(); ++k)
  {
    EXPECT_EQ(one.result.levels[k].finishedTets, two.result.levels[k].finishedTets);
    EXPECT_EQ(one.result.levels[k].interfaceTets, two.result.levels[k].interfaceTets);
  }
}

TEST(LevelAdapt, OnePartIsTheSerialRemesher)
{
  const LoopRun run = AdaptCube(3, 0.15, 1, 1);
  ASSERT_TRUE(run.result.ok);
  ASSERT_EQ(run.result.levels.size(), 1u);
  TetMesh serial = MakeCubeMesh(3);
  SetUniformMetric(serial, 0.15);
  CanonicalOrder(serial); // as AdaptPart does: the remesher depends on the order
  ASSERT_TRUE(Remesh(serial).ok);
  EXPECT_EQ(run.result.finishedTets, serial.NumberOfTets());
}

TEST(LevelAdapt, EachPartLeavesMemoryBeforeTheNextIsRemeshed)
{
  // More parts than threads keep memory at one part per thread only if a
  // remeshed part's arrays go as soon as it is written, not when the level
  // ends (TetMesh::Clear keeps their capacity).
  TetMesh mesh = MakeCubeMesh(6);
  SetUniformMetric(mesh, 0.1);
  std::vector<TetMesh> pieces;
  std::string error;
  ASSERT_TRUE(CutLevel(mesh, 1, 3, WorkMode::Anisotropic, PartitionMethod::BFSRestart, pieces,
    nullptr, error)) << error;
  ASSERT_EQ(pieces.size(), 3u);
  LevelAdaptOptions options;
  options.threads = 1;
  std::vector<int> written;
  const auto holds = [](const TetMesh& m)
  {
    return m.coords.capacity() + m.metric.capacity() + m.pointGlobalIds.capacity() +
      m.tetVertices.capacity() + m.tetNeighbors.capacity() + m.tetRefs.capacity() +
      m.triVertices.capacity() + m.triRefs.capacity();
  };
  const LevelRun run = RunLevel(pieces, { 0, 1, 2 }, options, 1,
    [&](TetMesh& finished, int, int part)
    {
      EXPECT_GT(finished.NumberOfTets(), 0);
      for (int j = 0; j <= part; ++j)
        EXPECT_EQ(holds(pieces[j]), 0u) << "part " << j << " still holds its arrays when part "
                                        << part << " is written";
      for (int j = part + 1; j < 3; ++j)
        EXPECT_GT(pieces[j].NumberOfTets(), 0) << "part " << j << " was remeshed too early";
      written.push_back(part);
      return true;
    });
  ASSERT_TRUE(run.ok) << run.error;
  EXPECT_EQ(written, (std::vector<int>{ 0, 1, 2 }));
  EXPECT_GT(run.interface.NumberOfTets(), 0);
}

TEST(LevelAdapt, FirstLevelPartsBoundTheTetsPerPart)
{
  // One part per core unless a bound asks for more: a multiple of the cores.
  EXPECT_EQ(FirstLevelParts(1e8, 2, 0.0, 1000000), 2);
  EXPECT_EQ(FirstLevelParts(1e8, 2, 1e8, 1000000), 2);
  EXPECT_EQ(FirstLevelParts(1e8, 2, 1e7, 1000000), 10);
  EXPECT_EQ(FirstLevelParts(1.01e8, 2, 1e7, 1000000), 12);
  EXPECT_EQ(FirstLevelParts(1e8, 3, 1e7, 1000000), 12);
  EXPECT_EQ(FirstLevelParts(6e7, 3, 1e7, 1000000), 6); // exactly the bound
  EXPECT_EQ(FirstLevelParts(6e7 + 1, 3, 1e7, 1000000), 9);
  // Never more parts than tets, nor than NewPointIdBase has blocks, and
  // still whole rounds of the cores when either clamps.
  EXPECT_EQ(FirstLevelParts(1e8, 2, 1e7, 7), 6);
  EXPECT_EQ(FirstLevelParts(1e8, 3, 1e7, 7), 6);
  EXPECT_EQ(FirstLevelParts(1e12, 4, 1.0, 1LL << 40), MaxPartsPerLevel);
  EXPECT_EQ(FirstLevelParts(1e12, 3, 1.0, 1LL << 40), MaxPartsPerLevel / 3 * 3);
  EXPECT_EQ(FirstLevelParts(1e8, 4, 1e7, 2), 2); // fewer tets than cores
  EXPECT_EQ(FirstLevelParts(1e8, 4, 0.0, 2), 2);
  EXPECT_EQ(FirstLevelParts(0.0, 0, 1e7, 0), 1);
}

TEST(LevelAdapt, AFailingSinkStopsTheLoopWithAnError)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetUniformMetric(mesh, 0.15);
  LevelAdaptOptions options;
  options.parts = 2;
  options.minTetsPerPart = 10;
  const LevelAdaptResult result =
    AdaptInLevels(mesh, options, [](TetMesh&, int, int) { return false; });
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("could not be stored"), std::string::npos) << result.error;
}

TEST(LevelAdapt, MissingMetricIsAnError)
{
  TetMesh mesh = MakeCubeMesh(2);
  const LevelAdaptResult result =
    AdaptInLevels(mesh, LevelAdaptOptions(), [](TetMesh&, int, int) { return true; });
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("metric"), std::string::npos);
}

TEST(LevelAdapt, PackedMeshesComeBackWhole)
{
  TetMesh mesh = MakeCubeMesh(2);
  SetUniformMetric(mesh, 0.3);
  mesh.pointGlobalIds.assign(mesh.NumberOfPoints(), 7);
  mesh.RemoveTet(3); // a hole is dropped
  const std::vector<char> packed = PackMesh(mesh);
  TetMesh back;
  std::string error;
  ASSERT_TRUE(UnpackMesh(packed.data(), packed.size(), back, error)) << error;
  EXPECT_EQ(back.NumberOfTets(), mesh.NumberOfTets());
  EXPECT_EQ(back.NumberOfTriangles(), mesh.NumberOfTriangles());
  EXPECT_EQ(back.coords, mesh.coords);
  EXPECT_EQ(back.metric, mesh.metric);
  EXPECT_EQ(back.pointGlobalIds, mesh.pointGlobalIds);
  EXPECT_TRUE(back.HasAdjacency());
  // Without adjacency (a piece to be merged): the same mesh, no neighbours.
  TetMesh bare;
  ASSERT_TRUE(UnpackMesh(packed.data(), packed.size(), bare, error, false)) << error;
  EXPECT_EQ(bare.tetVertices, back.tetVertices);
  EXPECT_EQ(bare.triVertices, back.triVertices);
  EXPECT_FALSE(bare.HasAdjacency());
  EXPECT_FALSE(UnpackMesh(packed.data(), packed.size() - 1, back, error));
  EXPECT_FALSE(UnpackMesh(packed.data() + 8, packed.size() - 8, back, error));
  std::vector<char> corrupt = packed;
  const Index outOfRange = 1 << 20; // the last triangle's last vertex, before the refs
  std::memcpy(
    corrupt.data() + corrupt.size() - sizeof(int) * mesh.NumberOfTriangles() - sizeof(Index),
    &outOfRange, sizeof(Index));
  EXPECT_FALSE(UnpackMesh(corrupt.data(), corrupt.size(), back, error));
}
