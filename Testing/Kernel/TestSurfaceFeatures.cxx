// Point kinds and ridge edges from the surface triangles: planar patches,
// ridges that continue one line, corners, folds of any angle, and the same on
// a turned cube, whose planes and lines hold only to the rounding of their
// coordinates.
#include "KernelTestUtilities.h"
#include "MeshFixtures.h"
#include "SurfaceFeatures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace paraadapt;

namespace
{
/// Interior, surface, ridge and corner points of `mesh` at a 45 degree ridge angle.
std::array<Index, 4> Kinds(const TetMesh& mesh)
{
  SurfaceFeatures features;
  features.Build(mesh, 45.0, false);
  const std::vector<Index> k = features.KindCounts();
  return { k[int(PointKind::Interior)], k[int(PointKind::Surface)], k[int(PointKind::Ridge)],
    k[int(PointKind::Corner)] };
}
} // namespace

// The cube of 3^3 cells: 8 inner points, 4 in each face, 2 on each edge, 8 corners.
TEST(SurfaceFeatures, TheCubeHasItsFacesEdgesAndCorners)
{
  const std::array<Index, 4> expected{ 8, 24, 24, 8 };
  EXPECT_EQ(Kinds(MakeCubeMesh(3)), expected);
}

// Turned about random axes, the cube's faces and edges are planes and lines
// only to rounding: the same kinds. With exact collinearity every point of
// an edge was a corner (it could never move or go, so re-adapting a turned
// box could not coarsen its edges), and with exact coplanarity every face
// point was one too.
TEST(SurfaceFeatures, ATurnedCubeHasTheSameKinds)
{
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial)
  {
    TetMesh mesh = MakeCubeMesh(3);
    const paraadapt_test::Mat3 r = paraadapt_test::RandomRotation(rng);
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      const Point3 x = mesh.Point(p);
      for (int i = 0; i < 3; ++i)
        mesh.coords[3 * p + i] = 3.7 * (r[i][0] * x[0] + r[i][1] * x[1] + r[i][2] * x[2]) + 0.3;
    }
    const std::array<Index, 4> expected{ 8, 24, 24, 8 };
    EXPECT_EQ(Kinds(mesh), expected) << "trial " << trial;
  }
}

// A fold below the ridge angle is a ridge all the same: the centre of the
// face z = 1 lifted by 0.1 (a fold of about 11 degrees) becomes a corner, the
// other points of the face stay as they were (those on the fold's straight
// lines through the centre are ridge points now).
TEST(SurfaceFeatures, AFoldOfAnyAngleIsARidge)
{
  TetMesh mesh = MakeCubeMesh(2);
  const Index centre = 1 + 3 * (1 + 3 * 2); // (0.5, 0.5, 1)
  mesh.coords[3 * centre + 2] = 1.1;
  SurfaceFeatures features;
  features.Build(mesh, 45.0, false);
  EXPECT_EQ(features.Kind(centre), PointKind::Corner);
  const Index faceCorner = 0 + 3 * (0 + 3 * 2); // (0, 0, 1), a corner of the cube
  EXPECT_EQ(features.Kind(faceCorner), PointKind::Corner);
  int foldEdges = 0;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    foldEdges += p != centre && features.IsRidgeEdge(centre, p);
  EXPECT_GE(foldEdges, 4);
}
