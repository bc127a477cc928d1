// The benchmark's analytic metrics (UGAWG cube-linear, polar-1, polar-2, and a
// uniform one) and their complexity on the unit cube, for scaling them to a
// target number of elements.
#ifndef paraadapt_AnalyticMetric_h
#define paraadapt_AnalyticMetric_h

#include "TetMesh.h"
#include "Types.h"

#include <string>

namespace paraadapt
{
enum class AnalyticMetricKind
{
  CubeLinear,
  Polar1,
  Polar2,
  Uniform
};

/// "cube-linear", "polar-1", "polar-2", "uniform". Returns false (and leaves
/// `kind` alone) for any other name.
bool ParseAnalyticMetricName(const std::string& name, AnalyticMetricKind& kind);
const char* AnalyticMetricName(AnalyticMetricKind kind);

/// The metric at x, exactly as benchmarks/README.md defines it (polar-2 in its
/// symmetric unit-cube form). Uniform is the isotropic size 0.1.
SymTensor EvaluateAnalyticMetric(AnalyticMetricKind kind, const double x[3]);

/// Integral of sqrt(det M) over the unit cube [0,1]^3 (the metric's
/// complexity), by piecewise adaptive Gauss-Legendre quadrature split at every
/// kink of the integrand; relative error below 1e-9.
double AnalyticComplexity(AnalyticMetricKind kind);

/// The s for which s M has complexity `targetComplexity`: (target / C0)^(2/3)
/// since sqrt(det(s M)) = s^(3/2) sqrt(det M). 1 when target <= 0.
double ComplexityScaleFactor(AnalyticMetricKind kind, double targetComplexity);

/// Sets mesh.metric to `scale` times the metric of `kind` at every point (the
/// benchmark's procedure: the analytic metric at the current vertices).
void SetAnalyticMetric(TetMesh& mesh, AnalyticMetricKind kind, double scale = 1.0);
} // namespace paraadapt

#endif
