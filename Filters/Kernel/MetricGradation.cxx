// Metric gradation (Mmg's -hgrad): along every edge ab, the size that a
// asks for may grow at most by the factor beta per unit of metric length, so
// M_b is intersected with M_a scaled by (1 + l_a(ab) ln beta)^-2, and back.
#include "Metric.h"
#include "PointNeighbours.h"
#include "Remesher.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
void GradeMetric(TetMesh& mesh, double beta)
{
  if (!(beta > 1.0) || !mesh.HasMetric())
    return;
  // Every edge once, from its smaller end: in (a, b) order, a < b.
  const PointNeighbours neighbours(mesh);
  const double logBeta = std::log(beta);
  // A change of less than this relative determinant is not propagated.
  const double tolerance = 1e-3;
  auto relax = [&](Index from, Index to) {
    const SymTensor ma = mesh.Metric(from);
    const double* xa = mesh.PointPtr(from);
    const double* xb = mesh.PointPtr(to);
    const double v[3] = { xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2] };
    const double eta = 1.0 / std::pow(1.0 + LengthAt(ma, v) * logBeta, 2.0);
    SymTensor grown;
    for (int c = 0; c < 6; ++c)
      grown[c] = eta * ma[c];
    const SymTensor mb = mesh.Metric(to);
    const SymTensor m = Intersect(mb, grown);
    if (!(Determinant(m) > Determinant(mb) * (1.0 + tolerance)))
      return false;
    std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(to));
    return true;
  };
  for (int sweep = 0; sweep < 32; ++sweep)
  {
    bool changed = false;
    for (Index a = 0; a < mesh.NumberOfPoints(); ++a)
      for (const Index* b = std::upper_bound(neighbours.First(a), neighbours.Last(a), a);
           b != neighbours.Last(a); ++b)
      {
        changed = relax(a, *b) || changed;
        changed = relax(*b, a) || changed;
      }
    if (!changed)
      break;
  }
}
} // namespace paraadapt
