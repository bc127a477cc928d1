// The conformity report: exact counts on known meshes, validity defects, and
// the same report whether a mesh is evaluated whole or as separate pieces.
#include "AnalyticMetric.h"
#include "ConformityReport.h"
#include "MeshFixtures.h"
#include "TetMesh.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <array>
#include <map>

using namespace paraadapt;

namespace
{
void SetCubeLinearMetric(TetMesh& mesh)
{
  paraadapt::SetAnalyticMetric(mesh, AnalyticMetricKind::CubeLinear);
}

/// A piece of `mesh`: the given tets and triangles, with only the points they
/// use, renumbered, and the original ids as global ids.
TetMesh ExtractPiece(const TetMesh& mesh, const std::vector<Index>& tets,
  const std::vector<Index>& triangles)
{
  TetMesh piece;
  std::map<Index, Index> local;
  auto use = [&](Index p) {
    auto it = local.find(p);
    if (it != local.end())
    {
      return it->second;
    }
    const Index q = piece.AddPoint(mesh.Point(p));
    const SymTensor m = mesh.Metric(p);
    piece.metric.resize(6 * static_cast<size_t>(q + 1));
    std::copy(m.begin(), m.end(), piece.metric.begin() + 6 * q);
    piece.pointGlobalIds.resize(static_cast<size_t>(q + 1));
    piece.pointGlobalIds[q] = p;
    local[p] = q;
    return q;
  };
  for (Index t : tets)
  {
    const Index* v = mesh.Tet(t);
    piece.AddTet(use(v[0]), use(v[1]), use(v[2]), use(v[3]), mesh.tetRefs[t]);
  }
  for (Index s : triangles)
  {
    const Index* v = mesh.Triangle(s);
    piece.AddTriangle(use(v[0]), use(v[1]), use(v[2]), mesh.triRefs[s]);
  }
  return piece;
}

double CentroidX(const TetMesh& mesh, const Index* v, int n)
{
  double x = 0;
  for (int k = 0; k < n; ++k)
  {
    x += mesh.PointPtr(v[k])[0];
  }
  return x / n;
}

/// Evaluates pieces as the MPI filter does: boundary and triangle points are
/// candidates, counted once after gathering.
ConformityReport EvaluatePieces(const std::vector<TetMesh>& pieces)
{
  ConformityReport total;
  ConformityCandidates all;
  for (const TetMesh& piece : pieces)
  {
    std::vector<char> shared = PieceBoundaryPoints(piece);
    for (Index s = 0; s < piece.TriangleCapacity(); ++s)
    {
      for (int k = 0; k < 3; ++k)
      {
        shared[piece.Triangle(s)[k]] = 1;
      }
    }
    ConformityCandidates candidates;
    total.Merge(EvaluateConformity(piece, &shared, &candidates));
    all.Append(candidates);
  }
  total.Merge(FinishCandidates(all));
  return total;
}
} // namespace

TEST(ConformityReport, CubeCountsFollowEuler)
{
  const int n = 4;
  TetMesh mesh = MakeCubeMesh(n);
  SetCubeLinearMetric(mesh);
  const ConformityReport r = EvaluateConformity(mesh, nullptr, nullptr);
  const std::int64_t v = (n + 1) * (n + 1) * (n + 1), t = 6 * n * n * n;
  const std::int64_t f = (4 * t + 12 * n * n) / 2;
  EXPECT_EQ(r.vertices, v);
  EXPECT_EQ(r.tets, t);
  EXPECT_EQ(r.triangles, f);
  EXPECT_EQ(r.edges, v + f - t - 1); // Euler characteristic of a ball
  EXPECT_EQ(r.lengthShort + r.lengthUnit + r.lengthLong, r.edges);
  std::int64_t q = 0, l = 0;
  for (int i = 0; i < ConformityReport::NumberOfBuckets; ++i)
  {
    q += r.qualityHistogram[i];
    l += r.lengthHistogram[i];
  }
  EXPECT_EQ(q, t);
  EXPECT_EQ(l, r.edges);
  EXPECT_TRUE(r.IsValid()) << r.Format();
  EXPECT_LE(r.qualityMax, 1.0 + 1e-12);
  EXPECT_GT(r.qualityMin, 0.0);
}

TEST(ConformityReport, PiecesGiveTheReportOfTheWhole)
{
  const int n = 6;
  TetMesh mesh = MakeCubeMesh(n);
  SetCubeLinearMetric(mesh);
  const ConformityReport whole = EvaluateConformity(mesh, nullptr, nullptr);

  // Three slabs by tet centroid; surface triangles deliberately given to a
  // piece other than their tet's, as a redistribution may do.
  std::vector<std::vector<Index>> tets(3), triangles(3);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    tets[std::min(2, static_cast<int>(3 * CentroidX(mesh, mesh.Tet(t), 4)))].push_back(t);
  }
  for (Index s = 0; s < mesh.TriangleCapacity(); ++s)
  {
    const int slab = std::min(2, static_cast<int>(3 * CentroidX(mesh, mesh.Triangle(s), 3)));
    triangles[(slab + 1) % 3].push_back(s);
  }
  std::vector<TetMesh> pieces;
  for (int k = 0; k < 3; ++k)
  {
    pieces.push_back(ExtractPiece(mesh, tets[k], triangles[k]));
  }
  const ConformityReport split = EvaluatePieces(pieces);
  EXPECT_EQ(split.Format(), whole.Format());
  EXPECT_TRUE(split.IsValid());
}

TEST(ConformityReport, MissingAndOrphanTrianglesAcrossPieces)
{
  const int n = 3;
  TetMesh mesh = MakeCubeMesh(n);
  SetCubeLinearMetric(mesh);
  std::vector<Index> all(mesh.TetCapacity());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    all[t] = t;
  }
  std::vector<Index> someTriangles;
  for (Index s = 1; s < mesh.TriangleCapacity(); ++s) // triangle 0 is missing
  {
    someTriangles.push_back(s);
  }
  std::vector<Index> firstHalf(all.begin(), all.begin() + all.size() / 2);
  std::vector<Index> secondHalf(all.begin() + all.size() / 2, all.end());
  std::vector<TetMesh> pieces = { ExtractPiece(mesh, firstHalf, {}),
    ExtractPiece(mesh, secondHalf, someTriangles) };
  ConformityReport r = EvaluatePieces(pieces);
  EXPECT_EQ(r.uncoveredFaces, 1);
  EXPECT_EQ(r.orphanTriangles, 0);
  EXPECT_FALSE(r.IsValid());

  // A triangle that is no face of any tet.
  TetMesh extra = MakeCubeMesh(1);
  SetCubeLinearMetric(extra);
  extra.AddTriangle(0, 3, 5, 9);
  r = EvaluateConformity(extra, nullptr, nullptr);
  EXPECT_EQ(r.orphanTriangles, 1);
}

TEST(ConformityReport, FaceOfThreeTetsAndInvertedTet)
{
  TetMesh mesh;
  mesh.AddPoint({ 0, 0, 0 });
  mesh.AddPoint({ 1, 0, 0 });
  mesh.AddPoint({ 0, 1, 0 });
  mesh.AddPoint({ 0, 0, 1 });
  mesh.AddPoint({ 0, 0, -1 });
  mesh.AddPoint({ 0.1, 0.1, 2 });
  mesh.metric.assign(6 * 6, 0.0);
  for (Index p = 0; p < 6; ++p)
  {
    mesh.metric[6 * p] = mesh.metric[6 * p + 1] = mesh.metric[6 * p + 2] = 1.0;
  }
  mesh.AddTet(0, 1, 2, 3);
  mesh.AddTet(0, 2, 1, 4);
  mesh.AddTet(0, 1, 2, 5);
  ConformityReport r = EvaluateConformity(mesh, nullptr, nullptr);
  EXPECT_EQ(r.overSharedFaces, 1);
  EXPECT_EQ(r.nonPositiveTets, 0);

  mesh.AddTet(0, 1, 3, 2); // inverted
  r = EvaluateConformity(mesh, nullptr, nullptr);
  EXPECT_EQ(r.nonPositiveTets, 1);
  EXPECT_EQ(r.firstNonPositiveTet, 3);
  EXPECT_LE(r.qualityMin, 0.0);
}

TEST(ConformityReport, MergeOfEmptyReportsKeepsRanges)
{
  ConformityReport a, b;
  a.AddQuality(0.5);
  a.AddLength(1.0);
  b.Merge(a);
  b.Merge(ConformityReport());
  EXPECT_DOUBLE_EQ(b.qualityMin, 0.5);
  EXPECT_DOUBLE_EQ(b.lengthMax, 1.0);
  EXPECT_NE(ConformityReport().Format().find("quality [0.00,0.00]"), std::string::npos);
}
