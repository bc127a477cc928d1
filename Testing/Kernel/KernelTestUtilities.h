// Helpers shared by the kernel tests: random rotations and metrics from them,
// analytic metrics set on a mesh, and the union of the loop's pieces.
#ifndef KernelTestUtilities_h
#define KernelTestUtilities_h

#include "AnalyticMetric.h"
#include "Interface.h"
#include "LevelAdapt.h"
#include "Metric.h"
#include "TetMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <vector>

namespace paraadapt_test
{
using Mat3 = std::array<std::array<double, 3>, 3>;

/// Rotation from a (normalised) random quaternion.
inline Mat3 RandomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  double q[4] = { g(rng), g(rng), g(rng), g(rng) };
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q)
    c /= n;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return { { { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
    { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
    { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) } } };
}

/// R diag(l) R^T.
inline paraadapt::SymTensor Rotated(const Mat3& r, double l0, double l1, double l2)
{
  paraadapt::SymEigen e;
  e.values = { l0, l1, l2 };
  for (int k = 0; k < 3; ++k)
    e.vectors[k] = { r[0][k], r[1][k], r[2][k] };
  return paraadapt::FromEigen(e);
}

/// The metric of the isotropic size h at every point.
inline void SetUniformMetric(paraadapt::TetMesh& mesh, double h)
{
  const paraadapt::SymTensor m = paraadapt::IsotropicMetric(h);
  mesh.metric.resize(6 * std::size_t(mesh.NumberOfPoints()));
  for (paraadapt::Index p = 0; p < mesh.NumberOfPoints(); ++p)
    std::copy(m.begin(), m.end(), mesh.metric.begin() + 6 * std::size_t(p));
}

/// The summed signed volume of the live tets.
inline double TotalVolume(const paraadapt::TetMesh& mesh)
{
  double v = 0.0;
  for (paraadapt::Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
    {
      const paraadapt::Index* w = mesh.Tet(t);
      v += paraadapt::TetVolume(
        mesh.PointPtr(w[0]), mesh.PointPtr(w[1]), mesh.PointPtr(w[2]), mesh.PointPtr(w[3]));
    }
  return v;
}

/// The centroid of tet t.
inline paraadapt::Point3 Centroid(const paraadapt::TetMesh& mesh, paraadapt::Index t)
{
  paraadapt::Point3 c{ 0, 0, 0 };
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d)
      c[d] += 0.25 * mesh.PointPtr(mesh.Tet(t)[k])[d];
  return c;
}
/// The union of the finished pieces of the parallel loop, their points
/// matched by exact coordinates (not by the global ids under test), with
/// their metric, each tet's reference and the surface triangles (reference
/// >= 0). With `keepConstrained`, the ConstrainedFaceRef triangles too, each
/// face once (the faces against finished pieces are in both pieces). Adjacency
/// built.
inline paraadapt::TetMesh StitchByCoordinates(
  const std::vector<paraadapt::TetMesh>& pieces, bool keepConstrained = false)
{
  using paraadapt::Index;
  paraadapt::TetMesh out;
  std::map<paraadapt::Point3, Index> id;
  std::set<std::array<Index, 3>> constrained;
  for (const paraadapt::TetMesh& piece : pieces)
  {
    std::vector<Index> local(piece.NumberOfPoints());
    for (Index p = 0; p < piece.NumberOfPoints(); ++p)
    {
      const auto it = id.emplace(piece.Point(p), out.NumberOfPoints());
      if (it.second)
      {
        out.coords.insert(
          out.coords.end(), piece.coords.begin() + 3 * p, piece.coords.begin() + 3 * p + 3);
        out.metric.insert(
          out.metric.end(), piece.metric.begin() + 6 * p, piece.metric.begin() + 6 * p + 6);
      }
      local[p] = it.first->second;
    }
    for (Index t = 0; t < piece.TetCapacity(); ++t)
      if (piece.IsTetAlive(t))
      {
        const Index* v = piece.Tet(t);
        const Index added = out.AddTet(local[v[0]], local[v[1]], local[v[2]], local[v[3]]);
        out.tetRefs[added] = piece.tetRefs[t];
      }
    for (Index s = 0; s < piece.TriangleCapacity(); ++s)
    {
      if (!piece.IsTriangleAlive(s))
        continue;
      const int ref = piece.triRefs[s];
      const bool isConstrained = keepConstrained && ref == paraadapt::ConstrainedFaceRef;
      if (ref < 0 && !isConstrained)
        continue;
      const Index* v = piece.Triangle(s);
      std::array<Index, 3> key{ local[v[0]], local[v[1]], local[v[2]] };
      std::sort(key.begin(), key.end());
      if (!isConstrained || constrained.insert(key).second)
        out.AddTriangle(local[v[0]], local[v[1]], local[v[2]], ref);
    }
  }
  out.BuildAdjacency();
  return out;
}
/// AdaptInLevels with a sink that keeps every finished piece (in `pieces`).
inline paraadapt::LevelAdaptResult AdaptKeepingPieces(paraadapt::TetMesh& mesh,
  const paraadapt::LevelAdaptOptions& options, std::vector<paraadapt::TetMesh>& pieces)
{
  std::mutex mutex;
  return paraadapt::AdaptInLevels(mesh, options,
    [&](paraadapt::TetMesh& piece, int, int)
    {
      std::lock_guard<std::mutex> lock(mutex);
      pieces.push_back(std::move(piece));
      return true;
    });
}
} // namespace paraadapt_test

#endif
