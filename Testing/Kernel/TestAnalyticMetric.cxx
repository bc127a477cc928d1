// Unit tests of the benchmark's analytic metrics and their complexities.
#include "AnalyticMetric.h"
#include "Metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace paraadapt;

namespace
{
const double Pi = 3.14159265358979323846;
const AnalyticMetricKind AllKinds[] = { AnalyticMetricKind::CubeLinear, AnalyticMetricKind::Polar1,
  AnalyticMetricKind::Polar2, AnalyticMetricKind::Uniform };

void ExpectTensorNear(const SymTensor& a, const SymTensor& b, double relTol)
{
  double scale = 0;
  for (int k = 0; k < 6; ++k)
    scale = std::max({ scale, std::fabs(a[k]), std::fabs(b[k]) });
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(a[k], b[k], relTol * scale) << "component " << k;
}

/// The polar metrics straight from the README: t = atan2(y, x), R the
/// rotation by t, M = R diag(hr^-2, ht^-2, hz^-2) R^T.
SymTensor PolarReference(bool polar2, const double x[3])
{
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
  const double t = std::atan2(x[1], x[0]);
  const double hr = 0.001 + 2 * (0.1 - 0.001) * std::fabs(r - 0.5);
  double ht = 0.1;
  if (polar2)
  {
    const double d0 = std::min(10 * std::fabs(r - 0.5), 1.0);
    ht = 0.1 * d0 + 0.025 * (1 - d0);
  }
  SymEigen e;
  e.values = { 1 / (hr * hr), 1 / (ht * ht), 1 / (0.1 * 0.1) };
  e.vectors[0] = { std::cos(t), std::sin(t), 0 };
  e.vectors[1] = { -std::sin(t), std::cos(t), 0 };
  e.vectors[2] = { 0, 0, 1 };
  return FromEigen(e);
}

double Density(AnalyticMetricKind kind, double x, double y, double z)
{
  const double p[3] = { x, y, z };
  return std::sqrt(Determinant(EvaluateAnalyticMetric(kind, p)));
}

/// Brute-force midpoint rule over the unit cube: n x n cells in x, y and nz
/// layers in z.
double MidpointComplexity(AnalyticMetricKind kind, int n, int nz)
{
  double sum = 0.0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        sum += Density(kind, (i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / nz);
  return sum / (double(n) * n * nz);
}

/// Composite Simpson on [a, b] with 2m panels: an independent reference for
/// the 1D reduction of the polar complexities.
template <typename F>
double Simpson(const F& f, double a, double b, int m)
{
  const double h = (b - a) / (2 * m);
  double sum = f(a) + f(b);
  for (int i = 1; i < 2 * m; ++i)
    sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

double SimpsonPolarComplexity(AnalyticMetricKind kind)
{
  // Density along the x axis at radius r (it depends on r only).
  auto f = [kind](double r) { return Density(kind, r, 0.0, 0.5); };
  auto inner = [&f](double r) { return f(r) * 0.5 * Pi * r; };
  const double breaks[] = { 0.0, 0.4, 0.5, 0.6, 1.0 };
  double total = 0.0;
  for (int i = 0; i < 4; ++i)
    total += Simpson(inner, breaks[i], breaks[i + 1], 100000);
  // The corner 1 < r < sqrt 2, in r = 1 + s^2 to remove the sqrt(r - 1).
  auto outer = [&f](double s) {
    const double r = 1 + s * s;
    return f(r) * r * (0.5 * Pi - 2 * std::acos(1 / r)) * 2 * s;
  };
  return total + Simpson(outer, 0.0, std::sqrt(std::sqrt(2.0) - 1.0), 100000);
}
} // namespace

TEST(AnalyticMetric, NamesRoundTrip)
{
  for (AnalyticMetricKind k : AllKinds)
  {
    AnalyticMetricKind parsed = AnalyticMetricKind::Uniform;
    if (k == AnalyticMetricKind::Uniform)
      parsed = AnalyticMetricKind::CubeLinear;
    EXPECT_TRUE(ParseAnalyticMetricName(AnalyticMetricName(k), parsed));
    EXPECT_EQ(parsed, k);
  }
  EXPECT_STREQ(AnalyticMetricName(AnalyticMetricKind::CubeLinear), "cube-linear");
  EXPECT_STREQ(AnalyticMetricName(AnalyticMetricKind::Polar1), "polar-1");
  EXPECT_STREQ(AnalyticMetricName(AnalyticMetricKind::Polar2), "polar-2");
  EXPECT_STREQ(AnalyticMetricName(AnalyticMetricKind::Uniform), "uniform");
  AnalyticMetricKind untouched = AnalyticMetricKind::Polar1;
  EXPECT_FALSE(ParseAnalyticMetricName("polar-3", untouched));
  EXPECT_FALSE(ParseAnalyticMetricName("Cube-Linear", untouched));
  EXPECT_FALSE(ParseAnalyticMetricName("", untouched));
  EXPECT_EQ(untouched, AnalyticMetricKind::Polar1);
}

TEST(AnalyticMetric, CubeLinearValues)
{
  const auto kind = AnalyticMetricKind::CubeLinear;
  const double mid[3] = { 0.3, 0.7, 0.5 };
  ExpectTensorNear(EvaluateAnalyticMetric(kind, mid), { 100, 100, 1e6, 0, 0, 0 }, 1e-13);
  const double bottom[3] = { 0.9, 0.1, 0.0 };
  const double top[3] = { 0.0, 1.0, 1.0 };
  ExpectTensorNear(EvaluateAnalyticMetric(kind, bottom), { 100, 100, 100, 0, 0, 0 }, 1e-13);
  ExpectTensorNear(EvaluateAnalyticMetric(kind, top), { 100, 100, 100, 0, 0, 0 }, 1e-13);
  // hz = 0.001 + 0.198 * 0.25 at z = 0.25 and 0.75.
  const double hz = 0.001 + 0.198 * 0.25;
  const double quarter[3] = { 0.5, 0.5, 0.25 };
  const double threeQuarters[3] = { 0.5, 0.5, 0.75 };
  ExpectTensorNear(EvaluateAnalyticMetric(kind, quarter), { 100, 100, 1 / (hz * hz), 0, 0, 0 },
    1e-13);
  ExpectTensorNear(EvaluateAnalyticMetric(kind, threeQuarters),
    { 100, 100, 1 / (hz * hz), 0, 0, 0 }, 1e-13);
}

TEST(AnalyticMetric, PolarValues)
{
  const double onX[3] = { 0.5, 0.0, 0.2 };
  const double onY[3] = { 0.0, 0.5, 0.2 };
  const double origin[3] = { 0.0, 0.0, 0.7 };
  const auto p1 = AnalyticMetricKind::Polar1;
  const auto p2 = AnalyticMetricKind::Polar2;
  ExpectTensorNear(EvaluateAnalyticMetric(p1, onX), { 1e6, 100, 100, 0, 0, 0 }, 1e-13);
  ExpectTensorNear(EvaluateAnalyticMetric(p1, onY), { 100, 1e6, 100, 0, 0, 0 }, 1e-13);
  // polar-2 at r = 0.5: ht = 0.025.
  ExpectTensorNear(EvaluateAnalyticMetric(p2, onX), { 1e6, 1600, 100, 0, 0, 0 }, 1e-13);
  // At r = 0, t = atan2(0, 0) = 0 and hr = 0.1: both are 100 I.
  ExpectTensorNear(EvaluateAnalyticMetric(p1, origin), { 100, 100, 100, 0, 0, 0 }, 1e-13);
  ExpectTensorNear(EvaluateAnalyticMetric(p2, origin), { 100, 100, 100, 0, 0, 0 }, 1e-13);
  // At 45 degrees the radial direction (1,1,0)/sqrt 2 carries hr^-2.
  const double diag[3] = { 0.3, 0.3, 0.0 };
  const SymTensor m = EvaluateAnalyticMetric(p1, diag);
  const double hr = 0.001 + 0.198 * std::fabs(0.3 * std::sqrt(2.0) - 0.5);
  const double radial[3] = { 1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0 };
  const double tangential[3] = { -1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0 };
  EXPECT_NEAR(LengthAt(m, radial), 1 / hr, 1e-12 / hr);
  EXPECT_NEAR(LengthAt(m, tangential), 10.0, 1e-12);
}

TEST(AnalyticMetric, PolarMatchesTrigonometricDefinition)
{
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    ExpectTensorNear(EvaluateAnalyticMetric(AnalyticMetricKind::Polar1, x),
      PolarReference(false, x), 1e-13);
    ExpectTensorNear(EvaluateAnalyticMetric(AnalyticMetricKind::Polar2, x),
      PolarReference(true, x), 1e-13);
  }
}

TEST(AnalyticMetric, Polar2TangentialSizeIsSymmetric)
{
  // ht = 0.1 d0 + 0.025 (1 - d0), d0 = min(10 |r - 0.5|, 1): check it along x.
  const double cases[][2] = { { 0.5, 0.025 }, { 0.45, 0.0625 }, { 0.55, 0.0625 }, { 0.4, 0.1 },
    { 0.6, 0.1 }, { 0.2, 0.1 }, { 1.3, 0.1 }, { 0.48, 0.04 } };
  for (const auto& c : cases)
  {
    const double x[3] = { c[0], 0.0, 0.0 };
    const SymTensor m = EvaluateAnalyticMetric(AnalyticMetricKind::Polar2, x);
    EXPECT_NEAR(m[YY], 1 / (c[1] * c[1]), 1e-9 * m[YY]) << "r = " << c[0];
  }
}

TEST(AnalyticMetric, Polar1ChordAlongTheCylinderIsLong)
{
  // Why polar-1 resists unit edges: a chord between two points of the
  // cylinder r = 0.5 with tangential span s leaves the cylinder by s^2 / (8 R),
  // 2.5 hr for s = ht = 0.1. In the metric at its ends its radial part is
  // s^2 / (2 R hr) = 1000 s^2 and its length sqrt((1000 s^2)^2 + (10 s)^2):
  // 10 for s = 0.1, so unit edges need a span near 0.03, a third of ht.
  const double R = 0.5;
  for (const double s : { 0.1, 0.05, 0.03 })
  {
    const double theta = 2.0 * std::asin(s / (2.0 * R));
    const double a[3] = { R, 0.0, 0.0 };
    const double b[3] = { R * std::cos(theta), R * std::sin(theta), 0.0 };
    const double chord = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double radial = chord * std::sin(theta / 2.0) / 0.001;
    const double tangential = chord * std::cos(theta / 2.0) / 0.1;
    const double expected = std::hypot(radial, tangential);
    const double length = EdgeLength(a, b, EvaluateAnalyticMetric(AnalyticMetricKind::Polar1, a),
      EvaluateAnalyticMetric(AnalyticMetricKind::Polar1, b));
    EXPECT_NEAR(length, expected, 1e-9 * expected) << "s = " << s;
    EXPECT_NEAR(length, std::hypot(1000.0 * s * s, 10.0 * s), 0.02 * length) << "s = " << s;
  }
  const double a[3] = { R, 0.0, 0.0 };
  const double b[3] = { R * std::cos(0.2), R * std::sin(0.2), 0.0 };
  EXPECT_GT(EdgeLength(a, b, EvaluateAnalyticMetric(AnalyticMetricKind::Polar1, a),
              EvaluateAnalyticMetric(AnalyticMetricKind::Polar1, b)),
    9.0);
}

TEST(AnalyticMetric, UniformAndSpd)
{
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    ExpectTensorNear(EvaluateAnalyticMetric(AnalyticMetricKind::Uniform, x),
      { 100, 100, 100, 0, 0, 0 }, 1e-14);
    for (AnalyticMetricKind k : AllKinds)
      EXPECT_TRUE(IsSymmetricPositiveDefinite(EvaluateAnalyticMetric(k, x)));
  }
}

TEST(AnalyticMetric, CubeLinearComplexityClosedForm)
{
  const double h0 = 0.001;
  const double a = 2 * (0.1 - h0);
  const double closed = 200 / a * std::log((h0 + a / 2) / h0);
  EXPECT_NEAR(AnalyticComplexity(AnalyticMetricKind::CubeLinear), closed, 1e-11 * closed);
  EXPECT_NEAR(closed, 4651.687056553, 1e-6);
}

TEST(AnalyticMetric, UniformComplexity)
{
  EXPECT_NEAR(AnalyticComplexity(AnalyticMetricKind::Uniform), 1000.0, 1e-10);
}

TEST(AnalyticMetric, PolarComplexityMatchesSimpson)
{
  for (AnalyticMetricKind k : { AnalyticMetricKind::Polar1, AnalyticMetricKind::Polar2 })
  {
    const double reference = SimpsonPolarComplexity(k);
    EXPECT_NEAR(AnalyticComplexity(k), reference, 1e-10 * reference) << AnalyticMetricName(k);
  }
}

TEST(AnalyticMetric, Polar1DiscPartClosedForm)
{
  // Over r <= 1, density 100 / hr: integral of (pi/2) r 100 / hr(r) dr is
  // 50 pi ln(0.1 / h0) / a (the r-weighted halves around 0.5 add up to that).
  // The corner 1 < r < sqrt 2 is what remains; it is positive and small.
  const double a = 2 * (0.1 - 0.001);
  const double disc = 50 * Pi * std::log(100.0) / a;
  const double total = AnalyticComplexity(AnalyticMetricKind::Polar1);
  EXPECT_GT(total - disc, 0.0);
  // The corner's area is 1 - pi/4 and the density there lies in [100/hr(sqrt 2), 100/hr(1)].
  const double hr1 = 0.001 + a * 0.5;
  const double hrMax = 0.001 + a * (std::sqrt(2.0) - 0.5);
  EXPECT_GT(total - disc, (1 - Pi / 4) * 100 / hrMax);
  EXPECT_LT(total - disc, (1 - Pi / 4) * 100 / hr1);
}

TEST(AnalyticMetric, PolarComplexityMatchesBruteForceMidpoint)
{
  // The metrics do not depend on z: few layers, fine cells in x and y.
  for (AnalyticMetricKind k : { AnalyticMetricKind::Polar1, AnalyticMetricKind::Polar2 })
  {
    const double brute = MidpointComplexity(k, 1500, 2);
    const double c = AnalyticComplexity(k);
    EXPECT_NEAR(c, brute, 1e-4 * c) << AnalyticMetricName(k);
  }
  const double brute = MidpointComplexity(AnalyticMetricKind::CubeLinear, 4, 20000);
  const double c = AnalyticComplexity(AnalyticMetricKind::CubeLinear);
  EXPECT_NEAR(c, brute, 1e-4 * c);
}

TEST(AnalyticMetric, Polar2ComplexityIsAbout7590)
{
  const double c = AnalyticComplexity(AnalyticMetricKind::Polar2);
  EXPECT_NEAR(c, 7590.0, 10.0);
  EXPECT_NEAR(c, 7587.2376786, 1e-5);
}

TEST(AnalyticMetric, ComplexityScaleFactor)
{
  for (AnalyticMetricKind k : AllKinds)
  {
    const double c0 = AnalyticComplexity(k);
    EXPECT_EQ(ComplexityScaleFactor(k, 0.0), 1.0);
    EXPECT_EQ(ComplexityScaleFactor(k, -5.0), 1.0);
    EXPECT_NEAR(ComplexityScaleFactor(k, c0), 1.0, 1e-14);
    EXPECT_NEAR(ComplexityScaleFactor(k, 8 * c0), 4.0, 1e-13);
    // s M has complexity s^(3/2) C0 = target.
    const double s = ComplexityScaleFactor(k, 500000.0);
    EXPECT_NEAR(std::pow(s, 1.5) * c0, 500000.0, 1e-8);
  }
}
