// The metric field of the input mesh, kept while the mesh is remeshed: new
// and moved points take their metric from it, not from their neighbours, so
// that repeated operations do not blur the field.
#ifndef paraadapt_BackgroundMetric_h
#define paraadapt_BackgroundMetric_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
/**
 * A copy of the input tets and points with the logarithm of the metric at
 * every point, so that the log-Euclidean interpolation at a point costs one
 * walk, one weighted sum and one exponential. Points outside the background
 * (a float step off a curved boundary) take the metric of the nearest face's
 * tet, clamped barycentric weights.
 *
 * hmin and hmax (0 = none) clip the eigenvalues of every metric into
 * [hmax^-2, hmin^-2], as Mmg's -hmin/-hmax do.
 */
class BackgroundMetric
{
public:
  /// Needs a mesh with a metric; builds its own adjacency. O(n).
  void Build(const TetMesh& mesh, double hmin = 0.0, double hmax = 0.0);
  /// The metric at p, walking from the tet `hint` (updated to the tet found,
  /// so that the next query nearby starts close).
  SymTensor Evaluate(const double p[3], Index& hint) const;
  /// A background tet containing mesh point p of the input (for hints).
  Index TetOfInputPoint(Index p) const { return this->PointTet[p]; }
  /// The input metric of point p, clipped.
  SymTensor InputMetric(Index p) const;
  Index NumberOfTets() const { return this->Mesh.NumberOfTets(); }

  /// Eigenvalue clipping with sizes hmin, hmax (0 = no bound).
  static SymTensor Clip(const SymTensor& m, double hmin, double hmax);

private:
  TetMesh Mesh;                // tets and coordinates of the input
  std::vector<double> Logs;    // 6 per point: log of the clipped metric
  std::vector<Index> PointTet; // one tet per input point
  double Hmin = 0.0, Hmax = 0.0;
};
} // namespace paraadapt

#endif
