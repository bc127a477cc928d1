#include "Work.h"

#include "Metric.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace paraadapt
{
namespace
{
/// The three densities of formula (1); `flat` when K has no natural metric.
struct Densities
{
  double dM = 0.0;
  double dK = 0.0;
  double dI = 0.0;
  bool flat = true;
};

/// The mode's formula from the densities; shared by tets and triangles.
double CombineDensities(const Densities& d, WorkMode mode)
{
  switch (mode)
  {
    case WorkMode::Density:
      return d.dM;
    case WorkMode::Isotropic:
      if (d.flat || !(d.dM > 0.0))
      {
        return 0.0; // no current mesh to compare with: see TetWork
      }
      // >= 0 exactly; the clamp only absorbs rounding when M = M_K.
      return std::max(0.0, std::max(d.dM / d.dK, d.dK / d.dM) - 1.0);
    case WorkMode::Anisotropic:
      if (d.flat)
      {
        return 3.0 * d.dM;
      }
      {
        // The common part of M and M_K, the smaller metric of the two in their
        // simultaneous-reduction basis: d_MU d_MI = d_M d_MK (eigenvalues
        // min(1, mu) and max(1, mu)). See Work.h for why not d_MI itself.
        const double dU = d.dI > 0.0 ? d.dM * d.dK / d.dI : 0.0;
        return 3.0 * (d.dM + d.dK) - 2.0 * dU;
      }
  }
  return 0.0;
}

double Trace(const SymTensor& m)
{
  return m[XX] + m[YY] + m[ZZ];
}

SymTensor MeanOf(const SymTensor* const m[], int n)
{
  SymTensor sum{};
  for (int i = 0; i < n; ++i)
  {
    for (int k = 0; k < 6; ++k)
    {
      sum[k] += (*m[i])[k];
    }
  }
  for (double& c : sum)
  {
    c /= n;
  }
  return sum;
}

/// sqrt(det ElementMetric(m)) of a tet without an eigen solve: det exp(S) =
/// exp(tr S) makes det M the geometric mean of the vertex determinants. A tree
/// of square roots takes its 8th root without the overflow of the plain
/// product, and without the cost of 4 logarithms.
double SqrtDetOfTetMetric(const SymTensor* const m[4])
{
  double r[4];
  for (int i = 0; i < 4; ++i)
  {
    r[i] = std::sqrt(Determinant(*m[i]));
  }
  return std::sqrt(std::sqrt(r[0] * r[1]) * std::sqrt(r[2] * r[3]));
}

/// d_MK, and whether K is flat, from the natural metric.
void SetNaturalDensity(const SymTensor& mk, double volume, Densities& d)
{
  const double det = Determinant(mk);
  d.flat = !(det > 0.0) || !std::isfinite(det);
  d.dK = d.flat ? 0.0 : volume * std::sqrt(det);
}

/// Anisotropic or isotropic work of a tet whose metric on K is exp(meanLog).
/// `sqrtDetM` is sqrt(det M), passed in because it is cheaper from the
/// vertex determinants than from meanLog when the mode needs no M.
double TetWorkFromMeanLog(const double* p[4], const SymTensor* meanLog, double sqrtDetM,
  WorkMode mode)
{
  const double volume = std::fabs(TetVolume(p[0], p[1], p[2], p[3]));
  Densities d;
  d.dM = volume * sqrtDetM;
  if (mode == WorkMode::Density)
  {
    return d.dM;
  }
  const SymTensor mk = NaturalMetric(p);
  SetNaturalDensity(mk, volume, d);
  if (mode == WorkMode::Anisotropic && !d.flat)
  {
    const SymTensor mi = Intersect(MetricExp(*meanLog), mk);
    d.dI = volume * std::sqrt(Determinant(mi));
    // A natural metric on the edge of flatness may fail the intersection's
    // factorisation: then it is no better than a flat tet.
    if (!std::isfinite(d.dI))
    {
      d.flat = true;
      d.dK = d.dI = 0.0;
    }
  }
  return CombineDensities(d, mode);
}

// ---- 2D helpers for surface triangles: tensors in a plane's (u, v) basis ----

struct Sym2
{
  double xx, yy, xy;
};

double Dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void Cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/// x^T M y.
double Bilinear(const SymTensor& m, const double x[3], const double y[3])
{
  return x[0] * (m[XX] * y[0] + m[XY] * y[1] + m[XZ] * y[2]) +
    x[1] * (m[XY] * y[0] + m[YY] * y[1] + m[YZ] * y[2]) +
    x[2] * (m[XZ] * y[0] + m[YZ] * y[1] + m[ZZ] * y[2]);
}

/// [u v]^T M [u v].
Sym2 Restrict(const SymTensor& m, const double u[3], const double v[3])
{
  return { Bilinear(m, u, u), Bilinear(m, v, v), Bilinear(m, u, v) };
}

/// Through the LDL^T pivots, like the 3D Determinant.
double Determinant2(const Sym2& m)
{
  if (m.xx > 0.0)
  {
    return m.xx * (m.yy - m.xy * (m.xy / m.xx));
  }
  return m.xx * m.yy - m.xy * m.xy;
}

/// The 2D natural metric of the triangle (0,0), (a,0), (b,c): E^-T G E^-1
/// with E = [(a,0) (b,c)] and G = [[1, 1/2], [1/2, 1]]. With the rows of E^-1
/// being the rotated edges over det E, this is adj(sum of e e^T over the 3
/// edges) / (2 (det E)^2), symmetric in the vertices.
Sym2 NaturalMetric2(double a, double b, double c)
{
  const double sxx = a * a + b * b + (b - a) * (b - a);
  const double syy = 2.0 * c * c;
  const double sxy = c * (2.0 * b - a);
  const double det = a * c;
  const double s = 1.0 / (2.0 * det * det);
  return { syy * s, sxx * s, -sxy * s };
}

/// prod max(1, mu_i) over the eigenvalues mu of the pencil (B, A): the ratio
/// det(A cap B) / det A of the simultaneous reduction. A must be SPD.
double IntersectionDeterminantRatio2(const Sym2& a, const Sym2& b)
{
  // C = L^-1 B L^-T with A = L L^T: symmetric, same eigenvalues as A^-1 B.
  const double l00 = std::sqrt(a.xx);
  const double l10 = a.xy / l00;
  const double l11 = std::sqrt(a.yy - l10 * l10);
  auto solveLower = [&](double w0, double w1, double& z0, double& z1) {
    z0 = w0 / l00;
    z1 = (w1 - l10 * z0) / l11;
  };
  double y00, y10, y01, y11; // Y = L^-1 B, by columns
  solveLower(b.xx, b.xy, y00, y10);
  solveLower(b.xy, b.yy, y01, y11);
  double c00, c10, c01, c11; // C = L^-1 Y^T, by columns
  solveLower(y00, y01, c00, c10);
  solveLower(y10, y11, c01, c11);
  const double cxy = 0.5 * (c10 + c01);
  // Eigenvalues as mean +- radius: the radius is a sum of squares, accurate
  // when both eigenvalues are close (B proportional to A).
  const double mean = 0.5 * (c00 + c11);
  const double radius = std::hypot(0.5 * (c00 - c11), cxy);
  return std::max(1.0, mean + radius) * std::max(1.0, mean - radius);
}

/// Densities of a triangle whose metric on T (3D) is `m`.
Densities TriangleDensities(const double* p[3], const SymTensor& m, WorkMode mode)
{
  // Origin at the vertex opposite the longest edge: its angle is the largest,
  // whose sine tells a flat triangle from a thin one.
  double l2[3];
  for (int i = 0; i < 3; ++i)
  {
    const double* a = p[(i + 1) % 3];
    const double* b = p[(i + 2) % 3];
    const double e[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    l2[i] = Dot3(e, e);
  }
  const int o = static_cast<int>(std::max_element(l2, l2 + 3) - l2);
  const double* p0 = p[o];
  const double* p1 = p[(o + 1) % 3];
  const double* p2 = p[(o + 2) % 3];
  const double e1[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
  const double e2[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
  double n[3];
  Cross3(e1, e2, n);
  const double n2 = Dot3(n, n);
  Densities d;
  if (!(n2 > 0.0))
  {
    return d; // no area, no plane: every density is 0
  }
  const double a2 = l2[(o + 2) % 3]; // |e1|^2
  const double a = std::sqrt(a2);
  const double nNorm = std::sqrt(n2);
  const double u[3] = { e1[0] / a, e1[1] / a, e1[2] / a };
  double v[3];
  Cross3(n, u, v); // unit: n is orthogonal to u
  for (double& c : v)
  {
    c /= nNorm;
  }
  const double area = 0.5 * nNorm;
  const Sym2 m2 = Restrict(m, u, v);
  d.dM = area * std::sqrt(Determinant2(m2));
  // As for tets: a sine below 8 sqrt(eps) is flat to working precision.
  d.flat = !(n2 > 64.0 * DBL_EPSILON * a2 * l2[(o + 1) % 3]);
  if (mode == WorkMode::Density || d.flat)
  {
    return d;
  }
  const Sym2 mt = NaturalMetric2(a, Dot3(e2, u), nNorm / a);
  d.dK = area * std::sqrt(Determinant2(mt));
  if (mode == WorkMode::Anisotropic)
  {
    d.dI = d.dM * std::sqrt(IntersectionDeterminantRatio2(m2, mt));
    if (!std::isfinite(d.dI))
    {
      d.flat = true;
      d.dK = d.dI = 0.0;
    }
  }
  return d;
}
} // namespace

// ------------------------------------------------------------------ names ----

const char* WorkModeName(WorkMode mode)
{
  switch (mode)
  {
    case WorkMode::Anisotropic:
      return "Anisotropic";
    case WorkMode::Isotropic:
      return "Isotropic";
    case WorkMode::Density:
      return "Density";
  }
  return "Unknown";
}

bool ParseWorkMode(const std::string& name, WorkMode& mode)
{
  static const WorkMode all[] = { WorkMode::Anisotropic, WorkMode::Isotropic,
    WorkMode::Density };
  for (WorkMode m : all)
  {
    if (name == WorkModeName(m))
    {
      mode = m;
      return true;
    }
  }
  return false;
}

// --------------------------------------------------------------- elements ----

SymTensor ElementMetric(const SymTensor* const m[], int n)
{
  if (n <= 0)
  {
    return SymTensor{};
  }
  SymTensor sum{};
  for (int i = 0; i < n; ++i)
  {
    const SymTensor l = MetricLog(*m[i]);
    for (int k = 0; k < 6; ++k)
    {
      sum[k] += l[k];
    }
  }
  for (double& c : sum)
  {
    c /= n;
  }
  return MetricExp(sum);
}

double TetWork(const double* p[4], const SymTensor* m[4], WorkMode mode)
{
  if (mode != WorkMode::Anisotropic)
  {
    return TetWorkFromMeanLog(p, nullptr, SqrtDetOfTetMetric(m), mode);
  }
  // The same arithmetic as TetWorkFromLogs, so that both agree exactly.
  const SymTensor logs[4] = { MetricLog(*m[0]), MetricLog(*m[1]), MetricLog(*m[2]),
    MetricLog(*m[3]) };
  const SymTensor* ptr[4] = { &logs[0], &logs[1], &logs[2], &logs[3] };
  return TetWorkFromLogs(p, ptr, mode);
}

double TetWorkFromLogs(const double* p[4], const SymTensor* logs[4], WorkMode mode)
{
  const SymTensor meanLog = MeanOf(logs, 4);
  return TetWorkFromMeanLog(p, &meanLog, std::exp(0.5 * Trace(meanLog)), mode);
}

double TriangleWork(const double* p[3], const SymTensor* m[3], WorkMode mode)
{
  return CombineDensities(TriangleDensities(p, ElementMetric(m, 3), mode), mode);
}

// ---------------------------------------------------------------- meshes ----

namespace
{
void RequireMetric(const TetMesh& mesh, const char* caller)
{
  if (!mesh.HasMetric())
  {
    throw std::invalid_argument(std::string(caller) + ": the mesh has no point metric");
  }
}
} // namespace

void ComputeLogMetrics(const TetMesh& mesh, Index begin, Index end, SymTensor* logs)
{
  RequireMetric(mesh, "ComputeLogMetrics");
  for (Index i = begin; i < end; ++i)
  {
    logs[i] = MetricLog(mesh.Metric(i));
  }
}

void ComputeTetWork(const TetMesh& mesh, WorkMode mode, Index begin, Index end, double* work)
{
  RequireMetric(mesh, "ComputeTetWork");
  for (Index t = begin; t < end; ++t)
  {
    if (!mesh.IsTetAlive(t))
    {
      work[t] = 0.0;
      continue;
    }
    const Index* v = mesh.Tet(t);
    const double* p[4];
    SymTensor m[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = mesh.PointPtr(v[k]);
      m[k] = mesh.Metric(v[k]);
    }
    const SymTensor* mp[4] = { &m[0], &m[1], &m[2], &m[3] };
    work[t] = TetWork(p, mp, mode);
  }
}

void ComputeTetWorkFromLogs(const TetMesh& mesh, const SymTensor* logs, WorkMode mode,
  Index begin, Index end, double* work)
{
  for (Index t = begin; t < end; ++t)
  {
    if (!mesh.IsTetAlive(t))
    {
      work[t] = 0.0;
      continue;
    }
    const Index* v = mesh.Tet(t);
    const double* p[4] = { mesh.PointPtr(v[0]), mesh.PointPtr(v[1]), mesh.PointPtr(v[2]),
      mesh.PointPtr(v[3]) };
    const SymTensor* l[4] = { &logs[v[0]], &logs[v[1]], &logs[v[2]], &logs[v[3]] };
    work[t] = TetWorkFromLogs(p, l, mode);
  }
}

void ComputeTriangleWork(const TetMesh& mesh, WorkMode mode, Index begin, Index end, double* work)
{
  RequireMetric(mesh, "ComputeTriangleWork");
  for (Index s = begin; s < end; ++s)
  {
    if (!mesh.IsTriangleAlive(s))
    {
      work[s] = 0.0;
      continue;
    }
    const Index* v = mesh.Triangle(s);
    const double* p[3];
    SymTensor m[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = mesh.PointPtr(v[k]);
      m[k] = mesh.Metric(v[k]);
    }
    const SymTensor* mp[3] = { &m[0], &m[1], &m[2] };
    work[s] = TriangleWork(p, mp, mode);
  }
}

std::vector<double> ComputeTetWork(const TetMesh& mesh, WorkMode mode)
{
  RequireMetric(mesh, "ComputeTetWork");
  std::vector<double> work(static_cast<std::size_t>(mesh.TetCapacity()));
  if (mode == WorkMode::Anisotropic)
  {
    // Each point is in ~24 tets: one log per point, not per tet corner.
    std::vector<SymTensor> logs(static_cast<std::size_t>(mesh.NumberOfPoints()));
    ComputeLogMetrics(mesh, 0, mesh.NumberOfPoints(), logs.data());
    ComputeTetWorkFromLogs(mesh, logs.data(), mode, 0, mesh.TetCapacity(), work.data());
  }
  else
  {
    ComputeTetWork(mesh, mode, 0, mesh.TetCapacity(), work.data());
  }
  return work;
}

std::vector<double> ComputeTriangleWork(const TetMesh& mesh, WorkMode mode)
{
  std::vector<double> work(static_cast<std::size_t>(mesh.TriangleCapacity()));
  ComputeTriangleWork(mesh, mode, 0, mesh.TriangleCapacity(), work.data());
  return work;
}

double EstimatedTets(const TetMesh& mesh)
{
  const std::vector<double> density = ComputeTetWork(mesh, WorkMode::Density);
  return 6.0 * std::sqrt(2.0) * std::accumulate(density.begin(), density.end(), 0.0);
}
} // namespace paraadapt
