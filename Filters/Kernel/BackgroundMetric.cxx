#include "BackgroundMetric.h"

#include "Locate.h"
#include "Metric.h"

#include <algorithm>
#include <cmath>

namespace paraadapt
{
SymTensor BackgroundMetric::Clip(const SymTensor& m, double hmin, double hmax)
{
  if (hmin <= 0.0 && hmax <= 0.0)
    return m;
  SymEigen e = EigenDecompose(m);
  const double top = hmin > 0.0 ? 1.0 / (hmin * hmin) : HUGE_VAL;
  const double bottom = hmax > 0.0 ? 1.0 / (hmax * hmax) : 0.0;
  for (double& l : e.values)
    l = std::min(top, std::max(bottom, l));
  return FromEigen(e);
}

void BackgroundMetric::Build(const TetMesh& mesh, double hmin, double hmax)
{
  this->Hmin = hmin;
  this->Hmax = hmax;
  this->Mesh.Clear();
  this->Mesh.coords = mesh.coords;
  this->Mesh.tetVertices.clear();
  this->Mesh.tetRefs.clear();
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    this->Mesh.AddTet(v[0], v[1], v[2], v[3], mesh.tetRefs[t]);
  }
  this->Mesh.BuildAdjacency();
  const Index np = mesh.NumberOfPoints();
  this->Logs.resize(6 * std::size_t(np));
  for (Index p = 0; p < np; ++p)
  {
    const SymTensor l = MetricLog(Clip(mesh.Metric(p), hmin, hmax));
    std::copy(l.begin(), l.end(), this->Logs.begin() + 6 * std::size_t(p));
  }
  this->PointTet.assign(np, InvalidIndex);
  for (Index t = 0; t < this->Mesh.TetCapacity(); ++t)
    for (int k = 0; k < 4; ++k)
      this->PointTet[this->Mesh.Tet(t)[k]] = t;
}

SymTensor BackgroundMetric::InputMetric(Index p) const
{
  SymTensor l;
  std::copy_n(this->Logs.begin() + 6 * std::size_t(p), 6, l.begin());
  return MetricExp(l);
}

SymTensor BackgroundMetric::Evaluate(const double p[3], Index& hint) const
{
  if (hint < 0 || hint >= this->Mesh.TetCapacity())
    hint = 0;
  const Index t = LocateTet(this->Mesh, p, hint);
  if (t != InvalidIndex)
    hint = t;
  const Index* v = this->Mesh.Tet(hint);
  const double* x[4] = { this->Mesh.PointPtr(v[0]), this->Mesh.PointPtr(v[1]),
    this->Mesh.PointPtr(v[2]), this->Mesh.PointPtr(v[3]) };
  const double volume = TetVolume(x[0], x[1], x[2], x[3]);
  double w[4];
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    const double* y[4] = { x[0], x[1], x[2], x[3] };
    y[k] = p;
    w[k] = volume != 0.0 ? std::max(0.0, TetVolume(y[0], y[1], y[2], y[3]) / volume) : 0.25;
    sum += w[k];
  }
  SymTensor l{ 0, 0, 0, 0, 0, 0 };
  for (int k = 0; k < 4; ++k)
  {
    const double wk = sum > 0.0 ? w[k] / sum : 0.25;
    const double* lk = this->Logs.data() + 6 * std::size_t(v[k]);
    for (int c = 0; c < 6; ++c)
      l[c] += wk * lk[c];
  }
  return MetricExp(l);
}
} // namespace paraadapt
