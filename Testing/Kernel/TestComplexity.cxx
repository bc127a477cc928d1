#include "AnalyticMetric.h"
#include "Complexity.h"
#include "MeshFixtures.h"
#include "Metric.h"

#include "KernelTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace paraadapt;

namespace
{
void SetMetric(TetMesh& mesh, AnalyticMetricKind kind)
{
  paraadapt::SetAnalyticMetric(mesh, kind);
}
} // namespace

TEST(Complexity, UniformMetricGivesVolumeOverCubedSize)
{
  TetMesh mesh = MakeCubeMesh(3);
  SetMetric(mesh, AnalyticMetricKind::Uniform); // h = 0.1
  EXPECT_NEAR(MeshComplexity(mesh), 1000.0, 1e-9);
}

TEST(Complexity, ConvergesOnASmoothField)
{
  // M = 100 diag(1+x, 1+y, 1+z): sqrt(det M) = 1000 sqrt((1+x)(1+y)(1+z)),
  // whose integral over the unit cube is 1000 ((2/3)(2^1.5 - 1))^3.
  const double exact = 1000 * std::pow((2.0 / 3.0) * (std::pow(2.0, 1.5) - 1), 3);
  double previousError = 1e30;
  for (int n : { 4, 8, 16 })
  {
    TetMesh mesh = MakeCubeMesh(n);
    mesh.metric.assign(2 * mesh.coords.size(), 0.0);
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        mesh.metric[6 * p + k] = 100 * (1 + mesh.PointPtr(p)[k]);
      }
    }
    const double error = std::abs(MeshComplexity(mesh) - exact) / exact;
    EXPECT_LT(error, previousError / 3); // second order: about 4x per halving
    previousError = error;
  }
  EXPECT_LT(previousError, 1e-3);
}

TEST(Complexity, ApproachesTheBenchmarkComplexity)
{
  // cube-linear's density peaks sharply at z = 0.5: the error shrinks as the mesh is refined.
  const double exact = AnalyticComplexity(AnalyticMetricKind::CubeLinear);
  double previousError = 1e30;
  for (int n : { 8, 16, 32 })
  {
    TetMesh mesh = MakeCubeMesh(n);
    SetMetric(mesh, AnalyticMetricKind::CubeLinear);
    const double error = std::abs(MeshComplexity(mesh) - exact) / exact;
    EXPECT_LT(error, previousError);
    previousError = error;
  }
}

TEST(Complexity, ScalingReachesTheTarget)
{
  TetMesh mesh = MakeCubeMesh(4);
  SetMetric(mesh, AnalyticMetricKind::Polar2);
  const double before = MeshComplexity(mesh);
  const double s = ScaleMetricToComplexity(mesh, 4 * before);
  EXPECT_NEAR(s, std::pow(4.0, 2.0 / 3.0), 1e-12);
  EXPECT_NEAR(MeshComplexity(mesh), 4 * before, 1e-9 * before);
  EXPECT_EQ(ScaleMetricToComplexity(mesh, 0.0), 1.0);
}
