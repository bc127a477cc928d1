// The points sharing an edge with each point of a tet mesh.
#ifndef paraadapt_PointNeighbours_h
#define paraadapt_PointNeighbours_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
/**
 * For every point, the points that share an edge of a live tet with it, each
 * once and in increasing order, as one compressed list: the neighbours of p
 * are list[begin[p]] .. list[begin[p + 1] - 1]. Every edge appears twice, once
 * from each end. O(tets) time and memory.
 */
struct PointNeighbours
{
  std::vector<Index> begin; // per point, + 1
  std::vector<Index> list;

  explicit PointNeighbours(const TetMesh& mesh);
  const Index* First(Index p) const { return this->list.data() + this->begin[p]; }
  const Index* Last(Index p) const { return this->list.data() + this->begin[p + 1]; }
};
} // namespace paraadapt

#endif
