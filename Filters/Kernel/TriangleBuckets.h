// The live triangles of a mesh filed by their smallest point, so that a tet
// face can be looked up among them in O(1): the passes over the tets that
// match faces with triangles (TetOfEachTriangle, AddMissingBoundaryTriangles,
// the summary of a partition) share it.
#ifndef paraadapt_TriangleBuckets_h
#define paraadapt_TriangleBuckets_h

#include "TetMesh.h"

#include <vector>

namespace paraadapt
{
class TriangleBuckets
{
public:
  /// Files the live triangles of `mesh`. O(triangles + points).
  explicit TriangleBuckets(const TetMesh& mesh);

  /// Live triangles filed.
  Index Size() const { return static_cast<Index>(this->Entries.size()); }

  /// Calls found(s) for every live triangle s on the face (a, b, c), its
  /// points given sorted (a < b < c), in triangle id order.
  template <class Found>
  void ForEach(Index a, Index b, Index c, Found found) const
  {
    for (Index k = this->Offsets[a]; k < this->Offsets[a + 1]; ++k)
      if (this->Entries[k].second == b && this->Entries[k].third == c)
        found(this->Entries[k].triangle);
  }

  /// Whether some live triangle lies on the face (a, b, c), sorted.
  bool Contains(Index a, Index b, Index c) const
  {
    for (Index k = this->Offsets[a]; k < this->Offsets[a + 1]; ++k)
      if (this->Entries[k].second == b && this->Entries[k].third == c)
        return true;
    return false;
  }

private:
  struct Entry
  {
    Index second, third; // the two larger points, sorted
    Index triangle;
  };
  std::vector<Index> Offsets; // per point + 1 (CSR)
  std::vector<Entry> Entries;
};
} // namespace paraadapt

#endif
