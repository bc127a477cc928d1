#include "AnalyticMetric.h"

#include "Metric.h"

#include <cmath>

namespace paraadapt
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double H0 = 0.001;   // smallest size of the three benchmark metrics
constexpr double HMax = 0.1;   // their largest size
constexpr double Slope = 2.0 * (HMax - H0);

inline double InvSquare(double h)
{
  return 1.0 / (h * h);
}

/// The size that goes from H0 at 0.5 to 0.1 at 0 and 1 (cube-linear's hz,
/// the polar metrics' hr).
inline double VShapedSize(double s)
{
  return H0 + Slope * std::fabs(s - 0.5);
}

/// Tangential size of polar-2: 0.025 at r = 0.5, 0.1 beyond |r - 0.5| >= 0.1.
inline double Polar2TangentialSize(double r)
{
  const double d0 = std::fmin(10.0 * std::fabs(r - 0.5), 1.0);
  return 0.1 * d0 + 0.025 * (1.0 - d0);
}

/// sqrt(det M) of the polar metrics, a function of r only.
double PolarDensity(AnalyticMetricKind kind, double r)
{
  const double ht = kind == AnalyticMetricKind::Polar2 ? Polar2TangentialSize(r) : 0.1;
  return 1.0 / (VShapedSize(r) * ht * 0.1);
}

// ---- quadrature ----

constexpr int GaussOrder = 10;
struct GaussRule
{
  double nodes[GaussOrder];
  double weights[GaussOrder];
};

/// Gauss-Legendre nodes on [-1, 1]: Newton on the Legendre polynomial from
/// the classical cosine guesses.
GaussRule MakeGaussRule()
{
  GaussRule rule;
  const int n = GaussOrder;
  for (int i = 0; i < n; ++i)
  {
    double x = std::cos(Pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter)
    {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k)
      {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16)
      {
        break;
      }
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

template <typename F>
double GaussLegendre(const F& f, double a, double b)
{
  static const GaussRule rule = MakeGaussRule();
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < GaussOrder; ++i)
  {
    sum += rule.weights[i] * f(mid + half * rule.nodes[i]);
  }
  return sum * half;
}

/// Bisects until the two halves agree with the whole to `tolPerLength` times
/// the panel's length, so the total error stays below tolPerLength * (b - a).
template <typename F>
double AdaptiveGauss(const F& f, double a, double b, double whole, double tolPerLength, int depth)
{
  const double mid = 0.5 * (a + b);
  const double left = GaussLegendre(f, a, mid);
  const double right = GaussLegendre(f, mid, b);
  if (depth <= 0 || std::fabs(left + right - whole) <= tolPerLength * (b - a))
  {
    return left + right;
  }
  return AdaptiveGauss(f, a, mid, left, tolPerLength, depth - 1) +
    AdaptiveGauss(f, mid, b, right, tolPerLength, depth - 1);
}

/// Integral over consecutive pieces [breaks[i], breaks[i+1]], on each of which
/// f is smooth; the tolerance is relative to a first estimate of the total.
template <typename F>
double PiecewiseIntegral(const F& f, const double* breaks, int count, double relTol)
{
  double rough = 0.0;
  for (int i = 0; i + 1 < count; ++i)
  {
    rough += std::fabs(GaussLegendre(f, breaks[i], breaks[i + 1]));
  }
  const double tolPerLength = relTol * rough / (breaks[count - 1] - breaks[0]);
  double total = 0.0;
  for (int i = 0; i + 1 < count; ++i)
  {
    const double a = breaks[i];
    const double b = breaks[i + 1];
    total += AdaptiveGauss(f, a, b, GaussLegendre(f, a, b), tolPerLength, 40);
  }
  return total;
}

constexpr double QuadratureTolerance = 1e-13;

double CubeLinearComplexity()
{
  // sqrt(det M) = 1 / (0.1 * 0.1 * hz(z)), kink at z = 0.5.
  auto f = [](double z) { return 1.0 / (HMax * HMax * VShapedSize(z)); };
  const double breaks[] = { 0.0, 0.5, 1.0 };
  return PiecewiseIntegral(f, breaks, 3, QuadratureTolerance);
}

double PolarComplexity(AnalyticMetricKind kind)
{
  // The density depends on r only: integrate it times the length of the arc of
  // radius r inside the unit square (the z extent is 1).
  auto inner = [kind](double r) { return PolarDensity(kind, r) * 0.5 * Pi * r; };
  // Kinks of hr at 0.5, of polar-2's ht at 0.4 and 0.6; 0.45 and 0.55 only
  // shorten the panels around the sharp peak at 0.5.
  const double breaks[] = { 0.0, 0.4, 0.45, 0.5, 0.55, 0.6, 1.0 };
  const double disc = PiecewiseIntegral(inner, breaks, 7, QuadratureTolerance);
  // For 1 < r <= sqrt 2 the arc is r (pi/2 - 2 acos(1/r)), which behaves like
  // sqrt(r - 1) at r = 1: r = 1 + s^2 makes the integrand smooth in s.
  auto outer = [kind](double s) {
    const double r = 1.0 + s * s;
    const double arc = r * (0.5 * Pi - 2.0 * std::acos(1.0 / r));
    return PolarDensity(kind, r) * arc * 2.0 * s;
  };
  const double corner[] = { 0.0, std::sqrt(std::sqrt(2.0) - 1.0) };
  return disc + PiecewiseIntegral(outer, corner, 2, QuadratureTolerance);
}
} // namespace

bool ParseAnalyticMetricName(const std::string& name, AnalyticMetricKind& kind)
{
  static const AnalyticMetricKind all[] = { AnalyticMetricKind::CubeLinear,
    AnalyticMetricKind::Polar1, AnalyticMetricKind::Polar2, AnalyticMetricKind::Uniform };
  for (AnalyticMetricKind k : all)
  {
    if (name == AnalyticMetricName(k))
    {
      kind = k;
      return true;
    }
  }
  return false;
}

const char* AnalyticMetricName(AnalyticMetricKind kind)
{
  switch (kind)
  {
    case AnalyticMetricKind::CubeLinear:
      return "cube-linear";
    case AnalyticMetricKind::Polar1:
      return "polar-1";
    case AnalyticMetricKind::Polar2:
      return "polar-2";
    case AnalyticMetricKind::Uniform:
      return "uniform";
  }
  return "unknown";
}

SymTensor EvaluateAnalyticMetric(AnalyticMetricKind kind, const double x[3])
{
  switch (kind)
  {
    case AnalyticMetricKind::CubeLinear:
      return { InvSquare(HMax), InvSquare(HMax), InvSquare(VShapedSize(x[2])), 0.0, 0.0, 0.0 };
    case AnalyticMetricKind::Polar1:
    case AnalyticMetricKind::Polar2:
    {
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
      // cos t and sin t of t = atan2(y, x) without the trigonometry; t = 0 at r = 0.
      const double c = r > 0.0 ? x[0] / r : 1.0;
      const double s = r > 0.0 ? x[1] / r : 0.0;
      const double ht = kind == AnalyticMetricKind::Polar2 ? Polar2TangentialSize(r) : 0.1;
      const double lr = InvSquare(VShapedSize(r));
      const double lt = InvSquare(ht);
      // R diag(lr, lt, lz) R^T with R the rotation by t about z.
      return { c * c * lr + s * s * lt, s * s * lr + c * c * lt, InvSquare(0.1), c * s * (lr - lt),
        0.0, 0.0 };
    }
    case AnalyticMetricKind::Uniform:
      break;
  }
  return IsotropicMetric(0.1);
}

double AnalyticComplexity(AnalyticMetricKind kind)
{
  switch (kind)
  {
    case AnalyticMetricKind::CubeLinear:
      return CubeLinearComplexity();
    case AnalyticMetricKind::Polar1:
    case AnalyticMetricKind::Polar2:
      return PolarComplexity(kind);
    case AnalyticMetricKind::Uniform:
      break;
  }
  return 1.0 / (0.1 * 0.1 * 0.1); // constant density over a unit volume
}

double ComplexityScaleFactor(AnalyticMetricKind kind, double targetComplexity)
{
  if (!(targetComplexity > 0.0))
  {
    return 1.0;
  }
  return std::pow(targetComplexity / AnalyticComplexity(kind), 2.0 / 3.0);
}
void SetAnalyticMetric(TetMesh& mesh, AnalyticMetricKind kind, double scale)
{
  mesh.metric.resize(6 * std::size_t(mesh.NumberOfPoints()));
  for (Index p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const SymTensor m = EvaluateAnalyticMetric(kind, mesh.PointPtr(p));
    for (int c = 0; c < 6; ++c)
      mesh.metric[6 * std::size_t(p) + c] = scale * m[c];
  }
}
} // namespace paraadapt
