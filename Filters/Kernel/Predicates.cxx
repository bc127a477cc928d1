#include "Predicates.h"

// CGAL stays private to the kernel library: only this file sees it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace paraadapt
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_3;

CgalPoint ToCgal(const double* p)
{
  return CgalPoint(p[0], p[1], p[2]);
}

double Norm(const double* x)
{
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}
} // namespace

// CGAL::orientation(p, q, r, s) is the sign of det(q-p, r-p, s-p): our convention.
int Orient3d(const double* a, const double* b, const double* c, const double* d)
{
  const CGAL::Orientation o = CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c), ToCgal(d));
  return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
}
bool Collinear(const double* a, const double* b, const double* c)
{
  return CGAL::collinear(ToCgal(a), ToCgal(b), ToCgal(c));
}

bool CoplanarToRounding(const double* a, const double* b, const double* c, const double* d)
{
  if (Orient3d(a, b, c, d) == 0)
    return true;
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
  return std::fabs(det) <= 1e-12 * Norm(u) * Norm(v) * Norm(w);
}

bool CollinearToRounding(const double* a, const double* b, const double* c)
{
  if (Collinear(a, b, c))
    return true;
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
    u[0] * v[1] - u[1] * v[0] };
  return Norm(n) <= 1e-12 * Norm(u) * Norm(v);
}
} // namespace paraadapt
