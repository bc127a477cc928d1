#include "PointNeighbours.h"

#include <algorithm>

namespace paraadapt
{
PointNeighbours::PointNeighbours(const TetMesh& mesh)
{
  const Index np = mesh.NumberOfPoints();
  // Each tet gives each of its points its 3 others; repeats are dropped below.
  std::vector<Index> count(np + 1, 0);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
    if (mesh.IsTetAlive(t))
      for (int k = 0; k < 4; ++k)
        count[mesh.Tet(t)[k] + 1] += 3;
  for (Index p = 0; p < np; ++p)
    count[p + 1] += count[p];
  std::vector<Index> fill(count.begin(), count.end() - 1);
  std::vector<Index> all(count[np]);
  for (Index t = 0; t < mesh.TetCapacity(); ++t)
  {
    if (!mesh.IsTetAlive(t))
      continue;
    const Index* v = mesh.Tet(t);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j)
          all[fill[v[i]]++] = v[j];
  }
  this->begin.assign(np + 1, 0);
  this->list.reserve(all.size() / 3);
  for (Index p = 0; p < np; ++p)
  {
    auto first = all.begin() + count[p], last = all.begin() + count[p + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    this->list.insert(this->list.end(), first, last);
    this->begin[p + 1] = static_cast<Index>(this->list.size());
  }
}
} // namespace paraadapt
