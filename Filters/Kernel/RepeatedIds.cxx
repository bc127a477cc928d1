#include "RepeatedIds.h"

#include <algorithm>
#include <cstdint>

namespace paraadapt
{
namespace
{
/// Open addressing on the ids themselves: a slot is taken once it has a point.
class IdSlots
{
public:
  explicit IdSlots(std::size_t n)
  {
    std::size_t size = 16;
    while (size < 2 * n)
      size *= 2;
    this->Mask = size - 1;
    this->Ids.assign(size, 0);
    this->Points.assign(size, InvalidIndex);
  }
  /// The first point given with `id`, after storing `p` for it if none was.
  Index FirstOr(GlobalId id, Index p)
  {
    std::size_t s = Hash(id) & this->Mask;
    while (this->Points[s] != InvalidIndex && this->Ids[s] != id)
      s = (s + 1) & this->Mask;
    if (this->Points[s] == InvalidIndex)
    {
      this->Ids[s] = id;
      this->Points[s] = p;
    }
    return this->Points[s];
  }

private:
  /// Every bit of the id reaches the low bits that the mask keeps (ids that
  /// are multiples of a large power of two would otherwise share slots).
  static std::size_t Hash(GlobalId id)
  {
    std::uint64_t x = static_cast<std::uint64_t>(id);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(x ^ (x >> 31));
  }
  std::size_t Mask = 0;
  std::vector<GlobalId> Ids;
  std::vector<Index> Points;
};

bool AnyRepeated(const std::vector<GlobalId>& ids)
{
  if (ids.size() < 2)
    return false;
  const auto range = std::minmax_element(ids.begin(), ids.end());
  const GlobalId low = *range.first;
  // 64 bits per point at most: one bit per id of the range. A rank's piece of
  // a large mesh has ids spread over the whole mesh, so the range can be far
  // wider than the piece; then a hash set.
  const auto span = static_cast<std::uint64_t>(*range.second) - static_cast<std::uint64_t>(low);
  if (span < 64 * static_cast<std::uint64_t>(ids.size()))
  {
    std::vector<std::uint64_t> seen(span / 64 + 1, 0);
    for (const GlobalId id : ids)
    {
      const std::uint64_t k = static_cast<std::uint64_t>(id) - static_cast<std::uint64_t>(low);
      const std::uint64_t bit = std::uint64_t(1) << (k & 63);
      if (seen[k >> 6] & bit)
        return true;
      seen[k >> 6] |= bit;
    }
    return false;
  }
  IdSlots slots(ids.size());
  for (std::size_t p = 0; p < ids.size(); ++p)
    if (slots.FirstOr(ids[p], static_cast<Index>(p)) != static_cast<Index>(p))
      return true;
  return false;
}
} // namespace

std::vector<Index> FirstPointOfEachId(const std::vector<GlobalId>& ids)
{
  std::vector<Index> first;
  if (!AnyRepeated(ids))
    return first;
  first.resize(ids.size());
  IdSlots slots(ids.size());
  for (std::size_t p = 0; p < ids.size(); ++p)
    first[p] = slots.FirstOr(ids[p], static_cast<Index>(p));
  return first;
}
} // namespace paraadapt
