// Insertions refused for the ball their cavity would make, with the points
// of that cavity. The Delaunay cavity of an edge's midpoint reaches past the
// edge's shell, so such a refusal holds only while none of the cavity's
// points has been in a new tet or next to a moved point since (the change
// counts of RemeshState::PointChange): then the cavity, the tets around it
// and every quality the test looked at are the same.
//
// The points live in one pool of bounded size; when it is full the memo
// starts again empty. Its memory is then bounded whatever the mesh size, and
// what it forgets is only asked again.
#ifndef paraadapt_RefusedCavities_h
#define paraadapt_RefusedCavities_h

#include "EdgeMemo.h"
#include "Types.h"

#include <cstdint>
#include <vector>

namespace paraadapt
{
class RefusedCavities
{
public:
  /// `poolSize` points at most (4 bytes each), with one entry per refusal.
  explicit RefusedCavities(std::size_t poolSize = std::size_t(1) << 19)
    : PoolSize(poolSize)
  {
  }

  /// The edge ab was refused at change count `time` by a cavity whose points
  /// are `points` (any order, no repeats needed).
  void Note(Index a, Index b, std::int64_t time, const std::vector<Index>& points)
  {
    if (points.size() > this->PoolSize)
      return;
    if (this->Pool.size() + points.size() > this->PoolSize)
      this->Clear();
    this->Entries.push_back({ time, static_cast<std::uint32_t>(this->Pool.size()),
      static_cast<std::uint32_t>(points.size()) });
    this->Pool.insert(this->Pool.end(), points.begin(), points.end());
    this->Memo.Set(a, b, static_cast<std::int64_t>(this->Entries.size() - 1));
  }

  /// Whether ab was refused and none of its cavity's points has changed
  /// since: changeOf(p) gives the change count of point p.
  template <typename ChangeOf>
  bool Known(Index a, Index b, ChangeOf changeOf) const
  {
    const std::int64_t e = this->Memo.Find(a, b, -1);
    if (e < 0)
      return false;
    const Entry& entry = this->Entries[static_cast<std::size_t>(e)];
    for (std::uint32_t k = 0; k < entry.count; ++k)
      if (changeOf(this->Pool[entry.start + k]) > entry.time)
        return false;
    return true;
  }

  /// Forgets everything (when the pool is full, and when points are
  /// renumbered), keeping the memory for the next refusals.
  void Clear()
  {
    this->Memo.Clear();
    this->Entries.clear();
    this->Pool.clear();
  }

  std::size_t Size() const { return this->Entries.size(); }

private:
  struct Entry
  {
    std::int64_t time;
    std::uint32_t start, count;
  };
  std::size_t PoolSize;
  EdgeMemo Memo; // edge -> its latest entry
  std::vector<Entry> Entries;
  std::vector<Index> Pool;
};
} // namespace paraadapt

#endif
