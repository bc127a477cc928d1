// Metric gradation (Mmg's -hgrad): along every edge ab, the size that a
// asks for may grow at most by the factor beta per unit of metric length, so
// M_b is intersected with M_a scaled by (1 + l_a(ab) ln beta)^-2, and back.
#include "Metric.h"
#include "Remesher.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
void GradeMetric(TetMesh& mesh, double beta)
{
  if (!(beta > 1.0) || !mesh.HasMetric())
    return;
  std::vector<std::uint64_t> edges;
  edges.reserve(7 * std::size_t(mesh.NumberOfPoints()));
  static const int tetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    for (const auto& e : tetEdges)
    {
      const Index a = std::min(v[e[0]], v[e[1]]), b = std::max(v[e[0]], v[e[1]]);
      edges.push_back((std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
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
    for (const std::uint64_t e : edges)
    {
      const Index a = static_cast<Index>(e >> 32), b = static_cast<Index>(e & 0xFFFFFFFFu);
      changed = relax(a, b) || changed;
      changed = relax(b, a) || changed;
    }
    if (!changed)
      break;
  }
}
} // namespace paraadapt
