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

namespace
{
SymTensor Diagonal(double a, double b, double c)
{
  return SymTensor{ a, b, c, 0, 0, 0 };
}

void ExpectTensorNear(const SymTensor& a, const SymTensor& b, double tolerance)
{
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(a[k], b[k], tolerance) << "component " << k;
}

double FrontAlongY(const double* x) { return std::tanh(10 * (x[1] - 0.5)); }
} // namespace

TEST(SolutionMetric, IntersectedHessiansTakeTheLargestScaledCurvatureInEveryDirection)
{
  // Per point: |H| / scale of each field, then their intersection. Diagonal
  // tensors intersect to the largest entry of each.
  const std::vector<std::vector<SymTensor>> h = { { Diagonal(2, 0, 0), Diagonal(-4, 1, 0) },
    { Diagonal(6, 2, 0), Diagonal(0, 0, 0) }, { Diagonal(9, 9, 9), Diagonal(9, 9, 9) } };
  std::vector<SymTensor> combined;
  ASSERT_EQ(IntersectHessians(h, { 1.0, 2.0, 0.0 }, combined), "");
  ASSERT_EQ(combined.size(), 2u);
  // Point 0: diag(2, 0, 0) and diag(6, 2, 0) / 2; the constant third field
  // (scale 0) adds nothing, and no curvature along z stays (nearly) none.
  ExpectTensorNear(combined[0], Diagonal(3, 1, 0), 1e-9);
  // Point 1: |diag(-4, 1, 0)| and a field without curvature there.
  ExpectTensorNear(combined[1], Diagonal(4, 1, 0), 1e-9);
  // The order of the fields does not matter.
  std::vector<SymTensor> swapped;
  ASSERT_EQ(IntersectHessians({ h[1], h[0] }, { 2.0, 1.0 }, swapped), "");
  for (std::size_t p = 0; p < combined.size(); ++p)
    ExpectTensorNear(swapped[p], combined[p], 1e-12);
  // One field: its |H| / scale.
  ASSERT_EQ(IntersectHessians({ h[0] }, { 4.0 }, swapped), "");
  ExpectTensorNear(swapped[1], Diagonal(1, 0.25, 0), 1e-12);
  // Nothing to combine anywhere: zero tensors (LpMetric floors them).
  ASSERT_EQ(IntersectHessians({ h[2] }, { 0.0 }, swapped), "");
  ExpectTensorNear(swapped[0], Diagonal(0, 0, 0), 0.0);
}

TEST(SolutionMetric, IntersectedHessiansOfTurnedTensorsHoldBoth)
{
  // A Hessian along x and one along a direction at 45 degrees: the
  // intersection asks at least each one's curvature in its own direction.
  const double s = std::sqrt(0.5);
  const SymTensor alongX = Diagonal(8, 0, 0);
  const SymTensor turned{ 4 * 0.5, 4 * 0.5, 0, 4 * 0.5, 0, 0 }; // 4 (s, s, 0)(s, s, 0)^T
  std::vector<SymTensor> combined;
  ASSERT_EQ(IntersectHessians({ { alongX }, { turned } }, { 1.0, 1.0 }, combined), "");
  const auto along = [&](double x, double y)
  {
    const SymTensor& m = combined[0];
    return m[0] * x * x + m[1] * y * y + 2 * m[3] * x * y;
  };
  EXPECT_GE(along(1, 0), 8.0 * (1 - 1e-9));
  EXPECT_GE(along(s, s), 4.0 * (1 - 1e-9));
  EXPECT_NEAR(combined[0][2], 0.0, 1e-9); // still nothing along z
}

TEST(SolutionMetric, TwoFrontsGiveAMetricFineAcrossEach)
{
  // Fronts across x and across y: the metric of their intersected Hessians
  // is fine across x near the first and across y near the second.
  const TetMesh mesh = PerturbedCube(16);
  std::vector<SymTensor> hx, hy, combined, m;
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, Front), hx), "");
  ASSERT_EQ(RecoverHessians(mesh, Sample(mesh, FrontAlongY), hy), "");
  ASSERT_EQ(IntersectHessians({ hx, hy }, { 2.0, 2.0 }, combined), "");
  LpMetricOptions options;
  options.complexity = 5000.0;
  ASSERT_EQ(LpMetric(mesh, combined, options, m), "");
  EXPECT_NEAR(ComplexityOf(mesh, m), 5000.0, 1e-6 * 5000.0);
  int nearX = 0, nearY = 0;
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double* x = mesh.PointPtr(p);
    const double xx = m[p][0], yy = m[p][1];
    // tanh bends most 0.066 off its centre; away from the other front, and
    // off the cube's edges along the front (a fit there is one-sided twice).
    const bool onEdge = (x[2] == 0.0 || x[2] == 1.0) && (x[0] == 0.0 || x[0] == 1.0 ||
                                                          x[1] == 0.0 || x[1] == 1.0);
    if (onEdge)
      continue;
    if (std::fabs(std::fabs(x[0] - 0.5) - 0.066) < 0.02 && std::fabs(x[1] - 0.5) > 0.3)
    {
      EXPECT_GT(xx, 5.0 * yy) << "point " << p;
      ++nearX;
    }
    if (std::fabs(std::fabs(x[1] - 0.5) - 0.066) < 0.02 && std::fabs(x[0] - 0.5) > 0.3)
    {
      EXPECT_GT(yy, 5.0 * xx) << "point " << p;
      ++nearY;
    }
  }
  EXPECT_GT(nearX, 0);
  EXPECT_GT(nearY, 0);
}

TEST(SolutionMetric, IntersectedHessiansRefuseBadInput)
{
  std::vector<SymTensor> combined;
  EXPECT_EQ(IntersectHessians({}, {}, combined), "no field to combine");
  EXPECT_NE(IntersectHessians({ { Diagonal(1, 1, 1) } }, { 1.0, 2.0 }, combined), "");
  EXPECT_NE(
    IntersectHessians({ { Diagonal(1, 1, 1) }, {} }, { 1.0, 1.0 }, combined).find("field 1 has 0"),
    std::string::npos);
  EXPECT_NE(IntersectHessians({ { Diagonal(1, 1, 1) } }, { -1.0 }, combined).find("scale"),
    std::string::npos);
  EXPECT_NE(IntersectHessians({ { Diagonal(1, 1, 1) } },
              { std::numeric_limits<double>::infinity() }, combined).find("scale"),
    std::string::npos);
}
