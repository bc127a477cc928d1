// Exact geometric predicates on double coordinates (CGAL's filtered kernel).
#ifndef paraadapt_Predicates_h
#define paraadapt_Predicates_h

namespace paraadapt
{
/**
 * Exact sign of det(b-a, c-a, d-a) for the double points a, b, c, d
 * (3 doubles each): +1 when (a, b, c, d) is a positive tet, i.e. d lies on the
 * side of the plane (a, b, c) that the right-hand normal of (a, b, c) points
 * to; -1 on the other side; 0 only when the four points are exactly coplanar.
 * A floating-point filter answers most calls; exact arithmetic the rest.
 */
int Orient3d(const double* a, const double* b, const double* c, const double* d);

/// Whether the double points a, b, c lie exactly on one line (exact).
bool Collinear(const double* a, const double* b, const double* c);
} // namespace paraadapt

#endif
