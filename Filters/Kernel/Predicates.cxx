#include "Predicates.h"

// CGAL stays private to the kernel library: only this file sees it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
} // namespace paraadapt
