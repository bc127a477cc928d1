// A value per edge (a pair of point ids) in one flat open-addressing table:
// the remesher asks it for most edges it looks at, so a lookup must cost one
// cache line, not the node chase of std::unordered_map.
#ifndef paraadapt_EdgeMemo_h
#define paraadapt_EdgeMemo_h

#include "Types.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace paraadapt
{
class EdgeMemo
{
public:
  /// The value stored for the edge ab (either order), or `absent`.
  std::int64_t Find(Index a, Index b, std::int64_t absent) const
  {
    if (this->Slots.empty())
      return absent;
    const std::uint64_t key = Key(a, b);
    for (std::size_t i = Hash(key) & this->Mask;; i = (i + 1) & this->Mask)
    {
      const Slot& s = this->Slots[i];
      if (s.key == key)
        return s.value;
      if (s.key == Empty)
        return absent;
    }
  }

  void Set(Index a, Index b, std::int64_t value)
  {
    if (2 * (this->Used + 1) > this->Slots.size())
      this->Grow();
    const std::uint64_t key = Key(a, b);
    for (std::size_t i = Hash(key) & this->Mask;; i = (i + 1) & this->Mask)
    {
      Slot& s = this->Slots[i];
      if (s.key == key || s.key == Empty)
      {
        this->Used += s.key == Empty;
        s.key = key;
        s.value = value;
        return;
      }
    }
  }

  std::size_t Size() const { return this->Used; }

  /// Forgets every edge and keeps the table's memory for the next ones.
  void Clear()
  {
    std::fill(this->Slots.begin(), this->Slots.end(), Slot{ Empty, 0 });
    this->Used = 0;
  }

  /// Keeps the edges for which keep(a, b, value) holds, in a table sized for
  /// them (stale entries would only take memory). `keep` may take a and b by
  /// reference and rename them (after the points are renumbered).
  template <typename Keep>
  void Prune(Keep keep)
  {
    std::vector<Slot> old;
    old.swap(this->Slots);
    this->Mask = 0;
    this->Used = 0;
    for (const Slot& s : old)
      if (s.key != Empty)
      {
        Index a = static_cast<Index>(s.key >> 32), b = static_cast<Index>(s.key & 0xffffffffu);
        if (keep(a, b, s.value))
          this->Set(a, b, s.value);
      }
  }

private:
  struct Slot
  {
    std::uint64_t key;
    std::int64_t value;
  };
  static constexpr std::uint64_t Empty = ~std::uint64_t(0); // no edge joins a point to itself

  static std::uint64_t Key(Index a, Index b)
  {
    const std::uint32_t lo = static_cast<std::uint32_t>(a < b ? a : b);
    const std::uint32_t hi = static_cast<std::uint32_t>(a < b ? b : a);
    return (std::uint64_t(lo) << 32) | hi;
  }
  static std::size_t Hash(std::uint64_t key)
  {
    key ^= key >> 33; // the finaliser of MurmurHash3: mixes both ids
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key);
  }
  void Grow()
  {
    std::vector<Slot> old;
    old.swap(this->Slots);
    std::size_t size = 1024;
    while (size < 4 * (this->Used + 1))
      size *= 2;
    this->Slots.assign(size, Slot{ Empty, 0 });
    this->Mask = size - 1;
    this->Used = 0;
    for (const Slot& s : old)
      if (s.key != Empty)
        this->Set(static_cast<Index>(s.key >> 32), static_cast<Index>(s.key & 0xffffffffu), s.value);
  }

  std::vector<Slot> Slots;
  std::size_t Mask = 0;
  std::size_t Used = 0;
};
} // namespace paraadapt

#endif
