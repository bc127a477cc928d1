#include "SolutionMetric.h"

#include "Metric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace paraadapt
{
namespace
{
/// Points sharing an edge with each point, as a compressed list.
struct PointNeighbours
{
  std::vector<Index> begin; // per point + 1
  std::vector<Index> list;

  explicit PointNeighbours(const TetMesh& mesh)
  {
    const Index np = mesh.NumberOfPoints();
    std::vector<Index> count(np + 1, 0);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
      if (mesh.IsTetAlive(t))
        for (int k = 0; k < 4; ++k)
          count[mesh.Tet(t)[k] + 1] += 3;
    for (Index p = 0; p < np; ++p)
      count[p + 1] += count[p];
    std::vector<Index> fill(count.begin(), count.end() - 1);
    std::vector<Index> all(count[np]);
    for (Index t = 0; t < mesh.TetCapacity(); ++t)
    {
      if (!mesh.IsTetAlive(t))
        continue;
      const Index* v = mesh.Tet(t);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (i != j)
            all[fill[v[i]]++] = v[j];
    }
    // Each neighbour once: sorted and unique per point.
    this->begin.assign(np + 1, 0);
    this->list.reserve(all.size() / 3);
    for (Index p = 0; p < np; ++p)
    {
      auto first = all.begin() + count[p], last = all.begin() + count[p + 1];
      std::sort(first, last);
      last = std::unique(first, last);
      this->list.insert(this->list.end(), first, last);
      this->begin[p + 1] = static_cast<Index>(this->list.size());
    }
  }
};

constexpr int Unknowns = 9; // gradient (3), then Hessian XX, YY, ZZ, XY, YZ, XZ

/// Least-squares quadratic through (x0, u0) over `points`; false if they do
/// not determine it. Coordinates are scaled by the RMS distance first, so
/// that the normal equations do not depend on the mesh size.
bool FitQuadratic(const TetMesh& mesh, const std::vector<double>& field, Index centre,
  const std::vector<Index>& points, SymTensor& hessian)
{
  if (points.size() < static_cast<std::size_t>(Unknowns))
    return false;
  const double* x0 = mesh.PointPtr(centre);
  double h2 = 0.0;
  for (const Index q : points)
  {
    const double* x = mesh.PointPtr(q);
    for (int c = 0; c < 3; ++c)
      h2 += (x[c] - x0[c]) * (x[c] - x0[c]);
  }
  h2 /= static_cast<double>(points.size());
  if (!(h2 > 0.0))
    return false;
  const double h = std::sqrt(h2);
  double normal[Unknowns][Unknowns] = {};
  double rhs[Unknowns] = {};
  for (const Index q : points)
  {
    const double* x = mesh.PointPtr(q);
    const double dx = (x[0] - x0[0]) / h, dy = (x[1] - x0[1]) / h, dz = (x[2] - x0[2]) / h;
    const double row[Unknowns] = { dx, dy, dz, 0.5 * dx * dx, 0.5 * dy * dy, 0.5 * dz * dz,
      dx * dy, dy * dz, dx * dz };
    const double b = field[q] - field[centre];
    for (int i = 0; i < Unknowns; ++i)
    {
      rhs[i] += row[i] * b;
      for (int j = 0; j <= i; ++j)
        normal[i][j] += row[i] * row[j];
    }
  }
  // Cholesky, in place in the lower triangle; a small pivot means the points
  // do not determine the quadratic (coplanar, or too few directions).
  double largest = 0.0;
  for (int i = 0; i < Unknowns; ++i)
    largest = std::max(largest, normal[i][i]);
  for (int j = 0; j < Unknowns; ++j)
  {
    double d = normal[j][j];
    for (int k = 0; k < j; ++k)
      d -= normal[j][k] * normal[j][k];
    if (!(d > 1e-10 * largest))
      return false;
    normal[j][j] = std::sqrt(d);
    for (int i = j + 1; i < Unknowns; ++i)
    {
      double s = normal[i][j];
      for (int k = 0; k < j; ++k)
        s -= normal[i][k] * normal[j][k];
      normal[i][j] = s / normal[j][j];
    }
  }
  double y[Unknowns];
  for (int i = 0; i < Unknowns; ++i)
  {
    double s = rhs[i];
    for (int k = 0; k < i; ++k)
      s -= normal[i][k] * y[k];
    y[i] = s / normal[i][i];
  }
  double c[Unknowns];
  for (int i = Unknowns - 1; i >= 0; --i)
  {
    double s = y[i];
    for (int k = i + 1; k < Unknowns; ++k)
      s -= normal[k][i] * c[k];
    c[i] = s / normal[i][i];
  }
  // A curvature whose quadratic term over the ring is at the rounding level of
  // the field's variation there is none (a linear field fits c ~ 1e-15).
  double variation = 0.0, curvature = 0.0;
  for (const Index q : points)
    variation = std::max(variation, std::fabs(field[q] - field[centre]));
  for (int k = 3; k < Unknowns; ++k)
    curvature = std::max(curvature, std::fabs(c[k]));
  if (!(curvature > 1e-9 * variation))
  {
    hessian = SymTensor{ 0, 0, 0, 0, 0, 0 };
    return true;
  }
  // Back to unscaled coordinates: second derivatives scale by 1 / h^2.
  hessian = { c[3] / h2, c[4] / h2, c[5] / h2, c[6] / h2, c[7] / h2, c[8] / h2 };
  return true;
}

/// Per point: the eigenvectors of |H| and its eigenvalues before the factor D.
struct BaseMetric
{
  std::vector<SymEigen> eigen;
};

SymTensor Clipped(const SymEigen& base, double factor, double lowest, double highest)
{
  SymEigen e = base;
  for (double& v : e.values)
    v = std::min(highest, std::max(lowest, factor * v));
  return FromEigen(e);
}

/// MeshComplexity's quadrature of sqrt(det M), M = clip(factor x base).
double Complexity(const TetMesh& mesh, const std::vector<double>& volumes, const BaseMetric& base,
  double factor, double lowest, double highest, const LpMetricOptions& options)
{
  const Index np = mesh.NumberOfPoints();
  std::vector<double> density(np);
  for (Index p = 0; p < np; ++p)
  {
    double d = 1.0;
    for (const double v : base.eigen[p].values)
      d *= std::min(highest, std::max(lowest, factor * v));
    density[p] = std::sqrt(d);
  }
  double sum = 0.0;
  for (Index t = 0, k = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    sum += volumes[k++] * 0.25 * (density[v[0]] + density[v[1]] + density[v[2]] + density[v[3]]);
  }
  return options.globalSum ? options.globalSum(sum) : sum;
}
} // namespace

std::string RecoverHessians(
  const TetMesh& mesh, const std::vector<double>& field, std::vector<SymTensor>& hessians)
{
  const Index np = mesh.NumberOfPoints();
  std::ostringstream error;
  if (field.size() != static_cast<std::size_t>(np))
  {
    error << "the solution has " << field.size() << " values for " << np << " points";
    return error.str();
  }
  for (Index p = 0; p < np; ++p)
    if (!std::isfinite(field[p]))
    {
      error << "the solution at point " << p << " is not finite";
      return error.str();
    }
  const PointNeighbours ring(mesh);
  hessians.assign(np, SymTensor{ 0, 0, 0, 0, 0, 0 });
  std::vector<Index> points;
  std::vector<Index> stamp(np, InvalidIndex);
  for (Index p = 0; p < np; ++p)
  {
    points.assign(ring.list.begin() + ring.begin[p], ring.list.begin() + ring.begin[p + 1]);
    if (points.size() >= 12 && FitQuadratic(mesh, field, p, points, hessians[p]))
      continue;
    // Too few neighbours (a corner, an edge of the boundary): the 2-ring.
    stamp[p] = p;
    for (const Index q : points)
      stamp[q] = p;
    const std::size_t first = points.size();
    for (std::size_t i = 0; i < first; ++i)
      for (Index k = ring.begin[points[i]]; k < ring.begin[points[i] + 1]; ++k)
      {
        const Index r = ring.list[k];
        if (stamp[r] != p)
        {
          stamp[r] = p;
          points.push_back(r);
        }
      }
    if (!FitQuadratic(mesh, field, p, points, hessians[p]))
      hessians[p] = SymTensor{ 0, 0, 0, 0, 0, 0 };
  }
  return "";
}

std::string LpMetric(const TetMesh& mesh, const std::vector<SymTensor>& hessians,
  const LpMetricOptions& options, std::vector<SymTensor>& metric)
{
  const Index np = mesh.NumberOfPoints();
  std::ostringstream error;
  if (hessians.size() != static_cast<std::size_t>(np))
    error << "there are " << hessians.size() << " Hessians for " << np << " points";
  else if (!(options.norm >= 1.0))
    error << "the norm must be at least 1 (got " << options.norm << ")";
  else if (!(options.complexity > 0.0) || !std::isfinite(options.complexity))
    error << "the complexity must be positive and finite (got " << options.complexity << ")";
  else if (!(options.hmin >= 0.0) || !(options.hmax >= 0.0))
    error << "hmin and hmax must be >= 0 (0: no bound)";
  else if (options.hmin > 0.0 && options.hmax > 0.0 && options.hmin > options.hmax)
    error << "hmin (" << options.hmin << ") is larger than hmax (" << options.hmax << ")";
  if (error.tellp() > 0)
    return error.str();

  BaseMetric base;
  base.eigen.resize(np);
  double largest = 0.0;
  for (Index p = 0; p < np; ++p)
  {
    base.eigen[p] = EigenDecompose(hessians[p]);
    for (double& v : base.eigen[p].values)
    {
      v = std::fabs(v);
      largest = std::max(largest, v);
    }
  }
  if (options.globalMax)
    largest = options.globalMax(largest);
  // det(|H|)^(-1 / (2p + 3)) |H|: the Lp weighting of the continuous mesh.
  const double exponent = std::isinf(options.norm) ? 0.0 : -1.0 / (2.0 * options.norm + 3.0);
  const double floor = largest > 0.0 ? 1e-10 * largest : 1.0;
  for (Index p = 0; p < np; ++p)
  {
    SymEigen& e = base.eigen[p];
    if (!(largest > 0.0))
    {
      e.values = { 1.0, 1.0, 1.0 }; // no curvature anywhere: a uniform mesh
      continue;
    }
    double det = 1.0;
    for (double& v : e.values)
    {
      v = std::max(v, floor);
      det *= v;
    }
    const double weight = std::pow(det, exponent);
    for (double& v : e.values)
      v *= weight;
  }
  std::vector<double> volumes;
  volumes.reserve(mesh.NumberOfTets());
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      const Index* v = mesh.Tet(t);
      volumes.push_back(std::fabs(TetVolume(
        mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]), mesh.PointPtr(v[3]))));
    }
  const double lowest = options.hmax > 0.0 ? 1.0 / (options.hmax * options.hmax) : 0.0;
  const double highest = options.hmin > 0.0 ? 1.0 / (options.hmin * options.hmin)
                                            : std::numeric_limits<double>::infinity();
  const double unbounded = Complexity(mesh, volumes, base, 1.0, 0.0,
    std::numeric_limits<double>::infinity(), options);
  if (!(unbounded > 0.0))
    return "the mesh has no volume";
  // Without bounds the complexity goes as factor^(3/2): one step. With them,
  // the same step again until the clipped field has the target.
  double factor = std::pow(options.complexity / unbounded, 2.0 / 3.0);
  double last = -1.0;
  for (int round = 0; round < 50; ++round)
  {
    const double c = Complexity(mesh, volumes, base, factor, lowest, highest, options);
    if (std::fabs(c / options.complexity - 1.0) < 1e-6 || c == last)
      break;
    last = c;
    factor *= std::pow(options.complexity / c, 2.0 / 3.0);
  }
  metric.resize(np);
  for (Index p = 0; p < np; ++p)
    metric[p] = Clipped(base.eigen[p], factor, lowest, highest);
  return "";
}
} // namespace paraadapt
