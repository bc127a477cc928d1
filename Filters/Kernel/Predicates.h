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

/**
 * Whether the triangles (a, b, c) and (a, b, d) lie in one plane: exactly, or
 * to the rounding of their coordinates (|det(b-a, c-a, d-a)| at most 1e-12
 * times |b-a| |c-a| |d-a|). The points of a plane that is not axis-aligned
 * are never exactly coplanar once rounded to doubles, and such a plane must
 * still count as one surface patch. A classification, not an orientation:
 * the validity of tets is always decided by Orient3d.
 */
bool CoplanarToRounding(const double* a, const double* b, const double* c, const double* d);

/// Whether a, b, c lie on one line: exactly, or to the rounding of their
/// coordinates (|(b-a) x (c-a)| at most 1e-12 |b-a| |c-a|), for the same reason
/// and with the same use as CoplanarToRounding: the edges of a turned box.
bool CollinearToRounding(const double* a, const double* b, const double* c);
} // namespace paraadapt

#endif
