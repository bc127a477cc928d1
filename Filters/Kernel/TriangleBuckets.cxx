#include "TriangleBuckets.h"

#include <algorithm>

namespace paraadapt
{
TriangleBuckets::TriangleBuckets(const TetMesh& mesh)
{
  const Index np = mesh.NumberOfPoints();
  const Index ns = mesh.TriangleCapacity();
  this->Offsets.assign(static_cast<std::size_t>(np) + 1, 0);
  for (Index s = 0; s < ns; ++s)
  {
    if (mesh.IsTriangleAlive(s))
      ++this->Offsets[*std::min_element(mesh.Triangle(s), mesh.Triangle(s) + 3) + 1];
  }
  for (std::size_t i = 1; i < this->Offsets.size(); ++i)
    this->Offsets[i] += this->Offsets[i - 1];
  this->Entries.resize(this->Offsets[np]);
  std::vector<Index> cursor(this->Offsets.begin(), this->Offsets.end() - 1);
  for (Index s = 0; s < ns; ++s) // in id order, so each bucket is too
  {
    if (!mesh.IsTriangleAlive(s))
      continue;
    Index a = mesh.Triangle(s)[0], b = mesh.Triangle(s)[1], c = mesh.Triangle(s)[2];
    SortThree(a, b, c);
    this->Entries[cursor[a]++] = { b, c, s };
  }
}
} // namespace paraadapt
