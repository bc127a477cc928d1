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
/// "" or an error naming the problem: a field of another size than `points`,
/// or the first point whose value is not finite.
std::string CheckSolution(const std::vector<double>& field, Index points);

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
 * Returns "" or CheckSolution's error. O(points x ring size).
 */
std::string RecoverHessians(
  const TetMesh& mesh, const std::vector<double>& field, std::vector<SymTensor>& hessians);

/**
 * The Hessians of several fields as one tensor per point, for a metric that
 * serves them all: each field's |H| (absolute eigenvalues) divided by its
 * scale (`scales[i]`, e.g. the field's range over the mesh, so that each
 * field's interpolation error counts relative to its own size, whatever its
 * unit), then intersected point by point (Intersect): in every direction the
 * largest scaled curvature of any field. A field of scale 0 (constant) or
 * without curvature at a point adds nothing there. Feed the result to
 * LpMetric as its Hessians. One field gives its |H| / scale.
 *
 * Returns "" or an error (no field, fields or scales of different sizes, a
 * scale that is negative or not finite).
 */
std::string IntersectHessians(const std::vector<std::vector<SymTensor>>& hessians,
  const std::vector<double>& scales, std::vector<SymTensor>& combined);

struct LpMetricOptions
{
  double norm = 2.0;         // p of the Lp norm (>= 1; infinity: the L-infinity metric)
  double complexity = 1.0e4; // target integral of sqrt(det M) over the mesh
  double hmin = 0.0;         // smallest size (0: no bound)
  double hmax = 0.0;         // largest size (0: the diagonal of the mesh's bounding box)
  /// Sum over all processes (identity when null): the complexity is an
  /// integral over the whole mesh, which may be spread over processes.
  std::function<double(double)> globalSum;
  /// Maximum over all processes (identity when null).
  std::function<double(double)> globalMax;
};

/**
 * The multiscale Lp metric of the Hessians:
 *   M = D det(|H|)^(-1 / (2p + 3)) |H|,
 * |H| the Hessian with its eigenvalues made positive and floored at
 * 1 / (D hmax^2), so that a direction without curvature (along a front)
 * counts in det |H| as one at the largest size rather than as none, and D the
 * factor for which the complexity (MeshComplexity's quadrature) is the
 * target. The eigenvalues of M are clipped to [hmax^-2, hmin^-2] (hmax 0:
 * the diagonal of the mesh's bounding box; hmin 0: no bound). D is found by
 * D *= (target / C)^(2/3) from D = 1 until the complexity C is the target to
 * 1e-10 or stops moving (at most 100 rounds): a target out of reach under the
 * bounds leaves the field at the nearest bound. A field without curvature
 * anywhere gives the uniform metric of the target.
 *
 * Returns "" or an error (a bad option, or Hessians of the wrong size).
 */
std::string LpMetric(const TetMesh& mesh, const std::vector<SymTensor>& hessians,
  const LpMetricOptions& options, std::vector<SymTensor>& metric);
} // namespace paraadapt

#endif
