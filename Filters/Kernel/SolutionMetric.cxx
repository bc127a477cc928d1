#include "SolutionMetric.h"

#include "Metric.h"
#include "PointNeighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace paraadapt
{
namespace
{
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
    if (!(d > 1e-6 * largest))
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

/// The metric of one point for the factor D. |H|'s eigenvalues are first
/// floored at the value D turns into hmax^-2 (so that det |H| counts a
/// direction without curvature as one at the largest size, not as none),
/// then weighted by det^exponent, scaled by D and clipped to [lowest, highest].
struct PointMetric
{
  double exponent, lowest, highest;

  std::array<double, 3> Values(const SymEigen& h, double factor) const
  {
    const double floor = std::max(this->lowest / factor, std::numeric_limits<double>::min());
    std::array<double, 3> v;
    double det = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      v[k] = std::max(h.values[k], floor);
      det *= v[k];
    }
    const double weight = this->exponent == 0.0 ? 1.0 : std::pow(det, this->exponent);
    for (double& x : v)
      x = std::min(this->highest, std::max(this->lowest, factor * weight * x));
    return v;
  }
};

/// MeshComplexity's quadrature of sqrt(det M) for the factor D.
double Complexity(const TetMesh& mesh, const std::vector<double>& volumes,
  const std::vector<SymEigen>& h, const PointMetric& metric, double factor,
  const LpMetricOptions& options)
{
  const Index np = mesh.NumberOfPoints();
  std::vector<double> density(np);
  for (Index p = 0; p < np; ++p)
  {
    const std::array<double, 3> v = metric.Values(h[p], factor);
    density[p] = std::sqrt(v[0] * v[1] * v[2]);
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

std::string CheckSolution(const std::vector<double>& field, Index points)
{
  std::ostringstream error;
  if (field.size() != static_cast<std::size_t>(points))
    error << "the solution has " << field.size() << " values for " << points << " points";
  for (Index p = 0; error.tellp() == 0 && p < points; ++p)
    if (!std::isfinite(field[p]))
      error << "the solution at point " << p << " is not finite";
  return error.str();
}

std::string RecoverHessians(
  const TetMesh& mesh, const std::vector<double>& field, std::vector<SymTensor>& hessians)
{
  const Index np = mesh.NumberOfPoints();
  const std::string error = CheckSolution(field, np);
  if (!error.empty())
    return error;
  const PointNeighbours ring(mesh);
  hessians.assign(np, SymTensor{ 0, 0, 0, 0, 0, 0 });
  std::vector<Index> points;
  std::vector<Index> stamp(np, InvalidIndex);
  for (Index p = 0; p < np; ++p)
  {
    points.assign(ring.First(p), ring.Last(p));
    if (points.size() >= 12 && FitQuadratic(mesh, field, p, points, hessians[p]))
      continue;
    // Too few neighbours (a corner, an edge of the boundary): the 2-ring.
    stamp[p] = p;
    for (const Index q : points)
      stamp[q] = p;
    const std::size_t first = points.size();
    for (std::size_t i = 0; i < first; ++i)
      for (const Index* r = ring.First(points[i]); r != ring.Last(points[i]); ++r)
      {
        if (stamp[*r] != p)
        {
          stamp[*r] = p;
          points.push_back(*r);
        }
      }
    if (!FitQuadratic(mesh, field, p, points, hessians[p]))
      hessians[p] = SymTensor{ 0, 0, 0, 0, 0, 0 };
  }
  return "";
}

std::string IntersectHessians(const std::vector<std::vector<SymTensor>>& hessians,
  const std::vector<double>& scales, std::vector<SymTensor>& combined)
{
  if (hessians.empty())
    return "no field to combine";
  if (scales.size() != hessians.size())
    return "there are " + std::to_string(scales.size()) + " scales for " +
      std::to_string(hessians.size()) + " fields";
  const std::size_t np = hessians[0].size();
  for (std::size_t i = 0; i < hessians.size(); ++i)
  {
    if (hessians[i].size() != np)
      return "field " + std::to_string(i) + " has " + std::to_string(hessians[i].size()) +
        " Hessians for " + std::to_string(np) + " points";
    if (!(scales[i] >= 0.0) || !std::isfinite(scales[i]))
      return "field " + std::to_string(i) + " has the scale " + std::to_string(scales[i]) +
        " (it must be >= 0 and finite)";
  }
  combined.assign(np, SymTensor{ 0, 0, 0, 0, 0, 0 });
  std::vector<SymEigen> scaled;
  for (std::size_t p = 0; p < np; ++p)
  {
    // The fields' |H| / scale; the intersection needs them definite, so each
    // is floored far below the largest curvature here (a direction without
    // curvature then adds nothing to the intersection).
    scaled.clear();
    double largest = 0.0;
    for (std::size_t i = 0; i < hessians.size(); ++i)
    {
      if (!(scales[i] > 0.0))
        continue;
      SymEigen e = EigenDecompose(hessians[i][p]);
      for (double& v : e.values)
      {
        v = std::fabs(v) / scales[i];
        largest = std::max(largest, v);
      }
      scaled.push_back(e);
    }
    if (!(largest > 0.0) || !std::isfinite(largest))
      continue; // no curvature: LpMetric floors it
    const double floor = 1e-12 * largest;
    bool first = true;
    for (SymEigen& e : scaled)
    {
      for (double& v : e.values)
        v = std::max(v, floor);
      const SymTensor h = FromEigen(e);
      combined[p] = first ? h : Intersect(combined[p], h);
      first = false;
    }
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

  std::vector<SymEigen> h(np);
  for (Index p = 0; p < np; ++p)
  {
    h[p] = EigenDecompose(hessians[p]);
    for (double& v : h[p].values)
      v = std::fabs(v);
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
  double volume = 0.0;
  for (const double v : volumes)
    volume += v;
  if (options.globalSum)
    volume = options.globalSum(volume);
  if (!(volume > 0.0))
    return "the mesh has no volume";
  // Without hmax, no element larger than the mesh: the diagonal of its box
  // bounds the sizes where the Hessian is singular, as along a front.
  double hmax = options.hmax;
  if (!(hmax > 0.0))
  {
    double extent[6];
    std::fill(extent, extent + 6, -std::numeric_limits<double>::infinity());
    for (Index p = 0; p < np; ++p)
      for (int c = 0; c < 3; ++c)
      {
        extent[c] = std::max(extent[c], mesh.PointPtr(p)[c]);
        extent[3 + c] = std::max(extent[3 + c], -mesh.PointPtr(p)[c]);
      }
    double diagonal2 = 0.0;
    for (int c = 0; c < 6; ++c)
      if (options.globalMax)
        extent[c] = options.globalMax(extent[c]);
    for (int c = 0; c < 3; ++c)
      diagonal2 += (extent[c] + extent[3 + c]) * (extent[c] + extent[3 + c]);
    hmax = std::sqrt(diagonal2);
  }
  if (!(hmax > 0.0))
    return "the mesh has no extent";
  PointMetric metricAt;
  // det(|H|)^(-1 / (2p + 3)) |H|: the Lp weighting of the continuous mesh.
  metricAt.exponent = std::isinf(options.norm) ? 0.0 : -1.0 / (2.0 * options.norm + 3.0);
  metricAt.lowest = 1.0 / (hmax * hmax);
  metricAt.highest = options.hmin > 0.0 ? 1.0 / (options.hmin * options.hmin)
                                        : std::numeric_limits<double>::infinity();
  // The complexity grows with D (as D^(3/2) where nothing is clipped or
  // floored): from D = 1, D *= (target / C)^(2/3) until C is the target or
  // stops moving (the bounds cannot give more, or less). A field without
  // curvature has every eigenvalue at the floor: a uniform metric.
  double factor = 1.0, last = -1.0;
  for (int round = 0; round < 100; ++round)
  {
    const double c = Complexity(mesh, volumes, h, metricAt, factor, options);
    if (!(c > 0.0) || std::fabs(c / options.complexity - 1.0) < 1e-10 || c == last)
      break;
    last = c;
    factor *= std::pow(options.complexity / c, 2.0 / 3.0);
  }
  metric.resize(np);
  for (Index p = 0; p < np; ++p)
  {
    SymEigen e = h[p];
    e.values = metricAt.Values(h[p], factor);
    metric[p] = FromEigen(e);
  }
  return "";
}
} // namespace paraadapt
