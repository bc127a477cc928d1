#include "SolutionMetric.h"

#include "Complexity.h"
#include "MeshFixtures.h"
#include "Metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace paraadapt;

namespace
{
/// The unit cube in n^3 cubes, its interior points moved at random by up to
/// a tenth of a cube (the tets stay positive), so that no fit sees a lattice.
TetMesh PerturbedCube(int n)
{
  TetMesh mesh = MakeCubeMesh(n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> shift(-0.1 / n, 0.1 / n);
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    for (int c = 0; c < 3; ++c)
    {
      double& x = mesh.coords[3 * p + c];
      if (x > 0.0 && x < 1.0)
        x += shift(random);
    }
  return mesh;
}

std::vector<double> Sample(const TetMesh& mesh, double (*f)(const double*))
{
  std::vector<double> values(mesh.NumberOfPoints());
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    values[p] = f(mesh.PointPtr(p));
  return values;
}

double Quadratic(const double* x)
{
  return 3 * x[0] * x[0] - 2 * x[0] * x[1] + x[1] * x[2] + 0.5 * x[2] * x[2] + x[0] - 1;
}

double Linear(const double* x) { return 2 * x[0] - x[1] + 3; }

double Front(const double* x) { return std::tanh(10 * (x[0] - 0.5)); }

double ComplexityOf(TetMesh mesh, const std::vector<SymTensor>& metric)
{
  mesh.metric.clear();
  for (const SymTensor& m : metric)
    mesh.metric.insert(mesh.metric.end(), m.begin(), m.end());
  return MeshComplexity(mesh);
}
} // namespace

TEST(SolutionMetric, QuadraticFieldHasItsHessianAtEveryPoint)
{
  const TetMesh mesh = PerturbedCube(4);
  std::vector<SymTensor> h;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Quadratic), h), "");
  const SymTensor exact{ 6, 0, 1, -2, 1, 0 }; // XX, YY, ZZ, XY, YZ, XZ
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    for (int k = 0; k < 6; ++k)
      ASSERT_NEAR(h[p][k], exact[k], 1e-8) << "point " << p << " component " << k;
}

TEST(SolutionMetric, LinearFieldGivesTheUniformMetricOfTheComplexity)
{
  const TetMesh mesh = PerturbedCube(3);
  std::vector<SymTensor> h, m;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Linear), h), "");
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
    for (int k = 0; k < 6; ++k)
      ASSERT_EQ(h[p][k], 0.0) << "point " << p;
  LpMetricOptions options;
  options.complexity = 1000.0;
  ASSERT_EQ(LpMetric(mesh, h, options, m), "");
  // The unit cube at complexity 1000: size 0.1 everywhere, isotropic.
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const SymEigen e = EigenDecompose(m[p]);
    for (const double v : e.values)
      ASSERT_NEAR(v, 100.0, 1e-6) << "point " << p;
  }
}

TEST(SolutionMetric, TheComplexityIsTheTargetWithAndWithoutBounds)
{
  const TetMesh mesh = PerturbedCube(8);
  std::vector<SymTensor> h, m;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Front), h), "");
  for (const double norm : { 1.0, 2.0, 4.0, std::numeric_limits<double>::infinity() })
  {
    LpMetricOptions options;
    options.norm = norm;
    options.complexity = 2000.0;
    ASSERT_EQ(LpMetric(mesh, h, options, m), "");
    EXPECT_NEAR(ComplexityOf(mesh, m), 2000.0, 2000.0 * 1e-9) << "p = " << norm;
    options.hmin = 0.01;
    options.hmax = 0.2;
    ASSERT_EQ(LpMetric(mesh, h, options, m), "");
    EXPECT_NEAR(ComplexityOf(mesh, m), 2000.0, 2000.0 * 1e-5) << "p = " << norm << ", bounded";
    for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
      for (const double v : EigenDecompose(m[p]).values)
      {
        ASSERT_GE(v, (1.0 - 1e-9) / (0.2 * 0.2)) << "point " << p;
        ASSERT_LE(v, (1.0 + 1e-9) / (0.01 * 0.01)) << "point " << p;
      }
  }
}

TEST(SolutionMetric, AFrontAsksForSmallSizesAcrossItAndLargeOnesAlong)
{
  const TetMesh mesh = PerturbedCube(20);
  std::vector<SymTensor> h, m;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Front), h), "");
  LpMetricOptions options;
  options.complexity = 5000.0;
  ASSERT_EQ(LpMetric(mesh, h, options, m), "");
  int checked = 0;
  double nearFront = 0.0, farFront = std::numeric_limits<double>::infinity();
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double x = mesh.PointPtr(p)[0];
    const SymEigen e = EigenDecompose(m[p]);
    // tanh(10 s) bends most at |s| = 0.066: the largest eigenvalue is across
    // the front (its Hessian is XX alone; the fit of a field that is not
    // quadratic over a ring 0.05 wide adds some of the other components).
    if (std::fabs(std::fabs(x - 0.5) - 0.066) < 0.02)
    {
      EXPECT_GT(std::fabs(e.vectors[2][0]), 0.95) << "point " << p;
      EXPECT_GT(e.values[2], 5.0 * e.values[0]) << "point " << p; // 9 on a face (one-sided fit)
      nearFront = std::max(nearFront, e.values[2]);
      ++checked;
    }
    if (std::fabs(x - 0.5) > 0.4)
      farFront = std::min(farFront, e.values[2]);
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(nearFront, 100.0 * farFront);
}

TEST(SolutionMetric, AOneTetMeshHasNoCurvatureToRecover)
{
  TetMesh mesh;
  mesh.AddPoint({ 0, 0, 0 });
  mesh.AddPoint({ 1, 0, 0 });
  mesh.AddPoint({ 0, 1, 0 });
  mesh.AddPoint({ 0, 0, 1 });
  mesh.AddTet(0, 1, 2, 3);
  std::vector<SymTensor> h, m;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Quadratic), h), "");
  for (const SymTensor& t : h)
    for (const double v : t)
      EXPECT_EQ(v, 0.0);
  LpMetricOptions options;
  options.complexity = 10.0;
  ASSERT_EQ(LpMetric(mesh, h, options, m), "");
  EXPECT_NEAR(ComplexityOf(mesh, m), 10.0, 1e-9);
}

TEST(SolutionMetric, BadInputIsNamed)
{
  const TetMesh mesh = MakeCubeMesh(2);
  std::vector<SymTensor> h, m;
  EXPECT_EQ(RecoverHessians(mesh, std::vector<double>(5, 0.0), h),
    "the solution has 5 values for 27 points");
  std::vector<double> field = Sample(mesh, Linear);
  field[3] = std::nan("");
  EXPECT_EQ(RecoverHessians(mesh, field, h), "the solution at point 3 is not finite");
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Quadratic), h), "");
  LpMetricOptions options;
  options.norm = 0.5;
  EXPECT_EQ(LpMetric(mesh, h, options, m), "the norm must be at least 1 (got 0.5)");
  options.norm = 2.0;
  options.complexity = 0.0;
  EXPECT_EQ(LpMetric(mesh, h, options, m), "the complexity must be positive and finite (got 0)");
  options.complexity = 100.0;
  options.hmin = 0.5;
  options.hmax = 0.1;
  EXPECT_EQ(LpMetric(mesh, h, options, m), "hmin (0.5) is larger than hmax (0.1)");
  EXPECT_EQ(LpMetric(mesh, std::vector<SymTensor>(2), LpMetricOptions(), m),
    "there are 2 Hessians for 27 points");
}
