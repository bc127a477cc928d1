// A metric from a solution: the Hessian of a point field recovered by a
// local quadratic fit, and the multiscale metric that minimises the Lp norm
// of the linear interpolation error for a given complexity (the continuous
// mesh framework of Loseille and Alauzet, on which the seed paper's remesher
// is driven).
#ifndef paraadapt_SolutionMetric_h
#define paraadapt_SolutionMetric_h

#include "TetMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace paraadapt
{
/**
 * Hessian of the field (one value per point) at every point, by a weighted
 * least-squares fit of a quadratic through the point's value over its
 * neighbours (the points sharing an edge with it; the neighbours of those
 * too where they are fewer than 12 or do not determine a quadratic). Exact
 * for a quadratic field wherever the fit is determined. A point whose 2-ring
 * does not determine it (a mesh of a few tets), or whose fitted curvature is
 * at the rounding level of the field's variation around it (a linear
 * field), gets a zero Hessian.
 *
 * Returns "" or an error naming the first offending point: a field of the
 * wrong size or with a non-finite value. O(points x ring size).
 */
std::string RecoverHessians(
  const TetMesh& mesh, const std::vector<double>& field, std::vector<SymTensor>& hessians);

struct LpMetricOptions
{
  double norm = 2.0;         // p of the Lp norm (>= 1; infinity: the L-infinity metric)
  double complexity = 1.0e4; // target integral of sqrt(det M) over the mesh
  double hmin = 0.0;         // smallest size (0: no bound)
  double hmax = 0.0;         // largest size (0: no bound)
  /// Sum over all processes (identity when null): the complexity is an
  /// integral over the whole mesh, which may be spread over processes.
  std::function<double(double)> globalSum;
  /// Largest |eigenvalue| over all processes (identity when null).
  std::function<double(double)> globalMax;
};

/**
 * The multiscale Lp metric of the Hessians:
 *   M = D det(|H|)^(-1 / (2p + 3)) |H|,
 * |H| the Hessian with its eigenvalues made positive (and no smaller than
 * 1e-10 times the largest over the mesh, so that a flat region asks for the
 * largest elements rather than for none), and D the factor for which the
 * complexity (MeshComplexity's quadrature) is the target. With hmin or hmax
 * the eigenvalues are clipped to [hmax^-2, hmin^-2] and D is found again
 * until the clipped field has the target complexity (to 1e-6, at most 50
 * rounds); a field that cannot reach it under the bounds (too small a target
 * for hmax, too large for hmin) stays at the nearest bound. A field without
 * curvature anywhere gives the uniform metric of that complexity.
 *
 * Returns "" or an error (a bad option, or Hessians of the wrong size).
 */
std::string LpMetric(const TetMesh& mesh, const std::vector<SymTensor>& hessians,
  const LpMetricOptions& options, std::vector<SymTensor>& metric);
} // namespace paraadapt

#endif
